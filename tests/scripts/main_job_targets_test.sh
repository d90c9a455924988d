#!/usr/bin/env bash
# main_job_targets_test.sh SOURCE_DIR CMAKE: the main job builds only what it runs (issue 18.10).
# Reads the target list scripts/main_job.sh hands scripts/build.sh (MVDC_TARGETS=...), configures
# a scratch tree and asks make what building those targets would compile (make -n: nothing is
# compiled): the mvdc tool's sources must be in it, and no test, benchmark or fuzz source.
set -euo pipefail
src=$1 cmake=$2
targets=$(sed -n 's/^MVDC_TARGETS=\([^ ]*\) bash scripts\/build.sh.*/\1/p' "$src/scripts/main_job.sh")
[[ -n $targets ]] || { echo "FAILED: scripts/main_job.sh passes no MVDC_TARGETS to scripts/build.sh (it would build everything)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cmake" -S "$src" -B "$tmp" -G "Unix Makefiles" -DCMAKE_BUILD_TYPE=Release -DMVDC_PYTHON=OFF >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log" >&2; exit 1; }
args=()
for t in $targets; do args+=(--target "$t"); done
# a dry run stops at the first link whose input is not there (a library, or the objects of an
# object library compiled in another directory, e.g. libmvdc.so's): each such input gets an empty
# stand-in and the dry run starts again, until it gets through to the tool; every compile any of
# the runs lists is one the targets' build would do
plans=()
for ((attempt = 0; attempt < 100; ++attempt)); do
  plan=$tmp/plan.$attempt.log
  plans+=("$plan")
  "$cmake" --build "$tmp" "${args[@]}" -- -n >"$plan" 2>&1 || true
  missing=$(sed -n "s/.*No rule to make target '\([^']*\)', needed by.*/\1/p" "$plan" | sort -u)
  [[ -n $missing ]] || break
  while read -r file; do mkdir -p "$(dirname "$tmp/$file")" && touch "$tmp/$file"; done <<<"$missing"
done
compiled=$(cat "${plans[@]}" | grep -oE -- '-c [^ ]+\.cc' | sed 's/^-c //' | sed "s#^$src/##" | sort -u)
count=$(printf '%s\n' "$compiled" | grep -c . || true)
echo "main job targets: $targets; $count translation units"
printf '%s\n' "$compiled" | grep -qx 'tools/cli/main.cc' || { echo "FAILED: the main job does not build tools/cli/main.cc" >&2; exit 1; }
extra=$(printf '%s\n' "$compiled" | grep -E '^(tests|examples)/' || true)
[[ -z $extra ]] || { printf 'FAILED: the main job would compile test code:\n%s\n' "$extra" >&2; exit 1; }
echo "main job builds only the mvdc tool and its libraries"
