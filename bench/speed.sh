#!/usr/bin/env bash
# The speed bench of the speed issue: MPPICFoam's Goldschmidt tutorial, our
# DEM and our CPM on the Table 3 bed, one after the other on one core, each
# timed over a window after start-up; prints one table (bench/speed.py).
#   bench/speed.sh [--mppic T0 T1] [--dem T0 T1] [--cpm T0 T1] [--core N] [--keep]
#                  [--runs "mppic dem cpm"] [--dry "15 150 600" | --no-dry] [--cpm-with "KEYWORDS"] [--mesh-paths]
#                  [--cpm-mesh-paths]
# Defaults: MPPICFoam 0.3-0.5 s, DEM 0.1-0.3 s, CPM 0.3-0.5 s (each run ends
# at its window's end). Then the dry fix cpm bed (bench/speed/in.dry-bed, no
# gas) with Table 3's cells and particles per cell, ny = 15, 150 and 600
# cells wide: 24,795, 250,560 and 1,003,545 particles, 50 steps timed after
# 50. --core N pins every run to core N (taskset; default 0). --cpm-with adds
# a second CPM run with KEYWORDS appended to fix cpm (e.g. docs/model.md
# section 7d's options) right after the first, and its cost over the default's.
# --runs may also name dem-uniform and dem-general (--mesh-paths: both): the
# DEM run with CFDEM's divided void fraction on the uniform fast path and on
# the general path of any mesh (meshPath general, docs/cpmFoam.md "Any
# mesh"), on Table 3's mesh, one after the other, and the general path's cost
# over the fast one's (issue 29). --cpm-mesh-paths (runs cpm-uniform and
# cpm-general) does the same for CPM: fix cpm on its uniform grid (cells 3 15
# 45) and on the CFD mesh itself (mesh ../CFD/constant/polyMesh with the
# box's six planes as surfaces, the general path of cpm-core and the
# coupling), both with CFDEM's divided void fraction and without the cell
# files (the general path has neither trilinear nor cell files).
# Runs go to out/bench-speed/ (the previous one is removed unless --keep).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CFDCPM_BUILD_DIR:-$root/build}
mppic=(0.3 0.5); dem=(0.1 0.3); cpm=(0.3 0.5); core=0; keep=0; runs="mppic dem cpm"; dry="15 150 600"; cpm_with=""
while [ $# -gt 0 ]; do
  case "$1" in
    --mppic) mppic=("$2" "$3"); shift 3 ;;
    --dem) dem=("$2" "$3"); shift 3 ;;
    --cpm) cpm=("$2" "$3"); shift 3 ;;
    --core) core=$2; shift 2 ;;
    --keep) keep=1; shift ;;
    --runs) runs=$2; shift 2 ;;
    --dry) dry=$2; shift 2 ;;
    --no-dry) dry=""; shift ;;
    --cpm-with) cpm_with=$2; shift 2 ;;
    --mesh-paths) runs="$runs dem-uniform dem-general"; shift ;;
    --cpm-mesh-paths) runs="$runs cpm-uniform cpm-general"; shift ;;
    -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
    *) echo "speed.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ -x "$build/bin/cpmFoam" ] || { echo "speed.sh: no $build/bin/cpmFoam: run scripts/build.sh first" >&2; exit 1; }
tutorial=/usr/share/doc/openfoam-examples/examples/lagrangian/MPPICFoam/Goldschmidt
[ -d "$tutorial" ] || { echo "speed.sh: no MPPICFoam tutorial ($tutorial): scripts/setup-deps.sh installs openfoam-examples" >&2; exit 1; }
out=${CFDCPM_OUT:-$root/out}/bench-speed
[ "$keep" -eq 1 ] || rm -rf "$out"
mkdir -p "$out"
export PATH="$build/bin:$PATH" WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export CFDCPM_CASES_COMMON=$root/cases/common CFDCPM_SCRIPTS=$root/scripts
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
pin=()
command -v taskset >/dev/null && pin=(taskset -c "$core")
timer=()
[ -x /usr/bin/time ] && timer=(/usr/bin/time -f "%M" -o)   # peak RSS [kB]
run() {   # name, then run-part.sh arguments
  local name=$1; shift
  echo "speed.sh: $name ($*) on core $core"
  if [ ${#timer[@]} -gt 0 ]; then
    "${pin[@]}" "${timer[@]}" "$out/$name.rss" bash "$root/validation/run-part.sh" "$out/$name" "$@" > "$out/$name.log" 2>&1
  else
    "${pin[@]}" bash "$root/validation/run-part.sh" "$out/$name" "$@" > "$out/$name.log" 2>&1
  fi || { echo "speed.sh: $name failed: $out/$name.log" >&2; tail -n 20 "$out/$name.log" >&2; exit 1; }
}
for r in $runs; do
  case "$r" in
    mppic) run mppic "$tutorial" mppic "${mppic[1]}" "${mppic[1]}" ;;
    dem) run dem "$root/cases/goldschmidt" cpmfoam dem --end "${dem[1]}" ;;
    cpm) run cpm "$root/cases/goldschmidt" cpmfoam cpm --end "${cpm[1]}"
         if [ -n "$cpm_with" ]; then   # the same case with the keywords appended to fix cpm
           rm -rf "$out/cpm-with-case"; cp -r "$root/cases/goldschmidt" "$out/cpm-with-case"
           sed -i "s|vtk 2500 post/cpm_cells\$|vtk 2500 post/cpm_cells $cpm_with|" "$out/cpm-with-case/DEM/in.liggghts_cpm"
           grep -qF "$cpm_with" "$out/cpm-with-case/DEM/in.liggghts_cpm" || { echo "speed.sh: no fix cpm line to extend" >&2; exit 1; }
           run cpm-with "$out/cpm-with-case" cpmfoam cpm --end "${cpm[1]}"
           echo "$cpm_with" > "$out/cpm-with.keywords"
         fi ;;
    dem-uniform|dem-general)   # the DEM case with divided, on either path
         rm -rf "$out/$r-case"; cp -r "$root/cases/goldschmidt" "$out/$r-case"
         props="$out/$r-case/CFD/constant/couplingProperties"
         extra=""; [ "$r" = dem-general ] && extra=" meshPath general;"
         sed -i "s|^voidFractionModel .*|voidFractionModel   divided;$extra|" "$props"
         grep -q "^voidFractionModel   divided;" "$props" || { echo "speed.sh: no voidFractionModel line in $props" >&2; exit 1; }
         run "$r" "$out/$r-case" cpmfoam dem --end "${dem[1]}" ;;
    cpm-uniform|cpm-general)   # the CPM case without cell files, fix cpm on its grid or on the mesh
         rm -rf "$out/$r-case"; cp -r "$root/cases/goldschmidt" "$out/$r-case"
         script="$out/$r-case/DEM/in.liggghts_cpm"
         sed -i "s| vtk 2500 post/cpm_cells\$||" "$script"
         # CFDEM's divided void fraction on both paths (the general path has no
         # trilinear), so that the two differ by the path alone
         sed -i "s|^voidFractionModel .*|voidFractionModel   divided;|" "$out/$r-case/CFD/constant/couplingProperties"
         if [ "$r" = cpm-general ]; then
           planes='surface primitive xplane 0 surface primitive xplane ${xhi} surface primitive yplane 0'
           planes="$planes"' surface primitive yplane ${yhi} surface primitive zplane 0 surface primitive zplane ${zhi}'
           sed -i "s|cpm cells 3 15 45 |cpm mesh ../CFD/constant/polyMesh $planes |" "$script"
           grep -q "cpm mesh" "$script" || { echo "speed.sh: no fix cpm cells line in $script" >&2; exit 1; }
         fi
         run "$r" "$out/$r-case" cpmfoam cpm --end "${cpm[1]}" ;;
    *) echo "speed.sh: --runs: unknown run '$r' (mppic, dem, cpm, dem-uniform, dem-general, cpm-uniform, cpm-general)" >&2; exit 2 ;;
  esac
done
for ny in $dry; do
  [[ "$ny" =~ ^[1-9][0-9]*$ ]] || { echo "speed.sh: --dry: '$ny' is not a number of cells" >&2; exit 2; }
  echo "speed.sh: dry fix cpm bed, 3 x $ny x 45 cells, on core $core"
  (cd "$out" && "${pin[@]}" "${timer[@]}" "dry-$ny.rss" "$build/bin/liggghts" -in "$root/bench/speed/in.dry-bed" \
      -var ny "$ny" -echo none -log "dry-$ny.log" -screen none) \
    || { echo "speed.sh: the dry bed ny = $ny failed: $out/dry-$ny.log" >&2; tail -n 20 "$out/dry-$ny.log" >&2; exit 1; }
done
/usr/bin/python3 "$root/bench/speed.py" "$out" --mppic "${mppic[@]}" --dem "${dem[@]}" --cpm "${cpm[@]}"
