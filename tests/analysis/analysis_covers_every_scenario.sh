#!/usr/bin/env bash
# analysis_covers_every_scenario.sh SOURCE_DIR MVDC: `mvdc analyze` on every case of every shipped
# scenario (graphs/**/*.yaml that `mvdc validate` calls a scenario). Each must analyse (exit 0), or
# refuse with exit status 2 and one located error (FILE:LINE:COL: error: ...) whose message is one
# of the refusals docs/analysis.md lists ("What the analysis refuses"). Prints every file/case
# that does otherwise and fails.
set -uo pipefail
src=$1 mvdc=$2
cd "$src" || exit 1
# the refusals a shipped scenario may answer with; each must be named in docs/analysis.md. Only the
# cylinder of graphs/tasks/curved.yaml is refused: every shipped node type declares a linear model
# (the joint position interface's too), so "cannot linearise" is not among them.
refusals=(
  "the stability analysis models planes and boxes aligned with the world axes"
)
doc=$(tr -s ' \n' '  ' <docs/analysis.md)  # the text with its line breaks as spaces
for r in "${refusals[@]}"; do
  [[ $doc == *"$r"* ]] || { echo "FAILED: docs/analysis.md does not document the refusal '$r'" >&2; exit 1; }
done

# the case names of a scenario: the keys of its top-level `cases:` block (two-space indent)
case_names() {
  awk '/^cases:/ {inside = 1; next} inside && /^[^ #]/ {inside = 0}
       inside && match($0, /^  [A-Za-z0-9_.-]+:/) {name = substr($0, 3, RLENGTH - 3); print name}' "$1"
}

failures=0 analysed=0 refused=0 scenarios=0
while IFS= read -r file; do
  verdict=$("$mvdc" validate "$file" 2>/dev/null) || { echo "FAILED: $file does not validate" >&2; failures=$((failures + 1)); continue; }
  [[ $verdict == *"(scenario, "* ]] || continue
  scenarios=$((scenarios + 1))
  count=$(sed -n 's/.*(scenario, \([0-9]*\) cases\{0,1\}.*/\1/p' <<<"$verdict")
  mapfile -t cases < <(case_names "$file")
  if ((${#cases[@]} == 0)); then cases=(""); fi
  if [[ ${#cases[@]} != "$count" ]]; then
    echo "FAILED: $file: found ${#cases[@]} cases (${cases[*]}), mvdc validate counts $count" >&2
    failures=$((failures + 1))
    continue
  fi
  for c in "${cases[@]}"; do
    args=("$file")
    [[ -n $c ]] && args+=(--case "$c")
    err=$("$mvdc" analyze "${args[@]}" 2>&1 >/dev/null)
    rc=$?
    label="$file${c:+ --case $c}"
    if ((rc == 0)); then
      analysed=$((analysed + 1))
      echo "analysed  $label"
      continue
    fi
    located='^'"$file"':[0-9]+:[0-9]+: error: '
    known=0
    for r in "${refusals[@]}"; do [[ $err == *"$r"* ]] && known=1; done
    if ((rc == 2)) && [[ $(grep -c . <<<"$err") == 1 ]] && grep -Eq "$located" <<<"$err" && ((known)); then
      refused=$((refused + 1))
      echo "refused   $label: ${err#*error: }"
    else
      echo "FAILED: mvdc analyze $label exited $rc: $err" >&2
      failures=$((failures + 1))
    fi
  done
done < <(find graphs -name '*.yaml' | sort)
echo "$scenarios scenarios: $analysed cases analysed, $refused refused (documented, located), $failures failed"
((scenarios > 0 && failures == 0))
