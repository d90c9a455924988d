#!/usr/bin/env bash
# mvdc view in a real browser: the pages of four shipped runs (wiping, panda_wiping with its joints
# traced, the damping sweep, panda_pad's disc tool) loaded by one start of headless Chromium, each
# page's self-check held against the run's traces and forward kinematics to 1e-9 m (the pad's axis
# against the traced orientation) and its screenshot checked for the arm (check_view.py).
#   view_browser_test.sh MVDC SOURCE_DIR
#   view_browser_test.sh --skip   (the viewer bundle was not built: exit status 77, ctest's SKIPPED)
set -euo pipefail
if [[ $1 == --skip ]]; then
  echo "SKIPPED: the viewer bundle was not built (esbuild or viewer/node_modules missing; scripts/setup.sh installs them)"
  exit 77
fi
mvdc=$1
source_dir=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v chromium >/dev/null || { echo "chromium is missing: scripts/setup.sh installs it"; exit 1; }
cd "$source_dir"

# mvdc view RUN_DIR on the run's effective.yaml; a short run is enough to draw
"$mvdc" run graphs/tasks/wiping.yaml --out "$work/wiping" --no-plot -j 2 --set duration=0.5 >/dev/null
"$mvdc" view "$work/wiping" --out "$work/wiping.html"
# mvdc run --view, a URDF arm drawn from its URDF at the traced joints
"$mvdc" run graphs/tasks/panda_wiping.yaml --out "$work/panda_wiping" --no-plot -j 2 --set duration=0.5 \
  --set outputs.robot_state=true --view >/dev/null
# a disc tool, its pad turned by the traced orientation (panda_pad traces the robot state)
"$mvdc" run graphs/tasks/panda_pad.yaml --out "$work/panda_pad" --no-plot -j 2 --set duration=0.5 --view >/dev/null
"$mvdc" run graphs/paper/damping_sweep.yaml --out "$work/damping_sweep" --no-plot -j 2 --set duration=0.5 >/dev/null
"$mvdc" view "$work/damping_sweep"

status=0
python3 "$here/check_view.py" "$work" "viewer_wiping=$work/wiping.html=$work/wiping" \
  "viewer_panda_wiping=$work/panda_wiping/view.html=$work/panda_wiping" \
  "viewer_damping_sweep=$work/damping_sweep/view.html=$work/damping_sweep" \
  "viewer_panda_pad=$work/panda_pad/view.html=$work/panda_pad" || status=1
if [[ -n ${MVDC_VIEW_SCREENSHOTS:-} ]]; then cp "$work"/viewer_*.png "$MVDC_VIEW_SCREENSHOTS"/; fi
exit "$status"
