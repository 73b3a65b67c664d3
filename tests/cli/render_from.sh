#!/bin/sh
# Issue 35: a render says how it was made, and is made again from that alone.
#   render_from.sh TENSORLOOM SOURCE_DIR
# A scene reading a FEM file is rendered; `info` on its EXR names the scene, the field file and
# the build; `render --from` gives the same file byte for byte (header and pixels); after the
# field file changes (a byte appended: the same field) it warns and the pixels stay the same;
# with the scene file gone it renders from the recorded scene. Every committed reference of the
# project's suite (tests/suite/references) is made again pixel for pixel, every channel exact.
set -eu
tl=$1 src=$2
rm -rf render_from && mkdir render_from && cd render_from
cp "$src/tests/data/fem/plate_hole.vtk" field.vtk
cat > scene.json <<'EOF'
{"field": {"file": "field.vtk"}, "film": {"width": 48, "spp": 2},
 "layers": [{"type": "color", "scalar": "tauR"}, {"type": "stripes", "period_px": 4}]}
EOF
"$tl" render scene.json --no-cache -q -o a.exr -o a.png
"$tl" info a.exr > info.txt
grep -q "scene .*render_from/scene.json" info.txt || { cat info.txt; echo "info names no scene"; exit 1; }
grep -q "input .*field.vtk (" info.txt || { cat info.txt; echo "info names no field file"; exit 1; }
grep -q "made by    tensorloom .*instruction set" info.txt || { cat info.txt; echo "no build"; exit 1; }
"$tl" info --json a.exr | grep -q '"resolved"' || { echo "no resolved scene in --json"; exit 1; }

"$tl" render --from a.exr --no-cache -o b.exr > from.txt 2>&1
grep -q "the same bits expected" from.txt || { cat from.txt; echo "no 'same bits'"; exit 1; }
cmp a.exr b.exr || { echo "render --from gave other bytes"; exit 1; }

echo >> field.vtk  # the same field, another file
"$tl" render --from a.exr --no-cache -q -o c.exr 2> changed.txt
grep -q "warning: input .*field.vtk has changed since the render" changed.txt ||
  { cat changed.txt; echo "no warning of the changed input"; exit 1; }
"$tl" compare c.exr a.exr --colour-tolerance 0 --colour-fraction 0 > /dev/null ||
  { echo "the same field rendered otherwise"; exit 1; }

rm scene.json
"$tl" render --from a.exr --no-cache -q -o d.exr 2> gone.txt
grep -q "scene.json is gone" gone.txt || { cat gone.txt; echo "no warning of the gone scene"; exit 1; }
"$tl" compare d.exr a.exr --colour-tolerance 0 --colour-fraction 0 > /dev/null ||
  { echo "the recorded scene rendered otherwise"; exit 1; }

references=0
for ref in "$src"/tests/suite/references/*.exr; do
  "$tl" render --from "$ref" --no-cache -q -o again.exr 2> /dev/null
  "$tl" compare again.exr "$ref" --colour-tolerance 0 --colour-fraction 0 > compare.txt ||
    { cat compare.txt; echo "render --from $ref differs"; exit 1; }
  references=$((references + 1))
done
[ "$references" -ge 4 ] || { echo "only $references references"; exit 1; }
echo "render-from-ok ($references references made again)"
