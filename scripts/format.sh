#!/usr/bin/env bash
# Formats every tracked C/C++ file (*.cc, *.h) with clang-format (Debian's package clang-format;
# scripts/setup.sh installs it) and the repository's .clang-format.
#   scripts/format.sh           rewrites the files in place
#   scripts/format.sh --check   changes nothing; lists the files that differ and exits 1 if any
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

check=0
case ${1:-} in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: scripts/format.sh [--check]" >&2; exit 2 ;;
esac
command -v clang-format >/dev/null 2>&1 ||
  { echo "format: clang-format not found (apt-get install clang-format, or scripts/setup.sh)" >&2; exit 2; }

mapfile -t files < <(git ls-files -- '*.cc' '*.h')
if ((check == 0)); then
  clang-format -i --style=file "${files[@]}"
  echo "format: formatted ${#files[@]} files"
  exit 0
fi
# one clang-format for all files: --dry-run reports each place that would change as
# "FILE:LINE:COL: error: code should be clang-formatted"
mapfile -t differ < <(clang-format --dry-run --Werror --style=file "${files[@]}" 2>&1 |
  sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if ((${#differ[@]} > 0)); then
  printf '%s\n' "${differ[@]}"
  echo "format: ${#differ[@]} of ${#files[@]} files differ from .clang-format (scripts/format.sh fixes them)" >&2
  exit 1
fi
echo "format: all ${#files[@]} files follow .clang-format"
