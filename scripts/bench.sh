#!/usr/bin/env bash
# The benchmark command (docs/performance.md): a Release build in build-release/, the bitwise
# equality and zero-allocation check, then the graph and simulator benchmarks; prints the tables.
#   MVDC_BENCH_BUILD_DIR    build tree (default: <repo>/build-release)
#   MVDC_JOBS               parallel build jobs (default: 2)
#   MVDC_BENCH_REPETITIONS  repetitions per benchmark, the tables show the median (default: 5)
#   MVDC_WHOLE_RUNS         repetitions of each whole-process run (default: 5; 0 skips them)
#   --before DIR            also time the whole-process runs with DIR's mvdc (DIR/tools/cli/mvdc, DIR/sim/cli/mvdc or
#                           DIR/mvdc, e.g. a build of main), alternating before, after, before, ...
#   --whole-only            only the whole-process runs (no benchmark programs)
#   other arguments go to both benchmark programs, e.g. --benchmark_filter=graph2d
set -euo pipefail

before=""
whole_only=0
bench_args=()
while (($#)); do
  case $1 in
    --before) before=$2; shift 2 ;;
    --whole-only) whole_only=1; shift ;;
    *) bench_args+=("$1"); shift ;;
  esac
done
set -- "${bench_args[@]+"${bench_args[@]}"}"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MVDC_BENCH_BUILD_DIR:-$root/build-release}
jobs=${MVDC_JOBS:-2}
reps=${MVDC_BENCH_REPETITIONS:-5}

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMVDC_BUILD_TESTS=ON -DMVDC_BUILD_BENCHMARKS=ON >/dev/null
targets=(mvdc mvdc_bench_check mvdc_bench_graph)
if grep -q '^MVDC_SIMULATOR:BOOL=ON' "$build/CMakeCache.txt"; then targets+=(mvdc_bench_sim); fi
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

# Whole processes, as a user runs them: wall seconds, median of the repetitions; with --before
# the two builds alternate so that a drift of the machine's speed hits both alike.
whole_runs() {
  local reps=${MVDC_WHOLE_RUNS:-5} after_bin=$build/tools/cli/mvdc before_bin=""
  ((reps > 0)) || return 0
  if [[ -n $before ]]; then
    for candidate in "$before/tools/cli/mvdc" "$before/sim/cli/mvdc" "$before/mvdc"; do [[ -x $candidate ]] && before_bin=$candidate && break; done
    [[ -n $before_bin ]] || { echo "bench.sh: no mvdc in $before" >&2; exit 2; }
  fi
  local scratch
  scratch=$(mktemp -d)
  local scenario=$root/graphs/paper/damping_sweep.yaml paper=$root/graphs/paper/paper_scenario.yaml
  local sweep_param=controller.nodes.admittance.damping_ratio=2,2.5,3,3.5,4,4.5,5,5.5
  local names=("mvdc --version (process start)" "run damping_sweep (plots)" "run damping_sweep --no-plot" "run damping_sweep --no-plot --jobs 1"
               "sweep 8 runs --jobs 1" "sweep 8 runs --jobs 2")
  local commands=("--version" "run $scenario --out $scratch/o" "run $scenario --no-plot --out $scratch/o"
                  "run $scenario --no-plot --jobs 1 --out $scratch/o"
                  "sweep $paper --param $sweep_param --jobs 1 --out $scratch/o" "sweep $paper --param $sweep_param --jobs 2 --out $scratch/o")
  # a `mvdc run` without --jobs (older builds) runs its cases one after another: no before figure
  local before_run_jobs=0
  [[ -n $before_bin ]] && "$before_bin" run --help 2>/dev/null | grep -q -- '--jobs' && before_run_jobs=1
  time_one() {  # time_one MVDC ARGS...: wall seconds of one whole process
    local start end
    rm -rf "$scratch/o"
    start=$(date +%s.%N)
    (cd "$scratch" && "$@" >/dev/null 2>&1) || { echo "bench.sh: failed: $*" >&2; exit 1; }
    end=$(date +%s.%N)
    echo "$end - $start" | bc -l
  }
  median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
  echo; echo "==> whole processes ($reps repetitions each, wall s, median; load $(cut -d' ' -f1-3 /proc/loadavg))"
  {
    echo "## whole processes (wall s, median of $reps; load before: $(cut -d' ' -f1-3 /proc/loadavg))"
    echo
    if [[ -n $before_bin ]]; then
      echo "| what | before | after | after/before |"; echo "|---|---:|---:|---:|"
    else
      echo "| what | wall s |"; echo "|---|---:|"
    fi
    local i r floor=() after_s=() before_s=()
    # the floor of every row: this harness's fork and exec of a program that does nothing
    for ((r = 0; r < reps; ++r)); do floor+=("$(time_one /bin/true)"); done
    if [[ -n $before_bin ]]; then
      printf '| /bin/true (the floor) | – | %.3f | – |\n' "$(printf '%s\n' "${floor[@]}" | median)"
    else
      printf '| /bin/true (the floor) | %.3f |\n' "$(printf '%s\n' "${floor[@]}" | median)"
    fi
    for i in "${!names[@]}"; do
      local a=() b=()
      read -r -a args <<<"${commands[$i]}"
      time_one "$after_bin" "${args[@]}" >/dev/null  # warm-up
      local with_before=0
      [[ -n $before_bin ]] && { [[ ${args[0]} != run || " ${args[*]} " != *" --jobs "* ]] || ((before_run_jobs)); } &&
        with_before=1
      for ((r = 0; r < reps; ++r)); do
        ((with_before)) && b+=("$(time_one "$before_bin" "${args[@]}")")
        a+=("$(time_one "$after_bin" "${args[@]}")")
      done
      local ma mb
      ma=$(printf '%s\n' "${a[@]}" | median)
      after_s[$i]=$ma
      if [[ -n $before_bin ]] && ! ((with_before)); then
        printf '| %s | – | %.3f | – |\n' "${names[$i]}" "$ma"
      elif [[ -n $before_bin ]]; then
        mb=$(printf '%s\n' "${b[@]}" | median)
        before_s[$i]=$mb
        printf '| %s | %.3f | %.3f | %.2f |\n' "${names[$i]}" "$mb" "$ma" "$(echo "$ma / $mb" | bc -l)"
      else
        printf '| %s | %.3f |\n' "${names[$i]}" "$ma"
      fi
    done
    # the sweep's speed-up, --jobs 1 over --jobs 2 (the last two rows), whole process
    local one=$((${#names[@]} - 2)) two=$((${#names[@]} - 1))
    echo
    printf 'sweep --jobs 2 speed-up, whole process: %.2fx' "$(echo "${after_s[$one]} / ${after_s[$two]}" | bc -l)"
    [[ -n ${before_s[$two]:-} ]] && printf ' (before: %.2fx)' "$(echo "${before_s[$one]} / ${before_s[$two]}" | bc -l)"
    echo
    echo
    # what the process start costs, counted (independent of the machine's load): shared
    # libraries loaded, openat calls (failed ones: library paths searched in vain), page faults
    start_counts() {  # start_counts MVDC
      local libs opens="" faults
      libs=$(ldd "$1" | grep -c '=>')
      if command -v strace >/dev/null; then
        opens=$(strace -f -c -e trace=openat "$1" --version 2>&1 >/dev/null | awk '$NF == "openat" {print $4 " openat (" (($5 ~ /^[0-9]+$/) ? $5 : 0) " failed)"}')
      fi
      faults=$(/usr/bin/time -f '%R' "$1" --version 2>&1 >/dev/null | tail -1)
      echo "$libs shared libraries, ${opens:-? openat}, $faults page faults"
    }
    [[ -n $before_bin ]] && echo "mvdc --version before: $(start_counts "$before_bin")"
    echo "mvdc --version: $(start_counts "$after_bin")"
    # The process start and the sweep once more, from one Python process (spawn, wait; interleaved):
    # this harness's own floor (a subshell, date) is ~10 ms, which would count in every row and
    # lower the sweep's speed-up. The start: median of 61; the sweeps: median of 15.
    if command -v python3 >/dev/null; then
      python3 - "$scratch" "$paper" "$sweep_param" /bin/true ${before_bin:+"$before_bin"} "$after_bin" <<'PY'
import shutil, statistics, subprocess, sys, time
scratch, paper, param, floor, *programs = sys.argv[1:]
def timed(command):
    shutil.rmtree(f"{scratch}/o", ignore_errors=True)
    start = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start
start = {p: [] for p in [floor] + programs}
for _ in range(61):
    for p in start:
        start[p].append(timed([p, "--version"]))
for p, t in start.items():
    print(f"{p} --version: {statistics.median(t) * 1e3:.2f} ms (median of 61, spawned from Python)")
sweep = {(p, j): [] for p in programs for j in (1, 2)}
for _ in range(15):
    for p, j in sweep:
        sweep[(p, j)].append(timed([p, "sweep", paper, "--param", param, "--jobs", str(j), "--out", f"{scratch}/o"]))
for p in programs:
    one, two = (statistics.median(sweep[(p, j)]) * 1e3 for j in (1, 2))
    print(f"{p} sweep 8 runs: --jobs 1 {one:.1f} ms, --jobs 2 {two:.1f} ms, {one / two:.2f}x (median of 15, spawned from Python)")
PY
    fi
    echo
    echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
  } | tee "$logs/whole.txt"
  rm -rf "$scratch"
}

whole_runs
if ((whole_only)); then
  echo; sed -n '/^## /,$p' "$logs/whole.txt"; exit 0
fi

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
for name in whole graph sim; do
  [[ -f $logs/$name.txt ]] && sed -n '/^## /,$p' "$logs/$name.txt"
done
echo
echo "(console output, JSON and these tables: $logs/)"
