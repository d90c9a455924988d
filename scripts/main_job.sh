#!/usr/bin/env bash
# The main job: installs what is missing, builds the mvdc command line tool (only it and its
# libraries: the tests and benchmarks are scripts/test.sh's), checks every graph and prints the
# paper's controller, then runs the paper simulation with plots.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build=${MVDC_BUILD_DIR:-$root/build}

bash scripts/setup.sh
MVDC_TARGETS=mvdc bash scripts/build.sh

mvdc=$build/tools/cli/mvdc

echo "==> mvdc validate graphs/*.yaml graphs/paper/*.yaml graphs/tasks/*.yaml graphs/design/*.yaml"
"$mvdc" validate graphs/*.yaml graphs/paper/*.yaml graphs/tasks/*.yaml graphs/design/*.yaml

echo "==> mvdc graph graphs/mvdfc.yaml"
"$mvdc" graph graphs/mvdfc.yaml

# The paper simulation (docs/reproduction.md): the damping sweep with its plots.
paper_scenario=graphs/paper/damping_sweep.yaml
paper_out=out/damping_sweep
echo "==> mvdc run $paper_scenario --out $paper_out"
"$mvdc" run "$paper_scenario" --out "$paper_out"
echo "results in $root/$paper_out (comparison.png: every case's force; <case>/trace.png, summary.json, trace.csv)"
