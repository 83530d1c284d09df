# LIGGGHTS 3.8.0 with the CFD-CPM styles compiled in.
#
# 1. scripts/prepare-liggghts-source.sh puts the patched source tree in the
#    cache (CFDCPM_CACHE_DIR), keyed by source, patches and core build file.
# 2. That tree's "core" (all of LIGGGHTS but the few files that see the style
#    headers we extend) is configured and built in the cache, once per key.
# 3. Here we generate style_fix.h & co. = LIGGGHTS' own list + our styles,
#    compile the style-dependent LIGGGHTS files and our styles, and link
#    libliggghts.so (for the coupled solver) and the `liggghts` executable.
# A change in liggghts-fix-cpm/ therefore recompiles only our files and the
# handful of LIGGGHTS files that include the changed headers.

set(CFDCPM_LIGGGHTS_SOURCE "" CACHE PATH
    "Existing LIGGGHTS-PUBLIC 3.8 tree (folder holding src/) to use instead of Debian's source package")

set(_patch_dir "${CMAKE_CURRENT_SOURCE_DIR}/patches")
set(_core_cmake "${CMAKE_CURRENT_SOURCE_DIR}/cmake/liggghts-core/CMakeLists.txt")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_core_cmake})
file(GLOB _patches "${_patch_dir}/*.patch")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_patches})

execute_process(
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/prepare-liggghts-source.sh"
          "${CFDCPM_CACHE_DIR}" "${_patch_dir}" "${_core_cmake}" "${CFDCPM_LIGGGHTS_SOURCE}"
  OUTPUT_VARIABLE _prep_out RESULT_VARIABLE _prep_rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _prep_rc EQUAL 0)
  message(FATAL_ERROR "Preparing the LIGGGHTS source tree failed (see the [liggghts-prepare] lines above)")
endif()
string(REGEX REPLACE ".*\n" "" LIGGGHTS_PREPARED_DIR "${_prep_out}")
message(STATUS "LIGGGHTS source tree: ${LIGGGHTS_PREPARED_DIR}")

# VTK: the headers prepared in the cache (cmake/CfdCpmVTK.cmake); the
# targets of the core's components come after the core's configure
cfdcpm_vtk_targets()

# Configure the core build in the cache once (again when VTK's headers
# moved); later configures reuse it.
set(_core_build "${LIGGGHTS_PREPARED_DIR}/build")
set(LIGGGHTS_VTK_INCLUDE_DIR "")
if(EXISTS "${_core_build}/liggghts-core-info.cmake")
  include("${_core_build}/liggghts-core-info.cmake")
endif()
if(NOT LIGGGHTS_VTK_INCLUDE_DIR STREQUAL CFDCPM_VTK_INCLUDE_DIR)
  message(STATUS "Configuring the LIGGGHTS core build in ${_core_build}")
  set(_launcher)
  if(CCACHE_PROGRAM)
    set(_launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM} -DCMAKE_C_COMPILER_LAUNCHER=${CCACHE_PROGRAM})
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S "${LIGGGHTS_PREPARED_DIR}" -B "${_core_build}" -G "${CMAKE_GENERATOR}"
            -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
            -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} ${_launcher} -DVTK_INCLUDE_DIR=${CFDCPM_VTK_INCLUDE_DIR}
    OUTPUT_QUIET RESULT_VARIABLE _cfg_rc)
  if(NOT _cfg_rc EQUAL 0)
    file(REMOVE "${_core_build}/liggghts-core-info.cmake")
    message(FATAL_ERROR "Configuring the LIGGGHTS core in ${_core_build} failed; "
                        "run: cmake -S ${LIGGGHTS_PREPARED_DIR} -B ${_core_build}")
  endif()
endif()
include("${_core_build}/liggghts-core-info.cmake")

include(ProcessorCount)
ProcessorCount(_ncpu)
if(_ncpu EQUAL 0)
  set(_ncpu 2)
endif()
# Always run: a no-op (about a second) when the cached archive is up to date.
add_custom_target(liggghts_core_build ALL
  COMMAND ${CMAKE_COMMAND} --build "${_core_build}" --parallel ${_ncpu}
  BYPRODUCTS "${LIGGGHTS_CORE_LIBRARY}"
  COMMENT "LIGGGHTS core (cached in ${_core_build})"
  USES_TERMINAL)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(JPEG REQUIRED)
find_package(ZLIB REQUIRED)

# ---- our styles ----------------------------------------------------------
set(CPM_STYLE_SOURCES
    src/fix_cpm.cpp
    src/fix_cpm_checks.cpp
    src/fix_cpm_on_mesh.cpp
    src/fix_cpm_halo.cpp)   # MPI, no LIGGGHTS headers
set(CPM_STYLE_SUPPORT_SOURCES   # no LIGGGHTS headers: also unit-tested alone
    src/fix_cpm_options.cpp
    src/fix_cpm_stepper_options.cpp
    src/fix_cpm_mesh.cpp
    src/cpm_cell_vtk.cpp)
file(GLOB CPM_STYLE_HEADERS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.h")

# style_<kind>.h = LIGGGHTS' generated list + each of our headers that
# registers a style of that kind (the same rule as LIGGGHTS' Make.sh).
set(_gen "${CMAKE_CURRENT_BINARY_DIR}/generated-styles")
set(_macro_style_fix.h FIX_CLASS)
set(_macro_style_compute.h COMPUTE_CLASS)
set(_macro_style_dump.h DUMP_CLASS)
set(_macro_style_command.h COMMAND_CLASS)
foreach(hdr IN LISTS LIGGGHTS_EXTENDED_STYLE_HEADERS)
  file(READ "${LIGGGHTS_SRC}/${hdr}" _content)
  set(_content "${_content}// CFD-CPM styles:\n")
  foreach(ours IN LISTS CPM_STYLE_HEADERS)
    file(STRINGS "${ours}" _hit REGEX "^#ifdef ${_macro_${hdr}}")
    if(_hit)
      get_filename_component(_name "${ours}" NAME)
      set(_content "${_content}#include \"${_name}\"\n")
    endif()
  endforeach()
  file(WRITE "${_gen}/${hdr}.tmp" "${_content}")
  configure_file("${_gen}/${hdr}.tmp" "${_gen}/${hdr}" COPYONLY)   # touched only if changed
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CPM_STYLE_HEADERS})

# The style-dependent LIGGGHTS sources are compiled from copies placed next to
# the generated style headers: a quoted #include looks in the including file's
# own folder first, so compiled in place they would see LIGGGHTS' unextended
# style_fix.h whatever the include path says. (Copies in the build tree only.)
set(_ligg_style_sources)
foreach(src IN LISTS LIGGGHTS_STYLE_DEPENDENT_SOURCES)
  if(NOT src STREQUAL "main.cpp")
    configure_file("${LIGGGHTS_SRC}/${src}" "${_gen}/${src}" COPYONLY)
    list(APPEND _ligg_style_sources "${_gen}/${src}")
  endif()
endforeach()
set_source_files_properties(${_ligg_style_sources} PROPERTIES
  COMPILE_OPTIONS "${LIGGGHTS_CXX_FLAGS}"
  COMPILE_DEFINITIONS "${LIGGGHTS_DEFINITIONS}")

cfdcpm_vtk_targets(${LIGGGHTS_VTK_COMPONENTS})
set(_vtk_targets ${LIGGGHTS_VTK_COMPONENTS})
list(TRANSFORM _vtk_targets PREPEND "VTK::")

add_library(liggghts_core STATIC IMPORTED GLOBAL)
set_target_properties(liggghts_core PROPERTIES IMPORTED_LOCATION "${LIGGGHTS_CORE_LIBRARY}")
add_dependencies(liggghts_core liggghts_core_build)

add_library(cpm_fix_options STATIC ${CPM_STYLE_SUPPORT_SOURCES})
target_include_directories(cpm_fix_options PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(cpm_fix_options PUBLIC cpm::core)

add_library(liggghts_shared SHARED ${_ligg_style_sources} ${CPM_STYLE_SOURCES})
set_target_properties(liggghts_shared PROPERTIES OUTPUT_NAME liggghts)
target_compile_definitions(liggghts_shared PUBLIC ${LIGGGHTS_DEFINITIONS})
# LIGGGHTS headers use `register`, which C++17 only warns about.
target_compile_options(liggghts_shared PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wno-register>)
target_include_directories(liggghts_shared BEFORE PUBLIC "${_gen}")
target_include_directories(liggghts_shared PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src" "${LIGGGHTS_SRC}")
target_link_libraries(liggghts_shared
  PRIVATE "-Wl,--whole-archive" liggghts_core "-Wl,--no-whole-archive" cpm_fix_options cpm::halo_mpi
  PUBLIC MPI::MPI_CXX ${_vtk_targets} JPEG::JPEG ZLIB::ZLIB)
add_library(liggghts::liggghts ALIAS liggghts_shared)

add_executable(liggghts_bin "${LIGGGHTS_SRC}/main.cpp")
set_target_properties(liggghts_bin PROPERTIES OUTPUT_NAME liggghts
                      RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set_source_files_properties("${LIGGGHTS_SRC}/main.cpp" PROPERTIES COMPILE_OPTIONS "${LIGGGHTS_CXX_FLAGS}")
target_link_libraries(liggghts_bin PRIVATE liggghts_shared)
set_target_properties(liggghts_shared PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")

set(CFDCPM_LIGGGHTS_EXECUTABLE "$<TARGET_FILE:liggghts_bin>" PARENT_SCOPE)

# ---- install (cmake --install build --prefix P; docs/build.md, "Install") --
set_target_properties(liggghts_shared liggghts_bin PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS liggghts_shared LIBRARY DESTINATION lib)
install(TARGETS liggghts_bin RUNTIME DESTINATION bin)
# LIGGGHTS' headers with the style lists that name ours, and our styles'
# headers: what a wmake build of the coupling includes
file(GLOB _ligg_headers "${LIGGGHTS_SRC}/*.h")
foreach(hdr IN LISTS LIGGGHTS_EXTENDED_STYLE_HEADERS)
  list(REMOVE_ITEM _ligg_headers "${LIGGGHTS_SRC}/${hdr}")
  list(APPEND _ligg_headers "${_gen}/${hdr}")
endforeach()
install(FILES ${_ligg_headers} ${CPM_STYLE_HEADERS} DESTINATION include/cfd-cpm/liggghts)
install(FILES doc/fix_cpm.txt DESTINATION share/doc/cfd-cpm)
