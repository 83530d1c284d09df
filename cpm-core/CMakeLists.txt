# cpm-core: the physics of docs/model.md (sections 3-9) on plain
# arrays. No LIGGGHTS, OpenFOAM or MPI headers: both adaptors link this.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(cpm_core STATIC
  src/grid.cpp
  src/mapping.cpp
  src/cell_statistics.cpp
  src/stress.cpp
  src/drag.cpp
  src/collision.cpp
  src/dissipation.cpp
  src/walls.cpp
  src/surface_walls.cpp
  src/integrator.cpp
  src/stepper.cpp
  src/packing.cpp
  src/names.cpp
  src/halo.cpp
  src/poly_mesh.cpp
  src/poly_operators.cpp
  src/poly_stencil.cpp
  src/poly_statistics.cpp
  src/poly_stepper.cpp
  src/openfoam_mesh.cpp)
add_library(cpm::core ALIAS cpm_core)
target_include_directories(cpm_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cpm_core PUBLIC Eigen3::Eigen)
target_compile_features(cpm_core PUBLIC cxx_std_17)
# Hidden: each library that links cpm-core (libliggghts.so, libcpmCoupling.so,
# cpmFoam) keeps its own copy, so calls inside it are direct and the compiler
# may inline them (with default visibility -fPIC makes every call
# interposable, through the PLT, and resolved to whichever copy loads first).
set_target_properties(cpm_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(cpm_core PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

# The halo messages (docs/parallel.md): header-only and MPI's, so outside
# cpm_core; fix cpm and the coupling include it with their own MPI.
add_library(cpm_halo_mpi INTERFACE)
add_library(cpm::halo_mpi ALIAS cpm_halo_mpi)
target_include_directories(cpm_halo_mpi INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mpi/include>)
target_link_libraries(cpm_halo_mpi INTERFACE cpm::core)

# Installed for OpenFOAM users who build the coupling with wmake against the
# install (cfdem-cpm-models/Allwmake): the static library and the headers.
install(TARGETS cpm_core ARCHIVE DESTINATION lib)
install(DIRECTORY include/cpm mpi/include/cpm DESTINATION include/cfd-cpm)

if(CFDCPM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
