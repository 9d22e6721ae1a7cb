#!/bin/bash
#SBATCH --job-name=shadelab-batch
#SBATCH --array=1-16
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
# Grades a class on a Slurm cluster, one shard per array task (docs/batch.md).
# From the repository root (its build/ on a shared file system):
#   sbatch scripts/slurm-grade.sbatch SUBMISSIONS OUT [batch options...]
#   build/shadelab batch merge OUT/shard-* --out OUT/class     # once every task is done
# The number of shards is the array's size: sbatch --array=1-40 ... makes 40.
set -euo pipefail
submissions=${1:?usage: sbatch scripts/slurm-grade.sbatch SUBMISSIONS OUT [batch options...]}
out=${2:?usage: sbatch scripts/slurm-grade.sbatch SUBMISSIONS OUT [batch options...]}
shift 2
shadelab=${SHADELAB:-build/shadelab}
"$shadelab" batch "$submissions" --out "$out/shard-$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/${SLURM_ARRAY_TASK_COUNT:?run it with sbatch --array}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
