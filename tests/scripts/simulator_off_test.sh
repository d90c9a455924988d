#!/usr/bin/env bash
# simulator_off_test.sh SOURCE_DIR MVDC: the mvdc tool of a build with MVDC_SIMULATOR=OFF links no
# Bullet or urdfdom, lists only the commands it has, checks and prints graph files, replays a log,
# and refuses a scenario or a simulator command in one line with exit status 2.
set -euo pipefail
src=$1 mvdc=$2
cd "$src"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mvdc-off-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

expect() {  # expect STATUS EXPECTED_OUTPUT COMMAND...: stdout+stderr and the exit status, exactly
  local status=$1 want=$2 got rc=0
  shift 2
  got=$("$@" 2>&1) || rc=$?
  [[ $rc == "$status" ]] || fail "$*: exit status $rc, expected $status; output: $got"
  [[ $got == "$want" ]] || fail "$*: output differs:"$'\n'"$got"$'\n'"expected:"$'\n'"$want"
}

if ldd "$mvdc" | grep -Ei 'bullet|urdf'; then fail "$mvdc links Bullet or urdfdom"; fi
commands=$("$mvdc" --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }' | tr '\n' ' ')
[[ $commands == "validate graph reference replay identify-tool check-signs rt-check " ]] ||
  fail "mvdc --help lists: $commands"

expect 0 "graphs/mvdfc.yaml: ok (graph, 4 nodes)" "$mvdc" validate graphs/mvdfc.yaml
off="this mvdc was built without the simulator (MVDC_SIMULATOR=OFF); it reads graph files only"
expect 2 "graphs/paper/contact_loss.yaml: error: a scenario: $off" "$mvdc" validate graphs/paper/contact_loss.yaml
expect 2 "graphs/design/paper_delay.yaml: error: a design spec: $off" "$mvdc" validate graphs/design/paper_delay.yaml
expect 2 "mvdc: error: run needs the simulator: this mvdc was built without it (MVDC_SIMULATOR=OFF); mvdc --help \
lists what it has" "$mvdc" run graphs/paper/contact_loss.yaml
expect 2 "graphs/paper/damping_sweep.yaml: error: a scenario: $off" \
  "$mvdc" replay tests/runner/replay_logs/good.csv --graph graphs/paper/damping_sweep.yaml --out "$tmp/replay"

# the log's three steps through the graph: the numbers of the simulator build
expect 0 "replay: 3 steps; largest |tau - tau_log| = 5.46 N*m (joint 1, t = 0.002 s)
replay.csv in $tmp/replay" "$mvdc" replay tests/runner/replay_logs/good.csv --graph graphs/mvdfc.yaml --out "$tmp/replay"
[[ $(wc -l <"$tmp/replay/replay.csv") == 4 ]] || fail "replay.csv has not a header and 3 rows"

"$mvdc" graph graphs/mvdfc.yaml >"$tmp/graph.txt"
grep -qxF 'axes: [x, z]' "$tmp/graph.txt" || fail "mvdc graph: $(head -3 "$tmp/graph.txt")"
# the reference documents the scenario keys too (they are declarations, not the simulator)
"$mvdc" reference >"$tmp/reference.md"
cmp -s "$tmp/reference.md" docs/yaml-reference.md || fail "mvdc reference differs from docs/yaml-reference.md"
echo "simulator-off tool: ok"
