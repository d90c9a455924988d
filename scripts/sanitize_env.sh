# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: the one sanitizer configuration both use, so
# that one build tree can serve both (MVDC_FUZZ_BUILD_DIR=<the sanitize tree> skips the second
# build). Sets: root, jobs, cxx, sanitize_configure (a function: configure build tree $1).
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${MVDC_JOBS:-2}
if [[ -n ${MVDC_SANITIZE_CXX:-} ]]; then
  cxx=$MVDC_SANITIZE_CXX
elif command -v clang++ >/dev/null 2>&1; then
  cxx=clang++
else
  cxx=g++
fi
cxx=$(command -v "$cxx")

# ASan + UBSan, UBSan without recovery (a report is a failure). With clang the code also gets
# libFuzzer's coverage instrumentation (fuzzer-no-link: inert without libFuzzer, a few % slower)
# and the fuzz harnesses are built, so scripts/fuzz.sh can reuse the tree.
sanitize_flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
sanitize_link="-fsanitize=address,undefined"
sanitize_fuzz=OFF
# Debug information: line tables only, what a report's stack needs (function, file:line); full
# variable information would make the objects twice as large and the build slower (the largest
# sources compile about 10 % faster), for a debugger this tree is not built for.
sanitize_debug="-g1"
if "$cxx" --version 2>/dev/null | grep -q clang; then
  sanitize_flags+=" -fsanitize=fuzzer-no-link"
  sanitize_fuzz=ON
  sanitize_debug="-gline-tables-only"
fi

sanitize_configure() {  # sanitize_configure BUILD_DIR
  local build=$1 cache=$1/CMakeCache.txt
  # a tree configured from another checkout or with another compiler cannot be reused
  if [[ -f $cache ]]; then
    local home old_cxx
    home=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$cache")
    old_cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")
    if [[ $(cd "$home" 2>/dev/null && pwd -P) != $(cd "$root" && pwd -P) || $old_cxx != "$cxx" ]]; then
      echo "sanitize: $build was configured for $home with $old_cxx; starting it again"
      rm -rf "$build"
    fi
  fi
  # Debug (assertions on) at -O1: about 2-3x slower than the release build instead of 10x.
  # No Python module: an ASan-instrumented extension cannot be loaded into an uninstrumented python3.
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_CXX_FLAGS="$sanitize_flags" -DCMAKE_CXX_FLAGS_DEBUG="-O1 $sanitize_debug" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitize_link" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize_link" \
    -DCMAKE_MODULE_LINKER_FLAGS="$sanitize_link" \
    -DMVDC_BUILD_TESTS=ON -DMVDC_BUILD_BENCHMARKS=OFF -DMVDC_FUZZ="$sanitize_fuzz" -DMVDC_PYTHON=OFF >/dev/null
}

# a report fails the test: ASan aborts, UBSan halts; leaks count
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
