#!/usr/bin/env bash
# Configures and builds mvdc into build/ (RelWithDebInfo, -j2), reusing an existing build tree.
#   MVDC_BUILD_DIR   build tree (default: <repo>/build)
#   MVDC_BUILD_TYPE  CMake build type (default: RelWithDebInfo)
#   MVDC_JOBS        parallel jobs (default: 2)
#   MVDC_TARGETS     build only these CMake targets and what they need, space-separated
#                    (e.g. "mvdc": the command line tool and its libraries); default: everything
#   extra arguments are passed to the CMake configure step, e.g. -DMVDC_WERROR=ON, or
#                    -DMVDC_SIMULATOR=OFF (no Bullet: docs/architecture.md, "Build options")
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${MVDC_BUILD_DIR:-$root/build}
type=${MVDC_BUILD_TYPE:-RelWithDebInfo}
jobs=${MVDC_JOBS:-2}

# A build tree configured from another checkout cannot be reused: start it again.
cache=$build/CMakeCache.txt
if [[ -f $cache ]]; then
  home=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$cache")
  if [[ -n $home && $(cd "$home" 2>/dev/null && pwd -P) != $(cd "$root" && pwd -P) ]]; then
    echo "build: $build was configured for $home; starting it again"
    rm -rf "$build"
  fi
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="$type" "$@"
targets=()
for target in ${MVDC_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
