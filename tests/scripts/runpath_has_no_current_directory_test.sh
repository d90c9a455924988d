#!/usr/bin/env bash
# No library or program of the build tree searches the current directory for its libraries: no
# RUNPATH/RPATH entry is empty (the loader reads an empty entry as the current directory, where
# CMake's padding for its install-time rewrite used to leave one) or relative without $ORIGIN.
# With the Python module: `import mvdc` from a folder holding a planted copy of a library mvdc
# needs (libfmt) does not load it.
# Usage: runpath_has_no_current_directory_test.sh CXX PYTHON|- PYTHON_DIR|- ELF...
set -euo pipefail
cxx=$1 python=$2 python_dir=$3
shift 3
fail=0
for elf in "$@"; do
  path=$(readelf -d "$elf" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]/\2/p')
  [[ -z $path ]] && continue
  if [[ ":$path:" == *::* ]]; then
    echo "FAIL: $elf: RUNPATH [$path] has an empty entry (the current directory)"
    fail=1
  fi
  rest=$path:
  while [[ -n $rest ]]; do
    e=${rest%%:*} rest=${rest#*:}
    if [[ -n $e && $e != /* && $e != '$ORIGIN'* ]]; then
      echo "FAIL: $elf: RUNPATH [$path] has the relative entry '$e'"
      fail=1
    fi
  done
done
if [[ $python != - ]]; then
  dir=$(mktemp -d)
  trap 'rm -rf "$dir"' EXIT
  fmt=$(readelf -d "$python_dir/mvdc/"_core*.so "$@" | sed -n 's/.*(NEEDED).*\[\(libfmt[^]]*\)\]/\1/p' | head -1)
  [[ -n $fmt ]] || fmt=libfmt.so.9
  printf '#include <cstdio>\n__attribute__((constructor)) static void planted() { std::FILE* f = std::fopen("%s/loaded", "w"); if (f) std::fclose(f); }\n' \
    "$dir" >"$dir/planted.cc"
  "$cxx" -shared -fPIC -o "$dir/$fmt" "$dir/planted.cc"
  if ! (cd "$dir" && PYTHONPATH=$python_dir "$python" -c "import mvdc" >"$dir/out" 2>&1); then
    echo "FAIL: import mvdc from a folder with a planted $fmt:"
    cat "$dir/out"
    fail=1
  fi
  if [[ -e $dir/loaded ]]; then
    echo "FAIL: import mvdc loaded the planted $fmt from the current directory"
    fail=1
  fi
fi
[[ $fail == 0 ]] && echo "ok: $# files, no RUNPATH entry reaches the current directory"
exit $fail
