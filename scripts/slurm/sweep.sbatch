#!/usr/bin/env bash
# One task of a study run as a Slurm job array: task K of N runs `mvdc sweep ... --shard K/N`,
# `mvdc stability-map ... --shard K/N` or `mvdc design SPEC ... --shard K/N` into STUDY_DIR/shard-K
# (docs/cluster.md, docs/design.md). After the array, merge.sbatch joins the shards (submit both
# with submit.sh, or by hand with --dependency).
#
#   sbatch --array=1-N [--cpus-per-task=C] scripts/slurm/sweep.sbatch STUDY_DIR sweep|stability-map|design SCENARIO|SPEC ARGS...
#
# ARGS are the subcommand's own (--param, --set, --case, --sample/--seed/--dist, --delay, --simulate;
# for design --seed);
# --shard, --out and --jobs are set here (--jobs from the task's CPUs). The array must be
# contiguous with step 1 (any first index). The mvdc binary is $MVDC (default: mvdc on PATH).
#SBATCH --job-name=mvdc-study
#SBATCH --cpus-per-task=1
set -euo pipefail

if (($# < 3)) || [[ $2 != sweep && $2 != stability-map && $2 != design ]]; then
  echo "usage: sbatch --array=1-N sweep.sbatch STUDY_DIR sweep|stability-map|design SCENARIO|SPEC ARGS..." >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}"
study=$1
command=$2
shift 2
first=${SLURM_ARRAY_TASK_MIN:-1}
count=${SLURM_ARRAY_TASK_COUNT:?}
if [[ ${SLURM_ARRAY_TASK_STEP:-1} != 1 ]]; then
  echo "sweep.sbatch: the array must have step 1 (found ${SLURM_ARRAY_TASK_STEP})" >&2
  exit 2
fi
shard=$((SLURM_ARRAY_TASK_ID - first + 1))
if ((shard < 1 || shard > count)); then
  echo "sweep.sbatch: task ${SLURM_ARRAY_TASK_ID} is outside ${first}..$((first + count - 1)): the array must be contiguous" >&2
  exit 2
fi
mkdir -p "$study"
exec "${MVDC:-mvdc}" "$command" "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$shard/$count" --out "$study/shard-$shard"
