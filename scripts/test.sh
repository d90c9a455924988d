#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (the command CI runs).
#   MVDC_BUILD_DIR, MVDC_BUILD_TYPE, MVDC_JOBS as in scripts/build.sh
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MVDC_BUILD_DIR:-$root/build}
jobs=${MVDC_JOBS:-2}

step() {  # step NAME COMMAND...: runs it and prints how long it took
  local name=$1 start=$SECONDS
  shift
  echo "==> $name"
  "$@"
  echo "==> $name: $((SECONDS - start)) s"
}

step setup bash "$root/scripts/setup.sh"
step build bash "$root/scripts/build.sh"
step test ctest --test-dir "$build" --output-on-failure --no-tests=error -j "$jobs" --timeout 900
