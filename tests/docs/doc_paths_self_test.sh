#!/usr/bin/env bash
# The checker itself: on bad_docs/ it must exit 1 with exactly bad_docs/expected.txt.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
actual=$(bash "$here/doc_paths_check.sh" "$here/bad_docs")
rc=$?
if [[ $rc -ne 1 ]]; then echo "expected exit status 1, got $rc"; exit 1; fi
diff <(echo "$actual") "$here/bad_docs/expected.txt" || { echo "the report differs from bad_docs/expected.txt"; exit 1; }
