// Cell sums and statistics on a PolyMesh (poly_statistics.hpp; issue 29):
// the Grid's on a uniform mesh, and a linear velocity field's gradient
// recovered in every cell of an O-grid cylinder.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpm/cell_statistics.hpp"
#include "cpm/grid.hpp"
#include "cpm/mapping.hpp"
#include "cpm/poly_statistics.hpp"
#include "poly_mesh_fixtures.hpp"

namespace cpm {
namespace {

struct Particles {
  std::vector<double> r, v, radius, mass;
  ParticleArrays view() {
    return {{r.data(), radius.size()}, {v.data(), radius.size()}, {radius.data(), radius.size()}, {mass.data(), radius.size()}};
  }
};

TEST(PolyStatistics, UniformMeshGivesTheGridsSumsAndFields) {
  const double h[3] = {0.005, 0.01, 0.01};   // Table 3's cells
  const Grid grid({0.0, 0.0, 0.0}, {3 * h[0], 5 * h[1], 6 * h[2]}, {3, 5, 6});
  const PolyMesh mesh(test::hexMesh(3, 5, 6, [&](double i, double j, double k) { return Vec3(h[0] * i, h[1] * j, h[2] * k); }));
  const PolyStencilMesh stencils(mesh);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  for (int i = 0; i < 3000; ++i) {
    for (int a = 0; a < 3; ++a) {
      p.r.push_back(grid.hi(a) * u(rng));
      p.v.push_back(u(rng) - 0.5);
    }
    p.radius.push_back(1.25e-3 * (0.8 + 0.4 * u(rng)));
    p.mass.push_back(2526.0 * sphereVolume(p.radius.back()));
  }
  const ParticleArrays view = p.view();
  std::vector<double> onGrid(kCellSumStride * grid.numCells()), onMesh(onGrid.size());
  accumulateCellSums(grid, view, onGrid.data(), nullptr);
  std::vector<std::int32_t> home(view.size(), -1);
  EXPECT_EQ(accumulatePolyCellSums(stencils, view, onMesh.data(), home.data()), 0u);
  for (std::size_t k = 0; k < onGrid.size(); ++k) EXPECT_NEAR(onMesh[k], onGrid[k], 1e-10 * std::abs(onGrid[k]) + 1e-19) << k;   // round-off of sums that cancel
  CellFields gridFields(grid.numCells()), meshFields;
  const StatisticsOptions options;
  finaliseCellStatistics(grid, onGrid.data(), options, gridFields);
  std::vector<double> packing;
  const std::vector<double> volumes = stencilVolumes(stencils, {}, 0.0);   // W_c: V_c on a uniform mesh
  const std::vector<double> edges = polyCellEdges(stencils);
  for (double e : edges) EXPECT_NEAR(e, grid.minSpacing(), 1e-15);
  finalisePolyCellStatistics(stencils, onMesh.data(), edges, volumes, options, meshFields, packing);
  for (std::size_t c = 0; c < grid.numCells(); ++c) {
    EXPECT_NEAR(meshFields.epsS[c], gridFields.epsS[c], 1e-12);
    EXPECT_NEAR(packing[c], gridFields.epsS[c], 1e-12);
    EXPECT_NEAR(meshFields.theta[c], gridFields.theta[c], 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(meshFields.solidsVelocity[3 * c + k], gridFields.solidsVelocity[3 * c + k], 1e-12);
    for (int k = 0; k < 9; ++k)
      EXPECT_NEAR(meshFields.velocityGradient[9 * c + k], gridFields.velocityGradient[9 * c + k], 1e-8);   // ~100 per s
  }
}

TEST(PolyStatistics, LinearVelocityFieldIsRecoveredInEveryCellOfAnOGrid) {
  // Eq. 15 on a cell of any shape: particles moving with u = u0 + A x give
  // grad u_s = A^T ((a, b) = d u_b / d x_a) in every cell that holds 4 or
  // more of them, and no fluctuation about the cell's linear field.
  const PolyMesh mesh(test::oGridCylinder(4, 3, 4, 0.03, 0.04));
  const PolyStencilMesh stencils(mesh);
  Mat3 A;
  A << 2.0, -1.0, 0.5, 0.3, -4.0, 1.0, -0.7, 0.2, 3.0;
  const Vec3 u0(0.1, -0.2, 0.3);
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  while (p.radius.size() < 20000) {
    const Vec3 x(0.03 * u(rng), 0.03 * u(rng), 0.02 + 0.02 * u(rng));
    if (mesh.cellOf(x.data()) < 0) continue;
    const Vec3 v = u0 + A * x;
    p.r.insert(p.r.end(), {x[0], x[1], x[2]});
    p.v.insert(p.v.end(), {v[0], v[1], v[2]});
    p.radius.push_back(1e-4);
    p.mass.push_back(1e-8);
  }
  const ParticleArrays view = p.view();
  std::vector<double> sums(kCellSumStride * mesh.numCells()), packing;
  std::vector<std::int32_t> home(view.size(), -1);
  ASSERT_EQ(accumulatePolyCellSums(stencils, view, sums.data(), home.data()), 0u);
  CellFields fields;
  const std::vector<double> W = stencilVolumes(stencils, {}, 0.0);
  finalisePolyCellStatistics(stencils, sums.data(), polyCellEdges(stencils), W, StatisticsOptions{}, fields, packing);
  int resolved = 0;
  for (std::size_t c = 0; c < mesh.numCells(); ++c) {
    if (fields.count[c] < 4) continue;
    ++resolved;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> gradient(&fields.velocityGradient[9 * c]);
    EXPECT_LT((gradient - A.transpose()).norm(), 1e-8 * A.norm()) << c;
    EXPECT_LT(fields.fluctuationTheta[c], 1e-12) << c;
  }
  EXPECT_EQ(resolved, static_cast<int>(mesh.numCells()));
}

}  // namespace
}  // namespace cpm
