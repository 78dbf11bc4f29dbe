#!/bin/bash
# Slurm job array for `dsloc sweep run`: array task i of K runs shard i/K into its own store;
# merge them afterwards. Source: Slurm job arrays (slurm.schedmd.com/job_array.html).
#
#   K=8; mkdir -p shards
#   sbatch --array=0-$((K - 1)) tools/slurm/sweep_array.sbatch scenarios/sweeps/thresholds.yaml shards
#   dsloc sweep merge shards/shard_*.sqlite -o thresholds.sqlite   # after the array finished
#
# Arguments: SPEC OUT_DIR [DSLOC]. A task that is requeued or resubmitted resumes its shard.
#SBATCH --job-name=dsloc-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=dsloc-sweep_%A_%a.log
set -euo pipefail
spec=$1
out=$2
dsloc=${3:-dsloc}
: "${SLURM_ARRAY_TASK_ID:?run through sbatch --array=0-(K-1)}"
K=${DSLOC_SHARDS:-$((SLURM_ARRAY_TASK_MAX + 1))}
exec "$dsloc" sweep run "$spec" --out "$out/shard_${SLURM_ARRAY_TASK_ID}.sqlite" \
  --shard "${SLURM_ARRAY_TASK_ID}/${K}" --jobs "${SLURM_CPUS_PER_TASK:-1}" -q
