#!/usr/bin/env bash
# mvdc view in a real browser: the pages of three shipped runs (wiping, panda_wiping with its joints
# traced, the damping sweep) loaded by headless Chromium, each page's self-check held against the
# run's traces to 1e-9 m and its screenshot checked for the arm (check_view.py).
#   view_browser_test.sh MVDC SOURCE_DIR
set -euo pipefail
mvdc=$1
source_dir=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v chromium >/dev/null || { echo "chromium is missing: scripts/setup.sh installs it"; exit 1; }
cd "$source_dir"

# mvdc view RUN_DIR on the run's effective.yaml; a short run is enough to draw
"$mvdc" run graphs/tasks/wiping.yaml --out "$work/wiping" --no-plot -j 2 --set duration=2 >/dev/null
"$mvdc" view "$work/wiping" --out "$work/wiping.html"
# mvdc run --view, a URDF arm drawn from its traced joints
"$mvdc" run graphs/tasks/panda_wiping.yaml --out "$work/panda_wiping" --no-plot -j 2 --set duration=1 \
  --set outputs.robot_state=true --view >/dev/null
"$mvdc" run graphs/paper/damping_sweep.yaml --out "$work/damping_sweep" --no-plot -j 2 --set duration=1 >/dev/null
"$mvdc" view "$work/damping_sweep"

status=0
python3 "$here/check_view.py" "$work/wiping.html" "$work/wiping" "$work/wiping.png" || status=1
python3 "$here/check_view.py" "$work/panda_wiping/view.html" "$work/panda_wiping" "$work/panda.png" || status=1
python3 "$here/check_view.py" "$work/damping_sweep/view.html" "$work/damping_sweep" "$work/damping.png" || status=1
if [[ -n ${MVDC_VIEW_SCREENSHOTS:-} ]]; then cp "$work"/*.png "$MVDC_VIEW_SCREENSHOTS"/; fi
exit "$status"
