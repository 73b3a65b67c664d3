#!/bin/sh
# Fig. 1 as the paper draws it (issue 33): the tensor with eigenvalues 0.6 and 0.15 maps the unit
# circle to an ellipse with those radii — measured on the render's glyph.id channel: the
# ellipse's extent along its major eigenvector (30°) and across it is 4:1 within 5 %, and its
# long radius is the circle's radius within 2 px.
#   fig1_ellipse.sh TENSORLOOM SCENES_DIR
set -eu
T=$1 SCENES=$2
S="$SCENES/fig1-tensor-ellipse.json"
"$T" render "$S" --size 512x0 --spp 1 --no-cache -q -o fig1_both.exr
"$T" render "$S" --size 512x0 --spp 1 --no-cache -q -o fig1_ellipse.exr --set glyphs.unit_circle=false
for f in both ellipse; do
  oiiotool "fig1_$f.exr" --ch glyph.id -o "fig1_${f}_id.exr"
  oiiotool --dumpdata "fig1_${f}_id.exr" > "fig1_$f.txt"
done
python3 - <<'PY'
import math, re
def glyph_pixels(name):  # glyph.id reads back normalised: a miss (0xFFFFFFFF) is 1, glyphs ~0
    out = []
    for line in open(name):
        m = re.match(r"\s*Pixel \((\d+), (\d+)\): ([0-9.e+-]+)", line)
        if m and float(m.group(3)) < 0.5:
            out.append((int(m.group(1)) + 0.5, int(m.group(2)) + 0.5))
    return out
disc = glyph_pixels("fig1_both.txt")      # the disc, with the ellipse inside it
ellipse = glyph_pixels("fig1_ellipse.txt")
r_disc = math.sqrt(len(disc) / math.pi)
cx = sum(p[0] for p in ellipse) / len(ellipse); cy = sum(p[1] for p in ellipse) / len(ellipse)
a = math.radians(30)  # image y grows downwards: the major axis at -30° in pixels
u = (math.cos(a), -math.sin(a)); v = (math.sin(a), math.cos(a))
along = max(abs((x - cx) * u[0] + (y - cy) * u[1]) for x, y in ellipse)
across = max(abs((x - cx) * v[0] + (y - cy) * v[1]) for x, y in ellipse)
print(f"ellipse radii {along:.1f} x {across:.1f} px (ratio {along / across:.2f}), circle {r_disc:.1f} px")
assert abs(along / across / 4 - 1) < 0.05, along / across
assert abs(along - r_disc) < 2, (along, r_disc)
PY
echo fig1-ellipse-ok
