#!/usr/bin/env bash
# The merge job of a study run with sweep.sbatch: `mvdc merge STUDY_DIR/shard-* --out STUDY_DIR/merged`.
# Submit it after the array: sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch STUDY_DIR
# `mvdc merge` refuses a hole, an overlap or shards of different studies (exit status 2).
#SBATCH --job-name=mvdc-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

if (($# != 1)); then
  echo "usage: sbatch --dependency=afterok:ID merge.sbatch STUDY_DIR" >&2
  exit 2
fi
shopt -s nullglob
shards=("$1"/shard-*)
if ((${#shards[@]} == 0)); then
  echo "merge.sbatch: no shard folders in $1" >&2
  exit 2
fi
exec "${MVDC:-mvdc}" merge "${shards[@]}" --out "$1/merged"
