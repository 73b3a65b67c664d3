#!/bin/sh
# The farm without Slurm, end to end: `farm` plans 3 crops of whole bands and writes the
# scripts (a job array of 3 tasks, an assembly after all of them: afterok), run-local.sh renders
# them and assembles; the assembled EXR and PNG equal the single-process render byte for byte.
# A missing crop stops the assembly with exit 2 naming it, and leaves no output.
#   farm_local.sh TENSORLOOM SCENES_DIR
set -eu
T=$1 SCENES=$2
rm -rf farm_local single_farm.exr single_farm.png
# A 97² field: the comparison is of the crops and their assembly, not of the segmentation.
F='field.builtin.resolution="97"'
"$T" farm "$SCENES/default.json" -q --tasks 3 --out farm_local --size 160x0 --spp 2 \
  --threads 1 --set "$F" -o final.exr -o final.png
grep -q -- '--array=0-2' farm_local/farm.sbatch
grep -q -- '--cpus-per-task=1' farm_local/farm.sbatch
grep -q -- '--dependency=afterok' farm_local/submit.sh
[ "$(grep -c 'crop=0,' farm_local/task.sh)" -eq 3 ]
farm_local/run-local.sh 2 > /dev/null
"$T" render "$SCENES/default.json" -q --size 160x0 --spp 2 --set "$F" \
  --cache-dir farm_local/cache -o single_farm.exr -o single_farm.png
cmp farm_local/final.exr single_farm.exr
cmp farm_local/final.png single_farm.png
rm farm_local/final.exr farm_local/crops/crop-0001.exr
if "$T" assemble farm_local 2> assemble.err; then echo "assembled without crop 1"; exit 1; fi
grep -q 'crop-0001.exr.*not been rendered' assemble.err || { cat assemble.err; exit 1; }
[ ! -e farm_local/final.exr ]
echo farm-local-ok
