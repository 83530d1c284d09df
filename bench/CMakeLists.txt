# Micro-benchmarks. cpm_core_bench: ns per particle-step of one full CPM step
# (Table 3 box, 24,750 particles at packed-bed density). Run: bench/run-core-bench.sh
if(TARGET cpm::core)
  add_executable(cpm_core_bench cpm_core_bench.cpp)
  target_link_libraries(cpm_core_bench PRIVATE cpm::core)
endif()
