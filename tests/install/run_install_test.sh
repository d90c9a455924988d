#!/usr/bin/env bash
# run_install_test.sh BUILD_DIR SOURCE_DIR CMAKE CXX BUILD_TYPE [PYTHON PYTHON_INSTALL_DIR]
#
# 1. installs the built project into a fresh temporary prefix;
# 2. configures and builds tests/install/consumer and examples/plugins against that prefix only
#    (and checks the plugin example defaults to Release without a build type);
# 3. runs the consumer on graphs/mvdfc.yaml and on the example plugin's graph (its plugin found by
#    name in MVDC_PLUGIN_PATH, the plugin just built), which checks the plugin's numbers; the
#    installed CLI validates it too, and without MVDC_PLUGIN_PATH refuses it (not found);
# 4. runs the consumer's ctest: its scenario test (consumer/press.yaml) through the exported
#    mvdc_add_scenario_test, with the installed mvdc; a broken expectation exits 1;
# 5. with PYTHON (the Python module is built): imports the installed module from
#    PREFIX/PYTHON_INSTALL_DIR and runs the plugin graph through it.
# Everything lives in one unique temporary directory, removed on exit.
set -euo pipefail

build=$1 src=$2 cmake=$3 cxx=$4 type=$5 python=${6:-} python_dir=${7:-}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/mvdc-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

run() {  # run LOG COMMAND...: quiet unless it fails
  local log=$1
  shift
  if ! "$@" >"$log" 2>&1; then
    echo "FAILED: $*" >&2
    cat "$log" >&2
    exit 1
  fi
}

echo "== install into $prefix"
run "$tmp/install.log" "$cmake" --install "$build" --prefix "$prefix"
for f in lib/cmake/mvdc/mvdcConfig.cmake lib/cmake/mvdc/mvdcTargets.cmake include/mvdc/framework/controller.h \
         include/mvdc/framework/plugin_api.h include/mvdc/layers/virtual_dynamics.h include/mvdc/layers/builtins.h \
         include/mvdc/virtual_forces/force_error_integral.h; do
  [[ -f $prefix/$f ]] || { echo "FAILED: $f is not installed" >&2; exit 1; }
done
ls "$prefix"/lib/libmvdc.so* "$prefix"/lib/libmvdc_builtins.so* >/dev/null

# Only the temporary prefix may provide mvdc: no package registries, no build tree.
configure() {  # configure SOURCE BINARY
  run "$2.configure.log" "$cmake" -S "$1" -B "$2" -DCMAKE_BUILD_TYPE="$type" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
    -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
  local found
  found=$(sed -n 's/^mvdc_DIR:PATH=//p' "$2/CMakeCache.txt")
  [[ $found == "$prefix"/* ]] || { echo "FAILED: $1 found mvdc at '$found', not in $prefix" >&2; exit 1; }
  run "$2.build.log" "$cmake" --build "$2" -j 2
}

echo "== consumer: configure + build against the prefix"
configure "$src/tests/install/consumer" "$tmp/consumer"
echo "== example plugin: configure + build against the prefix"
configure "$src/examples/plugins" "$tmp/plugin"
plugin=$tmp/plugin/deadband_external_force.so
[[ -f $plugin ]] || { echo "FAILED: $plugin was not built" >&2; exit 1; }
echo "== example plugin: configured without a build type, it is Release (not -O0)"
run "$tmp/plugin-default.configure.log" "$cmake" -S "$src/examples/plugins" -B "$tmp/plugin-default" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
default_type=$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$tmp/plugin-default/CMakeCache.txt")
[[ $default_type == Release ]] || { echo "FAILED: the example plugin's default build type is '$default_type', not Release" >&2; exit 1; }

# the example graph names its plugin: found in MVDC_PLUGIN_PATH, the directory just built
graph=$src/examples/plugins/deadband_admittance.yaml
grep -qF "plugins: [deadband_external_force]" "$graph" || { echo "FAILED: the example graph does not name its plugin" >&2; exit 1; }
export MVDC_PLUGIN_PATH=$tmp/plugin

echo "== consumer run"
"$tmp/consumer/mvdc_consumer" "$src/graphs/mvdfc.yaml" "$graph"

if [[ -x $prefix/bin/mvdc ]]; then
  echo "== installed mvdc validate (plugin graph)"
  "$prefix/bin/mvdc" validate "$graph"
  # without the search path the name is not found: a located error, exit status 2
  status=0
  env -u MVDC_PLUGIN_PATH "$prefix/bin/mvdc" validate "$graph" >"$tmp/unfound.log" 2>&1 || status=$?
  [[ $status == 2 ]] && grep -qF "plugins[0]: plugin 'deadband_external_force' not found" "$tmp/unfound.log" ||
    { echo "FAILED: an unfound plugin exited $status" >&2; cat "$tmp/unfound.log" >&2; exit 1; }

  # the consumer's ctest runs its scenario test through mvdc_add_scenario_test, with the prefix's mvdc
  echo "== consumer ctest (mvdc_add_scenario_test)"
  ctest=$(dirname "$cmake")/ctest
  grep -qF "$prefix/bin/mvdc" "$tmp/consumer/CTestTestfile.cmake" ||
    { echo "FAILED: the consumer's scenario test does not run $prefix/bin/mvdc" >&2; exit 1; }
  run "$tmp/consumer.ctest.log" "$ctest" --test-dir "$tmp/consumer" --output-on-failure --no-tests=error
  grep -q "consumer_press .*Passed" "$tmp/consumer.ctest.log" ||
    { echo "FAILED: consumer_press did not pass" >&2; cat "$tmp/consumer.ctest.log" >&2; exit 1; }
  # and an unmet expectation fails it: exit status 1, naming the measured value
  status=0
  "$prefix/bin/mvdc" test "$src/tests/install/consumer/press.yaml" \
    --set controller.nodes.force_control.damping_ratio=1 >"$tmp/failing.log" 2>&1 || status=$?
  [[ $status == 1 ]] && grep -q "^FAIL .*settling_time < 0.35: settling_time = 0.553, bound < 0.35$" "$tmp/failing.log" ||
    { echo "FAILED: a broken expectation exited $status" >&2; cat "$tmp/failing.log" >&2; exit 1; }
fi
if [[ -n $python ]]; then
  echo "== installed Python module"
  site=$prefix/$python_dir
  [[ -f $site/mvdc/__init__.py && -f $site/mvdc/_core.pyi ]] || { echo "FAILED: the mvdc package is not in $site" >&2; exit 1; }
  # only the prefix: the module and libmvdc.so from there, not from the build tree
  PYTHONPATH=$site "$python" - "$site" "$graph" "$prefix" <<'PY'
import sys, numpy as np, mvdc, mvdc._core
site, graph, prefix = sys.argv[1:]
assert mvdc._core.__file__.startswith(site), mvdc._core.__file__
maps = open("/proc/self/maps").read()
libs = {line.split()[-1] for line in maps.splitlines() if "libmvdc.so" in line}
assert libs and all(l.startswith(prefix) for l in libs), libs
g = mvdc.load_graph(graph)
ctl = mvdc.Controller(g, 2)
x = np.array([0.5, -0.505])
ctl.reset(np.zeros(2), np.zeros(2), x, np.zeros(2), np.eye(2))
ctl.step(np.zeros(2), np.zeros(2), x, np.zeros(2), np.eye(2), np.array([0.0, 1.5]))
assert ctl.faults == 0 and (ctl.motion("admittance")["x"] == x).all()
print("installed module:", mvdc._core.__file__, "with", sorted(libs)[0])
PY
fi
echo "install test passed"
