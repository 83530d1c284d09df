// cpm-core: OpenFOAM's polyMesh files (constant/polyMesh: points, faces,
// owner, neighbour) read into a PolyMeshData, so that fix cpm reads the
// coupled mesh itself (issue 29; docs/fix_cpm.md "Any mesh"). No OpenFOAM
// header: the format is OpenFOAM's ASCII list syntax,
//     FoamFile { ... format ascii; class faceList; ... }
//     N ( 4(0 1 2 3) ... )
// with faces as a faceList or a faceCompactList, or OpenFOAM's binary
// format (the lists' values as raw bytes, labels of the header's arch width).
// Compressed files are refused by name.
#pragma once

#include <string>

#include "cpm/poly_mesh.hpp"

namespace cpm {

// Throws std::runtime_error naming the file and what is wrong with it: a
// file missing or unreadable, compressed, binary of another byte order or
// of 32-bit scalars, a list cut short or
// not of its declared length, a word where a number belongs.
PolyMeshData readOpenFoamPolyMesh(const std::string& polyMeshDirectory);

}  // namespace cpm
