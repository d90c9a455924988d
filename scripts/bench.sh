#!/usr/bin/env bash
# The benchmark command (docs/performance.md): a Release build in build-release/, the bitwise
# equality and zero-allocation check, then the graph and simulator benchmarks; prints the tables.
#   MVDC_BENCH_BUILD_DIR    build tree (default: <repo>/build-release)
#   MVDC_JOBS               parallel build jobs (default: 2)
#   MVDC_BENCH_REPETITIONS  repetitions per benchmark, the tables show the median (default: 5)
#   extra arguments go to both benchmark programs, e.g. --benchmark_filter=graph2d
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MVDC_BENCH_BUILD_DIR:-$root/build-release}
jobs=${MVDC_JOBS:-2}
reps=${MVDC_BENCH_REPETITIONS:-5}

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMVDC_BUILD_TESTS=ON -DMVDC_BUILD_BENCHMARKS=ON >/dev/null
targets=(mvdc_bench_check mvdc_bench_graph)
if grep -q '^MVDC_BUILD_SIM:BOOL=ON' "$build/CMakeCache.txt"; then targets+=(mvdc_bench_sim); fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

bin=$build/tests/bench
logs=$build/bench-results
mkdir -p "$logs"
{
  echo "# mvdc benchmarks, $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
  echo
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GB", $2 / 1048576}' /proc/meminfo)"
  echo "compiler: $(c++ --version | head -1); CMAKE_BUILD_TYPE=Release"
  echo "load before the runs: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min)"
} | tee "$logs/machine.txt"

echo; echo "==> equality and allocations"
"$bin/mvdc_bench_check" | tee "$logs/check.txt"

run() {  # run NAME: one benchmark program, its console output, then its table
  echo; echo "==> $1"
  "$bin/mvdc_bench_$1" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
    --benchmark_out="$logs/$1.json" --benchmark_out_format=json "${@:2}" | tee "$logs/$1.txt"
}
run graph "$@"
[[ -x $bin/mvdc_bench_sim ]] && run sim "$@"

echo "load after the runs: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$logs/machine.txt"
echo
echo "=================================== summary ==================================="
cat "$logs/machine.txt"
echo
sed -n '/^bench_check/p' "$logs/check.txt"
for name in graph sim; do
  [[ -f $logs/$name.txt ]] && sed -n '/^## /,$p' "$logs/$name.txt"
done
echo
echo "(console output, JSON and these tables: $logs/)"
