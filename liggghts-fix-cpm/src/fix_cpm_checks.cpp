/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm's checks of its input (see fix_cpm.h): what LIGGGHTS
   accepts but a CPM run cannot do right stops with a message that names
   it, on every rank and in the log (doc/fix_cpm.txt, "Restrictions").
------------------------------------------------------------------------- */
#include "fix_cpm.h"

#include <mpi.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

// A failure found on some ranks stops every rank with the message of the
// lowest of them, printed by rank 0 to the screen and the log: LIGGGHTS'
// Error::one prints only where that rank has a screen (rank 0's), and the
// others would wait in the next collective.
void FixCPM::stopIfAnyRankFailed(const std::string &failure)
{
  const int mine = failure.empty() ? comm->nprocs : comm->me;
  int first = comm->nprocs;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  int length = comm->me == first ? int(failure.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, world);
  std::string message = comm->me == first ? failure : std::string(length, ' ');
  MPI_Bcast(&message[0], length, MPI_CHAR, first, world);
  if (comm->nprocs > 1) message += " (rank " + std::to_string(first) + ")";
  error->all(FLERR, message.c_str());
}

// fix cpm's stress is the particles' collisions: a pair style or a granular
// wall adds them a second time (and its contact force is NaN when the wall
// clamp puts two particles on one spot). A DEM script turned into a CPM one
// drops them (docs/fix_cpm.md, "From a DEM script").
void FixCPM::checkNoContactModels()
{
  if (force->pair) {
    const std::string msg = std::string("fix cpm: pair_style ") + force->pair_style +
                            " computes particle contacts, which the CPM stress already stands for (the collisions "
                            "would count twice); remove the pair_style and pair_coeff lines from a CPM script";
    error->all(FLERR, msg.c_str());
  }
  for (int f = 0; f < modify->nfix; ++f) {
    const Fix *other = modify->fix[f];
    if (strncmp(other->style, "wall/gran", 9) != 0) continue;
    const std::string msg = std::string("fix cpm: fix ") + other->id + " (" + other->style +
                            ") is a contact wall; fix cpm's walls are the grid bounds, with their restitution and "
                            "friction set by its keyword 'wall': remove the fix " + other->id;
    error->all(FLERR, msg.c_str());
  }
}

// The cell files' folder must exist before the run, not at the first
// output step (rank 0 writes them).
void FixCPM::checkCellFileFolder()
{
  if (options_.vtkEvery <= 0) return;
  std::string failure;
  if (comm->me == 0) {
    const std::size_t slash = options_.vtkPrefix.rfind('/');
    const std::string folder = slash == std::string::npos ? "." : options_.vtkPrefix.substr(0, slash + 1);
    if (access(folder.c_str(), W_OK) != 0)
      failure = "fix cpm: keyword 'vtk': the folder '" + folder + "' of the prefix '" + options_.vtkPrefix +
                "' does not exist or is not writable (" + strerror(errno) + "); make it first (shell mkdir " +
                folder + ")";
  }
  stopIfAnyRankFailed(failure);
}

// LIGGGHTS drops atoms outside the box without a word when it first sorts
// them onto the ranks (its default `thermo_modify lost ignore`), and its
// exchange resets atom->natoms to the atoms that are left: the count at
// init(), before that exchange, is the one the script made. A run that
// starts with fewer is refused.
void FixCPM::countAtomsBeforeSetup()
{
  const bigint local = atom->nlocal;
  MPI_Allreduce(&local, &atomsPresent_, 1, MPI_LMP_BIGINT, MPI_SUM, world);
}

void FixCPM::checkNoAtomsLostAtSetup()
{
  const bigint local = atom->nlocal;
  bigint present = 0;
  MPI_Allreduce(&local, &present, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint made = atomsPresent_;
  atomsPresent_ = present;
  if (present >= made) return;
  char msg[300];
  snprintf(msg, sizeof msg,
           "fix cpm: " BIGINT_FORMAT " of the " BIGINT_FORMAT " atoms were lost before the run: they were outside "
           "the simulation box, and LIGGGHTS drops such atoms (thermo_modify lost ignore); place every atom inside "
           "the box",
           made - present, made);
  error->all(FLERR, msg);
}

// Atoms lost during the run (past the walls before an exchange): a count in
// the log, step by step, never silent.
void FixCPM::reportLostAtoms(bigint present)
{
  if (present < atomsPresent_) {
    lostAtoms_ += atomsPresent_ - present;
    if (comm->me == 0) {
      char msg[240];
      snprintf(msg, sizeof msg,
               "fix cpm: step " BIGINT_FORMAT ": " BIGINT_FORMAT " atom(s) lost (they left the simulation box); "
               BIGINT_FORMAT " lost since the fix was made",
               update->ntimestep, atomsPresent_ - present, lostAtoms_);
      error->warning(FLERR, msg);
    }
  }
  atomsPresent_ = present;   // also when a fix inserts atoms
}

// During a run, a step that moved an atom further than a cell: the state
// has gone numerically unstable there (a particle shot out of the bed),
// which no check at the start can see. A warning in the log, the first
// time and every 1000th such step after, never silent.
void FixCPM::reportStepsLongerThanACell(double longestStep)
{
  const double minCell = smallestCellSize();
  if (!(longestStep > minCell)) return;   // also a NaN: the cell-sum check stops the run on it
  if (stepsLongerThanACell_++ % 1000 != 0 || comm->me != 0) return;
  char msg[320];
  snprintf(msg, sizeof msg,
           "fix cpm: step " BIGINT_FORMAT ": an atom moved %g m in one step (%g m/s), more than the smallest cell "
           "(%g m); " BIGINT_FORMAT " such step(s) in this run so far: the particle state is numerically unstable "
           "(docs/fix_cpm.md, \"Checks\")",
           update->ntimestep, longestStep, longestStep / update->dt, minCell, stepsLongerThanACell_);
  error->warning(FLERR, msg);
}

// LIGGGHTS takes any timestep; the stepper's kicks need a positive one.
void FixCPM::checkTimeStepPositive()
{
  if (update->dt > 0.0) return;
  char msg[120];
  snprintf(msg, sizeof msg, "fix cpm: timestep %g s: the time step must be positive", update->dt);
  error->all(FLERR, msg);
}

// At the first step of a run, with every force fix's f: a step that moves
// an atom further than a cell leaves the grid's statistics behind (a CPM
// step moves particles a fraction of a cell; the paper's 2e-4 s).
void FixCPM::checkStepMovesLessThanACell()
{
  const double minCell = smallestCellSize();
  const double dt = update->dt;
  double worst[2] = {0.0, 0.0};   // the largest step and its atom
  for (int i = 0; i < atom->nlocal; ++i) {
    const double *v = atom->v[i], *f = atom->f[i];
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double accel = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) / atom->rmass[i];
    const double step = speed * dt + accel * dt * dt;
    if (step > worst[0]) worst[0] = step, worst[1] = double(atom->tag[i]);
  }
  struct { double value; int rank; } mine{worst[0], comm->me}, largest{0.0, 0};
  MPI_Allreduce(&mine, &largest, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  MPI_Bcast(&worst[1], 1, MPI_DOUBLE, largest.rank, world);
  if (!(largest.value > minCell)) return;
  char msg[400];
  if (update->beginstep > 0)   // a state a run made (a restart, a later run)
    snprintf(msg, sizeof msg,
             "fix cpm: at step " BIGINT_FORMAT ", the start of this run, atom %.0f moves %g m in one step (v dt + a "
             "dt^2, %g m/s), more than the smallest cell (%g m): the state this run goes on from is numerically "
             "unstable (a particle shot out of the bed), or the time step %g s is larger than the one that made it",
             update->ntimestep, worst[1], largest.value, largest.value / dt, minCell, dt);
  else
    snprintf(msg, sizeof msg,
             "fix cpm: timestep %g s is too large: atom %.0f moves %g m in one step (v dt + a dt^2), more than the "
             "smallest cell (%g m); a CPM step must move particles a fraction of a cell (the paper's beds: 2e-4 s)",
             dt, worst[1], largest.value, minCell);
  error->all(FLERR, msg);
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
    if ((gridLo_[d] < domain->boxlo[d] - tol || gridHi_[d] > domain->boxhi[d] + tol) && comm->me == 0) {
      char msg[256];
      snprintf(msg, sizeof msg,
               "fix cpm: the grid reaches past the box in %c; the CPM walls are at the grid bounds, "
               "so atoms reaching the box faces first are lost",
               axis[d]);
      error->warning(FLERR, msg);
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
// than a cell cannot be represented by the grid at all. A particle of no
// size or no mass has no volume to map and no velocity to update: named
// here rather than as the NaN it becomes.
void FixCPM::checkParticleSizes()
{
  double extremes[3] = {0.0, -1e300, -1e300};   // max radius, -min radius, -min mass
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    extremes[0] = std::max(extremes[0], atom->radius[i]);
    extremes[1] = std::max(extremes[1], std::isfinite(atom->radius[i]) ? -atom->radius[i] : 1e300);
    extremes[2] = std::max(extremes[2], std::isfinite(atom->rmass[i]) ? -atom->rmass[i] : 1e300);
  }
  double all[3];
  MPI_Allreduce(extremes, all, 3, MPI_DOUBLE, MPI_MAX, world);
  char msg[300];
  if (all[1] >= 0.0 || all[2] >= 0.0) {
    snprintf(msg, sizeof msg,
             "fix cpm: an atom has %s %g: every particle needs a positive, finite diameter and density "
             "(set atom * diameter D density RHO)", all[1] >= 0.0 ? "diameter" : "mass",
             all[1] >= 0.0 ? std::fabs(2.0 * all[1]) : std::fabs(all[2]));
    error->all(FLERR, msg);
  }
  const double minCell = smallestCellSize();
  if (2.0 * all[0] > minCell) {
    snprintf(msg, sizeof msg,
             "fix cpm: particle diameter %g is larger than the smallest cell size %g; use fewer cells",
             2.0 * all[0], minCell);
    error->all(FLERR, msg);
  }
}

// Atoms outside the grid have no cell: refuse to start rather than clamp
// them silently.
void FixCPM::checkParticlesInsideGrid()
{
  double **x = atom->x;
  double firstBad[4] = {0, 0, 0, 0};
  int outside = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    bool inside = true;
    for (int d = 0; d < 3; ++d) inside = inside && x[i][d] >= gridLo_[d] && x[i][d] <= gridHi_[d];
    if (!inside && outside++ == 0) {
      firstBad[0] = double(atom->tag[i]);
      for (int d = 0; d < 3; ++d) firstBad[d + 1] = x[i][d];
    }
  }
  std::string failure;
  if (outside > 0) {
    char msg[320];
    snprintf(msg, sizeof msg,
             "fix cpm: %d atom(s) outside the CPM grid on this rank; e.g. atom %.0f at (%g, %g, %g), grid [%g, %g] x "
             "[%g, %g] x [%g, %g]",
             outside, firstBad[0], firstBad[1], firstBad[2], firstBad[3], gridLo_[0], gridHi_[0], gridLo_[1],
             gridHi_[1], gridLo_[2], gridHi_[2]);
    failure = msg;
  }
  stopIfAnyRankFailed(failure);
}
// A solids fraction above 1 at the start is particles that overlap (a
// lattice closer than a diameter, a data file in other units). Only at step
// 0: a state that a simulation made (a restart, a second run) may hold
// such a cell, since CPM's particles have no volume of their own
// (docs/model.md section 7a), and the run must go on from it.
void FixCPM::checkInitialPacking()
{
  if (!(maxEpsS_ > 1.0) || update->ntimestep > 0) return;
  char msg[240];
  snprintf(msg, sizeof msg,
           "fix cpm: the solids fraction at the start of the run reaches %g in a cell, above 1: the particles overlap "
           "(check the lattice spacing against the diameter, or the data file's units)",
           maxEpsS_);
  error->all(FLERR, msg);
}
