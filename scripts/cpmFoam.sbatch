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
CFDCPM_ROOT=${CFDCPM_ROOT:-$(cd "$(dirname "$(readlink -f "$0")")/.." && pwd)}
export PATH="$CFDCPM_ROOT/build/bin:$PATH" CFDCPM_CASES_COMMON="$CFDCPM_ROOT/cases/common"
# a full OpenFOAM installation: source its bashrc here instead
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
cd "${SLURM_SUBMIT_DIR:-$PWD}"
./Allrun "$@" --np "${SLURM_NTASKS:-1}"
