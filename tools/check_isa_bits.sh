#!/bin/sh
# check_isa_bits.sh — the two instruction sets of cmake/TensorloomIsa.cmake give the same images.
#
#   tools/check_isa_bits.sh [size=256]
#
# Builds `tensorloom` twice, for the x86-64 baseline (build-isa-x86-64/) and for x86-64-v3
# (build-isa-x86-64-v3/; needs a CPU with AVX2 and FMA to run), renders every scene in scenes/
# at size² with both, each computing its own segmentation, cells and phases (a fresh cache
# folder per set, so the whole pipeline is compared), and compares the EXRs byte for byte. Exits 1 if any differs. Takes about
# 20 minutes on 2 cores, most of it the two builds; not part of CI. An existing build folder of
# either set can stand in: BUILD_X86_64=… or BUILD_X86_64_V3=… (e.g. BUILD_X86_64_V3=build where
# `cmake --preset release` chose v3).
set -eu
size=${1:-256}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-isa-check
rm -rf "$out"
mkdir -p "$out"
build_x86_64=${BUILD_X86_64:-$root/build-isa-x86-64}
build_x86_64_v3=${BUILD_X86_64_V3:-$root/build-isa-x86-64-v3}
for isa in x86-64 x86-64-v3; do
  dir=$build_x86_64
  [ "$isa" = x86-64-v3 ] && dir=$build_x86_64_v3
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTENSORLOOM_ISA=$isa >/dev/null
  cmake --build "$dir" --target tensorloom
done
differ=0 scenes=0
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  for isa in x86-64 x86-64-v3; do
    dir=$build_x86_64
    [ "$isa" = x86-64-v3 ] && dir=$build_x86_64_v3
    "$dir/src/tensorloom" render "$scene" -q --size "${size}x$size" \
      --cache-dir "$out/cache-$isa" -o "$out/$name.$isa.exr"
  done
  scenes=$((scenes + 1))
  if cmp -s "$out/$name.x86-64.exr" "$out/$name.x86-64-v3.exr"; then
    echo "same bits  $name"
  else
    echo "DIFFERENT  $name"
    differ=$((differ + 1))
  fi
done
echo "$scenes scenes, $differ with different bits"
[ "$differ" -eq 0 ]
