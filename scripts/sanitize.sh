#!/usr/bin/env bash
# The whole project and its test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (docs/reliability.md): a Debug -O1 build in build-asan/, then ctest; exits non-zero on any
# failure, a sanitizer report included (UBSan does not recover, ASan aborts; leaks count).
#   MVDC_SANITIZE_BUILD_DIR  build tree (default: <repo>/build-asan)
#   MVDC_SANITIZE_CXX        compiler (default: clang++ when installed, else g++)
#   MVDC_JOBS                parallel jobs (default: 2)
# Left out, and why:
#   - the benchmarks (MVDC_BUILD_BENCHMARKS=OFF): timing programs, and bench_check replaces
#     operator new to count allocations, which fights the sanitizer's allocator; scripts/bench.sh
#     and scripts/test.sh run them.
#   - the install test (ctest -LE install): it builds an outside consumer and plugin without the
#     sanitizer flags against this instrumented libmvdc.so, which cannot link; scripts/test.sh
#     runs it.
#   - the Slurm test (ctest -LE slurm): it starts a whole cluster to run the mvdc binary in job
#     arrays; what it checks (shards, merge, byte equality) the study tests cover under the
#     sanitizer in-process, and scripts/test.sh runs it.
#   - the Realtime.* tests (framework_realtime_tests, ctest -E): that executable replaces malloc and
#     every operator new with counting versions, which bypasses the sanitizer's allocator (and its
#     counts differ under it); scripts/test.sh runs it.
#   - the viewer's browser test (viewer_pages_in_chromium, ctest -E): it exercises headless
#     Chromium on the pages, not C++; the page writer it drives is covered under the sanitizer by
#     the ViewPage.* and ViewCommand.* tests, and scripts/test.sh runs it.
#   - cli_carries_its_libraries (ctest -E): it checks that the tool exports every symbol libmvdc
#     exports; the coverage instrumentation adds section symbols (__start___sancov_*) to each
#     shared object that no executable can re-export. scripts/test.sh runs it.
#   - the rt-check smoke (rt_check_smoke, ctest -E): it locks the whole process in memory
#     (mlockall), which under ASan would mean its terabytes of shadow mappings, and counts page
#     faults and wake-up latencies that the instrumentation changes; RtLoop's own tests
#     (RtLoop.*) do run under the sanitizer, and scripts/test.sh runs the smoke.
# Plugins are dlopen'ed MODULE libraries: the in-tree test plugins get the same flags because
# they are built in this tree (CMAKE_CXX_FLAGS).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/sanitize_env.sh"
build=${MVDC_SANITIZE_BUILD_DIR:-$root/build-asan}

start=$SECONDS
sanitize_configure "$build"
cmake --build "$build" -j "$jobs"
echo "sanitize: build ($(basename "$cxx"), $sanitize_flags) took $((SECONDS - start)) s"

start=$SECONDS
status=0
ctest --test-dir "$build" --output-on-failure --no-tests=error -j "$jobs" --timeout 900 -LE 'install|slurm' -E '^Realtime\.|^viewer_pages_in_chromium$|^rt_check_smoke$|^cli_carries_its_libraries$' || status=$?
echo "sanitize: ctest exited with $status after $((SECONDS - start)) s"
exit "$status"
