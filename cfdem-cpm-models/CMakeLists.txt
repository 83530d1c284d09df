# The OpenFOAM side: coupling library and applications, compiled with CMake
# against OpenFOAM v1912 (Debian's binaries + source-package headers, or a full
# installation found through WM_PROJECT_DIR). See cmake/OpenFOAM.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/OpenFOAM.cmake)
find_package(MPI REQUIRED COMPONENTS CXX)

# libcpmCoupling: the particle cloud and the model families (CFDEM's shape).
file(GLOB_RECURSE CPM_COUPLING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/cpmCoupling/*.C")
file(GLOB_RECURSE _coupling_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/cpmCoupling/*.H")
set(_coupling_include_dirs)
foreach(h IN LISTS _coupling_headers)
  get_filename_component(_d "${h}" DIRECTORY)
  list(APPEND _coupling_include_dirs "${_d}")
endforeach()
list(REMOVE_DUPLICATES _coupling_include_dirs)
set_source_files_properties(${CPM_COUPLING_SOURCES} PROPERTIES LANGUAGE CXX)
add_library(cpmCoupling SHARED ${CPM_COUPLING_SOURCES})
target_include_directories(cpmCoupling PUBLIC ${_coupling_include_dirs})
target_link_libraries(cpmCoupling PUBLIC OpenFOAM::finiteVolume liggghts::liggghts cpm::core cpm::halo_mpi MPI::MPI_CXX)
target_compile_options(cpmCoupling PRIVATE -Wno-register)
set_target_properties(cpmCoupling PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib"
                      BUILD_RPATH "${PROJECT_BINARY_DIR}/lib;${CFDCPM_OPENFOAM_LIBDIR}")

# cpmFoam: the coupled solver (Model A/B, PISO), CPM or DEM.
set(_cpmFoam applications/solvers/cpmFoam/cpmFoam.C)
set_source_files_properties(${_cpmFoam} PROPERTIES LANGUAGE CXX)
add_executable(cpmFoam ${_cpmFoam})
target_include_directories(cpmFoam PRIVATE applications/solvers/cpmFoam)
target_link_libraries(cpmFoam PRIVATE cpmCoupling)
target_compile_options(cpmFoam PRIVATE -Wno-register)
set_target_properties(cpmFoam PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin"
                      BUILD_RPATH "${PROJECT_BINARY_DIR}/lib;${CFDCPM_OPENFOAM_LIBDIR}")

# cpmCouplingCheck: opens the case's mesh and an in-process LIGGGHTS on the
# solver's communicator, runs the case's particle script, prints what it found.
add_executable(cpmCouplingCheck applications/cpmCouplingCheck/cpmCouplingCheck.C)
set_source_files_properties(applications/cpmCouplingCheck/cpmCouplingCheck.C PROPERTIES LANGUAGE CXX)
target_link_libraries(cpmCouplingCheck PRIVATE cpmCoupling)
target_compile_options(cpmCouplingCheck PRIVATE -Wno-register)
set_target_properties(cpmCouplingCheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin"
                      BUILD_RPATH "${PROJECT_BINARY_DIR}/lib;${CFDCPM_OPENFOAM_LIBDIR}")


# ---- install (docs/build.md, "Install") ------------------------------------
set_target_properties(cpmCoupling cpmFoam cpmCouplingCheck PROPERTIES
                      INSTALL_RPATH "$ORIGIN/../lib;${CFDCPM_OPENFOAM_LIBDIR}")
install(TARGETS cpmCoupling LIBRARY DESTINATION lib)
install(TARGETS cpmFoam cpmCouplingCheck RUNTIME DESTINATION bin)
install(FILES ${_coupling_headers} DESTINATION include/cfd-cpm/cpmCoupling)
if(CFDCPM_OPENFOAM_MODE STREQUAL "full")
  set(CFDCPM_RUNTIME_WM_PROJECT_DIR "${CFDCPM_OPENFOAM_DIR}" PARENT_SCOPE)
else()
  set(CFDCPM_RUNTIME_WM_PROJECT_DIR "/usr/share/openfoam" PARENT_SCOPE)
endif()
