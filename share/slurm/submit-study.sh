#!/bin/bash
# Submits a study as a Slurm job array, one case a task (study-array.sh, beside this file),
# and the job that collects it once the array has ended however it ended (afterany: a collect
# after failed or cancelled tasks lists what is missing and exits 3).
# Usage: submit-study.sh STUDY OUT [TASKS]
#   TASKS: the tasks to (re)submit as an --array list, e.g. 1 or 0,2 (default: every case).
#   Prints the array's job id and the collect job's id.
set -euo pipefail
STUDY=$(readlink -f "$1") OUT=$(readlink -m "$2")
here=$(dirname "$(readlink -f "$0")")
n=$(chipdem study "$STUDY" --list-cases | wc -l)
jid=$(sbatch --parsable --array="${3:-0-$((n - 1))}" --export=ALL,STUDY="$STUDY",OUT="$OUT" "$here/study-array.sh")
cid=$(sbatch --parsable --dependency=afterany:"$jid" --export=ALL,STUDY="$STUDY",OUT="$OUT" \
        --job-name=chipdem-collect --output=slurm-%j.out --wrap "chipdem study '$STUDY' --out '$OUT' --collect")
echo "$jid $cid"
