#!/usr/bin/env bash
# One shard of a load sweep per task of a Slurm job array; all shards write into one folder
# (on a file system every node sees). Each shard runs the tasks k with k mod N = I - 1
# (`shellfrag sweep --shard I/N`) and skips what is already finished, so a failed or timed-out
# array task is simply submitted again.
#
#   sbatch --array=1-20 scripts/slurm/sweep-array.sbatch SWEEP.toml OUTPUT_FOLDER
#   (scripts/slurm/submit.sh does this and queues the criticality analysis after it)
#
# SHELLFRAG: the shellfrag executable (default: build/shellfrag of this checkout, else `shellfrag`
# on PATH). Cores: --cpus-per-task; `--jobs auto` fills the cores Slurm binds the task to.
#SBATCH --job-name=shellfrag-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=shellfrag-sweep-%A_%a.out
set -euo pipefail
spec=${1:?usage: sbatch --array=1-N sweep-array.sbatch SWEEP.toml OUTPUT_FOLDER}
out=${2:?usage: sbatch --array=1-N sweep-array.sbatch SWEEP.toml OUTPUT_FOLDER}
: "${SLURM_ARRAY_TASK_ID:?not a task of a Slurm job array (submit with sbatch --array=1-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?not a task of a Slurm job array (submit with sbatch --array=1-N)}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shellfrag=${SHELLFRAG:-$([ -x "$here/../../build/shellfrag" ] && echo "$here/../../build/shellfrag" || echo shellfrag)}
# Array indices may start anywhere (--array=0-19, 5-24): the shard is the position in the array.
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
echo "shard $shard/$SLURM_ARRAY_TASK_COUNT of $spec on $(hostname), ${SLURM_CPUS_PER_TASK:-?} cores"
exec "$shellfrag" sweep "$spec" -o "$out" --shard "$shard/$SLURM_ARRAY_TASK_COUNT" --jobs auto
