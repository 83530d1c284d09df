/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm's steps on any OpenFOAM mesh (keyword `mesh`; see
   fix_cpm.h, fix_cpm_mesh.h and doc/fix_cpm.txt). The grid's parts of
   fix_cpm.cpp, on the mesh: one rank, no gas coupling or cell files yet.
------------------------------------------------------------------------- */
#include <mpi.h>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_cpm.h"
#include "fix_cpm_mesh.h"
#include "update.h"

#include "cpm/poly_stepper.hpp"

using namespace LAMMPS_NS;

// At the fix's definition: the mesh is read once (its cell size keys the
// atom sort, as the grid's does).
void FixCPM::readMesh()
{
  try {
    mesh_.reset(new cfdcpm::FixCpmMesh(options_));
  } catch (const std::exception &e) {
    error->all(FLERR, (std::string("fix cpm: keyword 'mesh': ") + e.what()).c_str());
  }
  meshCellSize_ = mesh_->smallestCellSize();
}

long FixCPM::meshCells() const { return mesh_ ? long(mesh_->numCells()) : -1; }
double FixCPM::meshVolume() const { return mesh_ ? mesh_->volume() : -1.0; }

// What the general path does not have yet, and the walls the mesh needs.
void FixCPM::checkMeshRun()
{
  if (comm->nprocs > 1)
    error->all(FLERR, ("fix cpm: keyword 'mesh' runs on 1 rank so far (this run has " + std::to_string(comm->nprocs) +
                       "): a rank's part of a general mesh has no halo yet (issue 29); use 'cells nx ny nz' in parallel")
                          .c_str());
  if (options_.vtkEvery > 0)
    error->all(FLERR, "fix cpm: keyword 'vtk' writes the uniform grid's cells; with 'mesh' there are no cell files "
                      "yet: remove 'vtk'");
  const std::string off = mesh_->boundaryOffSurfaces();
  if (!off.empty()) error->all(FLERR, ("fix cpm: keyword 'mesh': " + off).c_str());
}

void FixCPM::buildMeshStepper()
{
  try {
    mesh_->build(options_, update->dt, meanDiameter_, meanDensity_);
  } catch (const std::exception &e) {
    error->all(FLERR, (std::string("fix cpm: ") + e.what()).c_str());
  }
}

// An atom in no cell of the mesh: at the start (a script that puts atoms
// where the mesh is not), or during the run (a wall the mesh has but no
// 'surface' gives, or a step longer than the walls catch).
void FixCPM::stopIfAtomsOutsideMesh(const char *when)
{
  const cpm::PolyStepper &stepper = mesh_->stepper();
  if (stepper.particlesOutside() == 0) return;
  const std::size_t i = stepper.firstOutside();
  char msg[600];
  snprintf(msg, sizeof msg,
           "fix cpm: %zu atom(s) %s are in no cell of the mesh '%s', e.g. atom " TAGINT_FORMAT " at (%g, %g, %g): "
           "beyond its boundary faces (a curved wall's mesh is a polygon of faces inside it), in a box that spans "
           "[%g, %g] x [%g, %g] x [%g, %g]",
           stepper.particlesOutside(), when, options_.meshPath.c_str(), atom->tag[i], atom->x[i][0], atom->x[i][1],
           atom->x[i][2], gridLo_[0], gridHi_[0], gridLo_[1], gridHi_[1], gridLo_[2], gridHi_[2]);
  error->one(FLERR, msg);
}

void FixCPM::setupOnMesh()
{
  cpm::PolyStepper &stepper = mesh_->stepper();
  stepper.accumulate(particleArrays());
  stopIfAtomsOutsideMesh("at the start of the run");
  stepper.finalise();
  updateGlobalOutput(0, 0, 0, 0);
  checkInitialPacking();
  firstStepOfRun_ = true;
  if (comm->me == 0) {
    char msg[512];
    snprintf(msg, sizeof msg, "fix cpm: mesh %s: %zu cells, smallest cell %g m, memory %.1f MiB\n",
             options_.meshPath.c_str(), mesh_->numCells(), meshCellSize_, memory_usage() / 1048576.0);
    if (screen) fputs(msg, screen);
    if (logfile) fputs(msg, logfile);
  }
}

// final_integrate's phases on the mesh (the grid's, less the halo).
void FixCPM::finalIntegrateOnMesh()
{
  auto t = Clock::now();
  cpm::PolyStepper &stepper = mesh_->stepper();
  const cpm::ParticleArrays p = particleArrays();
  stepper.kickBeforeStatistics(p, particleForcing());
  stepper.accumulate(p);
  stopIfAtomsOutsideMesh("during the run");
  t = lap(CELL_SUMS, t);
  stepper.finalise();
  stopIfCellSumsNotFinite();
  t = lap(CELL_FIELDS, t);
  stepper.kickAfterStatistics(p, particleForcing());
  const cpm::StepReport report = stepper.endStep(p);
  lap(COLLISIONS_WALLS, t);
  updateGlobalOutput(report.limitedCorrections, report.wallCollisions + stepWallCollisions_, 0,
                     report.viscousCappedCells);
  addStepToSafeguards();   // no stick limit on a mesh: its face count is 0
}
