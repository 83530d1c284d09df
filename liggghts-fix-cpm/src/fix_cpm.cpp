/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm (see fix_cpm.h and doc/fix_cpm.txt).
------------------------------------------------------------------------- */
#include "fix_cpm.h"

#include <mpi.h>
#include <stdexcept>
#include <string>
#include <vector>
#include <algorithm>
#include <cstdio>

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixCPM::FixCPM(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  std::vector<std::string> args(arg + 3, arg + narg);
  try {
    options_ = cfdcpm::parseFixCpmOptions(args);
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, e.what());
  }
  if (!atom->sphere_flag)
    error->all(FLERR, "fix cpm: requires atom_style sphere (per-particle radius and mass)");

  time_integrate = 1;   // the fix is the integrator; see checkNoOtherIntegrator()
  resolveGridBounds();
  useCellSizeForAtomSorting();
}

// Without a pair style the neighbour cutoff is 0, and LIGGGHTS' atom sorting
// (bin size = half the cutoff) stops with "bin size = 0.0". Sorting by CPM
// cell keeps the particles of a cell close in memory, which the cell loops
// like. An `atom_modify sort` after the fix overrides this.
void FixCPM::useCellSizeForAtomSorting()
{
  if (atom->sortfreq <= 0) return;   // sorting switched off by the user
  double minCell = 1e300;
  for (int d = 0; d < 3; ++d)
    minCell = std::min(minCell, (gridHi_[d] - gridLo_[d]) / options_.cells[d]);
  std::string freq = std::to_string(atom->sortfreq), bin = std::to_string(minCell);
  char *sortArgs[] = {const_cast<char *>("sort"), &freq[0], &bin[0]};
  atom->modify_params(3, sortArgs);
}

FixCPM::~FixCPM() {}

int FixCPM::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixCPM::resolveGridBounds()
{
  for (int d = 0; d < 3; ++d) {
    gridLo_[d] = options_.boundsFromBox ? domain->boxlo[d] : options_.bounds[2 * d];
    gridHi_[d] = options_.boundsFromBox ? domain->boxhi[d] : options_.bounds[2 * d + 1];
  }
}

void FixCPM::init()
{
  resolveGridBounds();   // the box may have changed since the fix was defined
  checkGridCoversBox();
  checkNoOtherIntegrator();
  checkParticlesFitCells();
  if (options_.coupled) checkCouplingProperties();

  if (update->nsteps > 0)
    error->all(FLERR, "fix cpm: CPM particle dynamics is not implemented yet; "
                      "only 'run 0' (argument checks) is supported in this version");
}

void FixCPM::setup(int) {}

void FixCPM::initial_integrate(int)
{
  error->all(FLERR, "fix cpm: CPM particle dynamics is not implemented yet");
}

void FixCPM::final_integrate()
{
  error->all(FLERR, "fix cpm: CPM particle dynamics is not implemented yet");
}

// The grid is where the CPM walls are: a box reaching past it would let
// particles out of the stress field, so the grid must cover the box.
void FixCPM::checkGridCoversBox()
{
  static const char *axis = "xyz";
  for (int d = 0; d < 3; ++d) {
    const double tol = 1e-9 * (domain->boxhi[d] - domain->boxlo[d]);
    if (gridLo_[d] > domain->boxlo[d] + tol || gridHi_[d] < domain->boxhi[d] - tol) {
      char msg[256];
      snprintf(msg, sizeof msg,
               "fix cpm: grid bounds %c [%g, %g] do not cover the simulation box %c [%g, %g]",
               axis[d], gridLo_[d], gridHi_[d], axis[d], domain->boxlo[d], domain->boxhi[d]);
      error->all(FLERR, msg);
    }
    if (domain->periodicity[d]) {
      char msg[160];
      snprintf(msg, sizeof msg, "fix cpm: the box is periodic in %c; CPM walls need a non-periodic box (boundary f or m)",
               axis[d]);
      error->all(FLERR, msg);
    }
  }
}

// fix cpm moves its atoms itself; a second integrator on the same atoms
// would move them twice per step.
void FixCPM::checkNoOtherIntegrator()
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int f = 0; f < modify->nfix; ++f) {
    Fix *other = modify->fix[f];
    if (other == this || !other->time_integrate) continue;
    int shared = 0;
    for (int i = 0; i < nlocal && !shared; ++i)
      shared = (mask[i] & groupbit) && (mask[i] & other->groupbit);
    int sharedAny = 0;
    MPI_Allreduce(&shared, &sharedAny, 1, MPI_INT, MPI_MAX, world);
    const bool sameGroup = other->igroup == igroup;
    if (sharedAny || sameGroup) {
      std::string msg = std::string("fix cpm integrates the particles itself: fix ") + other->id + " (" +
                        other->style + ") acts on the same atoms; remove it (no fix nve/sphere with fix cpm)";
      error->all(FLERR, msg.c_str());
    }
  }
}

// The cell statistics need several particles per cell: a particle larger
// than a cell cannot be represented by the grid at all.
void FixCPM::checkParticlesFitCells()
{
  double maxRadius = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && atom->radius[i] > maxRadius) maxRadius = atom->radius[i];
  double maxRadiusAll = 0.0;
  MPI_Allreduce(&maxRadius, &maxRadiusAll, 1, MPI_DOUBLE, MPI_MAX, world);
  double minCell = 1e300;
  for (int d = 0; d < 3; ++d) {
    const double h = (gridHi_[d] - gridLo_[d]) / options_.cells[d];
    if (h < minCell) minCell = h;
  }
  if (2.0 * maxRadiusAll > minCell) {
    char msg[256];
    snprintf(msg, sizeof msg,
             "fix cpm: particle diameter %g is larger than the smallest cell size %g; use fewer cells",
             2.0 * maxRadiusAll, minCell);
    error->all(FLERR, msg);
  }
}

void FixCPM::checkCouplingProperties()
{
  struct Needed { const char *name; const char *type; };
  const Needed needed[] = {{cfdcpm::kCoupledDragCoefficient, "scalar"},
                           {cfdcpm::kCoupledFluidVelocity, "vector"},
                           {cfdcpm::kCoupledExplicitForce, "vector"}};
  for (const Needed &n : needed) {
    if (!modify->find_fix_property(n.name, "property/atom", n.type, 0, 0, style, false)) {
      std::string msg = std::string("fix cpm: 'gas coupled' needs the per-atom ") + n.type + " '" + n.name +
                        "' (fix property/atom), which the CFD coupling defines; it is missing "
                        "(use 'gas none' for a run without gas)";
      error->all(FLERR, msg.c_str());
    }
  }
}
