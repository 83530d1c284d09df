// The collision update's operators on a PolyMesh (poly_operators.hpp; issue
// 29): the Grid's values on a uniform mesh, exactness for linear fields on a
// graded one, and conservation on a curved one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpm/collision.hpp"
#include "cpm/grid.hpp"
#include "cpm/poly_operators.hpp"
#include "poly_mesh_fixtures.hpp"

namespace cpm {
namespace {

// Table 3's cells (5 x 10 x 10 mm) on a 3 x 5 x 6 block, as a Grid and as a PolyMesh
const double kH[3] = {0.005, 0.01, 0.01};
Grid blockGrid() { return Grid({0.0, 0.0, 0.0}, {3 * kH[0], 5 * kH[1], 6 * kH[2]}, {3, 5, 6}); }
PolyMesh blockMesh() {
  return PolyMesh(test::hexMesh(3, 5, 6, [](double i, double j, double k) { return Vec3(kH[0] * i, kH[1] * j, kH[2] * k); }));
}

TEST(PolyOperators, ViscousForceOnAUniformMeshIsTheGrids) {
  const Grid grid = blockGrid();
  const PolyMesh mesh = blockMesh();
  ASSERT_EQ(mesh.numCells(), grid.numCells());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> tau(9 * grid.numCells()), eps(grid.numCells());
  for (auto& t : tau) t = u(rng);
  for (auto& e : eps) e = u(rng) > -0.6 ? 0.3 + 0.3 * u(rng) : 0.0;   // some empty cells
  const std::vector<double> w = linearWeights(mesh);
  for (double wi : w) EXPECT_NEAR(wi, 0.5, 1e-12);
  for (WallFaceStress wall : {WallFaceStress::AdjacentCell, WallFaceStress::Zero}) {
    std::vector<double> onGrid(3 * grid.numCells()), onMesh(3 * grid.numCells());
    viscousCellForces(grid, tau.data(), eps.data(), wall, onGrid.data());
    polyViscousCellForces(mesh, w, tau.data(), eps.data(), wall, onMesh.data());
    for (std::size_t k = 0; k < onGrid.size(); ++k) EXPECT_NEAR(onMesh[k], onGrid[k], 1e-15) << k;
  }
}

TEST(PolyOperators, ViscousForceOfALinearStressIsItsDivergenceOnAGradedMesh) {
  // tau_ba(x) = A_ba + B_ba . x: every interior cell gets V_c div tau
  // (linear interpolation is exact on the graded box's aligned centres).
  const int n[3] = {7, 3, 9};
  const PolyMesh mesh(test::hexMesh(n[0], n[1], n[2], test::gradedBox(n[0], n[1], n[2])));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double A[9], B[9][3];
  for (int k = 0; k < 9; ++k) {
    A[k] = u(rng);
    for (int d = 0; d < 3; ++d) B[k][d] = u(rng);
  }
  std::vector<double> tau(9 * mesh.numCells()), eps(mesh.numCells(), 0.5), force(3 * mesh.numCells());
  for (std::size_t c = 0; c < mesh.numCells(); ++c)
    for (int k = 0; k < 9; ++k) tau[9 * c + k] = A[k] + B[k][0] * mesh.cellCentre(c)[0] +
                                                  B[k][1] * mesh.cellCentre(c)[1] + B[k][2] * mesh.cellCentre(c)[2];
  polyViscousCellForces(mesh, linearWeights(mesh), tau.data(), eps.data(), WallFaceStress::AdjacentCell, force.data());
  int interior = 0;
  for (int k = 1; k < n[2] - 1; ++k)
    for (int j = 1; j < n[1] - 1; ++j)
      for (int i = 1; i < n[0] - 1; ++i, ++interior) {
        const std::size_t c = static_cast<std::size_t>(i + n[0] * (j + n[1] * k));
        for (int b = 0; b < 3; ++b) {   // (div tau)_b = sum_a d tau_ba / d x_a
          const double divergence = B[3 * b][0] + B[3 * b + 1][1] + B[3 * b + 2][2];
          EXPECT_NEAR(force[3 * c + b], mesh.cellVolume(c) * divergence, 1e-12 * mesh.cellVolume(c) * 10) << c;
        }
      }
  EXPECT_GT(interior, 10);
}

TEST(PolyOperators, ViscousForcesSumToTheBoundaryOnACurvedMesh) {
  // Internal faces cancel in pairs: the total is the boundary faces' own,
  // and with traction-free walls (Zero) it is 0 (momentum conserved).
  const PolyMesh mesh(test::hexMesh(8, 8, 4, test::cylinder(8, 4, 0.05, 0.1)));
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> tau(9 * mesh.numCells()), eps(mesh.numCells(), 0.4), force(3 * mesh.numCells());
  for (auto& t : tau) t = u(rng);
  polyViscousCellForces(mesh, linearWeights(mesh), tau.data(), eps.data(), WallFaceStress::Zero, force.data());
  Vec3 total = Vec3::Zero(), scale = Vec3::Zero();
  for (std::size_t c = 0; c < mesh.numCells(); ++c)
    for (int b = 0; b < 3; ++b) {
      total[b] += force[3 * c + b];
      scale[b] += std::abs(force[3 * c + b]);
    }
  for (int b = 0; b < 3; ++b) EXPECT_LT(std::abs(total[b]), 1e-13 * scale[b]);
}

TEST(PolyOperators, FaceNormalGradientIsTheGridsDifferenceAndExactForLinearFields) {
  const PolyMesh uniform = blockMesh();
  std::vector<double> field(uniform.numCells()), grad(uniform.numFaces());
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& f : field) f = u(rng);
  polyFaceNormalGradient(uniform, field.data(), grad.data());
  for (std::size_t f = 0; f < uniform.numFaces(); ++f) {
    if (f >= uniform.numInternalFaces()) {
      EXPECT_EQ(grad[f], 0.0);   // zero-gradient walls
      continue;
    }
    const std::size_t p = static_cast<std::size_t>(uniform.owner(f)), n = static_cast<std::size_t>(uniform.neighbour(f));
    const Vec3 d = uniform.cellCentre(n) - uniform.cellCentre(p);
    int a = 0;
    d.cwiseAbs().maxCoeff(&a);
    EXPECT_NEAR(grad[f], (field[n] - field[p]) / kH[a], 1e-12 * std::abs(field[n] - field[p]) / kH[a] + 1e-15);
  }
  // a linear field on the graded box: its gradient along each face's normal
  const PolyMesh graded(test::hexMesh(7, 3, 9, test::gradedBox(7, 3, 9)));
  const Vec3 g(0.7, -1.3, 2.1);
  std::vector<double> linear(graded.numCells()), normalGradient(graded.numFaces());
  for (std::size_t c = 0; c < graded.numCells(); ++c) linear[c] = 3.0 + g.dot(graded.cellCentre(c));
  polyFaceNormalGradient(graded, linear.data(), normalGradient.data());
  for (std::size_t f = 0; f < graded.numInternalFaces(); ++f)
    EXPECT_NEAR(normalGradient[f], g.dot(graded.faceArea(f).normalized()), 1e-12);
}

}  // namespace
}  // namespace cpm
