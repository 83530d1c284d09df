/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm's part of the grid on one MPI rank (docs/parallel.md).

   Each rank owns the cells whose centres lie in its LIGGGHTS sub-domain
   and works on a window around them: the cells its particles' home cells
   can be in (the sub-domain's cells grown by a margin) plus
   cpm::kStepperReach layers. After the particles' cell sums, sum() adds
   the halo copies into their owners and sends the totals back: messages to
   the neighbouring ranks only, nothing of the whole grid. No LIGGGHTS
   headers: the fix hands in its sub-domain and atom positions.
------------------------------------------------------------------------- */
#ifndef CFDCPM_FIX_CPM_HALO_H
#define CFDCPM_FIX_CPM_HALO_H

#include <mpi.h>

#include <array>
#include <cstddef>
#include <vector>

#include "cpm/cell_statistics.hpp"
#include "cpm/grid.hpp"
#include "cpm/halo.hpp"
#include "cpm/mpi/halo_exchange.hpp"

namespace cfdcpm {

class FixCpmHalo {
 public:
  FixCpmHalo(MPI_Comm comm, const cpm::Grid &whole);   // collective (duplicates comm)
  ~FixCpmHalo();
  FixCpmHalo(const FixCpmHalo &) = delete;
  FixCpmHalo &operator=(const FixCpmHalo &) = delete;

  // (Re)plans the window for the sub-domain with `margin` layers for
  // particles outside it. Collective.
  void plan(const cpm::SubDomain &sub, int margin);

  // The margin to re-plan with for the atoms at `positions` (n x 3), or 0
  // when the plan holds (cpm::MarginPolicy over all ranks). Collective (one
  // reduction of two integers).
  int marginNeeded(const cpm::SubDomain &sub, const double *positions, std::size_t n);

  const cpm::Grid &whole() const { return whole_; }
  const cpm::CellBox &window() const { return window_; }   // global cell indices
  const cpm::CellBox &owned() const { return owned_; }
  cpm::CellBox ownedInWindow() const;   // owned cells in window indices
  int margin() const { return margin_; }
  bool parallel() const { return nprocs_ > 1; }

  // Whole cell sums (cpm::kCellSumStride per window cell) in every window
  // cell from each rank's partial sums. Collective.
  void sum(double *cellSums);

  // The owned cells' fields of every rank into whole-grid fields on rank 0
  // (for the cell-field files; the other ranks' `out` is untouched).
  // Collective; not part of a time step.
  void gatherOnRoot(const cpm::CellFields &window, cpm::CellFields &out) const;

  const cpm::mpi::HaloExchange &exchange() const { return exchange_; }

  // Traffic of sum() since construction (over re-plans): calls, and the
  // bytes and messages this rank sent.
  double sums() const { return sums_; }
  double bytesSent() const { return bytesBefore_ + exchange_.bytesSent(); }
  double messagesSent() const { return messagesBefore_ + exchange_.messagesSent(); }

 private:
  MPI_Comm comm_;
  int me_ = 0, nprocs_ = 1;
  cpm::Grid whole_;
  int margin_ = 0;
  cpm::MarginPolicy policy_;
  cpm::CellBox owned_, subDomainCells_, window_;
  std::vector<cpm::CellBox> allOwned_;   // every rank's, for gatherOnRoot
  cpm::mpi::HaloExchange exchange_;
  double sums_ = 0.0, bytesBefore_ = 0.0, messagesBefore_ = 0.0;
};

}  // namespace cfdcpm

#endif
