// cpm-core: the operators of the collision update (docs/model.md section 7)
// on a PolyMesh (issue 29): the face gradient of section 7a and the Gauss
// viscous force of section 7b (eq. 28), on cells of any shape, as OpenFOAM
// discretises them (surfaceInterpolation's linear weights, the uncorrected
// snGrad). On a uniform hexahedral mesh they give collision.hpp's values on
// the Grid to round-off (tests PolyOperators.*), so the general path can
// take the fast path's place where the mesh is not a box.
#pragma once

#include <cstddef>
#include <vector>

#include "cpm/collision.hpp"
#include "cpm/poly_mesh.hpp"

namespace cpm {

// OpenFOAM's linear interpolation weight of the owner on each internal face
// f: w = (S_f . (C_N - C_f)) / (S_f . (C_N - C_P)), so that
// phi_f = w phi_P + (1 - w) phi_N (1/2 between equal cells).
std::vector<double> linearWeights(const PolyMesh& mesh);

// Section 7a on each face: the gradient along the face's unit normal n (out
// of its owner), (f_N - f_P) / (n . (C_N - C_P)) on internal faces
// (OpenFOAM's uncorrected snGrad), 0 on boundary faces (zero-gradient
// walls, as faceGradient() on the Grid). out: numFaces values.
void polyFaceNormalGradient(const PolyMesh& mesh, const double* cellField, double* out);

// Section 7b, eq. 28: F_c = sum over c's faces of tau_f . S_f, S_f the area
// vector out of c, tau_f = w tau_P + (1 - w) tau_N (linearWeights; 9 per cell,
// row-major, (b, a) = 3 b + a as viscousCellForces() takes it). A boundary
// face carries the cell's own stress (WallFaceStress::AdjacentCell) or none
// (Zero); cells without mapped particle volume get F_c = 0. Internal faces
// add to their two cells with opposite signs, so sum_c F_c is the boundary
// faces' sum to round-off. force: 3 per cell.
void polyViscousCellForces(const PolyMesh& mesh, const std::vector<double>& weights, const double* viscousStress,
                           const double* epsS, WallFaceStress wallStress, double* force);

}  // namespace cpm
