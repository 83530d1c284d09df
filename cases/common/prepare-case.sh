#!/usr/bin/env bash
# Completes a cpmFoam case from cases/common: every shared file the case
# does not have itself is copied in (the case's own files win).
#   cases/common/prepare-case.sh CASE_DIR        (the folder holding CFD/)
set -euo pipefail
common=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cfd=$1/CFD
[ -d "$cfd/system" ] || { echo "prepare-case.sh: $cfd/system not found" >&2; exit 1; }
mkdir -p "$cfd/0" "$cfd/constant"
copy() { [ -e "$2/$1" ] || cp "$common/$1" "$2/$1"; }
for f in U p voidfraction; do copy "$f" "$cfd/0"; done
for f in fvSchemes fvSolution; do copy "$f" "$cfd/system"; done
copy transportProperties "$cfd/constant"
