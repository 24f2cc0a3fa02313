#!/usr/bin/env bash
# The analysis of a finished sweep folder: critical point, exponents, data collapse
# (criticality.json, CSVs and figures in the folder). Queue it after the sweep's array with
# --dependency=afterok:ARRAY_JOB_ID (scripts/slurm/submit.sh does). Extra arguments go to
# `shellfrag criticality` (e.g. --bootstrap 500).
#
#   sbatch --dependency=afterok:123456 scripts/slurm/criticality.sbatch OUTPUT_FOLDER [OPTIONS]
#SBATCH --job-name=shellfrag-criticality
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=shellfrag-criticality-%j.out
set -euo pipefail
out=${1:?usage: sbatch criticality.sbatch OUTPUT_FOLDER [criticality options]}
shift
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shellfrag=${SHELLFRAG:-$([ -x "$here/../../build/shellfrag" ] && echo "$here/../../build/shellfrag" || echo shellfrag)}
exec "$shellfrag" criticality "$out" "$@"
