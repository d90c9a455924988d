#!/usr/bin/env bash
# libFuzzer on the graph loader, the scenario loader and the --set/--param/--shard parsers
# (docs/reliability.md, "Fuzzing and sanitizers"): clang with -fsanitize=fuzzer,address,undefined,
# a build in build-fuzz/, then each harness for FUZZ_SECONDS with the seed corpus (graphs/**/*.yaml,
# tests/**/bad_*/*.yaml, tests/fuzz/arguments.seeds, tests/fuzz/regressions/) and the dictionary
# tests/fuzz/yaml.dict. Exits non-zero on a finding and prints the reproducer's path.
#   FUZZ_SECONDS          seconds per harness (default: 30); the long run: FUZZ_SECONDS=3600
#   FUZZ_RUNS             the reproducible run (CI's): each harness executes this many inputs from
#                         seed 1 with a fresh corpus and no corpus reload, the same inputs on every
#                         run of one build tree (another build or commit takes others); FUZZ_SECONDS
#                         is then only a cap (a slower machine stops early, on a prefix of them)
#   MVDC_FUZZ_TARGETS     harnesses to run (default: "graph scenario arguments")
#   MVDC_FUZZ_BUILD_DIR   build tree (default: <repo>/build-fuzz); scripts/sanitize.sh's tree
#                         (build-asan/) has the same configuration, so pointing here reuses it
#   MVDC_JOBS             parallel build jobs (default: 2)
#   extra arguments go to every libFuzzer run, e.g. -seed=1 or -runs=1000
# Reproduce a finding: <build>/tests/fuzz/mvdc_fuzz_<target> <reproducer>; then minimize it with
# -minimize_crash=1 -runs=10000 and commit it under tests/fuzz/regressions/<target>/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/sanitize_env.sh"
build=${MVDC_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-30}
runs=${FUZZ_RUNS:-}
if [[ -n $runs && ! $runs =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz: error: FUZZ_RUNS must be a positive count of inputs, not '$runs'" >&2
  exit 2
fi
read -r -a targets <<<"${MVDC_FUZZ_TARGETS:-graph scenario arguments}"

if [[ $sanitize_fuzz != ON ]]; then
  echo "fuzz: error: libFuzzer needs clang ($cxx is not); install clang and libclang-rt-14-dev (scripts/setup.sh)" >&2
  exit 1
fi

start=$SECONDS
sanitize_configure "$build"
cmake --build "$build" -j "$jobs" --target mvdc_fuzzers
echo "fuzz: build took $((SECONDS - start)) s"

work=$build/fuzz
seeds_for() {  # seeds_for TARGET DIR: a fresh seed directory (copies, nothing committed twice)
  local target=$1 dir=$2 i=0
  rm -rf "$dir"
  mkdir -p "$dir"
  if [[ $target == arguments ]]; then
    while IFS= read -r line; do
      [[ -n $line ]] && printf '%s' "$line" >"$dir/seed_$((i++))"
    done <"$root/tests/fuzz/arguments.seeds"
  else
    shopt -s globstar nullglob
    for f in "$root"/graphs/**/*.yaml "$root"/tests/**/bad_*/*.yaml; do
      cp "$f" "$dir/$(echo "${f#"$root"/}" | tr / _)"
    done
    shopt -u globstar nullglob
  fi
  if [[ -d $root/tests/fuzz/regressions/$target ]]; then
    find "$root/tests/fuzz/regressions/$target" -maxdepth 1 -type f ! -name README.md ! -name '*.disabled' -exec cp {} "$dir/" \;
  fi
}

# a reproducible run also turns address-space randomisation off and puts the harness's files at a
# path without a pid: with either, the inputs libFuzzer keeps differ from run to run (addresses and
# paths reach the coverage and the comparisons libFuzzer mutates from)
launch=()
if [[ -n $runs ]]; then
  launch=(env MVDC_FUZZ_FIXTURE=/tmp/mvdc-fuzz-reproducible)
  if setarch "$(uname -m)" -R true 2>/dev/null; then
    launch+=(setarch "$(uname -m)" -R)
  else
    echo "fuzz: warning: setarch -R is refused here: with address randomisation on, this run's inputs differ from another run's" >&2
  fi
fi

status=0
found=()
for target in "${targets[@]}"; do
  bin=$build/tests/fuzz/mvdc_fuzz_$target
  if [[ ! -x $bin ]]; then
    echo "fuzz: error: $bin was not built (MVDC_SIMULATOR=OFF?)" >&2
    status=1
    continue
  fi
  corpus=$work/$target/corpus    # grows across runs of the same tree, except a reproducible run's
  reproducible=()
  if [[ -n $runs ]]; then
    corpus=$work/$target/corpus-reproducible
    rm -rf "$corpus"
    reproducible=(-seed=1 -runs="$runs" -reload=0)
  fi
  artifacts=$work/$target/findings/
  mkdir -p "$corpus" "$artifacts"
  seeds_for "$target" "$work/$target/seeds"
  echo "==> fuzz $target ${runs:+$runs inputs from seed 1, at most }${seconds} s ($(ls "$work/$target/seeds" | wc -l) seeds, $(ls "$corpus" | wc -l) in the corpus)"
  before=$(find "$artifacts" -type f | sort)
  rc=0
  "${launch[@]}" "$bin" "$corpus" "$work/$target/seeds" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
    -rss_limit_mb=2048 -dict="$root/tests/fuzz/yaml.dict" -artifact_prefix="$artifacts" \
    -print_final_stats=1 "${reproducible[@]}" "$@" >"$work/$target/log.txt" 2>&1 || rc=$?
  grep -E '^(Done [0-9]+ runs|stat::number_of_executed_units|stat::new_units_added|==mvdc-fuzz==|SUMMARY)' \
    "$work/$target/log.txt" || true
  new=$(comm -13 <(echo "$before") <(find "$artifacts" -type f | sort) | sed '/^$/d')
  if ((rc != 0)) || [[ -n $new ]]; then
    status=1
    echo "fuzz: FINDING in $target (libFuzzer exit $rc); log: $work/$target/log.txt"
    grep -E -m 20 '==mvdc-fuzz==|ERROR: (AddressSanitizer|libFuzzer|LeakSanitizer)|runtime error:|#[0-9]+ 0x.* in mvdc' "$work/$target/log.txt" || tail -n 30 "$work/$target/log.txt"
    for f in $new; do
      echo "fuzz: reproducer: $f"
      echo "fuzz:   rerun:    $bin $f"
      found+=("$f")
    done
  fi
done

echo "fuzz: ${#targets[@]} harness(es), ${runs:+$runs inputs or }${seconds} s each, $((SECONDS - start)) s in all; ${#found[@]} finding(s)"
exit "$status"
