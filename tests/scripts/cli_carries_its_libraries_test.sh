#!/usr/bin/env bash
# cli_carries_its_libraries_test.sh MVDC MODULE LIBMVDC LIBMVDC_BUILTINS PLUGIN GRAPH: the mvdc
# program links the C library only, its command module MODULE carries libmvdc and libmvdc_builtins
# (docs/architecture.md), and a plugin still binds to one copy of them.
#  1. the program needs the C library alone and has no RUNPATH; `mvdc --version` maps no other
#     library; the module needs neither shared libmvdc and has no RUNPATH (no directory searched in
#     vain, no empty entry, which would be the current directory);
#     a link to the program elsewhere finds the module (through the link); a copy of the program
#     without its module says so in one line and exits 1;
#  2. the module exports every symbol the two libraries export and has libmvdc's soname;
#  3. loading PLUGIN (linked against libmvdc.so.0) for GRAPH maps no libmvdc.so beside the module,
#     and the plugin's symbols of mvdc bind to the module.
set -euo pipefail
mvdc=$1 module=$2 core=$3 builtins=$4 plugin=$5 graph=$6
status=0
fail() { echo "FAILED: $*" >&2; status=1; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT

needed=$(readelf -d "$mvdc" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')
[[ $needed == "libc.so.6 " ]] || fail "the program needs more than the C library: $needed"
readelf -d "$mvdc" | grep -qE '\((RUNPATH|RPATH)\)' && fail "the program has a run path"
LD_DEBUG=files "$mvdc" --version >"$log" 2>&1 || { cat "$log" >&2; fail "mvdc --version exited non-zero"; }
grep -E 'file=[^ ]+;  generating link map' "$log" | grep -vE 'file=libc\.so\.6;' >&2 &&
  fail "mvdc --version mapped more than the C library"
grep -qE '^mvdc [0-9.]+ \(plugin ABI [0-9]+\)$' "$log" || fail "mvdc --version printed no version line"
dir=$(mktemp -d)
trap 'rm -f "$log"; rm -rf "$dir"' EXIT
ln -s "$mvdc" "$dir/linked"
"$dir/linked" validate "$graph" --no-plugins >"$log" 2>&1 || { cat "$log" >&2; fail "a link to the program did not run its commands"; }
mkdir "$dir/bin"
cp "$mvdc" "$dir/bin/mvdc"
code=0
"$dir/bin/mvdc" validate "$graph" >"$log" 2>&1 || code=$?
[[ $code == 1 && $(cat "$log") =~ ^"mvdc: error: cannot find the command module $dir/bin/"[^\ ]*"/mvdc_cli.so: No such file or directory"$ ]] ||
  fail "a program without its module exited $code with: $(cat "$log")"
# a program so deep that its module's path would pass PATH_MAX (4096) says so, not "Success"
deep="$dir"
while ((${#deep} < 3800)); do deep+="/$(printf 'd%.0s' {1..200})"; done
deep+="/$(printf 'd%.0s' $(seq $((4080 - ${#deep}))))"  # the program's path fits, its module's does not
mkdir -p "$deep"
cp "$mvdc" "$deep/mvdc"
code=0
"$deep/mvdc" validate "$graph" >"$log" 2>&1 || code=$?
[[ $code == 1 && $(cat "$log") =~ ^"mvdc: error: cannot find the command module ".*": File name too long"$ ]] ||
  fail "a program whose module path is too long exited $code with: $(cat "$log" | cut -c1-200)...$(tail -c 80 "$log")"

dynamic=$(readelf -d "$module")
grep -qE '\((RUNPATH|RPATH)\)' <<<"$dynamic" && fail "the module has a run path: $(grep -E 'R(UN)?PATH' <<<"$dynamic")"
grep -qE 'NEEDED.*\[libmvdc' <<<"$dynamic" && fail "the module loads $(grep -oE 'libmvdc[^]]*' <<<"$dynamic" | tr '\n' ' ')"
grep -qF "Library soname: [$(readelf -d "$core" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')]" <<<"$dynamic" ||
  fail "the module's soname is not libmvdc's"
exported() { nm -D --defined-only "$1" | awk '{print $3}' | sort -u; }
for lib in "$core" "$builtins"; do
  missing=$(comm -23 <(exported "$lib") <(exported "$module") | sed -n 1,5p)
  [[ -z $missing ]] || fail "the module does not export what $(basename "$lib") exports, e.g. $missing"
done

MVDC_PLUGIN_PATH=$(dirname "$plugin") LD_DEBUG=files,bindings "$mvdc" validate "$graph" >"$log" 2>&1 ||
  { cat "$log" >&2; fail "mvdc validate $graph exited non-zero"; }
grep -qF "file=$plugin" "$log" || fail "the plugin $plugin was not loaded"
grep -E 'file=[^ ]*libmvdc(_builtins)?\.so' "$log" >&2 && fail "a shared libmvdc was mapped beside the module"
bound=$(grep -F "binding file $plugin" "$log" | grep -F "to $module " | grep -c '_ZN4mvdc\|_ZTIN4mvdc\|_ZTVN4mvdc' || true)
[[ $bound -gt 0 ]] || fail "no mvdc symbol of the plugin bound to the module"
[[ $status == 0 ]] && echo "the program links the C library only; its module carries libmvdc and libmvdc_builtins; the plugin bound $bound mvdc symbols to it"
exit $status
