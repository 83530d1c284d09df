// cpm-core: the collision update's operators on a PolyMesh (issue 29).
#include "cpm/poly_operators.hpp"

#include <algorithm>

namespace cpm {

std::vector<double> linearWeights(const PolyMesh& mesh) {
  std::vector<double> w(mesh.numInternalFaces());
  for (std::size_t f = 0; f < w.size(); ++f) {
    const Vec3 s = mesh.faceArea(f);
    const Vec3 cp = mesh.cellCentre(static_cast<std::size_t>(mesh.owner(f)));
    const Vec3 cn = mesh.cellCentre(static_cast<std::size_t>(mesh.neighbour(f)));
    w[f] = s.dot(cn - mesh.faceCentre(f)) / s.dot(cn - cp);
  }
  return w;
}

void polyFaceNormalGradient(const PolyMesh& mesh, const double* field, double* out) {
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    if (f >= mesh.numInternalFaces()) {   // zero-gradient walls (section 7a)
      out[f] = 0.0;
      continue;
    }
    const std::size_t p = static_cast<std::size_t>(mesh.owner(f)), n = static_cast<std::size_t>(mesh.neighbour(f));
    const Vec3 normal = mesh.faceArea(f).normalized();
    out[f] = (field[n] - field[p]) / normal.dot(mesh.cellCentre(n) - mesh.cellCentre(p));
  }
}

void polyViscousCellForces(const PolyMesh& mesh, const std::vector<double>& weights, const double* tau,
                           const double* epsS, WallFaceStress wallStress, double* force) {
  std::fill(force, force + 3 * mesh.numCells(), 0.0);
  const auto add = [&](std::size_t c, const double* stress, const Vec3& s, double sign) {
    for (int b = 0; b < 3; ++b)
      force[3 * c + b] += sign * (stress[3 * b] * s[0] + stress[3 * b + 1] * s[1] + stress[3 * b + 2] * s[2]);
  };
  double face[9];
  for (std::size_t f = 0; f < mesh.numFaces(); ++f) {
    const Vec3 s = mesh.faceArea(f);   // out of the owner
    const std::size_t p = static_cast<std::size_t>(mesh.owner(f));
    if (f < mesh.numInternalFaces()) {
      const std::size_t n = static_cast<std::size_t>(mesh.neighbour(f));
      const double w = weights[f];
      for (int k = 0; k < 9; ++k) face[k] = w * tau[9 * p + k] + (1.0 - w) * tau[9 * n + k];
      add(p, face, s, 1.0);
      add(n, face, s, -1.0);
    } else if (wallStress == WallFaceStress::AdjacentCell) {
      add(p, tau + 9 * p, s, 1.0);
    }
  }
  for (std::size_t c = 0; c < mesh.numCells(); ++c)
    if (!(epsS[c] > 0.0)) force[3 * c] = force[3 * c + 1] = force[3 * c + 2] = 0.0;   // nothing to carry it [choice]
}

}  // namespace cpm
