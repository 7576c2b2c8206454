// The surface barrier term (fem/terms/surface_barrier_term.hpp): its triangulation, the
// energy of one point over a triangle against the law, +inf at contact, and the continuous
// collision step limit: a sheet driven through another, a free edge driven edge-on into a
// sheet (the approach the Gauss-point contact misses), sliding at a constant gap, and many
// limited steps in a row that never let the sheets cross (fem/metrics/surface_intersections).
// The gradient and Hessian are in the finite-difference suite (tests/support/cases).
#include "fem/terms/surface_barrier_term.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fem/metrics/surface_intersections.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::fem {
namespace {

using test::all_shells;

/// A flat cells x cells quad sheet of edge `length` with its corner at `origin`, in the
/// plane of the unit vectors u and v.
std::vector<int> add_sheet(Mesh* mesh, int cells, double length, const Vec3& origin,
                           const Vec3& u = Vec3::UnitX(), const Vec3& v = Vec3::UnitY()) {
  const double h = length / cells;
  return test::append_sheet(mesh, origin, h * u, h * v, cells, cells);
}

/// The smallest distance over all pairs the barrier considers, by brute force over the
/// triangulation (within the barrier distance: the active pairs; else +inf).
double closest_pair(const SurfaceBarrierTerm& term, const VectorXd& x) {
  double closest = INFINITY;
  for (const BarrierPair& p : term.active_pairs(x)) closest = std::min(closest, p.distance);
  return closest;
}

/// x with the nodes from `first_node` on moved by `shift`.
VectorXd shifted(const VectorXd& x, int first_node, const Vec3& shift) {
  VectorXd y = x;
  for (int n = first_node; 3 * n < y.size(); ++n) y.segment<3>(3 * n) += shift;
  return y;
}

TEST(SurfaceBarrierTerm, TriangulatesQuadsAlongTheirFirstDiagonal) {
  Mesh mesh;
  add_sheet(&mesh, 2, 1.0, Vec3::Zero());
  const SurfaceBarrierTerm term(mesh, all_shells(mesh), {});
  EXPECT_EQ(term.vertex_count(), 9);
  EXPECT_EQ(term.triangle_count(), 8);
  EXPECT_EQ(term.edge_count(), 12 + 4);  // sides and one diagonal per quad
  // A flat sheet at rest: no pair within the barrier distance, zero energy.
  EXPECT_TRUE(term.active_pairs(mesh.reference_positions()).empty());
  EXPECT_EQ(term.evaluate(mesh.reference_positions(), nullptr, nullptr), 0.0);
}

TEST(SurfaceBarrierTerm, LeavesOutPairsOfShellsSharingANode) {
  // A strip of three unit quads A, B, C in a row (A and C share no node).
  Mesh mesh;
  for (int i = 0; i <= 3; ++i) {
    mesh.nodes.emplace_back(i, 0.0, 0.0);
    mesh.nodes.emplace_back(i, 1.0, 0.0);
  }
  for (int i = 0; i < 3; ++i) mesh.shells.push_back({{2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1}});
  const SurfaceBarrierTerm term(mesh, {0, 1, 2}, {});
  // A's corner 3 (node 1) pushed to 0.02 mm from A's own diagonal 0-2 (nodes 0-3): the two
  // triangles of one shell, left out.
  VectorXd x = mesh.reference_positions();
  x.segment<3>(3 * 1) = Vec3(0.5, 0.5 + 0.02 * std::sqrt(2.0), 0.0);
  EXPECT_TRUE(term.active_pairs(x).empty());
  EXPECT_EQ(term.evaluate(x, nullptr, nullptr), 0.0);
  // C folded back over A, 0.05 mm above it: pairs between A and C act; none involve B's
  // nodes against A or C (they share nodes with both).
  x = mesh.reference_positions();
  for (int n : {6, 7}) x.segment<3>(3 * n) = Vec3(0.3, mesh.nodes[n].y(), 0.05);
  for (int n : {4, 5}) x.segment<3>(3 * n) = Vec3(0.9, mesh.nodes[n].y(), 0.05);
  const std::vector<BarrierPair> pairs = term.active_pairs(x);
  ASSERT_FALSE(pairs.empty());
  for (const BarrierPair& p : pairs) {
    bool in_a = false, in_c = false;
    for (int n : p.nodes) {
      in_a = in_a || n <= 3;
      in_c = in_c || n >= 6;
    }
    EXPECT_TRUE(in_a && in_c) << "pair of nodes " << p.nodes[0] << " " << p.nodes[1] << " "
                              << p.nodes[2] << " " << p.nodes[3];
  }
}

TEST(SurfaceBarrierTerm, OnePointOverATriangleHasTheLawsEnergy) {
  Mesh mesh;
  // Built with the point 1 mm up (far in the reference: the full d^), evaluated 0.04 mm up.
  mesh.nodes = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, 1.0}, {0.5, 3.5, 2.5},
                {3.5, 0.5, 2.5}};
  mesh.shells = {{{0, 1, 2, -1}}, {{3, 4, 5, -1}}};
  const SurfaceBarrierTerm term(mesh, {0, 1}, {});
  VectorXd x = mesh.reference_positions();
  for (int n = 3; n < 6; ++n) x[3 * n + 2] -= 0.96;
  const std::vector<BarrierPair> pairs = term.active_pairs(x);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_FALSE(pairs[0].edge_edge);
  EXPECT_EQ(pairs[0].nodes[0], 3);
  EXPECT_NEAR(pairs[0].distance, 0.04, 1e-15);
  EXPECT_EQ(pairs[0].barrier_distance, 0.1);
  EXPECT_NEAR(term.evaluate(x, nullptr, nullptr), surface_barrier({}, 0.04 * 0.04).value, 1e-15);
  // The force on the point is along +z, -psi'(0.04).
  VectorXd g = VectorXd::Zero(x.size());
  term.evaluate(x, &g, nullptr);
  EXPECT_NEAR(g[3 * 3 + 2], 2.0 * 0.04 * surface_barrier({}, 0.04 * 0.04).first, 1e-12);
  EXPECT_NEAR(g.segment<2>(3 * 3).norm(), 0.0, 1e-15);
  // On the triangle: inadmissible.
  VectorXd touching = x;
  touching[3 * 3 + 2] = 0.0;
  EXPECT_TRUE(std::isinf(term.evaluate(touching, nullptr, nullptr)));
  EXPECT_EQ(term.max_step(touching, x), 0.0);
  // Built at 0.04 mm (neighbours in the reference): d^ = 0.02 mm, inactive at rest.
  Mesh close = mesh;
  for (int n = 3; n < 6; ++n) close.nodes[n].z() -= 0.96;
  const SurfaceBarrierTerm at_rest(close, {0, 1}, {});
  EXPECT_TRUE(at_rest.active_pairs(x).empty());
  EXPECT_EQ(at_rest.evaluate(x, nullptr, nullptr), 0.0);
  VectorXd closer = x;
  closer[3 * 3 + 2] = 0.015;
  ASSERT_EQ(at_rest.active_pairs(closer).size(), 1u);
  EXPECT_NEAR(at_rest.active_pairs(closer)[0].barrier_distance, 0.02, 1e-15);
}

TEST(SurfaceBarrierTerm, StepThroughASheetStopsAtHalfTheGap) {
  Mesh mesh;
  add_sheet(&mesh, 4, 2.0, Vec3::Zero());
  const int upper = mesh.node_count();
  add_sheet(&mesh, 4, 2.0, Vec3(0.1, 0.13, 0.3));
  const SurfaceBarrierTerm term(mesh, all_shells(mesh), {});
  const VectorXd x0 = mesh.reference_positions();
  const VectorXd x1 = shifted(x0, upper, Vec3(0.0, 0.0, -1.0));  // 0.7 mm below the lower
  const double alpha = term.max_step(x0, x1);
  // Target 0.05 mm (half of d^, the pair starting beyond d^): the gap 0.3 - alpha >= 0.05,
  // and conservative advancement stops within 10 % of the target.
  EXPECT_LE(alpha, 0.25 + 1e-12);
  EXPECT_GE(alpha, 0.245);
  const VectorXd x = x0 + alpha * (x1 - x0);
  EXPECT_GE(closest_pair(term, x), 0.05 - 1e-12);
  EXPECT_TRUE(shell_intersections(mesh, x).empty());
  // From there, a pair inside d^ may close half its own gap (the step moves the upper
  // sheet by `travel` in z).
  const double beta = term.max_step(x, x1);
  const double gap = 0.3 - alpha, travel = gap + 0.7;
  EXPECT_LE(beta * travel, 0.5 * gap + 1e-12);
  EXPECT_GE(beta * travel, 0.45 * gap);
  // Moving apart, or sliding at a gap beyond d^, is not limited.
  EXPECT_EQ(term.max_step(x, shifted(x, upper, Vec3(0.0, 0.0, 0.5))), 1.0);
  EXPECT_EQ(term.max_step(x0, shifted(x0, upper, Vec3(0.7, -0.4, 0.0))), 1.0);
}

TEST(SurfaceBarrierTerm, FreeEdgeDrivenEdgeOnIntoASheetIsStopped) {
  // A vertical sheet whose lower free edge sits 0.2 mm above a horizontal sheet, driven
  // 1 mm down: its pairs lie in its own plane, normal to the other sheet (the Gauss-point
  // contact's normal test drops such pairs), and only its edge nodes and edges come close.
  Mesh mesh;
  add_sheet(&mesh, 4, 2.0, Vec3::Zero());
  const int upper = mesh.node_count();
  add_sheet(&mesh, 3, 1.5, Vec3(0.27, 1.04, 0.2), Vec3::UnitX(), Vec3::UnitZ());
  const SurfaceBarrierTerm term(mesh, all_shells(mesh), {});
  const VectorXd x0 = mesh.reference_positions();
  const VectorXd x1 = shifted(x0, upper, Vec3(0.0, 0.0, -1.0));
  const double alpha = term.max_step(x0, x1);
  EXPECT_LE(alpha, 0.15 + 1e-12);
  EXPECT_GE(alpha, 0.14);
  EXPECT_TRUE(shell_intersections(mesh, x0 + alpha * (x1 - x0)).empty());
  EXPECT_FALSE(shell_intersections(mesh, x1).empty());
}

TEST(SurfaceBarrierTerm, LimitedStepsNeverCross) {
  // A tilted sheet driven through another in 40 steps of 0.1 mm, each cut by max_step:
  // the sheets approach but never cross, and the energy stays finite.
  Mesh mesh;
  add_sheet(&mesh, 5, 2.5, Vec3::Zero());
  const int upper = mesh.node_count();
  add_sheet(&mesh, 4, 2.0, Vec3(0.2, 0.3, 0.5), Vec3(1, 0, 0.3).normalized(),
            Vec3(0, 1, -0.2).normalized());
  const SurfaceBarrierTerm term(mesh, all_shells(mesh), {});
  VectorXd x = mesh.reference_positions();
  double shortest = 1.0;
  for (int step = 0; step < 40; ++step) {
    const VectorXd target = shifted(x, upper, Vec3(0.01, 0.0, -0.1));
    const double alpha = term.max_step(x, target);
    shortest = std::min(shortest, alpha);
    x += 0.9 * alpha * (target - x);
    ASSERT_TRUE(shell_intersections(mesh, x).empty()) << "step " << step;
    ASSERT_TRUE(std::isfinite(term.evaluate(x, nullptr, nullptr))) << "step " << step;
  }
  EXPECT_LT(shortest, 0.1);  // the limit did act
  EXPECT_GT(closest_pair(term, x), 0.0);
  EXPECT_LT(closest_pair(term, x), 0.01);  // and the sheets did come close
}

}  // namespace
}  // namespace valveplan::fem
