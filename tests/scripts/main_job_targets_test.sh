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
# a dry run stops at the first link whose input library is not there: a stand-in for the core
# (libmvdc.so, linked by the built-in types' shared library) lets it go on to the tool's sources,
# so every compile of the targets' sources is listed before it stops
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$tmp/CMakeCache.txt")
mkdir -p "$tmp/framework" && touch "$tmp/framework/libmvdc.so.$version"
"$cmake" --build "$tmp" "${args[@]}" -- -n >"$tmp/plan.log" 2>&1 || true
compiled=$(grep -oE -- '-c [^ ]+\.cc' "$tmp/plan.log" | sed 's/^-c //' | sed "s#^$src/##" | sort -u)
count=$(printf '%s\n' "$compiled" | grep -c . || true)
echo "main job targets: $targets; $count translation units"
printf '%s\n' "$compiled" | grep -qx 'sim/cli/main.cc' || { echo "FAILED: the main job does not build sim/cli/main.cc" >&2; exit 1; }
extra=$(printf '%s\n' "$compiled" | grep -E '^(tests|examples)/' || true)
[[ -z $extra ]] || { printf 'FAILED: the main job would compile test code:\n%s\n' "$extra" >&2; exit 1; }
echo "main job builds only the mvdc tool and its libraries"
