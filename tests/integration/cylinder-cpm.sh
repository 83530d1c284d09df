#!/usr/bin/env bash
# fix cpm on an OpenFOAM O-grid (issue 29): blockMesh makes the mesh of
# cases/tests/packedBedCylinder, then a dry bed settles in it
# (tests/inputs/in.cylinder_settle) and check_cpm_run.py cylinder checks it.
# usage: cylinder-cpm.sh LIGGGHTS WORKDIR [--stl] [liggghts -var pairs...]
#   --stl: the side wall is the mesh's own wall patch as an STL surface
#          (surfaceMeshExtract), not the zcylinder primitive
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
liggghts=$1 work=$2
shift 2
stl=0
if [ "${1:-}" = --stl ]; then stl=1; shift; fi
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp -r "$root/cases/tests/packedBedCylinder/CFD" CFD
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
(cd CFD && blockMesh > log.blockMesh 2>&1) || { tail -n 20 CFD/log.blockMesh; exit 1; }
side=()
if [ $stl -eq 1 ]; then
  (cd CFD && surfaceMeshExtract -patches '(walls)' walls.stl > log.surfaceMeshExtract 2>&1) ||
    { tail -n 20 CFD/log.surfaceMeshExtract; exit 1; }
  side=(-var side_kind stl -var side CFD/walls.stl)
fi
"$liggghts" -in "$root/tests/inputs/in.cylinder_settle" -echo none -var mesh CFD/constant/polyMesh "${side[@]}" "$@" \
  > screen.txt 2>&1 || { tail -n 30 screen.txt; exit 1; }
grep "fix cpm: mesh" log.liggghts
/usr/bin/python3 "$here/check_cpm_run.py" cylinder log.liggghts --radius 0.01 --particle-radius 0.00057
