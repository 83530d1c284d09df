// CFD-CPM: the halo messages between neighbouring MPI ranks
// (docs/parallel.md). The one MPI piece of the cell bookkeeping, kept out of
// cpm-core (which has no MPI) and shared, header-only, by fix cpm and the
// OpenFOAM coupling.
//
// A peer is a rank this one shares cells with (cpm::HaloLink). For each
// peer two lists pair this rank's array entries with the peer's, cell by
// cell and in the same order on both sides:
//   owned  entries of cells this rank owns that the peer holds as halo;
//   halo   entries of cells the peer owns that this rank holds as halo.
// sumIntoOwners adds every halo copy into its owner's entry (the reverse
// exchange of partial sums), copyToHalos overwrites every halo copy with the
// owner's value (the forward exchange). Both send only to the peers, so
// traffic and buffers follow the sub-domain's surface, not the grid.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpm/halo.hpp"

namespace cpm {
namespace mpi {

class HaloExchange {
 public:
  HaloExchange() = default;
  HaloExchange(MPI_Comm comm, std::vector<HaloLink> peers) : comm_(comm), peers_(std::move(peers)) {
    sendBuffers_.resize(peers_.size());
    receiveBuffers_.resize(peers_.size());
    requests_.resize(2 * peers_.size());
  }

  const std::vector<HaloLink>& peers() const { return peers_; }

  // Halo copies (in `halo`, stride doubles per entry) added into their
  // owners' entries (in `owner`); the two may be one array. Additions in
  // peer (rank) order, so a run is reproducible.
  void sumIntoOwners(const double* halo, double* owner, int stride) {
    exchange(halo, stride, kSumTag, &HaloLink::halo, &HaloLink::owned);
    unpack(&HaloLink::owned, owner, stride, [](double& to, double from) { to += from; });
  }

  // Owners' entries (in `owner`) copied to every halo copy (in `halo`).
  void copyToHalos(const double* owner, double* halo, int stride) {
    exchange(owner, stride, kCopyTag, &HaloLink::owned, &HaloLink::halo);
    unpack(&HaloLink::halo, halo, stride, [](double& to, double from) { to = from; });
  }

  // Traffic since construction: bytes and messages this rank sent.
  double bytesSent() const { return bytesSent_; }
  double messagesSent() const { return messagesSent_; }
  // Bytes of this exchange's buffers and lists (memory per rank).
  std::size_t bufferBytes() const {
    std::size_t bytes = 0;
    for (std::size_t p = 0; p < peers_.size(); ++p)
      bytes += sendBuffers_[p].capacity() * sizeof(double) + receiveBuffers_[p].capacity() * sizeof(double) +
               (peers_[p].owned.capacity() + peers_[p].halo.capacity()) * sizeof(std::uint32_t);
    return bytes;
  }

 private:
  static constexpr int kSumTag = 7301, kCopyTag = 7302;
  using CellList = std::vector<std::uint32_t> HaloLink::*;

  // The received values into `to` at each peer's `cells`, peer by peer.
  template <class Op>
  void unpack(CellList cells, double* to, int stride, Op op) {
    for (std::size_t p = 0; p < peers_.size(); ++p) {
      const std::vector<std::uint32_t>& list = peers_[p].*cells;
      const double* in = receiveBuffers_[p].data();
      for (std::size_t k = 0; k < list.size(); ++k)
        for (int c = 0; c < stride; ++c) op(to[std::size_t(list[k]) * stride + c], in[k * stride + c]);
    }
  }

  // Sends from[send cells] to each peer, receives its [receive cells] count.
  void exchange(const double* from, int stride, int tag, CellList send, CellList receive) {
    std::size_t n = 0;
    for (std::size_t p = 0; p < peers_.size(); ++p) {
      const std::vector<std::uint32_t>& in = peers_[p].*receive;
      receiveBuffers_[p].resize(in.size() * stride);
      if (!in.empty())
        MPI_Irecv(receiveBuffers_[p].data(), int(receiveBuffers_[p].size()), MPI_DOUBLE, peers_[p].rank, tag, comm_,
                  &requests_[n++]);
    }
    for (std::size_t p = 0; p < peers_.size(); ++p) {
      const std::vector<std::uint32_t>& out = peers_[p].*send;
      if (out.empty()) continue;
      std::vector<double>& buffer = sendBuffers_[p];
      buffer.resize(out.size() * stride);
      for (std::size_t k = 0; k < out.size(); ++k)
        for (int c = 0; c < stride; ++c) buffer[k * stride + c] = from[std::size_t(out[k]) * stride + c];
      MPI_Isend(buffer.data(), int(buffer.size()), MPI_DOUBLE, peers_[p].rank, tag, comm_, &requests_[n++]);
      bytesSent_ += double(buffer.size() * sizeof(double));
      messagesSent_ += 1.0;
    }
    MPI_Waitall(int(n), requests_.data(), MPI_STATUSES_IGNORE);
  }

  MPI_Comm comm_ = MPI_COMM_NULL;
  std::vector<HaloLink> peers_;
  std::vector<std::vector<double>> sendBuffers_, receiveBuffers_;
  std::vector<MPI_Request> requests_;
  double bytesSent_ = 0.0, messagesSent_ = 0.0;
};

}  // namespace mpi
}  // namespace cpm
