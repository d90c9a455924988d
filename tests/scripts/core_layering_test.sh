#!/usr/bin/env bash
# core_layering_test.sh SOURCE_DIR LIBMVDC: the core (framework/, libmvdc.so) sits below everything.
#  1. no file of framework/ includes a header of a folder above it (layers/, virtual_forces/, the
#     plant sim/, the outer wing's scenario/, runner/, studies/, tools/, analysis/, expect/,
#     design/, or python/); and no file of the plant sim/ includes one of the outer wing's;
#  2. libmvdc.so uses no mvdc symbol it does not define itself: every built-in type (in
#     libmvdc_builtins.so) and everything of sim/ is above it, so nothing of mvdc is left undefined.
set -euo pipefail
src=$1 lib=$2
status=0
outer_wing='scenario|runner|studies|tools|analysis|expect|design|python'
upward=$(grep -nE "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"(layers|virtual_forces|sim|$outer_wing)/" \
  "$src"/framework/*.h "$src"/framework/*.cc || true)
if [[ -n $upward ]]; then
  echo "FAILED: framework/ includes from a layer above it:" >&2
  echo "${upward//$src\//}" >&2
  status=1
fi
plant_up=$(grep -nE "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"($outer_wing)/" "$src"/sim/*.h "$src"/sim/*.cc || true)
if [[ -n $plant_up ]]; then
  echo "FAILED: the plant (sim/) includes from the outer wing above it:" >&2
  echo "${plant_up//$src\//}" >&2
  status=1
fi
[[ -f $lib ]] || { echo "FAILED: no library $lib" >&2; exit 1; }
undefined=$(nm -DC --undefined-only "$lib" | grep -E '[[:space:]](mvdc::|typeinfo for mvdc::|vtable for mvdc::)' || true)
if [[ -n $undefined ]]; then
  echo "FAILED: $(basename "$lib") needs mvdc symbols defined elsewhere (above the core):" >&2
  echo "$undefined" >&2
  status=1
fi
count=$(nm -DC --defined-only "$lib" | grep -c ' mvdc::' || true)
[[ $count -gt 0 ]] || { echo "FAILED: $(basename "$lib") defines no mvdc symbol (is it the core?)" >&2; exit 1; }
[[ $status == 0 ]] && echo "core layering ok: framework/ includes nothing above it, sim/ nothing of the outer wing; $(basename "$lib") defines its $count mvdc symbols itself"
exit $status
