#!/usr/bin/env bash
# Runs tools/slurm/sweep_array.sbatch as a 3-task array on a throwaway single-node Slurm
# (munged + slurmctld + slurmd on localhost, all state in WORK_DIR) and checks the merged shards
# equal the single-process run. Exit 77 (CTest skip) with the reason when Slurm cannot start here.
# Usage: sweep_slurm_test.sh DSLOC SOURCE_DIR WORK_DIR
set -uo pipefail
dsloc=$1 src=$2 work=$3
skip() { echo "SKIP: $*"; exit 77; }
for b in munged slurmctld slurmd sbatch squeue; do
  command -v "$b" >/dev/null ||
    skip "$b not installed; enable this test with: sudo apt-get install -y slurm-wlm munge"
done
[ "$(id -u)" -eq 0 ] || skip "needs root to start slurmd; run the tests as root (sudo ctest ...)"
rm -rf "$work" && mkdir -p "$work"/{spool,state,munge,shards} && cd "$work" || exit 1
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; }
trap cleanup EXIT
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
dd if=/dev/urandom of=munge/key bs=1024 count=1 2>/dev/null && chmod 400 munge/key
munged --key-file="$work/munge/key" --socket="$work/munge/sock" --pid-file="$work/munge/pid" \
  --log-file="$work/munge/log" --seed-file="$work/munge/seed" --force 2>munge/err ||
  skip "munged did not start: $(cat munge/err)"
pids+=("$(cat munge/pid)")
cat > slurm.conf <<CONF
ClusterName=dslocsweep
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge/sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -f "$SLURM_CONF" > ctld.out 2>&1 & pids+=($!)
slurmd -D -f "$SLURM_CONF" > slurmd.out 2>&1 & pids+=($!)
up=0
for _ in $(seq 1 50); do
  if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then up=1; break; fi
  sleep 0.2
done
if [ $up -eq 0 ]; then
  skip "single-node Slurm did not come up: sinfo: $(sinfo -h 2>&1 | head -1);" \
    "slurmctld: $(tail -2 slurmctld.log ctld.out 2>/dev/null | tr '\n' ' ');" \
    "slurmd: $(tail -2 slurmd.log slurmd.out 2>/dev/null | tr '\n' ' ')"
fi
cat > tiny.yaml <<YAML
world: $src/sim/worlds/exhibition_hall.yaml
robot: $src/robots/jinny.yaml
start: [5.0, 18.0, 90]
duration: 2
motion:
  segments: [{duration: 2, vx: 0.3}]
localization:
  initial_pose: known
  samples: {global: 200, local: 100}
expect:
  pose_error: {final_below: 0.3}
YAML
printf 'scenarios: [tiny.yaml]\ngrid: {samples.local: [50, 100]}\nseeds: [1, 2, 3]\n' > spec.yaml
"$dsloc" sweep run spec.yaml --out single.sqlite -q || exit 1
job=$(sbatch --parsable --array=0-2 --chdir="$work" "$src/tools/slurm/sweep_array.sbatch" \
  spec.yaml shards "$dsloc") || skip "sbatch failed"
for _ in $(seq 1 300); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || { echo "array $job did not finish"; exit 1; }
"$dsloc" sweep merge shards/shard_0.sqlite shards/shard_1.sqlite shards/shard_2.sqlite \
  -o merged.sqlite || { cat dsloc-sweep_*.log; exit 1; }
diff <("$dsloc" sweep rows single.sqlite) <("$dsloc" sweep rows merged.sqlite) || exit 1
echo "sweep_slurm_test: array $job (3 tasks) merged == single run"
