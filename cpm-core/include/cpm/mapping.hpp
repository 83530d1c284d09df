// cpm-core: mapping (particle -> grid) and interpolation (grid -> particle),
// docs/model.md section 4. One generic scheme for any number of components, so the
// LIGGGHTS fix and the OpenFOAM coupling map eps_s, U_s and K_c identically.
#pragma once

#include <cmath>
#include <cstddef>

#include "cpm/grid.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace cpm {

// acc[k] += w * v[k] for k < N: in SSE2 pairs where the target has them (every
// x86-64), else one by one. Each element gets the same multiply and add
// either way, so the results are bit-identical; the compiler does not pair
// these by itself when acc and v may alias.
template <int N>
inline void addScaled(double* acc, double w, const double* v) {
  int k = 0;
#if defined(__SSE2__)
  const __m128d wPair = _mm_set1_pd(w);
  for (; k + 2 <= N; k += 2)
    _mm_storeu_pd(acc + k, _mm_add_pd(_mm_loadu_pd(acc + k), _mm_mul_pd(wPair, _mm_loadu_pd(v + k))));
#endif
  for (; k < N; ++k) acc[k] += w * v[k];
}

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
    addScaled<NComp>(out, w, field + c * NComp);
  });
}
template <int NComp, int Stride>
inline void mapFixed(const Grid& grid, const ParticleStencil& s, const double* values, double* cellSums) {
  double v[NComp];   // a local copy: the sums never overwrite the values
  for (int k = 0; k < NComp; ++k) v[k] = values[k];
  forEachCorner(grid, s, [&](std::size_t c, double w) {   // section 4, inverse trilinear with folding
    addScaled<NComp>(cellSums + c * Stride, w, v);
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

// Particle volume 4/3 pi r^3 (inline: the hot loops compute it per particle
// rather than store it).
inline double sphereVolume(double radius) { return 4.0 / 3.0 * M_PI * radius * radius * radius; }

}  // namespace cpm
