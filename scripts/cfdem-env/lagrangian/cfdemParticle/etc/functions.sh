# CFD-CPM's stand-in for CFDEMcoupling's etc/functions.sh (issue 29;
# docs/cfdem-keywords.md, "CFDEM's tutorials with their own scripts").
#
# A CFDEM tutorial's scripts (Allrun.sh, parDEMrun.sh, parCFDDEMrun.sh)
# source $CFDEM_SRC_DIR/lagrangian/cfdemParticle/etc/functions.sh and call
# the functions below with CFDEM's arguments. scripts/run-cfdem-tutorial.sh
# points CFDEM_SRC_DIR here and puts cfdemSolverPiso (cpmFoam) and
# LIGGGHTS on PATH, so those scripts run as written. Written from the
# functions' documented arguments, not from CFDEM's code.

# the liggghts executable: CFDEM's variable, else the one on PATH
cfdcpm_liggghts() { echo "${CFDEM_LIGGGHTS_EXEC:-liggghts}"; }
cfdcpm_mpirun() {   # NP COMMAND...: mpirun, oversubscribed where the cores are fewer
  local np=$1; shift
  mpirun ${CFDCPM_MPIRUN_ARGS:---oversubscribe} -np "$np" "$@"
}

# DEMrun LOGPATH LOGFILE CASE HEADER SCRIPT [DEBUG]: LIGGGHTS on one rank in CASE/DEM
DEMrun() {
  local logpath=$1 logfile=$2 casePath=$3 header=$4 script=$5
  ( cd "$casePath/DEM" && echo "//   $header   //" && "$(cfdcpm_liggghts)" -in "$script" ) 2>&1 | tee "$logpath/$logfile"
  return "${PIPESTATUS[0]}"
}

# parDEMrun LOGPATH LOGFILE CASE HEADER SCRIPT NP MACHINEFILE DEBUG
parDEMrun() {
  local logpath=$1 logfile=$2 casePath=$3 header=$4 script=$5 np=$6
  ( cd "$casePath/DEM" && echo "//   $header   //" && cfdcpm_mpirun "$np" "$(cfdcpm_liggghts)" -in "$script" ) 2>&1 \
    | tee "$logpath/$logfile"
  return "${PIPESTATUS[0]}"
}

# CFDDEMrun LOGPATH LOGFILE CASE HEADER SOLVER [DEBUG]: the coupled solver on one rank in CASE/CFD
CFDDEMrun() {
  local logpath=$1 logfile=$2 casePath=$3 header=$4 solver=$5
  ( cd "$casePath/CFD" && echo "//   $header   //" && "$solver" ) 2>&1 | tee "$logpath/$logfile"
  return "${PIPESTATUS[0]}"
}

# parCFDDEMrun LOGPATH LOGFILE CASE HEADER SOLVER NP MACHINEFILE DEBUG [SEPARATE RECONSTRUCT DECOMPOSE]:
# decomposePar (unless DECOMPOSE is false), the solver on NP ranks, reconstructPar when RECONSTRUCT is true
parCFDDEMrun() {
  local logpath=$1 logfile=$2 casePath=$3 header=$4 solver=$5 np=$6 reconstruct=${10:-false} decompose=${11:-true}
  (
    cd "$casePath/CFD" || exit 1
    echo "//   $header   //"
    if [ "$decompose" != false ]; then decomposePar -force > log.decomposePar 2>&1 || { tail -n 20 log.decomposePar; exit 1; }; fi
    cfdcpm_mpirun "$np" "$solver" -parallel || exit 1
    if [ "$reconstruct" = true ]; then reconstructPar > log.reconstructPar 2>&1; fi
  ) 2>&1 | tee "$logpath/$logfile"
  return "${PIPESTATUS[0]}"
}

# cleanCFDEMcase CASE ...: CFDEM's deletes the results after a key press; here they are kept
cleanCFDEMcase() {
  echo "cleanCFDEMcase: the results in $1 are kept (CFD-CPM's functions.sh does not delete a case)"
}
