# CFD-CPM: one build for everything. Parts can be switched off for a quick
# core-only build:  cmake -S . -B build -DCFDCPM_WITH_LIGGGHTS=OFF -DCFDCPM_WITH_OPENFOAM=OFF
cmake_minimum_required(VERSION 3.18)
project(cfd-cpm VERSION 0.1.0 LANGUAGES C CXX)

option(CFDCPM_WITH_LIGGGHTS "Build LIGGGHTS 3.8 with fix cpm compiled in" ON)
option(CFDCPM_WITH_OPENFOAM "Build the OpenFOAM side (needs CFDCPM_WITH_LIGGGHTS)" ON)
option(CFDCPM_BUILD_TESTS   "Build unit and integration tests" ON)
option(CFDCPM_BUILD_BENCH   "Build the benchmarks in bench/" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # cpm-core goes into shared libraries

# Instruction set of our own code (cpm-core, fix cpm, the OpenFOAM side; not
# the cached LIGGGHTS core). Empty (default): the compiler's baseline
# (x86-64), which runs on every node of a cluster. "native" tunes for the
# build machine only: on a cluster of mixed nodes use the oldest nodes'
# level (e.g. x86-64-v3 for AVX2) or one build per node type.
# -ffp-contract=off keeps the compiler from fusing multiply-adds, but Eigen's
# wider vector paths sum some small products in another order, so such a
# build agrees with the default one to round-off, not bit for bit (measured:
# 5-8% faster particle step here; docs/cpm-core.md, "Performance").
set(CFDCPM_ARCH "" CACHE STRING "-march= for CFD-CPM's own code (empty: compiler default; e.g. native, x86-64-v3)")
if(CFDCPM_ARCH)
  add_compile_options(-march=${CFDCPM_ARCH} -ffp-contract=off)
endif()

# Heavy artefacts (patched LIGGGHTS tree and objects, OpenFOAM headers) live
# outside the clone, keyed by version and patch hash.
if(DEFINED ENV{CFDCPM_CACHE})
  set(_cache_default "$ENV{CFDCPM_CACHE}")
else()
  set(_cache_default "$ENV{HOME}/.cache/cfd-cpm")
endif()
set(CFDCPM_CACHE_DIR "${_cache_default}" CACHE PATH "Cache for heavy third-party builds")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(CFDCPM_BUILD_TESTS)
  enable_testing()
endif()

include(cmake/CfdCpmVTK.cmake)
add_subdirectory(cpm-core)
if(CFDCPM_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
if(CFDCPM_WITH_LIGGGHTS)
  add_subdirectory(liggghts-fix-cpm)
endif()
if(CFDCPM_WITH_OPENFOAM)
  if(NOT CFDCPM_WITH_LIGGGHTS)
    message(FATAL_ERROR "CFDCPM_WITH_OPENFOAM needs CFDCPM_WITH_LIGGGHTS=ON (the solver links libliggghts)")
  endif()
  add_subdirectory(cfdem-cpm-models)
endif()
if(CFDCPM_BUILD_TESTS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt")
  add_subdirectory(tests)
endif()

# ---- install: cmake --install build --prefix P (docs/build.md, "Install") --
# P/bin, P/lib, P/include/cfd-cpm (the parts' own rules), and here: the case
# templates, the scripts the cases call, the docs, and P/etc/cfd-cpm.sh
# (plus a module file) that puts it all on the paths.
install(DIRECTORY cases/ DESTINATION share/cfd-cpm/cases USE_SOURCE_PERMISSIONS
        PATTERN "tests" EXCLUDE
        # output of a run made in the clone
        PATTERN "processor*" EXCLUDE PATTERN "postProcessing" EXCLUDE PATTERN "log.*" EXCLUDE
        PATTERN "post" EXCLUDE PATTERN "restart" EXCLUDE PATTERN "*.png" EXCLUDE)
install(PROGRAMS scripts/plot-pressure-drop.py DESTINATION share/cfd-cpm/scripts)
install(FILES scripts/cpmFoam.sbatch DESTINATION share/cfd-cpm/scripts)
install(DIRECTORY docs/ DESTINATION share/doc/cfd-cpm)
install(FILES README.md DESTINATION share/doc/cfd-cpm)
# the OpenFOAM the build used (cfdem-cpm-models sets it), for run-time
set(_wm_project_dir "${CFDCPM_RUNTIME_WM_PROJECT_DIR}")
if(NOT _wm_project_dir)
  set(_wm_project_dir "/usr/share/openfoam")
endif()
# written at install time: the prefix is cmake --install's
install(CODE "
  set(CFDCPM_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(CFDCPM_VERSION \"${PROJECT_VERSION}\")
  set(CFDCPM_WM_PROJECT_DIR \"${_wm_project_dir}\")
  foreach(f cfd-cpm.sh modulefiles/cfd-cpm)
    configure_file(\"${PROJECT_SOURCE_DIR}/cmake/install/\${f}.in\" \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/etc/\${f}\" @ONLY)
    message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/etc/\${f}\")
  endforeach()
")
