#!/bin/sh
# check_isa_bits.sh — the two instruction sets of cmake/TensorloomIsa.cmake give the same images.
#
#   tools/check_isa_bits.sh [size=256]
#
# Builds `tensorloom` twice, for the x86-64 baseline (build-isa-x86-64/) and for x86-64-v3
# (build-isa-x86-64-v3/; needs a CPU with AVX2 and FMA to run), and compares the two with
# tools/check_same_bits.sh: every scene rendered size pixels wide by both, each computing its
# own segmentation, cells and phases (a fresh cache folder per set, so the whole pipeline is
# compared), the EXRs compared byte for byte ("base" is x86-64, "new" x86-64-v3). Exits 1 if any differs. Takes about
# 20 minutes on 2 cores, most of it the two builds; not part of CI. An existing build folder of
# either set can stand in: BUILD_X86_64=… or BUILD_X86_64_V3=… (e.g. BUILD_X86_64_V3=build where
# `cmake --preset release` chose v3).
set -eu
size=${1:-256}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-isa-check
build_x86_64=${BUILD_X86_64:-$root/build-isa-x86-64}
build_x86_64_v3=${BUILD_X86_64_V3:-$root/build-isa-x86-64-v3}
for isa in x86-64 x86-64-v3; do
  dir=$build_x86_64
  [ "$isa" = x86-64-v3 ] && dir=$build_x86_64_v3
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTENSORLOOM_ISA=$isa >/dev/null
  cmake --build "$dir" --target tensorloom
done
# The comparison itself is a refactoring's: the same scenes, fresh caches, byte for byte.
OUT=$out exec "$root/tools/check_same_bits.sh" "$build_x86_64/src/tensorloom" \
  "$build_x86_64_v3/src/tensorloom" "$size"
