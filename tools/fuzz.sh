#!/bin/bash
# tools/fuzz.sh — builds the libFuzzer targets (clang, ASan + UBSan; the `fuzz` preset) and
# runs each for a set time on a corpus seeded from tests/data/, scenes/ and materials/.
#
#   tools/fuzz.sh [SECONDS_PER_TARGET=1800] [TARGET ...]   targets: vtk_legacy vtu pvtu scene cache
#                                                          vtp xdmf pvd exodus
#   FUZZ_PARALLEL=2 tools/fuzz.sh 1800                      two targets at a time
#
# Corpora grow in build-fuzz/corpus/<target>/ across runs; findings (crash-*, timeout-*,
# leak-*, oom-*) land in build-fuzz/findings/<target>/ and are copied to tests/data/fuzz/<target>/,
# where the normal test suite replays them once the bug is fixed. Each run's statistics
# (executions, coverage, corpus size) are printed at the end and kept in build-fuzz/logs/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-1800}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(vtk_legacy vtu pvtu scene cache vtp xdmf pvd exodus)
parallel=${FUZZ_PARALLEL:-1}

cmake --preset fuzz > /dev/null
cmake --build --preset fuzz --target $(printf 'fuzz_%s ' "${targets[@]}")

seed() {  # target → seed files
  case "$1" in
    vtk_legacy) ls tests/data/vtk/*.vtk ;;
    vtu) ls tests/data/vtk/*.vtu tests/data/fuzz/vtu/mixed-cells.vtu ;;
    pvtu) ls tests/data/fuzz/pvtu/*.pvtu ;;
    scene) ls scenes/*.json materials/*.json ;;
    vtp) ls tests/data/writers/*.vtp tests/data/fuzz/vtp/*.vtp ;;
    xdmf) ls tests/data/fuzz/xdmf/*.xdmf ;;
    pvd) ls tests/data/writers/*.pvd tests/data/fuzz/pvd/*.pvd ;;
    exodus) ls tests/data/writers/*.exo ;;
    cache) ;;  # made below from real cache files
  esac
}

# Cache seeds: payloads of real cache files (magic line, 16-character key and 8-byte size
# stripped at the front, the 8-byte checksum at the end), prefixed by the decoder byte
# (0 segmentation, 1 cell geometry, 2 stripe phase: fuzz_targets.h reads it modulo 3).
make_cache_seeds() {
  local dir=build-fuzz/corpus/cache tmp
  tmp=$(mktemp -d)
  build/src/tensorloom segment --resolution 17 --cache-dir "$tmp" --cells "$tmp/c.vtu" -q \
    || { echo "fuzz.sh: build the release preset first for cache seeds" >&2; return 0; }
  # A stripe-phase cache file too (the default scene's stripes use the global phase).
  build/src/tensorloom render scenes/default.json --set 'field.builtin.resolution="17"' \
    --size 16x16 --spp 1 --cache-dir "$tmp" -q -o "$tmp/seed.png" || true
  for f in "$tmp"/*.bin; do
    local name prefix header
    name=$(basename "$f")
    case "$name" in segmentation-*) prefix='\x00' ;; cells-*) prefix='\x01' ;; *) prefix='\x02' ;; esac
    header=$(( $(head -n 1 "$f" | wc -c) + 16 + 8 ))
    { printf "$prefix"; tail -c +$((header + 1)) "$f" | head -c -8; } > "$dir/seed-$name"
  done
  rm -rf "$tmp"
}

run_one() {
  local t=$1 corpus=build-fuzz/corpus/$1 findings=build-fuzz/findings/$1
  mkdir -p "$corpus" "$findings" build-fuzz/logs "tests/data/fuzz/$t"
  for f in $(seed "$t"); do cp -n "$f" "$corpus/" 2>/dev/null || true; done
  [ "$t" = cache ] && make_cache_seeds
  # libFuzzer stops at its first finding: restart it until the time is used up, so every run
  # gets its full time and every finding is kept.
  local start=$SECONDS left=$seconds round=0 execs=0 n
  : > "build-fuzz/logs/$t.log"
  while [ "$left" -gt 0 ]; do
    round=$((round + 1))
    build-fuzz/tools/fuzz/fuzz_$t -max_total_time="$left" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" \
      "$corpus" "tests/data/fuzz/$t" > "build-fuzz/logs/$t.$round.log" 2>&1 || true
    cat "build-fuzz/logs/$t.$round.log" >> "build-fuzz/logs/$t.log"
    # Executions: the final statistics, or after a finding the last "#N" progress line.
    n=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/logs/$t.$round.log" | grep -o '[0-9]*$' || true)
    [ -z "$n" ] && n=$(grep -o '^#[0-9][0-9]*' "build-fuzz/logs/$t.$round.log" | tail -1 | tr -d '#' || true)
    execs=$((execs + ${n:-0}))
    left=$((seconds - (SECONDS - start)))
  done
  for f in "$findings"/*; do [ -e "$f" ] && cp -n "$f" "tests/data/fuzz/$t/"; done
  local cov units found
  cov=$(grep -o 'cov: [0-9]*' "build-fuzz/logs/$t.log" | tail -1 | grep -o '[0-9]*' || echo '?')
  units=$(ls "$corpus" | wc -l)
  found=$(ls "$findings" | wc -l)
  echo "fuzz.sh: $t: ${seconds} s in $round run(s), $execs executions, coverage $cov edges, corpus $units, findings $found"
}

running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then wait -n; running=$((running - 1)); fi
done
wait
