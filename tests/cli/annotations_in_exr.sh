#!/bin/sh
# output.annotations_in_exr: the legend (inside-top-right) is burnt into the EXR's colour in its
# corner only — the opposite corner's colour is unchanged — and every data channel is equal,
# bit for bit, to the plain render's. A margin placement cannot be burnt in (exit 2).
#   annotations_in_exr.sh TENSORLOOM SCENES_DIR CACHE_DIR
set -eu
T=$1 SCENES=$2 CACHE=$3
R="$T render $SCENES/default.json -q --size 200x0 --spp 1 --set film.dpi=72 --cache-dir $CACHE --set field.builtin.resolution=\"97\""
A='annotations={"placement": "inside-top-right", "font_pt": 3}'
rm -f burnt.exr plain.exr
$R --set "$A" --set output.annotations_in_exr=true -o burnt.exr
$R --set "$A" -o plain.exr
for ch in cell.id glyph.id tauR tau lambda1 lambda2 s t etaS etaT phase.major phase.minor Z; do
  oiiotool plain.exr --ch "$ch" -o "plain_$ch.exr"
  oiiotool burnt.exr --ch "$ch" -o "burnt_$ch.exr"
  idiff -fail 0 -warn 0 "plain_$ch.exr" "burnt_$ch.exr" > /dev/null || { echo "data channel $ch changed"; exit 1; }
done
oiiotool plain.exr --ch R,G,B,A --cut 0,150,60,200 -o plain_corner.exr
oiiotool burnt.exr --ch R,G,B,A --cut 0,150,60,200 -o burnt_corner.exr
idiff -fail 0 -warn 0 plain_corner.exr burnt_corner.exr > /dev/null || { echo "colour changed away from the legend"; exit 1; }
oiiotool plain.exr --ch R,G,B,A --cut 140,0,200,50 -o plain_legend.exr
oiiotool burnt.exr --ch R,G,B,A --cut 140,0,200,50 -o burnt_legend.exr
if idiff -fail 0 -warn 0 plain_legend.exr burnt_legend.exr > /dev/null; then echo "no legend burnt in"; exit 1; fi
if $R --set 'annotations={}' --set output.annotations_in_exr=true -o never.exr 2> margin.err; then
  echo "a margin placement was burnt in"; exit 1
fi
grep -q 'output.annotations_in_exr: an EXR holds the render only' margin.err
echo annotations-in-exr-ok
