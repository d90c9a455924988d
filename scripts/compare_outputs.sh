#!/usr/bin/env bash
# Runs every shipped scenario (graphs/**/*.yaml with a robot: or controller: key) with two mvdc
# binaries and compares what they write (trace.csv, summary.json, summary.csv, effective.yaml;
# no plots), byte for byte: the check that a change leaves outputs identical. Then the studies:
# sweeps (a grid with every run's trace, Monte Carlo with a criterion, two shards and their
# merge), stability maps (predicted, simulated, two shards and their merge) and `mvdc analyze`
# (text and JSON) of the paper, the Panda and the stick-slip scenarios.
#   usage: scripts/compare_outputs.sh OLD_MVDC NEW_MVDC [WORK_DIR]
# Both binaries read the scenario files of this checkout. Prints one line per scenario
# (identical / DIFFERENT / failed), then a summary; exits 1 when any scenario differs or fails.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d)}
mkdir -p "$work"
cd "$root"

identical=0 different=0 failed=0
# compare NAME COMMAND...: runs `mvdc COMMAND...` with both binaries (in the arguments OUT is the
# side's output folder for NAME and SIDE the side's work folder; stdout is kept as NAME/stdout.txt)
# and compares the folders
compare() {
  local name=$1 status=ok
  shift
  for side in old new; do
    local bin=$old dir=$work/$side/$name
    [[ $side == new ]] && bin=$new
    rm -rf "$dir" && mkdir -p "$dir"
    local args=("${@//OUT/$dir}")
    args=("${args[@]//SIDE/$work/$side}")
    # the PNGs are gnuplot's, not mvdc's bytes
    if ! "$bin" "${args[@]}" >"$dir/stdout.txt" 2>"$work/$side.$name.log"; then status=failed; fi
    sed -i "s|$dir|OUT|g" "$dir/stdout.txt"  # the folder it names is the side's
    find "$dir" -name '*.png' -delete
  done
  if [[ $status == failed ]]; then
    echo "failed     $name (logs: $work/old.$name.log, $work/new.$name.log)"
    failed=$((failed + 1))
  elif diff -r "$work/old/$name" "$work/new/$name" >"$work/$name.diff" 2>&1; then
    echo "identical  $name"
    identical=$((identical + 1))
  else
    echo "DIFFERENT  $name (diff -r $work/old/$name $work/new/$name)"
    different=$((different + 1))
  fi
}
while IFS= read -r file; do
  grep -qE '^(robot|controller):' "$file" || continue
  name=${file#graphs/}
  name=${name%.yaml}
  compare "${name//\//_}" run "$file" --no-plot --jobs 2 --out OUT/o
done < <(find graphs -name '*.yaml' | sort)

paper=graphs/paper/paper_scenario.yaml zeta=controller.nodes.admittance.damping_ratio
compare sweep_grid sweep $paper --param $zeta=2,3,4,5 --param "controller.nodes.force_control.virtual_forces[0].gain[1]=10,20" --traces \
  --jobs 2 --out OUT/o
compare sweep_monte_carlo sweep $paper --sample 6 --seed 3 --dist "$zeta=uniform(2,5)" \
  --criterion 'abs(steady_state_error) < 0.1' --jobs 2 --out OUT/o
compare sweep_merge_shard1 sweep $paper --param $zeta=2,3,4 --shard 1/2 --out OUT/s1
compare sweep_merge_shard2 sweep $paper --param $zeta=2,3,4 --shard 2/2 --out OUT/s2
compare sweep_merged merge SIDE/sweep_merge_shard1/s1 SIDE/sweep_merge_shard2/s2 --out OUT/m
compare map_predicted stability-map $paper --param $zeta=2,3,4 --delay 0:0.03:0.005 --out OUT/o
compare map_simulated stability-map $paper --param $zeta=2,4 --delay 0.01:0.03:0.01 --simulate --jobs 2 --out OUT/o
compare map_merge_shard1 stability-map $paper --param $zeta=2,4 --delay 0:0.02:0.01 --shard 1/2 --out OUT/s1
compare map_merge_shard2 stability-map $paper --param $zeta=2,4 --delay 0:0.02:0.01 --shard 2/2 --out OUT/s2
compare map_merged merge SIDE/map_merge_shard1/s1 SIDE/map_merge_shard2/s2 --out OUT/m
for scenario in $paper graphs/paper/panda_damping.yaml graphs/tasks/incline_stick_slip.yaml; do
  base=$(basename "$scenario" .yaml)
  compare "analyze_${base}_text" analyze "$scenario"
  compare "analyze_${base}_json" analyze "$scenario" --format json
done

echo "compare_outputs: $identical identical, $different different, $failed failed (outputs in $work)"
((different == 0 && failed == 0))
