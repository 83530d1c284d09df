/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm (see fix_cpm.h and doc/fix_cpm.txt).

   One LIGGGHTS time step with fix cpm (docs/model.md section 8, Table 2):
     initial_integrate  half kick with f(t) (+ implicit drag), drift,
                        walls (so that no atom leaves the box at exchange)
     -- LIGGGHTS: exchange/reneighbour, f(t+dt) from fix gravity & coupling --
     final_integrate    cell sums of the local atoms, summed with the
                        neighbouring ranks' halos (docs/parallel.md),
                        statistics & stress, second half kick with f(t+dt),
                        collision update, corrected position, walls
------------------------------------------------------------------------- */
#include "fix_cpm.h"

#include <mpi.h>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include "cpm/mapping.hpp"
#include "cpm/poly_stepper.hpp"
#include "cpm/stepper.hpp"
#include "cpm_cell_vtk.h"
#include "fix_cpm_halo.h"
#include "fix_cpm_mesh.h"
#include "fix_cpm_stepper_options.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// f_ID[1..4] the step's flow numbers, f_ID[5..8] the phases' wall seconds,
// f_ID[9..10] the viscous safeguards of the step
enum OutputIndex { MAX_EPS_S = 0, MEAN_THETA, LIMITED_CORRECTIONS, WALL_COLLISIONS, FIRST_PHASE_SECONDS,
                   VISCOUS_LIMITED_FACES = FIRST_PHASE_SECONDS + FixCPM::NUM_PHASES, VISCOUS_CAPPED_CELLS,
                   NUM_OUTPUTS };
}

FixCPM::FixCPM(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), dragCoefficient_(nullptr), fluidVelocity_(nullptr), explicitForce_(nullptr),
      maxEpsS_(0.0), meanTheta_(0.0), limitedCorrections_(0.0), wallCollisions_(0.0), stepWallCollisions_(0)
{
  std::vector<std::string> args(arg + 3, arg + narg);
  try {
    options_ = cfdcpm::parseFixCpmOptions(args);
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, e.what());
  }
  if (!atom->sphere_flag)
    error->all(FLERR, "fix cpm: requires atom_style sphere (per-particle radius and mass)");
  if (igroup != 0)
    error->all(FLERR, "fix cpm: must act on group 'all' (the CPM grid statistics take every particle)");

  time_integrate = 1;   // the fix is the integrator; see checkNoOtherIntegrator()
  vector_flag = 1;      // thermo output: f_ID[1..10], see compute_vector()
  size_vector = NUM_OUTPUTS;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;   // the safeguard totals continue across restart files
  if (!options_.meshPath.empty()) readMesh();
  resolveGridBounds();
  useCellSizeForAtomSorting();
}

FixCPM::~FixCPM() {}

int FixCPM::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | POST_RUN;
}

// With `gas coupled` the fix makes the per-atom arrays the coupling writes
// (K_i, u_f at the particle, the explicit force), as LIGGGHTS' own coupling
// fixes do: a script need not declare them. A script that declares them
// (before or after this fix, same ID and style) keeps working; with
// `restart yes` their values travel in LIGGGHTS' restart files.
void FixCPM::post_create()
{
  if (!options_.coupled) return;
  struct Array { const char *name; const char *type; int values; };
  const Array arrays[] = {{cfdcpm::kCoupledDragCoefficient, "scalar", 1},
                          {cfdcpm::kCoupledFluidVelocity, "vector", 3},
                          {cfdcpm::kCoupledExplicitForce, "vector", 3}};
  for (const Array &a : arrays) {
    if (modify->find_fix_property(a.name, "property/atom", a.type, 0, 0, style, false)) continue;
    const char *args[] = {a.name, "all", "property/atom", a.name, a.type, "yes", "no", "no", "0.", "0.", "0."};
    modify->add_fix_property_atom(8 + a.values, const_cast<char **>(args), style);
  }
}

// The safeguards' totals over the run (docs/fix_cpm.md, "Output"): how
// often the limiters acted, for a run to report next to its results.
void FixCPM::post_run()
{
  // only at the end of a run: the coupling's open-ended run calls
  // cleanup() after every coupled step and prints the totals itself
  if (update->ntimestep == update->laststep) {
    printSafeguards();
    printHaloTraffic();
  }
}

// Per step since the fix was made: the most bytes and messages one rank
// sent and the mean over ranks, against what the whole-grid reduction it
// replaced reduced on every rank (kCellSumStride doubles per grid cell).
void FixCPM::printHaloTraffic() const
{
  if (!halo_ || !halo_->parallel()) return;
  const double steps = haloSumsBefore_ + halo_->sums();
  if (steps == 0.0) return;
  double mine[2] = {(haloBytesBefore_ + halo_->bytesSent()) / steps,
                    (haloMessagesBefore_ + halo_->messagesSent()) / steps},
         most[2], total[2];
  MPI_Allreduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mine, total, 2, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  const double wholeGrid = double(cpm::kCellSumStride) * 8.0 * double(halo_->whole().numCells());
  char msg[400];
  snprintf(msg, sizeof msg,
           "fix cpm: halo exchange over %.0f steps: per step at most %.0f bytes and %.1f messages sent by one of %d "
           "ranks (mean %.0f bytes); a whole-grid reduction would reduce %.0f bytes on every rank\n",
           steps, most[0], most[1], comm->nprocs, total[0] / comm->nprocs, wholeGrid);
  if (screen) fputs(msg, screen);
  if (logfile) fputs(msg, logfile);
}

// The step's counts (updateGlobalOutput's) into the run's totals.
void FixCPM::addStepToSafeguards()
{
  safeguards_.steps += 1;
  safeguards_.particleSteps += double(atom->natoms);
  safeguards_.limitedCorrections += limitedCorrections_;
  safeguards_.limitedFaces += viscousLimitedFaces_;
  safeguards_.cappedCells += viscousCappedCells_;
}

void FixCPM::printSafeguards() const
{
  if (comm->me != 0 || safeguards_.steps == 0) return;
  const double particleSteps = safeguards_.particleSteps > 0 ? safeguards_.particleSteps : 1.0;
  double interiorFaces = 0.0;   // the stick limit acts on interior faces, 3 components each (not on a mesh)
  if (halo_) {
    const cpm::Grid &g = halo_->whole();
    for (int a = 0; a < 3; ++a) interiorFaces += 3.0 * double(g.cells(a) - 1) * double(g.numCells() / g.cells(a));
  }
  const double faceSteps = double(safeguards_.steps) * std::max(interiorFaces, 1.0);
  char msg[512];
  snprintf(msg, sizeof msg,
           "fix cpm: safeguards over %ld steps: pressure corrections limited (eq. 27) in %.3g%% of particle-steps; "
           "viscous face exchanges cut by the stick limit in %.3g%% of face-component-steps; "
           "viscous cap (viscous_cap) acted on %.0f cell-steps\n",
           safeguards_.steps, 100.0 * safeguards_.limitedCorrections / particleSteps,
           100.0 * safeguards_.limitedFaces / faceSteps, safeguards_.cappedCells);
  if (screen) fputs(msg, screen);
  if (logfile) fputs(msg, logfile);
}

// The one state fix cpm keeps between steps: the safeguard totals
// (docs/fix_cpm.md, "Restart"). The cell fields are recomputed from the
// particles in setup(), so they need no restart data.
void FixCPM::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[] = {double(safeguards_.steps), safeguards_.particleSteps, safeguards_.limitedCorrections,
                         safeguards_.limitedFaces, safeguards_.cappedCells};
  const int size = int(sizeof list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof list, 1, fp);
}

void FixCPM::restart(char *buf)
{
  const double *list = reinterpret_cast<const double *>(buf);
  safeguards_.steps = long(list[0]);
  safeguards_.particleSteps = list[1];
  safeguards_.limitedCorrections = list[2];
  safeguards_.limitedFaces = list[3];
  safeguards_.cappedCells = list[4];
}

void FixCPM::resolveGridBounds()
{
  if (mesh_) {   // the mesh's bounding box
    mesh_->boundingBox(gridLo_, gridHi_);
    return;
  }
  for (int d = 0; d < 3; ++d) {
    gridLo_[d] = options_.boundsFromBox ? domain->boxlo[d] : options_.bounds[2 * d];
    gridHi_[d] = options_.boundsFromBox ? domain->boxhi[d] : options_.bounds[2 * d + 1];
  }
}

// Without a pair style the neighbour cutoff is 0, and LIGGGHTS' atom sorting
// (bin size = half the cutoff) stops with "bin size = 0.0". Sorting by CPM
// cell keeps the particles of a cell close in memory, which the cell loops
// like. An `atom_modify sort` after the fix overrides this.
void FixCPM::useCellSizeForAtomSorting()
{
  if (atom->sortfreq <= 0) return;   // sorting switched off by the user
  const double minCell = smallestCellSize();
  char freq[32], bin[32];   // %.17g: std::to_string's %f would print a sub-micron cell as 0
  snprintf(freq, sizeof freq, "%d", atom->sortfreq);
  snprintf(bin, sizeof bin, "%.17g", minCell);
  char *sortArgs[] = {const_cast<char *>("sort"), freq, bin};
  atom->modify_params(3, sortArgs);
}

void FixCPM::init()
{
  resolveGridBounds();   // the box may have changed since the fix was defined
  if (mesh_)
    checkMeshRun();
  else
    checkGridCoversBox();
  checkTimeStepPositive();
  checkNoOtherIntegrator();
  checkNoContactModels();
  checkParticleSizes();
  checkCellFileFolder();
  countAtomsBeforeSetup();
  if (options_.coupled) checkCouplingProperties();
  // section 7c: one linear system over the whole grid; the rank windows
  // (docs/parallel.md) have no global solve
  if (options_.packing == "implicit" && comm->nprocs > 1)
    error->all(FLERR, ("fix cpm: packing implicit solves one linear system over the whole grid and runs on 1 rank "
                       "only (this run has " + std::to_string(comm->nprocs) + "); use packing explicit in parallel").c_str());
  buildStepper();
}

void FixCPM::reset_dt()
{
  buildStepper();
}

// The stepper holds dt and the particle size/density the stress models
// need, so it is rebuilt whenever those may have changed (each run), on
// this rank's window of the grid (docs/parallel.md).
void FixCPM::buildStepper()
{
  double local[3] = {0.0, 0.0, 0.0};   // sum of diameters, sum of densities, count
  for (int i = 0; i < atom->nlocal; ++i) {
    const double r = atom->radius[i];
    local[0] += 2.0 * r;
    local[1] += atom->rmass[i] / cpm::sphereVolume(r);
    local[2] += 1.0;
  }
  double global[3];
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_SUM, world);
  meanDiameter_ = global[2] > 0 ? global[0] / global[2] : 0.0;
  meanDensity_ = global[2] > 0 ? global[1] / global[2] : 0.0;
  if (mesh_) return buildMeshStepper();
  try {
    const cpm::Grid whole({gridLo_[0], gridLo_[1], gridLo_[2]}, {gridHi_[0], gridHi_[1], gridHi_[2]}, options_.cells);
    if (halo_) {
      haloSumsBefore_ += halo_->sums();
      haloBytesBefore_ += halo_->bytesSent();
      haloMessagesBefore_ += halo_->messagesSent();
    }
    halo_.reset();
    halo_ = std::make_unique<cfdcpm::FixCpmHalo>(world, whole);
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, (std::string("fix cpm: ") + e.what()).c_str());
  }
  buildStepperOnWindow(1);
}

// This rank's window: the cells its atoms' home cells can be in (`margin`
// layers past its sub-domain's) and the stencil reach around them. A wall
// of the grid is a wall of the window only where the window reaches it.
void FixCPM::buildStepperOnWindow(int margin)
{
  // every rank must learn of a failure (a partition that does not hold, no
  // memory for the window) before the next collective, or the others hang
  std::string failure;
  stepper_.reset();   // the old window's memory first
  try {
    halo_->plan(subDomain(), margin);
    cfdcpm::ParticleProperties particles;
    if (meanDiameter_ > 0.0) {
      particles.meanDiameter = meanDiameter_;
      particles.meanDensity = meanDensity_;
    }
    cpm::StepperOptions stepperOptions = cfdcpm::toStepperOptions(options_, update->dt, particles);
    const cpm::CellBox &window = halo_->window();
    for (int a = 0; a < 3; ++a) {
      if (window.lo[a] > 0) stepperOptions.walls[2 * a].enabled = false;
      if (window.hi[a] < halo_->whole().cells(a)) stepperOptions.walls[2 * a + 1].enabled = false;
    }
    stepper_ = std::make_unique<cpm::Stepper>(halo_->whole().window(window), stepperOptions, atom->nmax);
    stepper_->setCountedCells(halo_->ownedInWindow());
  } catch (const std::exception &e) {
    failure = std::string("fix cpm: ") + e.what();
  }
  stopIfAnyRankFailed(failure);
}

cpm::SubDomain FixCPM::subDomain() const
{
  cpm::SubDomain sub;
  for (int a = 0; a < 3; ++a) {
    sub.lo[a] = domain->sublo[a];
    sub.hi[a] = domain->subhi[a];
    sub.lowEnd[a] = comm->myloc[a] == 0;
    sub.highEnd[a] = comm->myloc[a] == comm->procgrid[a] - 1;
  }
  return sub;
}

// Atoms leave their sub-domain between LIGGGHTS' exchanges (by up to the
// skin, or more with a neighbour delay): the window follows when one is
// further out than the margin, or when a sub-domain moved.
void FixCPM::followParticlesWithWindow()
{
  const int before = halo_->margin();
  const int margin = halo_->marginNeeded(subDomain(), atom->nlocal ? atom->x[0] : nullptr, atom->nlocal);
  if (margin == 0) return;
  buildStepperOnWindow(margin);
  if (margin > before && comm->me == 0) {
    char msg[200];
    snprintf(msg, sizeof msg,
             "fix cpm: step " BIGINT_FORMAT ": an atom is %d cell layer(s) outside its sub-domain; the halo follows\n",
             update->ntimestep, margin);
    if (screen) fputs(msg, screen);
    if (logfile) fputs(msg, logfile);
  }
}

// The cell fields of the initial positions, so that thermo output and the
// cell files are meaningful from step 0 on; nothing moves here.
void FixCPM::setup(int)
{
  checkNoAtomsLostAtSetup();
  if (mesh_) return setupOnMesh();
  checkParticlesInsideGrid();
  followParticlesWithWindow();
  stepper_->accumulate(particleArrays());
  sumCellStatisticsOverRanks();
  stepper_->finalise();
  updateGlobalOutput(0, 0, 0, 0);
  checkInitialPacking();
  firstStepOfRun_ = true;
  printMemory();
  printMemoryPerRank();
}

cpm::ParticleArrays FixCPM::particleArrays() const
{
  // LIGGGHTS' per-atom arrays are contiguous n x 3 blocks (memory->create),
  // viewed in place; nlocal == 0 may leave x[0] unallocated, hence the guard.
  const std::size_t n = atom->nlocal;
  cpm::ParticleArrays p;
  p.position = {n ? atom->x[0] : nullptr, n};
  p.velocity = {n ? atom->v[0] : nullptr, n};
  p.radius = {atom->radius, n};
  p.mass = {atom->rmass, n};
  return p;
}

// F_nd = LIGGGHTS' f (fix gravity and every other force fix) plus, coupled,
// the explicit coupling force; K_i and u_f|_i from the coupling's arrays.
cpm::ParticleForcing FixCPM::particleForcing()
{
  const std::size_t n = atom->nlocal;
  cpm::ParticleForcing forcing;
  if (!options_.coupled) {
    forcing.nonDragForce = {n ? atom->f[0] : nullptr, n};
    return forcing;
  }
  // read in place: the half kick adds the two (no copy of f + f_explicit)
  forcing.nonDragForce = {n ? atom->f[0] : nullptr, n};
  forcing.explicitForce = {n ? explicitForce_->array_atom[0] : nullptr, n};
  forcing.dragCoefficient = {dragCoefficient_->vector_atom, n};
  forcing.fluidVelocity = {n ? fluidVelocity_->array_atom[0] : nullptr, n};
  return forcing;
}

const char *FixCPM::phaseName(int phase)
{
  static const char *names[NUM_PHASES] = {"kick drift and walls", "cell sums", "cell fields",
                                          "kick collision update and walls"};
  return phase >= 0 && phase < NUM_PHASES ? names[phase] : "?";
}

FixCPM::Clock::time_point FixCPM::lap(int phase, Clock::time_point since)
{
  const Clock::time_point now = Clock::now();
  phaseSeconds_[phase] += std::chrono::duration<double>(now - since).count();
  return now;
}

void FixCPM::initial_integrate(int)
{
  const auto t = Clock::now();
  // Table 2 steps 1-2, then section 9 at once: an atom drifted past a wall
  // would be lost at the next exchange.
  stepWallCollisions_ = mesh_ ? mesh_->stepper().beginStep(particleArrays(), particleForcing(), true)
                              : stepper_->beginStep(particleArrays(), particleForcing(), true);
  lap(KICK_DRIFT_WALLS, t);
}

// Stepper::endStep's parts one by one, to time them.
void FixCPM::final_integrate()
{
  auto t = Clock::now();
  if (firstStepOfRun_) {   // the forces of every fix are in f from now on
    checkStepMovesLessThanACell();
    firstStepOfRun_ = false;
  }
  if (mesh_) return finalIntegrateOnMesh();
  followParticlesWithWindow();
  const cpm::ParticleArrays p = particleArrays();
  // Table 2 step 5 gives u': before the statistics with statistics_velocity
  // full, after them with half (the default; docs/cpm-core.md choice 12).
  stepper_->kickBeforeStatistics(p, particleForcing());
  stepper_->accumulate(p);          // section 4/5 (a): sums of the local atoms
  sumCellStatisticsOverRanks();     // cells cut by a processor boundary
  t = lap(CELL_SUMS, t);
  stepper_->finalise();             // sections 5 (b), 6, 7 cell fields
  stopIfCellSumsNotFinite();        // before any particle is updated from them
  t = lap(CELL_FIELDS, t);
  stepper_->kickAfterStatistics(p, particleForcing());
  const cpm::StepReport report = stepper_->applyCollisions(p, true);     // sections 7 and 9
  lap(COLLISIONS_WALLS, t);
  updateGlobalOutput(report.limitedCorrections, report.wallCollisions + stepWallCollisions_,
                     stepper_->viscousLimitedFaces(), stepper_->viscousCappedCells());
  addStepToSafeguards();
  writeCellFieldsIfDue();
}

// Halo exchange (docs/parallel.md): the partial sums of the cells shared
// with a neighbouring rank go to their owner and the totals come back.
void FixCPM::sumCellStatisticsOverRanks()
{
  halo_->sum(stepper_->cellSums());
}

// Every rank decides together: the first non-finite cell by global index.
void FixCPM::stopIfCellSumsNotFinite()
{
  const cpm::CellFields &cells = mesh_ ? mesh_->stepper().cells() : stepper_->cells();
  long long count = static_cast<long long>(cells.nonFiniteCells), first = LLONG_MAX;
  if (halo_ && halo_->parallel()) {
    const cpm::Grid &window = stepper_->grid();
    const cpm::CellBox &box = halo_->window();
    const cpm::CellBox owned = halo_->ownedInWindow();
    count = 0;
    const double *sums = stepper_->cellSums();
    for (std::size_t c = 0; c < window.numCells() && cells.nonFiniteCells > 0; ++c) {
      const auto ijk = window.ijk(c);
      if (!owned.contains(ijk[0], ijk[1], ijk[2])) continue;
      double total = 0.0;
      for (int k = 0; k < cpm::kCellSumStride; ++k) total += sums[c * cpm::kCellSumStride + k];
      if (std::isfinite(total)) continue;
      ++count;
      const long long global = static_cast<long long>(
          halo_->whole().index(ijk[0] + box.lo[0], ijk[1] + box.lo[1], ijk[2] + box.lo[2]));
      first = std::min(first, global);
    }
    long long firstAll = LLONG_MAX, countAll = 0;
    MPI_Allreduce(&first, &firstAll, 1, MPI_LONG_LONG, MPI_MIN, world);
    if (firstAll == LLONG_MAX) return;
    MPI_Allreduce(&count, &countAll, 1, MPI_LONG_LONG, MPI_SUM, world);
    first = firstAll;
    count = countAll;
  } else {
    if (count == 0) return;
    first = static_cast<long long>(cells.firstNonFiniteCell);
  }
  char msg[256];
  snprintf(msg, sizeof msg,
           "fix cpm: non-finite cell statistics in %lld cell(s), the first is cell %lld, at step " BIGINT_FORMAT
           " (a particle position or velocity is NaN/Inf: check the forces and the time step)",
           count, first, update->ntimestep);
  error->all(FLERR, msg);
}

// Over the owned cells of every rank (each cell counted once).
void FixCPM::updateGlobalOutput(long limited, long walls, std::size_t limitedFaces, std::size_t cappedCells)
{
  double maxEps = 0.0, massTheta = 0.0, mass = 0.0;
  if (mesh_) {
    mesh_->cellTotals(maxEps, massTheta, mass);
  } else {
    const cpm::CellFields &cells = stepper_->cells();
    const cpm::Grid &window = stepper_->grid();
    const cpm::CellBox owned = halo_->ownedInWindow();
    for (int k = owned.lo[2]; k < owned.hi[2]; ++k)
      for (int j = owned.lo[1]; j < owned.hi[1]; ++j)
        for (int i = owned.lo[0]; i < owned.hi[0]; ++i) {
          const std::size_t c = window.index(i, j, k);
          maxEps = std::max(maxEps, cells.epsS[c]);
          massTheta += cells.mass[c] * cells.theta[c];
          mass += cells.mass[c];
        }
  }
  double local[7] = {double(limited), double(walls), massTheta, mass, double(limitedFaces), double(cappedCells),
                     double(atom->nlocal)};
  double global[7];
  MPI_Allreduce(local, global, 7, MPI_DOUBLE, MPI_SUM, world);
  reportLostAtoms(bigint(global[6]));
  const double speed = mesh_ ? mesh_->stepper().largestDriftSpeed() : stepper_->largestDriftSpeed();
  double most[2] = {maxEps, speed * update->dt};   // the longest step of an atom [m]
  if (halo_ && halo_->parallel()) MPI_Allreduce(MPI_IN_PLACE, most, 2, MPI_DOUBLE, MPI_MAX, world);
  maxEpsS_ = most[0];
  reportStepsLongerThanACell(most[1]);
  meanTheta_ = global[3] > 0.0 ? global[2] / global[3] : 0.0;
  limitedCorrections_ = global[0];
  wallCollisions_ = global[1];
  viscousLimitedFaces_ = global[4];
  viscousCappedCells_ = global[5];
}

// f_ID[1] max cell eps_s, [2] mass-weighted mean cell Theta [m^2/s^2],
// [3] limited pressure corrections and [4] wall collisions in the last step;
// [5..8] wall seconds on this rank since the fix was made in the first half
// kick, drift and walls; cell sums; cell fields; the second half kick,
// collision update and walls (phaseSeconds()); [9] viscous face exchanges
// cut by the stick limit and [10] cells capped by viscous_cap in the last step.
double FixCPM::compute_vector(int n)
{
  switch (n) {
    case MAX_EPS_S: return maxEpsS_;
    case MEAN_THETA: return meanTheta_;
    case LIMITED_CORRECTIONS: return limitedCorrections_;
    case WALL_COLLISIONS: return wallCollisions_;
    case VISCOUS_LIMITED_FACES: return viscousLimitedFaces_;
    case VISCOUS_CAPPED_CELLS: return viscousCappedCells_;
    default:
      if (n >= FIRST_PHASE_SECONDS && n < NUM_OUTPUTS) return phaseSeconds_[n - FIRST_PHASE_SECONDS];
      return 0.0;
  }
}

void FixCPM::writeCellFieldsIfDue()
{
  if (options_.vtkEvery <= 0 || update->ntimestep % options_.vtkEvery != 0) return;
  // each rank holds its window: the owned cells go to rank 0 (output steps only)
  cpm::CellFields gathered;
  if (halo_->parallel()) halo_->gatherOnRoot(stepper_->cells(), gathered);
  if (comm->me != 0) return;
  char name[32];
  snprintf(name, sizeof name, "_" BIGINT_FORMAT ".vtk", update->ntimestep);
  const std::string path = options_.vtkPrefix + name;
  try {
    cfdcpm::writeCellFieldsVtk(path, halo_->whole(), halo_->parallel() ? gathered : stepper_->cells(),
                               update->ntimestep);
  } catch (const std::runtime_error &e) {
    error->one(FLERR, (std::string("fix cpm: ") + e.what()).c_str());
  }
}

// Bytes this rank's fix holds: the stepper's per-particle buffers (32 per
// particle), per-cell fields (about 700 per cell of this rank's window) and
// the halo buffers; the coupling's arrays are read in place. LIGGGHTS adds
// it to the "Memory usage per processor" line; setup() prints the split.
double FixCPM::memory_usage()
{
  if (mesh_) return mesh_->bytes();
  if (!stepper_) return 0.0;
  return double(stepper_->particleBufferBytes()) + double(stepper_->cellBufferBytes()) +
         double(halo_->exchange().bufferBytes());
}

void FixCPM::printMemory()
{
  if (comm->me != 0 || !stepper_) return;
  const double particles = double(std::max(atom->nlocal, 1));
  const double perParticle = double(stepper_->particleBufferBytes()) / particles;
  const double perCell = double(stepper_->cellBufferBytes()) / double(stepper_->grid().numCells());
  char msg[256];
  snprintf(msg, sizeof msg,
           "fix cpm: memory %.1f MiB on rank 0 (%.0f bytes per local particle, %.0f per window cell, %zu of the "
           "grid's %zu cells in its window)\n",
           memory_usage() / 1048576.0, perParticle, perCell, stepper_->grid().numCells(), halo_->whole().numCells());
  if (screen) fputs(msg, screen);
  if (logfile) fputs(msg, logfile);
}

// The spread over ranks of memory_usage() and of the windows (setup only).
void FixCPM::printMemoryPerRank()
{
  if (!halo_ || !halo_->parallel()) return;
  const double mine[2] = {memory_usage(), double(stepper_->grid().numCells())};
  double most[2], least[2];
  MPI_Allreduce(mine, most, 2, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(mine, least, 2, MPI_DOUBLE, MPI_MIN, world);
  if (comm->me != 0) return;
  char msg[256];
  snprintf(msg, sizeof msg,
           "fix cpm: memory per rank %.1f to %.1f MiB, windows of %.0f to %.0f of the grid's %zu cells (%d ranks)\n",
           least[0] / 1048576.0, most[0] / 1048576.0, least[1], most[1], halo_->whole().numCells(), comm->nprocs);
  if (screen) fputs(msg, screen);
  if (logfile) fputs(msg, logfile);
}

void FixCPM::checkCouplingProperties()
{
  struct Needed { const char *name; const char *type; FixPropertyAtom **target; };
  const Needed needed[] = {{cfdcpm::kCoupledDragCoefficient, "scalar", &dragCoefficient_},
                           {cfdcpm::kCoupledFluidVelocity, "vector", &fluidVelocity_},
                           {cfdcpm::kCoupledExplicitForce, "vector", &explicitForce_}};
  for (const Needed &n : needed) {
    Fix *found = modify->find_fix_property(n.name, "property/atom", n.type, 0, 0, style, false);
    if (!found) {
      std::string msg = std::string("fix cpm: 'gas coupled' needs the per-atom ") + n.type + " '" + n.name +
                        "' (fix property/atom), which the fix makes itself; another fix of that ID but of "
                        "another kind replaced it (use 'gas none' for a run without gas)";
      error->all(FLERR, msg.c_str());
    }
    *n.target = static_cast<FixPropertyAtom *>(found);
  }
}
