#!/usr/bin/env bash
# Submits a sharded sweep as a Slurm job array of N tasks and its analysis after it.
#
#   scripts/slurm/submit.sh SWEEP.toml OUTPUT_FOLDER N [criticality options]
#
# Prints the two job ids. The analysis runs only when every shard succeeded (afterok); if one
# failed, resubmit the array (finished tasks are skipped), then the analysis.
set -euo pipefail
spec=${1:?usage: submit.sh SWEEP.toml OUTPUT_FOLDER N [criticality options]}
out=${2:?usage: submit.sh SWEEP.toml OUTPUT_FOLDER N [criticality options]}
shards=${3:?usage: submit.sh SWEEP.toml OUTPUT_FOLDER N [criticality options]}
shift 3
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
array=$(sbatch --parsable --array="1-$shards" "$here/sweep-array.sbatch" "$spec" "$out")
analysis=$(sbatch --parsable --dependency="afterok:${array%%;*}" "$here/criticality.sbatch" "$out" "$@")
echo "sweep array: job $array ($shards shards); criticality: job $analysis (after the array)"
