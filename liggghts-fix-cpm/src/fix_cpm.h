/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm -- Continuum Particle Model particle dynamics.

   Replaces pair_style gran + fix nve/sphere: the fix integrates the
   particles itself, with collisions from the divergence of a per-cell
   continuum particle stress (docs/model.md sections 4-9). A thin
   adaptor: all physics lives in cpm-core (cpm::Stepper); this class hands
   it LIGGGHTS' atom arrays in place, sums the cell statistics with the
   neighbouring MPI ranks (FixCpmHalo, docs/parallel.md), and does the
   output. Documentation: doc/fix_cpm.txt.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS

FixStyle(cpm,FixCPM)

#else

#ifndef LMP_FIX_CPM_H
#define LMP_FIX_CPM_H

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "fix_cpm_options.h"

namespace cpm { class Stepper; struct ParticleArrays; struct ParticleForcing; struct SubDomain; }
namespace cfdcpm { class FixCpmHalo; class FixCpmMesh; }

namespace LAMMPS_NS {

class FixCPM : public Fix {
 public:
  FixCPM(class LAMMPS *, int, char **);
  ~FixCPM();
  int setmask();
  void post_create();
  void init();
  void setup(int);
  void initial_integrate(int);
  void final_integrate();
  void post_run();
  void reset_dt();
  void write_restart(FILE *);
  void restart(char *);
  double compute_vector(int);
  double memory_usage();

  const cfdcpm::FixCpmOptions &options() const { return options_; }
  // The safeguards' totals since the fix was made (screen and log, rank 0).
  void printSafeguards() const;
  // The halo exchange's traffic and each rank's memory (docs/parallel.md):
  // collective, rank 0 prints; nothing on one rank.
  void printHaloTraffic() const;
  // Grid bounds in use (the box, or the 'bounds' keyword), for the CFD
  // coupling's check that the CPM grid is the CFD mesh.
  const double *gridLo() const { return gridLo_; }
  // keyword 'mesh': the number of the mesh's cells (-1 on the uniform grid),
  // for the CFD coupling's check that fix cpm's mesh is the CFD mesh
  long meshCells() const;
  double meshVolume() const;   // the mesh's total cell volume [m^3] (-1 on the uniform grid)
  const double *gridHi() const { return gridHi_; }
  // The smallest cell extent of the grid [m] (the checks' and the sort bin's length)
  double smallestCellSize() const
  {
    if (meshCellSize_ > 0.0) return meshCellSize_;   // keyword 'mesh'
    double h = 1e300;
    for (int d = 0; d < 3; ++d) h = std::min(h, (gridHi_[d] - gridLo_[d]) / options_.cells[d]);
    return h;
  }

  // Wall seconds spent in each phase of the fix since it was created, for
  // the coupling's log and bench/speed.sh (docs/fix_cpm.md, "Timing").
  enum Phase { KICK_DRIFT_WALLS = 0, CELL_SUMS, CELL_FIELDS, COLLISIONS_WALLS, NUM_PHASES };
  static const char *phaseName(int phase);
  const std::array<double, NUM_PHASES> &phaseSeconds() const { return phaseSeconds_; }

 private:
  cfdcpm::FixCpmOptions options_;
  double gridLo_[3], gridHi_[3];   // grid bounds actually used
  std::unique_ptr<cpm::Stepper> stepper_;   // on this rank's window of the grid
  std::unique_ptr<cfdcpm::FixCpmHalo> halo_;
  // keyword 'mesh' (docs/fix_cpm.md "Any mesh"): the OpenFOAM mesh and its
  // PolyStepper in place of the grid, its halo and its Stepper (1 rank)
  std::unique_ptr<cfdcpm::FixCpmMesh> mesh_;
  double meshCellSize_ = 0.0;
  // the traffic of the halos before the current one (each init(), e.g. in
  // write_restart, makes a new one), for printHaloTraffic()
  double haloSumsBefore_ = 0.0, haloBytesBefore_ = 0.0, haloMessagesBefore_ = 0.0;
  double meanDiameter_ = 0.0, meanDensity_ = 0.0;   // the stress models' particle size and density (all atoms)

  // coupled mode: the per-atom arrays the CFD coupling writes
  class FixPropertyAtom *dragCoefficient_, *fluidVelocity_, *explicitForce_;

  // global output vector (thermo), see compute_vector()
  double maxEpsS_, meanTheta_;
  double limitedCorrections_, wallCollisions_;
  long stepWallCollisions_;            // wall collisions found in initial_integrate
  double viscousLimitedFaces_ = 0.0, viscousCappedCells_ = 0.0;
  struct SafeguardTotals {               // over the run, for post_run()'s summary
    long steps = 0;
    double particleSteps = 0.0, limitedCorrections = 0.0, limitedFaces = 0.0, cappedCells = 0.0;
  } safeguards_;
  void addStepToSafeguards();

  bigint atomsPresent_ = 0, lostAtoms_ = 0;   // reportLostAtoms()
  bool firstStepOfRun_ = false;                // checkStepMovesLessThanACell()
  using Clock = std::chrono::steady_clock;
  std::array<double, NUM_PHASES> phaseSeconds_{};
  // adds the time since `since` to phase and returns now
  Clock::time_point lap(int phase, Clock::time_point since);

  void resolveGridBounds();
  void useCellSizeForAtomSorting();
  void checkGridCoversBox();
  void checkNoOtherIntegrator();
  void checkParticleSizes();
  void checkNoContactModels();
  void checkCellFileFolder();
  void countAtomsBeforeSetup();
  void checkNoAtomsLostAtSetup();
  void checkStepMovesLessThanACell();
  void checkTimeStepPositive();
  void checkInitialPacking();
  void reportLostAtoms(bigint present);
  void reportStepsLongerThanACell(double longestStep);
  bigint stepsLongerThanACell_ = 0;   // steps in which an atom moved more than the smallest cell
  void stopIfAnyRankFailed(const std::string &failure);
  void checkCouplingProperties();
  void checkParticlesInsideGrid();
  // keyword 'mesh' (fix_cpm_mesh.cpp): what the grid's parts do, on the mesh
  void readMesh();
  void checkMeshRun();
  void buildMeshStepper();
  void setupOnMesh();
  void finalIntegrateOnMesh();
  void stopIfAtomsOutsideMesh(const char *when);
  void buildStepper();
  void buildStepperOnWindow(int margin);
  cpm::SubDomain subDomain() const;
  void followParticlesWithWindow();

  cpm::ParticleArrays particleArrays() const;
  cpm::ParticleForcing particleForcing();
  void sumCellStatisticsOverRanks();
  void stopIfCellSumsNotFinite();
  void updateGlobalOutput(long limited, long walls, std::size_t limitedFaces, std::size_t cappedCells);
  void writeCellFieldsIfDue();
  void printMemory();
  void printMemoryPerRank();
};

}

#endif
#endif
