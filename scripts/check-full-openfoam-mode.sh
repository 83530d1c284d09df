#!/usr/bin/env bash
# Checks the "full OpenFOAM installation" set-up without one: lays out a fake
# installation tree (OpenFOAM-v1912/{src,etc,platforms/<options>/lib}) from
# Debian's binaries and the cached source-package headers, configures and
# builds CFD-CPM against it through WM_PROJECT_DIR, and runs cpmFoam's smoke
# check (cpmCouplingCheck) on 2 ranks with that WM_PROJECT_DIR.
#   scripts/check-full-openfoam-mode.sh [WORKDIR]     (default /tmp/cfdcpm-fullfoam)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${1:-/tmp/cfdcpm-fullfoam}
cache=${CFDCPM_CACHE:-$HOME/.cache/cfd-cpm}
headers=$(bash "$root/scripts/prepare-openfoam-headers.sh" "$cache" | tail -n 1)
foam=$work/OpenFOAM-v1912
lib=$foam/platforms/linux64GccDPInt32Opt/lib
rm -rf "$work"; mkdir -p "$lib/sys-openmpi" "$lib/dummy"
ln -s "$headers/src" "$foam/src"
ln -s /usr/share/openfoam/etc "$foam/etc"
for l in OpenFOAM finiteVolume meshTools; do ln -s "/usr/lib/lib$l.so" "$lib/"; done
ln -s /usr/lib/openmpi-system/libPstream.so "$lib/sys-openmpi/"
ln -s /usr/lib/dummy/libPstream.so "$lib/dummy/"

export WM_PROJECT_DIR=$foam
cmake -S "$root" -B "$work/build" -G Ninja -DCFDCPM_BUILD_TESTS=OFF -DCFDCPM_BUILD_BENCH=OFF | grep "OpenFOAM ("
cmake --build "$work/build" > "$work/build.log" 2>&1 || { tail -n 30 "$work/build.log"; exit 1; }
ldd "$work/build/bin/cpmFoam" | grep -E "libOpenFOAM|libPstream"

cp -r "$root/cases/smoke" "$work/case"
cd "$work/case/CFD"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
CFDCPM_MPIRUN_ARGS=--oversubscribe bash "$root/cases/common/run-app.sh" 2 "$work/build/bin/cpmCouplingCheck" \
  || { tail -n 30 log.cpmCouplingCheck; exit 1; }
grep "cpmCouplingCheck:" log.cpmCouplingCheck
echo "check-full-openfoam-mode.sh: OK"
