#!/usr/bin/env bash
# Runs every shipped scenario (graphs/**/*.yaml with a robot: or controller: key) with two mvdc
# binaries and compares what they write (trace.csv, summary.json, summary.csv, effective.yaml;
# no plots), byte for byte: the check that a change leaves outputs identical.
#   usage: scripts/compare_outputs.sh OLD_MVDC NEW_MVDC [WORK_DIR]
# Both binaries read the scenario files of this checkout. Prints one line per scenario
# (identical / DIFFERENT / failed), then a summary; exits 1 when any scenario differs or fails.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d)}
mkdir -p "$work"
cd "$root"

identical=0 different=0 failed=0
while IFS= read -r file; do
  grep -qE '^(robot|controller):' "$file" || continue
  name=${file#graphs/}
  name=${name%.yaml}
  name=${name//\//_}
  status=ok
  for side in old new; do
    bin=$old
    [[ $side == new ]] && bin=$new
    rm -rf "$work/$side/$name"
    if ! "$bin" run "$file" --no-plot --jobs 2 --out "$work/$side/$name" >"$work/$side.$name.log" 2>&1; then
      status=failed
    fi
  done
  if [[ $status == failed ]]; then
    echo "failed     $file (logs: $work/old.$name.log, $work/new.$name.log)"
    failed=$((failed + 1))
  elif diff -r "$work/old/$name" "$work/new/$name" >"$work/$name.diff" 2>&1; then
    echo "identical  $file"
    identical=$((identical + 1))
  else
    echo "DIFFERENT  $file (diff -r $work/old/$name $work/new/$name)"
    different=$((different + 1))
  fi
done < <(find graphs -name '*.yaml' | sort)

echo "compare_outputs: $identical identical, $different different, $failed failed (outputs in $work)"
((different == 0 && failed == 0))
