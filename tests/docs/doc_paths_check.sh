#!/usr/bin/env bash
# doc_paths_check.sh ROOT: the docs stand on their own. Reads ROOT/README.md and every ROOT/docs/**.md
# and reports, as FILE:LINE: error: MESSAGE, each
#   - name of a note users do not have (the design and Bullet notes the project started from);
#   - absolute path of a build machine (/work/, /home/, /root/, /tmp/) or a path into ../shared/;
#   - Markdown link to a file that is not inside ROOT or does not exist;
#   - repository path in the text (framework/..., sim/..., docs/..., ...) that does not exist.
# Exit status 1 when anything was reported, 0 otherwise.
set -uo pipefail

root=$(cd "${1:?usage: doc_paths_check.sh ROOT}" && pwd -P)
status=0
report() {  # report FILE LINE MESSAGE
  echo "$1:$2: error: $3"
  status=1
}

files=()
[[ -f $root/README.md ]] && files+=("$root/README.md")
if [[ -d $root/docs ]]; then
  while IFS= read -r f; do files+=("$f"); done < <(find "$root/docs" -name '*.md' -type f | LC_ALL=C sort)
fi

top='(framework|layers|virtual_forces|graphs|sim|examples|tests|scripts|docs|models|cmake)'
for file in "${files[@]}"; do
  rel=${file#"$root"/}
  dir=$(dirname "$file")
  # notes that are not part of the repository
  while IFS=: read -r line name; do
    report "$rel" "$line" "names '$name', a note outside the repository (carry what it says into docs/)"
  done < <(grep -n -o -E 'DESIGN\.md|bullet-notes(\.md)?|STYLE\.md|slurm-notes(\.md)?|panda-parameters(\.md)?' "$file")
  # absolute paths of a machine, and the shared folder beside the repository
  while IFS=: read -r line path; do
    report "$rel" "$line" "names '$path', a path outside the repository"
  done < <(grep -n -o -E '(/work/|/home/|/root/|/tmp/|\.\./shared/)[^ )`"'"'"'<>]*' "$file")
  # Markdown links: relative to the file, inside the repository, existing
  while IFS=: read -r line target; do
    target=${target#](}
    target=${target%%#*}
    [[ -z $target || $target =~ ^[a-z]+: ]] && continue  # an anchor, or a URL
    resolved=$(realpath -m "$dir/$target")
    if [[ $resolved != "$root" && $resolved != "$root"/* ]]; then
      report "$rel" "$line" "links to '$target', outside the repository"
    elif [[ ! -e $resolved ]]; then
      report "$rel" "$line" "links to '$target', which does not exist"
    fi
  done < <(grep -n -o -E '\]\([^) ]+\)' "$file" | sed 's/)$//')
  # repository paths in the text (not part of a longer path like build/sim/...; no wildcards)
  while IFS=: read -r line path; do
    path=${path#[ \`(\[]}
    path=${path%%[.,:;]}
    [[ $path == *'*'* || $path =~ /[A-Z]+(\.[a-z]+)?$ ]] && continue  # a pattern or a placeholder (NAME.yaml)
    [[ -e $root/$path ]] || report "$rel" "$line" "names '$path', which does not exist in the repository"
  done < <(grep -n -o -E "(^|[ \`(\[])$top/[A-Za-z0-9_./*-]*[A-Za-z0-9_/*]" "$file")
done
exit $status
