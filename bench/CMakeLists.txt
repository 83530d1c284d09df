# Micro-benchmarks. cpm_core_bench: ns per particle-step of one full CPM step
# (Table 3 box, 24,750 particles at packed-bed density). Run: bench/run-core-bench.sh
if(TARGET cpm::core)
  add_executable(cpm_core_bench cpm_core_bench.cpp)
  target_link_libraries(cpm_core_bench PRIVATE cpm::core)
endif()

# mpi_cell_sum_bench: cost per step of fix cpm's MPI_Allreduce of the cell sums.
# Run: bench/run-mpi-cell-sum-bench.sh
find_package(MPI COMPONENTS CXX)
if(TARGET cpm::core AND MPI_FOUND)
  add_executable(mpi_cell_sum_bench mpi_cell_sum_bench.cpp)
  target_link_libraries(mpi_cell_sum_bench PRIVATE cpm::core MPI::MPI_CXX)
endif()
