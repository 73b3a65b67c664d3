#!/bin/sh
# A field in other units gives the same image (issue 31): the default scene's built-in field
# with its load ×1e6 and ×1e-3 (the stresses scale with it), each with its own cache, renders
# colour, τ_R, (s,t), their rates, both phases and the cell and glyph ids equal within 1e-6, and
# λ1, λ2, τ scaled by the factor. At the scene's own 257² and 256 px: with the cells stage's
# old A = 1 this fails on s, t, etaS, etaT in 397 pixels (at 97² and 96 px it did not).
#   units_same_image.sh TENSORLOOM SCENES_DIR
set -eu
T=$1 SCENES=$2
render() {
  rm -rf "cache_units_$1"
  $T render "$SCENES/default.json" --size 256x256 --spp 1 --cache-dir "cache_units_$1" -q \
    --set "field.builtin.magnitude=$1" -o "units_$1.exr"
}
render 1
for factor in 1e6 1e-3; do
  render $factor
  oiiotool units_1.exr --ch R,G,B,A,Z,s,t,etaS,etaT,tauR,phase.major,phase.minor,cell.id,glyph.id \
    units_$factor.exr --ch R,G,B,A,Z,s,t,etaS,etaT,tauR,phase.major,phase.minor,cell.id,glyph.id \
    --fail 1e-6 --diff
  back=$(python3 -c "print(1 / $factor)")
  oiiotool units_$factor.exr --ch lambda1,lambda2,tau --mulc "$back" \
    units_1.exr --ch lambda1,lambda2,tau --fail 1e-6 --diff
done
echo units-same-image
