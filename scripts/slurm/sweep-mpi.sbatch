#!/usr/bin/env bash
# A load sweep farmed over MPI ranks (rank 0 hands out tasks, the others run them), then its
# analysis, in one job. Needs a build with MPI (`shellfrag sweep --mpi`; Debian's openmpi).
#
#   sbatch --ntasks=64 scripts/slurm/sweep-mpi.sbatch SWEEP.toml OUTPUT_FOLDER
#SBATCH --job-name=shellfrag-sweep-mpi
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=shellfrag-sweep-mpi-%j.out
set -euo pipefail
spec=${1:?usage: sbatch --ntasks=K sweep-mpi.sbatch SWEEP.toml OUTPUT_FOLDER}
out=${2:?usage: sbatch --ntasks=K sweep-mpi.sbatch SWEEP.toml OUTPUT_FOLDER}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shellfrag=${SHELLFRAG:-$([ -x "$here/../../build/shellfrag" ] && echo "$here/../../build/shellfrag" || echo shellfrag)}
srun "$shellfrag" sweep "$spec" -o "$out" --mpi
"$shellfrag" criticality "$out"
