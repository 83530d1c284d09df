// Cost of fix cpm's first cell-sum exchange scheme: one MPI_Allreduce of the
// whole grid's sums (cpm::kCellSumStride doubles per cell) per step.
//   mpirun -np N mpi_cell_sum_bench [nx ny nz] [repeats]
// Prints, on rank 0, the grid, the message size and the median time per call.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cpm/cell_statistics.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int nx = argc > 3 ? std::atoi(argv[1]) : 3, ny = argc > 3 ? std::atoi(argv[2]) : 15,
            nz = argc > 3 ? std::atoi(argv[3]) : 45;
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 2000;
  const int count = cpm::kCellSumStride * nx * ny * nz;
  std::vector<double> sums(count, 1.0);
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double t0 = MPI_Wtime();
    MPI_Allreduce(MPI_IN_PLACE, sums.data(), count, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    times.push_back(MPI_Wtime() - t0);
    std::fill(sums.begin(), sums.end(), 1.0);
  }
  std::sort(times.begin(), times.end());
  if (rank == 0)
    std::printf("%5d %4dx%dx%d %10d %12.1f %12.1f\n", size, nx, ny, nz, count * 8, 1e6 * times[times.size() / 2],
                1e6 * times[times.size() * 9 / 10]);
  MPI_Finalize();
  return 0;
}
