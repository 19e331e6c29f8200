#!/bin/bash
#SBATCH --job-name=chipdem-study
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
# One case of a study per task of a Slurm job array (submit-study.sh submits it). The case's
# folder is OUT/cases/<id>, on a file system every node sees.
set -euo pipefail
: "${STUDY:?set STUDY to the study file}" "${OUT:?set OUT to the output folder}"
id=$(chipdem study "$STUDY" --list-cases | sed -n "$((SLURM_ARRAY_TASK_ID + 1))p")
[ -n "$id" ] || { echo "no case for task $SLURM_ARRAY_TASK_ID" >&2; exit 2; }
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
exec chipdem study "$STUDY" --out "$OUT" --case "$id" --quiet
