#!/bin/sh
# A mesh far from the origin renders as it does at the origin (issue 34, item 3): the same
# field on a grid of dyadic coordinates (exact after any offset here) placed at 0, 10^6 and
# 10^9 gives the same EXR, every channel bit for bit, and its worldToNDC maps the domain's centre
# to the same place; a non-dyadic offset (10^6 + 0.3) the same colour within half-float
# rounding. Before the local origin (b5d5a22): blocky at 10^6 (82 % of pixels differ), black at
# 10^9.
#   far_from_origin.sh TENSORLOOM
set -eu
T=$1
field() {  # field OFFSET FILE: a wedge-trisector pair on a 33² grid of [-1, 1]², shifted
  python3 - "$1" "$2" <<'PY'
import sys
o, out = float(sys.argv[1]), sys.argv[2]
n = 33
pts, ten, tris = [], [], []
for j in range(n):
    for i in range(n):
        x, y = -1 + i / 16, -1 + j / 16
        pts.append((x + o, y))
        a, b = x * x - y * y - 0.1, 1.4 * x * y + 0.05 * x
        ten.append((1 + a, 1 - a, b))
for j in range(n - 1):
    for i in range(n - 1):
        v = j * n + i
        tris += [(v, v + 1, v + n + 1), (v, v + n + 1, v + n)]
with open(out, "w") as f:
    f.write("# vtk DataFile Version 3.0\nfar\nASCII\nDATASET UNSTRUCTURED_GRID\n")
    f.write(f"POINTS {len(pts)} double\n" + "".join(f"{x!r} {y!r} 0\n" for x, y in pts))
    f.write(f"CELLS {len(tris)} {4 * len(tris)}\n" + "".join(f"3 {a} {b} {c}\n" for a, b, c in tris))
    f.write(f"CELL_TYPES {len(tris)}\n" + "5\n" * len(tris))
    f.write(f"POINT_DATA {len(pts)}\nTENSORS stress double\n")
    f.write("".join(f"{a!r} {c!r} 0\n{c!r} {b!r} 0\n0 0 0\n" for a, b, c in ten))
PY
}
for o in 0 1e6 1e9 1000000.3; do
  field "$o" "far_$o.vtk"
  "$T" render "far_$o.vtk" --size 192x0 --spp 2 --no-cache -q -o "far_$o.exr"
done
for o in 1e6 1e9; do
  oiiotool far_0.exr "far_$o.exr" --fail 0 --failpercent 0 --diff > /dev/null ||
    { echo "offset $o: the EXR differs from the one at the origin"; exit 1; }
done
oiiotool far_0.exr --ch R,G,B,A far_1000000.3.exr --ch R,G,B,A --fail 0.002 --diff > /dev/null ||
  { echo "offset 1e6 + 0.3: the colour differs"; exit 1; }
# The double worldToNDC (Imath's row-vector storage: the last row is the translation) is the
# field's own: the same scale, the translation moved by the offset (to oiiotool's 6 digits;
# tests/output/test_output.cpp checks the doubles exactly).
for o in 0 1e9; do
  oiiotool --info -v "far_$o.exr" | sed -n 's/.*tensorloom:worldToNDC: //p' > "ndc_$o.txt"
done
python3 - <<'PY'
m0 = [float(v) for v in open("ndc_0.txt").read().split(",")]
m9 = [float(v) for v in open("ndc_1e9.txt").read().split(",")]
assert len(m0) == 16 and m0[:12] == m9[:12], (m0, m9)
assert abs(m9[12] - (m0[12] - m0[0] * 1e9)) <= 1e-5 * abs(m9[12]), (m0[12], m9[12])
assert m9[13:] == m0[13:], (m0, m9)
PY
echo far-from-origin-same-image
