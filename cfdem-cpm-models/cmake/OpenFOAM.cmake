# Locate OpenFOAM v1912 for compiling against it with CMake (not wmake).
#
# Two set-ups:
#  * full installation: CFDCPM_OPENFOAM_DIR (default: $WM_PROJECT_DIR) holds
#    src/OpenFOAM/lnInclude, i.e. a built OpenFOAM as cluster users have it.
#    Libraries come from $FOAM_LIBBIN, else platforms/<WM_OPTIONS>/lib.
#  * Debian: the `openfoam`/`libopenfoam` binaries (libraries in /usr/lib) plus
#    headers from the `openfoam` source package, prepared in the cache by
#    scripts/prepare-openfoam-headers.sh (wmakeLnInclude trees).
#
# Defines the INTERFACE target OpenFOAM::finiteVolume (OpenFOAM, finiteVolume,
# meshTools, Pstream) and the variable CFDCPM_OPENFOAM_MODE (full|debian).

if(DEFINED ENV{WM_PROJECT_DIR})
  set(_of_default "$ENV{WM_PROJECT_DIR}")
else()
  set(_of_default "")
endif()
set(CFDCPM_OPENFOAM_DIR "${_of_default}" CACHE PATH
    "Full OpenFOAM v1912 installation (WM_PROJECT_DIR); empty or headerless: use Debian's packages")
set(CFDCPM_OPENFOAM_API 1912 CACHE STRING "Value of the OPENFOAM define (API version)")
# The binaries must be compiled with the same precision and label size.
set(_of_label 32)
if(DEFINED ENV{WM_LABEL_SIZE})
  set(_of_label "$ENV{WM_LABEL_SIZE}")
endif()
set(CFDCPM_OPENFOAM_LABEL_SIZE ${_of_label} CACHE STRING "WM_LABEL_SIZE of the OpenFOAM binaries")

set(_of_libs OpenFOAM finiteVolume meshTools)
set(_of_inc_libs OpenFOAM OSspecific/POSIX finiteVolume meshTools)

if(CFDCPM_OPENFOAM_DIR AND EXISTS "${CFDCPM_OPENFOAM_DIR}/src/OpenFOAM/lnInclude/fvCFD.H"
   OR CFDCPM_OPENFOAM_DIR AND EXISTS "${CFDCPM_OPENFOAM_DIR}/src/OpenFOAM/lnInclude/argList.H")
  set(CFDCPM_OPENFOAM_MODE full)
  set(_of_src "${CFDCPM_OPENFOAM_DIR}/src")
  if(DEFINED ENV{FOAM_LIBBIN} AND EXISTS "$ENV{FOAM_LIBBIN}")
    set(_of_libdir "$ENV{FOAM_LIBBIN}")
  else()
    file(GLOB _of_libdirs "${CFDCPM_OPENFOAM_DIR}/platforms/*/lib")
    list(FILTER _of_libdirs EXCLUDE REGEX "Debug|Prof")
    if(NOT _of_libdirs)
      message(FATAL_ERROR "OpenFOAM installation ${CFDCPM_OPENFOAM_DIR} has headers but no "
                          "platforms/<options>/lib; set FOAM_LIBBIN or source its etc/bashrc")
    endif()
    list(GET _of_libdirs 0 _of_libdir)
  endif()
  # Pstream lives in lib/<mpi>/ (FOAM_MPI); never pick the dummy one if a real exists.
  set(_of_pstream_dirs)
  if(DEFINED ENV{FOAM_MPI})
    list(APPEND _of_pstream_dirs "${_of_libdir}/$ENV{FOAM_MPI}")
  endif()
  file(GLOB _of_mpi_dirs LIST_DIRECTORIES true "${_of_libdir}/*")
  list(FILTER _of_mpi_dirs EXCLUDE REGEX "/dummy$")
  list(APPEND _of_pstream_dirs ${_of_mpi_dirs} "${_of_libdir}")
else()
  set(CFDCPM_OPENFOAM_MODE debian)
  if(NOT EXISTS /usr/lib/libOpenFOAM.so)
    message(FATAL_ERROR "No OpenFOAM found: install Debian's openfoam and libopenfoam "
                        "(scripts/setup-deps.sh) or set CFDCPM_OPENFOAM_DIR / WM_PROJECT_DIR "
                        "to a full OpenFOAM v1912 installation")
  endif()
  execute_process(
    COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/prepare-openfoam-headers.sh" "${CFDCPM_CACHE_DIR}"
    OUTPUT_VARIABLE _of_prep RESULT_VARIABLE _of_rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _of_rc EQUAL 0)
    message(FATAL_ERROR "Preparing OpenFOAM headers failed (see the [openfoam-prepare] lines above)")
  endif()
  string(REGEX REPLACE ".*\n" "" _of_prepared "${_of_prep}")
  set(_of_src "${_of_prepared}/src")
  set(_of_libdir /usr/lib)
  set(_of_pstream_dirs /usr/lib/openmpi-system /usr/lib)
endif()

set(_of_includes)
foreach(lib IN LISTS _of_inc_libs)
  list(APPEND _of_includes "${_of_src}/${lib}/lnInclude")
endforeach()
list(APPEND _of_includes "${_of_src}/OpenFOAM/include" "${_of_src}/finiteVolume/include")

set(_of_link)
foreach(lib IN LISTS _of_libs)
  find_library(CFDCPM_OPENFOAM_LIB_${lib} NAMES ${lib} HINTS "${_of_libdir}" NO_DEFAULT_PATH)
  if(NOT CFDCPM_OPENFOAM_LIB_${lib})
    message(FATAL_ERROR "lib${lib}.so not found in ${_of_libdir}")
  endif()
  list(APPEND _of_link "${CFDCPM_OPENFOAM_LIB_${lib}}")
endforeach()
find_library(CFDCPM_OPENFOAM_LIB_Pstream NAMES Pstream HINTS ${_of_pstream_dirs} NO_DEFAULT_PATH)
if(NOT CFDCPM_OPENFOAM_LIB_Pstream)
  message(FATAL_ERROR "libPstream.so (the MPI one) not found in ${_of_pstream_dirs}")
endif()

add_library(OpenFOAM_finiteVolume INTERFACE)
add_library(OpenFOAM::finiteVolume ALIAS OpenFOAM_finiteVolume)
target_include_directories(OpenFOAM_finiteVolume SYSTEM INTERFACE ${_of_includes})
# The defines OpenFOAM's binaries were built with (wmake's linux64Gcc rules).
target_compile_definitions(OpenFOAM_finiteVolume INTERFACE
  OPENFOAM=${CFDCPM_OPENFOAM_API} WM_DP WM_LABEL_SIZE=${CFDCPM_OPENFOAM_LABEL_SIZE} linux64 NoRepository)
target_compile_options(OpenFOAM_finiteVolume INTERFACE -m64 -ftemplate-depth-100)
target_link_libraries(OpenFOAM_finiteVolume INTERFACE ${_of_link} "${CFDCPM_OPENFOAM_LIB_Pstream}" dl m)
set(CFDCPM_OPENFOAM_LIBDIR "${_of_libdir}")
message(STATUS "OpenFOAM (${CFDCPM_OPENFOAM_MODE}): headers ${_of_src}, libraries ${_of_libdir}, "
               "Pstream ${CFDCPM_OPENFOAM_LIB_Pstream}")
