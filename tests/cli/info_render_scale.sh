#!/bin/sh
# `info` and `render` draw a field at one scale: the λ_ref, A and τ_R range at the vertices
# that info prints are the ones render prints; the λ_ref and A that info prints (and computes
# its τ_R range with) are the ones render prints for the same file, given or automatic.
#   info_render_scale.sh TENSORLOOM SCENES_DIR FIELD CACHE_DIR
set -eu
T=$1 SCENES=$2 FIELD=$3 CACHE=$4
scale_of() { sed -n 's/^  scale *//p'; }
tau_r_of() { sed -n 's/^  tauR *\(\[[^]]*\]\).*/\1/p'; }
for given in "" "250"; do
  info_opt="" render_opt=""
  if [ -n "$given" ]; then
    info_opt="--lambda-ref $given"
    render_opt="--set field.lambda_ref=$given"
  fi
  info=$($T info "$FIELD" $info_opt)
  render=$($T render "$SCENES/default.json" --size 16x16 --spp 1 --cache-dir "$CACHE" \
      --set "field={\"file\": \"$FIELD\"}" $render_opt -o info_render_scale.exr)
  i=$(echo "$info" | scale_of) r=$(echo "$render" | scale_of)
  ti=$(echo "$info" | tau_r_of) tr=$(echo "$render" | tau_r_of)
  echo "info:   $i; tauR $ti"
  echo "render: $r; tauR $tr"
  [ -n "$i" ] && [ "$i" = "$r" ] || { echo "the scales differ"; exit 1; }
  [ -n "$ti" ] && [ "$ti" = "$tr" ] || { echo "the tauR ranges differ"; exit 1; }
done
# The τ_R range info prints is computed with that A (A = 1 would give other numbers).
$T info "$FIELD" | grep -q "tauR .*(with that A, as render computes it)"
echo info-render-same-scale
