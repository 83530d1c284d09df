// cpm-core: mapping (particle -> grid) and interpolation (grid -> particle),
// docs/model.md section 4. One generic scheme for any number of components, so the
// LIGGGHTS fix and the OpenFOAM coupling map eps_s, U_s and K_c identically.
#pragma once

#include <cstddef>

#include "cpm/grid.hpp"

namespace cpm {

// Interpolation, section 4: trilinear from the 8 surrounding cell centres,
// wall-side (zero-gradient) values within half a cell of a wall.
// interpolateFixed<N>: field holds N values per cell (c*N .. c*N+N-1); out gets N.
double interpolateScalar(const Grid& grid, const ParticleStencil& s, const double* field);
Vec3 interpolateVec3(const Grid& grid, const ParticleStencil& s, const double* field);

// Compile-time-width versions of the two above, for the hot loops.
template <int NComp>
inline void interpolateFixed(const Grid& grid, const ParticleStencil& s, const double* field, double* out) {
  for (int k = 0; k < NComp; ++k) out[k] = 0.0;
  forEachCorner(grid, s, [&](std::size_t c, double w) {   // section 4, trilinear
    const double* v = field + c * NComp;
    for (int k = 0; k < NComp; ++k) out[k] += w * v[k];
  });
}
template <int NComp, int Stride>
inline void mapFixed(const Grid& grid, const ParticleStencil& s, const double* values, double* cellSums) {
  forEachCorner(grid, s, [&](std::size_t c, double w) {   // section 4, inverse trilinear with folding
    double* sum = cellSums + c * Stride;
    for (int k = 0; k < NComp; ++k) sum[k] += w * values[k];
  });
}

// Interpolation of a face-staggered vector (component a stored on the
// a-faces, e.g. a face gradient; see faceGradient in collision.hpp).
Vec3 interpolateFaceVector(const Grid& grid, const ParticleStencil& s, const double* const faceField[3]);

// Mapping, section 4: inverse trilinear with the same weights w_ic; adds
// w_ic * values[k] to cellSums[c*stride + k] for k < ncomp (ghost weights
// are folded back onto their mirror cells, so nothing is lost at walls).
void mapComponents(const Grid& grid, const ParticleStencil& s, const double* values, int ncomp, double* cellSums,
                   int stride);

// Solids fraction, eq. 18: eps_s,c = (1/V_cell) sum_i w_ic V_i. epsS has
// numCells entries and is overwritten.
void mapSolidsFraction(const Grid& grid, const ParticleStencil* stencils, ConstScalarView particleVolume,
                       double* epsS);

// Particle volume 4/3 pi r^3.
double sphereVolume(double radius);

}  // namespace cpm
