#!/bin/sh
# Every scene in scenes/ renders at 128², 1 spp, and the render read back by OpenImageIO is
# 128 × 128 and not constant (a scene that renders nothing but background fails). The EXR is the
# render itself; a PNG of a scene with annotations would be its figure page, of another size.
#   render_every_scene.sh TENSORLOOM SCENES_DIR CACHE_DIR   prints "all-scenes-rendered"
set -u
tl=$1 scenes=$2 cache=$3
for f in "$scenes"/*.json; do
  name=$(basename "$f" .json)
  out="scene_$name.exr"
  "$tl" render "$f" -q --size 128x128 --spp 1 --cache-dir "$cache" -o "$out" || { echo "$name: render failed"; exit 1; }
  stats=$(oiiotool "$out" --printstats 2>&1)
  echo "$stats" | grep -q "128 x  128" || { echo "$name: not 128x128: $stats"; exit 1; }
  echo "$stats" | grep -q "Constant: No" || { echo "$name: a constant image"; exit 1; }
  echo "$name: ok"
done
echo all-scenes-rendered
