#!/usr/bin/env bash
# Submits a study as a Slurm job array of N tasks and its merge job, which starts when every task
# has succeeded. Prints the two job ids; the whole table ends up in STUDY_DIR/merged/.
#
#   scripts/slurm/submit.sh N STUDY_DIR sweep|stability-map|design SCENARIO|SPEC ARGS...
#
# Extra sbatch options (partition, time, CPUs per task) go in SBATCH_* environment variables or
# $MVDC_SBATCH_OPTIONS, e.g. MVDC_SBATCH_OPTIONS="--partition=short --cpus-per-task=4 --time=1:00:00".
set -euo pipefail

if (($# < 4)); then
  echo "usage: submit.sh N STUDY_DIR sweep|stability-map|design SCENARIO|SPEC ARGS..." >&2
  exit 2
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tasks=$1
study=$2
shift 2
mkdir -p "$study"
read -r -a options <<< "${MVDC_SBATCH_OPTIONS:-}"
array=$(sbatch --parsable "${options[@]}" --array="1-$tasks" --output="$study/slurm-%A_%a.out" "$here/sweep.sbatch" "$study" "$@")
array=${array%%;*}
merge=$(sbatch --parsable "${options[@]}" --dependency="afterok:$array" --output="$study/slurm-%j-merge.out" "$here/merge.sbatch" "$study")
merge=${merge%%;*}
echo "array job $array ($tasks tasks), merge job $merge; the table will be in $study/merged/"
