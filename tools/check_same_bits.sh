#!/bin/sh
# check_same_bits.sh — two builds of tensorloom give the same images: a refactoring's check.
#
#   tools/check_same_bits.sh BASE_TENSORLOOM NEW_TENSORLOOM [size=128]
#
# Renders every scene in scenes/ and scenes/print/ size pixels wide (the height from the
# scene's aspect) with both binaries, each computing
# its own segmentation, cells and phases (a fresh cache folder per binary, so the whole pipeline
# is compared, not a cache the first one wrote), and compares the EXRs pixel for pixel, every
# channel exact (`tensorloom compare` with no tolerance: the headers differ, as each records its
# build's revision). Exits 1 if any differs. The base is usually the previous commit's build (a `git worktree` of it built with
# `cmake --preset release && cmake --build --preset release --target tensorloom`).
# Not part of CI (two builds); about a minute per binary at 128² on 2 cores.
set -eu
base=$1 new=$2 size=${3:-128}
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/build-same-bits}
rm -rf "$out"
mkdir -p "$out"
differ=0 scenes=0
for scene in "$root"/scenes/*.json "$root"/scenes/print/*.json; do
  [ -e "$scene" ] || continue
  name=$(basename "$scene" .json)
  for which in base new; do
    bin=$base
    [ "$which" = new ] && bin=$new
    "$bin" render "$scene" -q --size "${size}x0" --cache-dir "$out/cache-$which" \
      -o "$out/$name.$which.exr"
  done
  scenes=$((scenes + 1))
  if "$new" compare "$out/$name.new.exr" "$out/$name.base.exr" --colour-tolerance 0 \
    --colour-fraction 0 > /dev/null 2>&1; then
    echo "same bits  $name"
  else
    echo "DIFFERENT  $name"
    differ=$((differ + 1))
  fi
done
echo "$scenes scenes, $differ with different bits"
[ "$differ" -eq 0 ]
