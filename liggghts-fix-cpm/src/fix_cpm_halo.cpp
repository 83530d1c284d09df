/* ----------------------------------------------------------------------
   CFD-CPM: fix cpm's part of the grid on one MPI rank (see fix_cpm_halo.h).
------------------------------------------------------------------------- */
#include "fix_cpm_halo.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cfdcpm {

namespace {

std::array<int, 6> flat(const cpm::CellBox &b)
{
  return {b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]};
}

cpm::CellBox unflat(const int *v)
{
  cpm::CellBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = v[a];
    b.hi[a] = v[3 + a];
  }
  return b;
}

// The fields of the cell-field files, per cell.
constexpr int kGathered = 8;   // eps_s, U_s (3), p_s, Theta, |S|, particles

}  // namespace

// A communicator of its own, so that no other message on LIGGGHTS' world
// (the coupling's, in the same process) can match the halo's.
FixCpmHalo::FixCpmHalo(MPI_Comm comm, const cpm::Grid &whole) : whole_(whole)
{
  MPI_Comm_dup(comm, &comm_);
  MPI_Comm_rank(comm_, &me_);
  MPI_Comm_size(comm_, &nprocs_);
  owned_ = subDomainCells_ = window_ = whole_.allCells();
}

FixCpmHalo::~FixCpmHalo()
{
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Comm_free(&comm_);
}

void FixCpmHalo::plan(const cpm::SubDomain &sub, int margin)
{
  margin_ = std::max(margin, 1);
  if (nprocs_ == 1) return;   // the whole grid, no halo
  owned_ = cpm::ownedCells(whole_, sub);
  subDomainCells_ = cpm::windowCells(whole_, sub, 0);
  window_ = cpm::windowCells(whole_, sub, margin_ + cpm::kStepperReach);

  std::array<int, 12> mine;
  const std::array<int, 6> o = flat(owned_), w = flat(window_);
  std::copy(o.begin(), o.end(), mine.begin());
  std::copy(w.begin(), w.end(), mine.begin() + 6);
  std::vector<int> all(12 * std::size_t(nprocs_));
  MPI_Allgather(mine.data(), 12, MPI_INT, all.data(), 12, MPI_INT, comm_);
  std::vector<cpm::CellBox> windows(nprocs_);
  allOwned_.resize(nprocs_);
  for (int r = 0; r < nprocs_; ++r) {
    allOwned_[r] = unflat(&all[12 * std::size_t(r)]);
    windows[r] = unflat(&all[12 * std::size_t(r) + 6]);
  }
  if (!cpm::partitionsGrid(whole_, allOwned_))
    throw std::runtime_error("the ranks' cells (centres in their sub-domains) do not partition the CPM grid; "
                             "fix cpm needs LIGGGHTS' brick decomposition (processors Px Py Pz)");
  bytesBefore_ += exchange_.bytesSent();
  messagesBefore_ += exchange_.messagesSent();
  exchange_ = cpm::mpi::HaloExchange(comm_, cpm::haloLinks(me_, allOwned_, windows));
}

int FixCpmHalo::marginNeeded(const cpm::SubDomain &sub, const double *x, std::size_t n)
{
  if (nprocs_ == 1) return 0;
  const bool changed = !(cpm::ownedCells(whole_, sub) == owned_) || !(cpm::windowCells(whole_, sub, 0) == subDomainCells_);
  int mine[2] = {cpm::layersPastSubDomain(whole_, subDomainCells_, x, n), changed ? 1 : 0}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, comm_);
  return policy_.next(margin_, all[0], all[1] != 0);
}

cpm::CellBox FixCpmHalo::ownedInWindow() const
{
  cpm::CellBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = owned_.lo[a] - window_.lo[a];
    b.hi[a] = owned_.hi[a] - window_.lo[a];
  }
  return b;
}

void FixCpmHalo::sum(double *cellSums)
{
  if (nprocs_ == 1) return;
  sums_ += 1.0;
  exchange_.sumIntoOwners(cellSums, cellSums, cpm::kCellSumStride);
  exchange_.copyToHalos(cellSums, cellSums, cpm::kCellSumStride);
}

void FixCpmHalo::gatherOnRoot(const cpm::CellFields &cells, cpm::CellFields &out) const
{
  if (nprocs_ == 1) {
    out = cells;
    return;
  }
  const std::vector<std::uint32_t> mine = cpm::windowIndices(window_, owned_);
  std::vector<double> packed(kGathered * mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const std::size_t c = mine[k];
    double *v = &packed[kGathered * k];
    v[0] = cells.epsS[c];
    for (int a = 0; a < 3; ++a) v[1 + a] = cells.solidsVelocity[3 * c + a];
    v[4] = cells.pressure[c];
    v[5] = cells.theta[c];
    v[6] = cells.strainRate[c];
    v[7] = cells.count[c];
  }
  std::vector<int> counts(nprocs_), offsets(nprocs_);
  std::vector<double> all;
  if (me_ == 0) {
    int offset = 0;
    for (int r = 0; r < nprocs_; ++r) {
      counts[r] = int(kGathered * allOwned_[r].numCells());
      offsets[r] = offset;
      offset += counts[r];
    }
    all.resize(std::size_t(offset));
  }
  MPI_Gatherv(packed.data(), int(packed.size()), MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, comm_);
  if (me_ != 0) return;
  out.resize(whole_.numCells());
  const cpm::CellBox everything = whole_.allCells();
  for (int r = 0; r < nprocs_; ++r) {
    const std::vector<std::uint32_t> cellsOfRank = cpm::windowIndices(everything, allOwned_[r]);
    const double *in = all.data() + offsets[r];   // (a rank may own no cell: offset == size)
    for (std::size_t k = 0; k < cellsOfRank.size(); ++k) {
      const std::size_t c = cellsOfRank[k];
      const double *v = in + kGathered * k;
      out.epsS[c] = v[0];
      for (int a = 0; a < 3; ++a) out.solidsVelocity[3 * c + a] = v[1 + a];
      out.pressure[c] = v[4];
      out.theta[c] = v[5];
      out.strainRate[c] = v[6];
      out.count[c] = v[7];
    }
  }
}

}  // namespace cfdcpm
