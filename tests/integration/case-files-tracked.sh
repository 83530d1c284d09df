#!/usr/bin/env bash
# The test cases and the shared case files reach a clean checkout: no file
# under cases/tests or cases/common may be one that .gitignore hides (the
# in-place run patterns once hid cfdemTutorial's own 0/rho and
# transportProperties, so CI ran that case with the shared air).
# Outside a git work tree (a source tarball) there is nothing to check.
#   case-files-tracked.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
if ! git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "case-files-tracked: SKIP: $root is not a git work tree"
  exit 77
fi
hidden=$(git ls-files --others --ignored --exclude-standard -- cases/tests cases/common)
if [ -n "$hidden" ]; then
  echo "case-files-tracked: FAIL: .gitignore hides these case files, so a clean checkout lacks them:"
  sed 's/^/  /' <<<"$hidden"
  echo "(track them with a '!' exception in .gitignore, or delete them if a run wrote them)"
  exit 1
fi
echo "case-files-tracked: ok"
