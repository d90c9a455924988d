#!/usr/bin/env bash
# cli_carries_its_libraries_test.sh MVDC LIBMVDC LIBMVDC_BUILTINS PLUGIN GRAPH: the mvdc tool carries
# libmvdc and libmvdc_builtins (docs/architecture.md) and a plugin still binds to one copy of them.
#  1. the tool needs neither shared library and has no RUNPATH (no directory searched in vain, no
#     empty entry, which would be the current directory);
#  2. it exports every symbol the two libraries export and has libmvdc's soname;
#  3. loading PLUGIN (linked against libmvdc.so.0) for GRAPH maps no libmvdc.so beside the tool,
#     and the plugin's symbols of mvdc bind to the tool.
set -euo pipefail
mvdc=$1 core=$2 builtins=$3 plugin=$4 graph=$5
status=0
fail() { echo "FAILED: $*" >&2; status=1; }
dynamic=$(readelf -d "$mvdc")
grep -qE '\((RUNPATH|RPATH)\)' <<<"$dynamic" && fail "the tool has a run path: $(grep -E 'R(UN)?PATH' <<<"$dynamic")"
grep -qE 'NEEDED.*\[libmvdc' <<<"$dynamic" && fail "the tool loads $(grep -oE 'libmvdc[^]]*' <<<"$dynamic" | tr '\n' ' ')"
grep -qF "Library soname: [$(readelf -d "$core" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')]" <<<"$dynamic" ||
  fail "the tool's soname is not libmvdc's"
exported() { nm -D --defined-only "$1" | awk '{print $3}' | sort -u; }
for lib in "$core" "$builtins"; do
  missing=$(comm -23 <(exported "$lib") <(exported "$mvdc") | sed -n 1,5p)
  [[ -z $missing ]] || fail "the tool does not export what $(basename "$lib") exports, e.g. $missing"
done
log=$(mktemp)
trap 'rm -f "$log"' EXIT
MVDC_PLUGIN_PATH=$(dirname "$plugin") LD_DEBUG=files,bindings "$mvdc" validate "$graph" >"$log" 2>&1 ||
  { cat "$log" >&2; fail "mvdc validate $graph exited non-zero"; }
grep -qF "file=$plugin" "$log" || fail "the plugin $plugin was not loaded"
grep -E 'file=[^ ]*libmvdc(_builtins)?\.so' "$log" >&2 && fail "a shared libmvdc was mapped beside the tool"
bound=$(grep -F "binding file $plugin" "$log" | grep -F "to $mvdc " | grep -c '_ZN4mvdc\|_ZTIN4mvdc\|_ZTVN4mvdc' || true)
[[ $bound -gt 0 ]] || fail "no mvdc symbol of the plugin bound to the tool"
[[ $status == 0 ]] && echo "the tool carries libmvdc and libmvdc_builtins; the plugin bound $bound mvdc symbols to it"
exit $status
