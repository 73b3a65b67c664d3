#!/bin/sh
# A solid's cut through every command that takes one (issue 32), on VTK's tetrahedral box
# (tests/data/writers/vtk_cut_solid.vtu) cut obliquely:
#   - `segment --cut` traces lines on their field: p99 of the lines' angle to it ≤ 2°;
#   - `field FILE --cut -o cut.vtu` writes the cut, and `info cut.vtu` reads back the same
#     field (counts, ranges, the plane's frame) as `info FILE --cut`;
#   - `info SCENE.json` of a scene with that cut prints the same figures again, and its EXR's
#     header says where the plane lies (tensorloom:planeFrame = the frame info prints);
#   - a cut in two pieces, one with a hole (meshio_pieces.vtu), segments into cells on both
#     pieces, the hole kept as a hole, and renders.
#   solid_cut_commands.sh TENSORLOOM WRITERS_DIR SCENE   prints "solid-cut-commands"
set -eu
tl=$1 data=$2 tl_scene=$3
cut="origin=1,0.5,0.5,normal=1,2,3"
"$tl" segment "$data/vtk_cut_solid.vtu" --cut "$cut" --no-cache -q --json cut_segment.json
"$tl" field "$data/vtk_cut_solid.vtu" --cut "$cut" -q -o cut_written.vtu
"$tl" info "$data/vtk_cut_solid.vtu" --cut "$cut" --json > cut_direct.json
"$tl" info cut_written.vtu --json > cut_reread.json
cat > cut_scene.json <<JSON
{"field": {"file": "$data/vtk_cut_solid.vtu",
           "cut": {"origin": [1, 0.5, 0.5], "normal": [1, 2, 3]}}}
JSON
"$tl" info cut_scene.json --json > cut_scene_info.json
"$tl" render "$tl_scene" --size 32x32 --spp 1 --no-cache -q -o cut_scene.exr \
  --set "field={\"file\": \"$data/vtk_cut_solid.vtu\", \"cut\": {\"origin\": [1, 0.5, 0.5], \"normal\": [1, 2, 3]}}"
oiiotool --info -v cut_scene.exr | grep "tensorloom:planeFrame" > cut_scene_frame.txt
pieces="origin=0,0,0.3,normal=0,0,1"
"$tl" segment "$data/meshio_pieces.vtu" --cut "$pieces" --no-cache -q --json pieces_segment.json
"$tl" render "$tl_scene" --size 96x64 --spp 1 --no-cache -q -o pieces.png \
  --set "field={\"file\": \"$data/meshio_pieces.vtu\", \"cut\": {\"origin\": [0, 0, 0.3], \"normal\": [0, 0, 1]}}"
test -s pieces.png
python3 - <<'PY'
import json, sys
p99 = json.load(open("cut_segment.json"))["quality"]["alignment"]["all"]["p99_degrees"]
direct, reread, scene = (json.load(open(f)) for f in
                         ("cut_direct.json", "cut_reread.json", "cut_scene_info.json"))
problems = [] if p99 <= 2 else [f"lines off their field: p99 {p99:.3f} degrees > 2"]
def close(a, b, tolerance=1e-9):
    if isinstance(a, list):
        return len(a) == len(b) and all(close(x, y, tolerance) for x, y in zip(a, b))
    return abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))
for name, other in (("cut_written.vtu read back", reread), ("info SCENE.json", scene)):
    for key in ("vertices", "triangles", "area", "lambda1", "lambda2", "lambda_ref"):
        if not close(direct[key], other[key]):
            problems.append(f"{name}: {key} {other[key]} != {direct[key]}")
    for axis in ("origin", "e1", "e2"):
        if not close(direct["plane"][axis], other["plane"][axis]):
            problems.append(f"{name}: plane {axis} {other['plane'][axis]} != {direct['plane'][axis]}")
header = [float(v) for v in open("cut_scene_frame.txt").read().split(":", 2)[2].split(",")]
# oiiotool prints 6 significant digits
if not close(header, direct["plane"]["origin"] + direct["plane"]["e1"] + direct["plane"]["e2"], 1e-5):
    problems.append(f"EXR tensorloom:planeFrame {header} is not the cut's frame {direct['plane']}")
cells = json.load(open("pieces_segment.json"))["cells"]
left = [c for c in cells if c["barycentroid"]["x"] < 1]
right = [c for c in cells if c["barycentroid"]["x"] > 1.5]
if not left or not right or len(left) + len(right) != len(cells):
    problems.append(f"pieces: cells {[c['barycentroid'] for c in cells]} not on both pieces")
if sum(len(c["holes"]) for c in left) != 1 or any(c["holes"] for c in right):
    problems.append("pieces: the hole through the first piece is not one hole")
if not any("out of the plane" in n for n in direct["notes"]):
    problems.append("info FILE --cut does not report the out-of-plane part")
print("\n".join(problems) if problems else "solid-cut-commands")
sys.exit(1 if problems else 0)
PY
