#!/bin/sh
# film.phase_memory_mb (issue 33, forks at poster size): a period finer than a phase mesh of that
# memory carries is raised by whole octaves, and the render says so — how many stripes each fork
# ends and what to raise the budget to; within the budget it says nothing.
#   phase_budget.sh TENSORLOOM SCENES_DIR
set -eu
T=$1 SCENES=$2
S="$SCENES/fig4a-major-even.json"
# A 33² field at 256 px: 8 px stripes need its triangles cut 4x (about 17 000 vertices).
render() { "$T" render "$S" --no-cache --size 256x0 --spp 1 --set 'field.builtin.resolution="33"' "$@"; }
render -o phase_budget.exr > phase_budget_default.out
if grep -q "^  phase " phase_budget_default.out; then
  cat phase_budget_default.out; echo "a phase within its budget was reported as raised"; exit 1
fi
render --set film.phase_memory_mb=1 -o phase_budget.exr > phase_budget_small.out
line=$(grep "^  phase     major stripes: solved for" phase_budget_small.out) || {
  cat phase_budget_small.out; echo "no note for a period the budget raised"; exit 1; }
echo "$line" | grep -q "every fork ends [0-9]* stripes at once" || { echo "$line"; exit 1; }
echo "$line" | grep -q "raise film.phase_memory_mb" || { echo "$line"; exit 1; }
echo phase-budget-ok
