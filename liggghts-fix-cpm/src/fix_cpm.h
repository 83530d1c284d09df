/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm -- Continuum Particle Model particle dynamics.

   Replaces pair_style gran + fix nve/sphere: the fix integrates the
   particles itself, with collisions from the divergence of a per-cell
   continuum particle stress (cpm-model-spec.md sections 4-9). A thin
   adaptor: all physics lives in cpm-core. Documentation: doc/fix_cpm.txt.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS

FixStyle(cpm,FixCPM)

#else

#ifndef LMP_FIX_CPM_H
#define LMP_FIX_CPM_H

#include "fix.h"
#include "fix_cpm_options.h"

namespace LAMMPS_NS {

class FixCPM : public Fix {
 public:
  FixCPM(class LAMMPS *, int, char **);
  ~FixCPM();
  int setmask();
  void init();
  void setup(int);
  void initial_integrate(int);
  void final_integrate();

  const cfdcpm::FixCpmOptions &options() const { return options_; }

 private:
  cfdcpm::FixCpmOptions options_;
  double gridLo_[3], gridHi_[3];   // grid bounds actually used

  void resolveGridBounds();
  void useCellSizeForAtomSorting();
  void checkGridCoversBox();
  void checkNoOtherIntegrator();
  void checkParticlesFitCells();
  void checkCouplingProperties();
};

}

#endif
#endif
