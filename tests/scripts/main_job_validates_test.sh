#!/usr/bin/env bash
# main_job_validates_test.sh SOURCE_DIR MVDC: the main job validates every shipped YAML file.
# Reads the file list of the `mvdc validate` line of scripts/main_job.sh, expands it in the source
# tree, checks that it names every graphs/**/*.yaml and runs that line's validation with MVDC.
set -euo pipefail
src=$1 mvdc=$2
cd "$src"
line=$(sed -n 's/^"\$mvdc" validate \(.*\)$/\1/p' scripts/main_job.sh)
[[ -n $line ]] || { echo "FAILED: scripts/main_job.sh has no \"\$mvdc\" validate line" >&2; exit 1; }
read -r -a patterns <<<"$line"
listed=$(for p in "${patterns[@]}"; do compgen -G "$p" || true; done | sort -u)
shipped=$(find graphs -name '*.yaml' | sort -u)
missing=$(comm -13 <(printf '%s\n' "$listed") <(printf '%s\n' "$shipped"))
[[ -z $missing ]] || { printf 'FAILED: the main job does not validate:\n%s\n' "$missing" >&2; exit 1; }
# shellcheck disable=SC2086 # the globs of the line, expanded as the main job expands them
"$mvdc" validate $line
echo "main job validates all $(printf '%s\n' "$shipped" | grep -c .) shipped YAML files"
