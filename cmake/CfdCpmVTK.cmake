# VTK 9.1 for LIGGGHTS' VTK dumps and our tests, without Debian's libvtk9-dev.
#
# libvtk9-dev depends on python3-vtk9, which conflicts with ParaView's
# python3-paraview: installing one removes the other (docs/build.md,
# "ParaView"). So we use VTK's runtime libraries (libvtk9.1, which coexists
# with ParaView and Debian's liggghts) and the headers of libvtk9-dev of the
# same version, extracted from its .deb into the cache by
# scripts/prepare-vtk-headers.sh. VTK's own CMake package (in libvtk9-dev) is
# therefore not used: cfdcpm_vtk_targets() defines the VTK::<Component>
# targets the build links.
#
#   cfdcpm_vtk_targets(Component...)   -> VTK::Component, CFDCPM_VTK_INCLUDE_DIR
#
# The targets carry no dependencies on each other (VTK's package would):
# link every component whose symbols the code calls (vtkWriter is IOCore's,
# for example); the linker's "undefined reference" names the missing one.

function(cfdcpm_vtk_targets)
  get_property(_prepared GLOBAL PROPERTY CFDCPM_VTK_PREPARED)
  if(NOT _prepared)   # once per configure (a no-op when the cache has them)
    set_property(GLOBAL PROPERTY CFDCPM_VTK_PREPARED TRUE)
    execute_process(
      COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/prepare-vtk-headers.sh" "${CFDCPM_CACHE_DIR}"
      OUTPUT_VARIABLE _out RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "Preparing VTK's headers failed (see the [vtk-prepare] lines above)")
    endif()
    string(REGEX REPLACE ".*\n" "" _dir "${_out}")
    set(CFDCPM_VTK_INCLUDE_DIR "${_dir}/include/vtk-9.1" CACHE INTERNAL "VTK 9.1 headers (prepared in the cache)" FORCE)
    message(STATUS "VTK headers: ${CFDCPM_VTK_INCLUDE_DIR} (from libvtk9-dev's .deb, not installed)")
  endif()
  foreach(c IN LISTS ARGN)
    if(TARGET VTK::${c})
      continue()
    endif()
    find_library(CFDCPM_VTK_${c}_LIBRARY NAMES libvtk${c}-9.1.so.1)
    if(NOT CFDCPM_VTK_${c}_LIBRARY)
      message(FATAL_ERROR "VTK's runtime library libvtk${c}-9.1.so.1 not found: install libvtk9.1 "
                          "(scripts/setup-deps.sh does)")
    endif()
    add_library(VTK::${c} SHARED IMPORTED GLOBAL)
    set_target_properties(VTK::${c} PROPERTIES
      IMPORTED_LOCATION "${CFDCPM_VTK_${c}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${CFDCPM_VTK_INCLUDE_DIR}")
  endforeach()
endfunction()
