#!/usr/bin/env bash
# Slurm batch template for a cpmFoam case (CPM or DEM), N MPI ranks.
#   cd cases/goldschmidt && sbatch --ntasks=8 /path/to/cfd-cpm/scripts/cpmFoam.sbatch cpm
# Arguments are passed to the case's Allrun (cpm|dem, --end T, --full); the
# rank count comes from Slurm. Edit the #SBATCH lines for your cluster.
#SBATCH --job-name=cpmFoam
#SBATCH --ntasks=4
#SBATCH --time=24:00:00
#SBATCH --output=cpmFoam.%j.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$PWD}"
if [ -z "${CFDCPM_ROOT:-}" ]; then
  # sbatch runs a spooled copy of this file, so $0 is not in the checkout:
  # ask Slurm for the submitted path (relative to the submit directory)
  script=$0
  if [ -n "${SLURM_JOB_ID:-}" ] && command -v scontrol > /dev/null; then
    script=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')
  fi
  CFDCPM_ROOT=$(cd "$(dirname "$(readlink -f "$script")")/.." && pwd)
fi
[ -x "$CFDCPM_ROOT/build/bin/cpmFoam" ] || {
  echo "cpmFoam.sbatch: no build/bin/cpmFoam under $CFDCPM_ROOT; set CFDCPM_ROOT to the CFD-CPM checkout"
  exit 1; }
export PATH="$CFDCPM_ROOT/build/bin:$PATH" CFDCPM_CASES_COMMON="$CFDCPM_ROOT/cases/common"
# a full OpenFOAM installation: source its bashrc here instead
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
./Allrun "$@" --np "${SLURM_NTASKS:-1}"
