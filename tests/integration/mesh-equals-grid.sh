#!/usr/bin/env bash
# fix cpm's general path (keyword mesh) on the uniform grid's own cells, read
# as an OpenFOAM mesh, against the fast path (cells NX NY NZ): the same dry
# bed (tests/inputs/in.mesh_equivalence), every thermo row to round-off.
# usage: mesh-equals-grid.sh LIGGGHTS WORKDIR [RTOL]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
liggghts=$1 work=$2 rtol=${3:-1e-8}
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp -r "$root/cases/tests/packedBed/CFD" CFD
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
(cd CFD && blockMesh > log.blockMesh 2>&1) || { tail -n 20 CFD/log.blockMesh; exit 1; }
for grid in cells mesh; do
  "$liggghts" -in "$root/tests/inputs/in.mesh_equivalence" -echo none -var grid $grid -log log.$grid \
    > screen.$grid 2>&1 || { tail -n 20 screen.$grid; exit 1; }
done
for column in 'cpm[1]' 'cpm[2]' 'cpm[3]' 'cpm[4]' zcm vmean; do
  /usr/bin/python3 "$here/compare_runs.py" thermo log.cells log.mesh --column "$column" --each-row --rtol "$rtol"
done
