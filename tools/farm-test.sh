#!/usr/bin/env bash
# The farm on a real Slurm, end to end, on this one machine: installs slurm-wlm and munge
# (Debian), starts munged, slurmctld and slurmd on localhost with a private configuration,
# submits `tensorloom farm`'s job array and its dependent assembly job, waits, and checks that
# the assembled EXR and PNG equal the single-process render byte for byte.
#
#   tools/farm-test.sh BUILD_DIR [--tasks N] [--size WxH] [--poster]
#
# --poster: instead, a 20000 × 20000 poster (colour only) in 16 crops through the local
# script, with the assembly's wall time and peak memory (/usr/bin/time -v).
# Needs root (it starts daemons). Not part of ctest: daemons and a scheduler are too much for
# CI; the local path (run-local.sh) is tested there (tests/cli/farm_local.sh).
set -euo pipefail
build=${1:?usage: tools/farm-test.sh BUILD_DIR [--tasks N] [--size WxH] [--poster]}
shift
tasks=4 size=512x0 poster=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --tasks) tasks=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --poster) poster=1; shift ;;
    *) echo "farm-test.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
here=$(cd "$(dirname "$0")/.." && pwd)
T=$(cd "$build" && pwd)/src/tensorloom
work=$(mktemp -d /tmp/tensorloom-farm-test.XXXXXX)
echo "farm-test: working in $work"

if [[ $poster -eq 1 ]]; then
  "$T" farm "$here/scenes/default.json" --tasks 16 --out "$work/poster" --size 20000x20000 \
    --spp 1 --set film.data_channels=false -o poster.exr
  start=$(date +%s)
  seq 0 15 | xargs -P 1 -n 1 "$work/poster/task.sh"
  echo "farm-test: 16 crops rendered in $(( $(date +%s) - start )) s"
  /usr/bin/time -v "$T" assemble "$work/poster" 2> "$work/assemble.time"
  grep -E 'Elapsed|Maximum resident' "$work/assemble.time"
  ls -l "$work/poster/poster.exr"
  exrheader "$work/poster/poster.exr" | grep -E 'dataWindow|tiles'
  exit 0
fi

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge
fi
host=$(hostname -s)
cpus=$(nproc)
memory=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512 ))
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=tensorloom-test
SlurmctldHost=$host
AuthType=auth/munge
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmdSpoolDir=$work/spool
StateSaveLocation=$work/state
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
cleanup() {
  [[ -f $work/slurmd.pid ]] && kill "$(cat "$work/slurmd.pid")" 2>/dev/null || true
  [[ -f $work/slurmctld.pid ]] && kill "$(cat "$work/slurmctld.pid")" 2>/dev/null || true
  [[ -f $work/munged.pid ]] && kill "$(cat "$work/munged.pid")" 2>/dev/null || true
}
trap cleanup EXIT
mkdir -p /run/munge
munged --force --pid-file="$work/munged.pid" --socket=/run/munge/munge.socket.2 \
  --log-file="$work/munged.log" || { cat "$work/munged.log"; exit 1; }
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo
sinfo -h -o %T | grep -q idle || { echo "farm-test: the node did not come up"; tail "$work"/slurm*.log; exit 1; }

start=$(date +%s)
"$T" farm "$here/scenes/default.json" --tasks "$tasks" --out "$work/farm" --size "$size" \
  --spp 2 --threads 1 -o final.exr -o final.png
"$work/farm/submit.sh"
for _ in $(seq 600); do
  [[ -z $(squeue -h) ]] && break
  sleep 1
done
echo "farm-test: Slurm ran $tasks crop tasks and the assembly in $(( $(date +%s) - start )) s"
cat "$work/farm/logs/assemble.log"
[[ -f $work/farm/final.exr ]] || { echo "farm-test: no assembled image"; tail "$work"/farm/logs/*; exit 1; }
"$T" render "$here/scenes/default.json" -q --size "$size" --spp 2 --cache-dir "$work/farm/cache" \
  -o "$work/single.exr" -o "$work/single.png"
cmp "$work/farm/final.exr" "$work/single.exr"
cmp "$work/farm/final.png" "$work/single.png"
echo "farm-test: the Slurm-assembled EXR and PNG equal the single render byte for byte"
