#!/usr/bin/env bash
# Runs a cpmFoam case from a fresh copy.
#   run-coupled-case.sh BIN_DIR CASE_SRC WORKDIR NP [KEY=VALUE ...]
# KEY=VALUE pairs are written into CFD/constant/caseParameters (e.g.
# inletVelocity=0.1); the special key script=FILE selects the LIGGGHTS script
# (liggghtsScript in couplingProperties), mode=cpm|dem the particle mode,
# modelType=A|B the model, endTime=T the end time, and edit=FILE:SED applies
# `sed -i SED FILE` (FILE relative to the case folder), for bad-input tests,
# and touch=FILE makes an empty file there (a file where a folder should be),
# mkdir=DIR a folder (a folder where a file should be);
# copy=FROM:TO copies cases/tests/FROM to TO in the case;
# decompose=SPEC is run-app.sh's --decompose (simple:AxBxC or scotch);
# stl=PATCH:FILE meshes the case and writes the mesh's patch PATCH as an STL
# surface to FILE (relative to CFD/; surfaceMeshExtract), for LIGGGHTS' mesh walls.
# NP > 1 decomposes the mesh (decomposeParDict's numberOfSubdomains is set
# to NP) and runs mpirun -np NP cpmFoam -parallel. Logs stay in WORKDIR/CFD.
set -euo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd); work=$3; np=$4; shift 4
here=$(cd "$(dirname "$0")" && pwd)
common=$(cd "$here/../../cases/common" && pwd)
rm -rf "$work"; mkdir -p "$work"
cp -r "$src/." "$work/"
bash "$common/prepare-case.sh" "$work"
cd "$work/CFD"
decompose=(); stl=""
for kv in "$@"; do
  key=${kv%%=*}; value=${kv#*=}
  case "$key" in
    script) if grep -q "liggghtsScript" constant/couplingProperties; then
              sed -i "s|liggghtsScript .*|liggghtsScript  \"$value\";|" constant/couplingProperties
            else
              echo "liggghtsInProcessProps { liggghtsScript \"$value\"; }" >> constant/couplingProperties
            fi ;;
    edit) ( cd .. && sed -i "${value#*:}" "${value%%:*}" ) ;;
    touch) ( cd .. && touch "$value" ) ;;
    mkdir) ( cd .. && mkdir -p "$value" ) ;;
    copy) cp "$src/../${value%%:*}" "../${value#*:}" ;;
    decompose) decompose=(--decompose "$value") ;;
    stl) stl=$value ;;
    endTime) sed -i "s|^endTime .*|endTime         $value;|" system/controlDict ;;
    mode) sed -i "s|^\(particleMode *\)[^;]*;|\1$value;|" constant/couplingProperties ;;
    modelType) sed -i "s|^modelType .*|modelType           $value;|" constant/couplingProperties ;;
    *) if grep -q "^$key " constant/caseParameters; then
         sed -i "s|^$key .*|$key $value;|" constant/caseParameters
       else
         echo "$key $value;" >> constant/caseParameters
       fi ;;
  esac
done
export PATH="$bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
if [ -n "$stl" ]; then
  blockMesh > log.blockMesh 2>&1 || { tail -n 20 log.blockMesh; exit 1; }
  surfaceMeshExtract -patches "(${stl%%:*})" "${stl#*:}" > log.surfaceMeshExtract 2>&1 ||
    { tail -n 20 log.surfaceMeshExtract; exit 1; }
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1   # tests run as root
CFDCPM_MPIRUN_ARGS=--oversubscribe bash "$common/run-app.sh" "${decompose[@]}" "$np" cpmFoam || { tail -n 40 log.cpmFoam; exit 1; }
grep "cpmFoam: t =" log.cpmFoam | tail -n 1
