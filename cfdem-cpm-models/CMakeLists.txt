# The OpenFOAM side: coupling library and applications, compiled with CMake
# against OpenFOAM v1912 (Debian's binaries + source-package headers, or a full
# installation found through WM_PROJECT_DIR). See cmake/OpenFOAM.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/OpenFOAM.cmake)
find_package(MPI REQUIRED COMPONENTS CXX)

# cpmCouplingCheck: opens the case's mesh and an in-process LIGGGHTS on the
# solver's communicator, runs the case's particle script, prints what it found.
add_executable(cpmCouplingCheck applications/cpmCouplingCheck/cpmCouplingCheck.C)
set_source_files_properties(applications/cpmCouplingCheck/cpmCouplingCheck.C PROPERTIES LANGUAGE CXX)
target_link_libraries(cpmCouplingCheck PRIVATE OpenFOAM::finiteVolume liggghts::liggghts MPI::MPI_CXX)
target_compile_options(cpmCouplingCheck PRIVATE -Wno-register)
set_target_properties(cpmCouplingCheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin"
                      BUILD_RPATH "${PROJECT_BINARY_DIR}/lib;${CFDCPM_OPENFOAM_LIBDIR}")
