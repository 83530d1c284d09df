// cpm-core: mapping and interpolation (docs/model.md section 4).
#include "cpm/mapping.hpp"

#include <algorithm>
#include <cmath>

namespace cpm {

double interpolateScalar(const Grid& grid, const ParticleStencil& s, const double* field) {
  double value;
  interpolateFixed<1>(grid, s, field, &value);   // section 4
  return value;
}

Vec3 interpolateVec3(const Grid& grid, const ParticleStencil& s, const double* field) {
  Vec3 value;
  interpolateFixed<3>(grid, s, field, value.data());
  return value;
}

Vec3 interpolateFaceVector(const Grid& grid, const ParticleStencil& s, const double* const faceField[3]) {
  Vec3 value = Vec3::Zero();
  for (int a = 0; a < 3; ++a)   // section 7a: [grad]_i from the faces
    forEachFaceNode(grid, s, a, [&](std::size_t f, double w) { value[a] += w * faceField[a][f]; });
  return value;
}

void mapComponents(const Grid& grid, const ParticleStencil& s, const double* values, int ncomp, double* cellSums,
                   int stride) {
  forEachCorner(grid, s, [&](std::size_t c, double w) {   // section 4, inverse trilinear with folding
    double* sum = cellSums + c * stride;
    for (int k = 0; k < ncomp; ++k) sum[k] += w * values[k];
  });
}

void mapSolidsFraction(const Grid& grid, const ParticleStencil* stencils, ConstScalarView particleVolume,
                       double* epsS) {
  std::fill(epsS, epsS + grid.numCells(), 0.0);
  for (std::size_t i = 0; i < particleVolume.n; ++i) mapFixed<1, 1>(grid, stencils[i], &particleVolume[i], epsS);
  const double invCellVolume = 1.0 / grid.cellVolume();   // eq. 18
  for (std::size_t c = 0; c < grid.numCells(); ++c) epsS[c] *= invCellVolume;
}

}  // namespace cpm
