// Verification of BendingTerm: a flat plate wrapped isometrically onto a cylinder of radius
// R stores D/(2 R^2) per unit area; pure twist stores D tau^2 on quads; the reference shape
// and its rigid motions store nothing; input validation. (Derivatives: the FD suite.)
//
// Measured ratios E / (D A / (2 R^2)), 10 x 10 mm plate, R = 20 mm (n cells per side):
//   quads, any orientation of the grid:      n = 20: 0.950, n = 40: 0.975 (= (n-1)/n: the
//                                             half strips missing along the free edges);
//   right triangles aligned with the axis:   n = 40: 0.975 (both diagonal patterns);
//   equilateral triangles (n = 40):          0.987; jittered by 0.15 side: 1.027;
//   mesh dependence of triangles (n = 40):   right triangles at 0.3 rad: 0.74 (rising) and
//                                             1.14 (alternating); alternating at 45°: 1.49;
//                                             equilateral jittered by 0.3 side: 1.19;
//                                             tri/quad checkerboard at 0.3 rad: 0.78;
//   with Grinspun's strip factor m = 3:      3x the above (2.93 for aligned right triangles).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "fem/core/check.hpp"
#include "fem/terms/bending_term.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/finite_difference.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::test {
namespace {

using fem::BendingParameters;
using fem::BendingTerm;
using fem::Mesh;
using fem::Vec3;
using fem::VectorXd;

constexpr double kRadius = 20.0;  // [mm]

double total_area(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& e : mesh.shells) {
    const auto p = [&](int k) { return mesh.nodes[e.nodes[k]]; };
    area += e.is_quad() ? 0.5 * (p(2) - p(0)).cross(p(3) - p(1)).norm()
                        : 0.5 * (p(1) - p(0)).cross(p(2) - p(0)).norm();
  }
  return area;
}

/// E / (D A / (2 R^2)) after rotating the flat mesh by `angle` in its plane and wrapping it
/// onto the cylinder (axis along y).
double cylinder_ratio(const Mesh& mesh, double angle,
                      const BendingParameters& parameters = {0.4, 0.6, 0.5}) {
  const BendingTerm term(mesh, all_shells(mesh), parameters);
  const double c = std::cos(angle), s = std::sin(angle);
  const VectorXd x = map_positions(mesh.reference_positions(), [&](const Vec3& p) {
    return wrap_onto_cylinder(Vec3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), 0.0), kRadius);
  });
  const double exact = term.flexural_rigidity() * total_area(mesh) / (2.0 * kRadius * kRadius);
  return term.evaluate(x, nullptr, nullptr) / exact;
}

TEST(BendingParameters, FlexuralRigidityIsEh3Over12OneMinusNuSquared) {
  const BendingParameters leaflet{0.396, 0.6, 0.5};
  EXPECT_NEAR(leaflet.flexural_rigidity(), 0.6 * std::pow(0.396, 3) / (12.0 * 0.75), 1e-15);
  EXPECT_NEAR(leaflet.flexural_rigidity(), 4.140e-3, 1e-6);  // [N mm]
}

TEST(BendingCylinder, QuadGridIsExactUpToTheFreeEdgesForAnyOrientation) {
  for (double angle : {0.0, 0.3, std::numbers::pi / 4.0}) {
    const double coarse = cylinder_ratio(rectangle_quad_mesh(20, 20, 10, 10), angle);
    const double fine = cylinder_ratio(rectangle_quad_mesh(40, 40, 10, 10), angle);
    EXPECT_NEAR(coarse, 19.0 / 20.0, 2e-3) << "angle " << angle;
    EXPECT_NEAR(fine, 39.0 / 40.0, 2e-3) << "angle " << angle;
    EXPECT_NEAR(fine, 1.0, 0.03) << "angle " << angle;
  }
}

TEST(BendingCylinder, TriangleMeshesWithinAFewPercent) {
  EXPECT_NEAR(cylinder_ratio(rectangle_triangle_mesh(40, 40, 10, 10), 0.0), 0.975, 2e-3);
  EXPECT_NEAR(cylinder_ratio(rectangle_triangle_mesh(40, 40, 10, 10, Diagonal::alternating), 0.0),
              0.975, 2e-3);
  const Mesh equilateral = equilateral_triangle_mesh(40, 10.0);
  for (double angle : {0.0, 0.3, std::numbers::pi / 4.0, std::numbers::pi / 2.0})
    EXPECT_NEAR(cylinder_ratio(equilateral, angle), 1.0, 0.025) << "angle " << angle;
  EXPECT_NEAR(cylinder_ratio(equilateral_triangle_mesh(40, 10.0, 0.15), 0.0), 1.0, 0.04);
}

// Known weakness of hinges on triangles: the stiffness depends on the edge directions. These
// bounds pin the measured values so that a change of the model shows up here.
TEST(BendingCylinder, TriangleMeshDependenceIsBounded) {
  EXPECT_NEAR(cylinder_ratio(rectangle_triangle_mesh(40, 40, 10, 10), 0.3), 0.743, 0.01);
  EXPECT_NEAR(cylinder_ratio(rectangle_triangle_mesh(40, 40, 10, 10, Diagonal::alternating), 0.3),
              1.138, 0.01);
  EXPECT_NEAR(cylinder_ratio(rectangle_triangle_mesh(40, 40, 10, 10, Diagonal::alternating),
                             std::numbers::pi / 4.0),
              1.488, 0.01);
  EXPECT_NEAR(cylinder_ratio(equilateral_triangle_mesh(40, 10.0, 0.3), 0.0), 1.19, 0.02);
  EXPECT_NEAR(cylinder_ratio(rectangle_mixed_mesh(40, 40, 10, 10), 0.0), 0.975, 2e-3);
  EXPECT_NEAR(cylinder_ratio(rectangle_mixed_mesh(40, 40, 10, 10), 0.3), 0.781, 0.01);
}

TEST(BendingCylinder, GrinspunStripFactorThreeIsThreeTimesTooStiff) {
  BendingParameters grinspun{0.4, 0.6, 0.5};
  grinspun.triangle_strip_factor = 3.0;
  const Mesh mesh = rectangle_triangle_mesh(40, 40, 10, 10);
  EXPECT_NEAR(cylinder_ratio(mesh, 0.0, grinspun), 3.0 * cylinder_ratio(mesh, 0.0), 1e-9);
  EXPECT_NEAR(cylinder_ratio(equilateral_triangle_mesh(40, 10.0), 0.0, grinspun), 2.96, 0.02);
}

// z = tau x y (twist) and z = tau (x^2 - y^2)/2 (the same curvature rotated by 45 degrees)
// both have |K|^2 = 2 tau^2: the hinges store D/2 |K|^2 A = D tau^2 A on quads.
TEST(BendingTwist, QuadGridStoresTheTwistEnergyInEveryFrame) {
  const int n = 40;
  const Mesh mesh = rectangle_quad_mesh(n, n, 10, 10);
  const BendingTerm term(mesh, all_shells(mesh), 0.4, 0.6, 0.5);
  const double tau = 0.005;  // [1/mm]
  const double exact = term.flexural_rigidity() * tau * tau * 100.0;
  const VectorXd twist = map_positions(mesh.reference_positions(), [&](const Vec3& p) {
    return Vec3(p.x(), p.y(), tau * (p.x() - 5.0) * (p.y() - 5.0));
  });
  const VectorXd saddle = map_positions(mesh.reference_positions(), [&](const Vec3& p) {
    const double u = p.x() - 5.0, v = p.y() - 5.0;
    return Vec3(p.x(), p.y(), 0.5 * tau * (u * u - v * v));
  });
  EXPECT_NEAR(term.evaluate(twist, nullptr, nullptr) / exact, 39.0 / 40.0, 5e-3);
  EXPECT_NEAR(term.evaluate(saddle, nullptr, nullptr) / exact, 39.0 / 40.0, 5e-3);
}

TEST(BendingRest, CurvedReferenceAndItsRigidMotionsStoreNothing) {
  const auto curve = [](const Vec3& p) { return wrap_onto_cylinder(p, 3.0); };
  const Mesh meshes[] = {with_mapped_nodes(rectangle_quad_mesh(4, 3, 4, 3), curve),
                         with_mapped_nodes(rectangle_triangle_mesh(4, 3, 4, 3), curve),
                         with_mapped_nodes(rectangle_mixed_mesh(4, 3, 4, 3), curve)};
  std::mt19937 rng(3);
  for (const Mesh& mesh : meshes) {
    const BendingTerm term(mesh, all_shells(mesh), 0.4, 0.6, 0.5);
    const VectorXd reference = mesh.reference_positions();
    VectorXd g = VectorXd::Zero(reference.size());
    EXPECT_EQ(term.evaluate(reference, &g, nullptr), 0.0);
    EXPECT_EQ(g.norm(), 0.0);

    // Scale of a genuine bending state, to judge "zero" after a rigid motion.
    VectorXd g_bent = VectorXd::Zero(reference.size());
    const double e_bent = term.evaluate(perturbed(reference, 0.05, rng), &g_bent, nullptr);
    ASSERT_GT(e_bent, 0.0);
    const VectorXd moved = rigidly_moved(reference, {1, -2, 0.5}, 2.1, {3, -4, 5});
    g.setZero();
    EXPECT_LT(term.evaluate(moved, &g, nullptr), 1e-20 * e_bent);
    EXPECT_LT(g.norm(), 1e-9 * g_bent.norm());
  }
}

TEST(BendingRest, HessianAtReferenceIsSymmetricPsdWithRigidNullSpace) {
  const Mesh mesh = with_mapped_nodes(rectangle_mixed_mesh(3, 3, 3, 3),
                                      [](const Vec3& p) { return wrap_onto_cylinder(p, 4.0); });
  const BendingTerm term(mesh, all_shells(mesh), 0.4, 0.6, 0.5);
  const Eigen::MatrixXd h = dense_hessian(term, mesh.reference_positions());
  EXPECT_LT((h - h.transpose()).norm(), 1e-14 * h.norm());
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues();
  EXPECT_GT(eigenvalues.minCoeff(), -1e-12 * eigenvalues.maxCoeff());
  // Rigid translations and rotations are null vectors.
  const VectorXd x = mesh.reference_positions();
  for (int axis = 0; axis < 3; ++axis) {
    VectorXd translation = VectorXd::Zero(x.size());
    VectorXd rotation = VectorXd::Zero(x.size());
    for (int a = 0; a < mesh.node_count(); ++a) {
      translation[3 * a + axis] = 1.0;
      rotation.segment<3>(3 * a) = Vec3::Unit(axis).cross(Vec3(x.segment<3>(3 * a)));
    }
    EXPECT_LT((h * translation).norm(), 1e-12 * h.norm() * translation.norm());
    EXPECT_LT((h * rotation).norm(), 1e-12 * h.norm() * rotation.norm());
  }
}

TEST(BendingHinges, OneHingePerInteriorEdge) {
  const int n = 3;
  EXPECT_EQ(BendingTerm(rectangle_quad_mesh(n, n, 1, 1),
                        all_shells(rectangle_quad_mesh(n, n, 1, 1)), 0.4, 0.6, 0.5)
                .hinge_count(),
            2 * n * (n - 1));
  const Mesh triangles = rectangle_triangle_mesh(n, n, 1, 1);
  EXPECT_EQ(BendingTerm(triangles, all_shells(triangles), 0.4, 0.6, 0.5).hinge_count(),
            3 * n * n - 2 * n);
  // Only the listed elements take part: one element has no hinge.
  EXPECT_EQ(BendingTerm(triangles, {0}, 0.4, 0.6, 0.5).hinge_count(), 0);
}

/// Two flat triangles sharing the unit edge (0,0,0)-(1,0,0), apexes at y = +1 and -1
/// (node 3 is the one the tests fold).
Mesh unit_edge_hinge() {
  Mesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}};
  mesh.shells.resize(2);
  mesh.shells[0].nodes = {0, 1, 2, -1};
  mesh.shells[1].nodes = {1, 0, 3, -1};
  return mesh;
}

TEST(BendingHinges, AngleIsTheSignedFoldAngle) {
  const Mesh mesh = unit_edge_hinge();
  const BendingTerm term(mesh, {0, 1}, 0.4, 0.6, 0.5);
  const double fold = 0.7;  // rotate node 3 about the x axis (the shared edge)
  for (double sign : {1.0, -1.0}) {
    VectorXd x = mesh.reference_positions();
    x.segment<3>(9) = Vec3(0.5, -std::cos(fold), sign * std::sin(fold));
    const std::vector<double> angles = term.hinge_angle_changes(x);
    ASSERT_EQ(angles.size(), 1u);
    EXPECT_NEAR(std::abs(angles[0]), fold, 1e-14);
    // E = k theta^2 with k = D |e|^2 m / (2 (A_A + A_B)), m = 1, |e| = 1, A = 0.5 each.
    const double k = term.flexural_rigidity() / 2.0;
    EXPECT_NEAR(term.hinge_stiffnesses()[0], k, 1e-15);
    EXPECT_NEAR(term.evaluate(x, nullptr, nullptr), k * fold * fold, 1e-15);
  }
  // Folding up and down give opposite signs.
  VectorXd up = mesh.reference_positions(), down = up;
  up.segment<3>(9) = Vec3(0.5, -std::cos(fold), std::sin(fold));
  down.segment<3>(9) = Vec3(0.5, -std::cos(fold), -std::sin(fold));
  EXPECT_LT(term.hinge_angle_changes(up)[0] * term.hinge_angle_changes(down)[0], 0.0);
}

// A hinge folded past pi through accepted states keeps its sign and keeps stiffening; a
// wrapped angle would jump to -pi there and its moment would flip (the closure of a valve
// stalled on such a fold: a 0.02 N jump in the residual for a 3e-4 mm move).
TEST(BendingHinges, FoldPastPiIsUnwrappedAboutTheAcceptedState) {
  const Mesh mesh = unit_edge_hinge();
  BendingTerm term(mesh, {0, 1}, 0.4, 0.6, 0.5);
  const auto folded = [&](double angle) {
    VectorXd x = mesh.reference_positions();
    x.segment<3>(9) = Vec3(0.5, -std::cos(angle), std::sin(angle));
    return x;
  };
  const double k = term.flexural_rigidity() / 2.0;
  const double sign = term.hinge_angle_changes(folded(0.5))[0] > 0.0 ? 1.0 : -1.0;
  // Accept the fold step by step up to 0.95 pi, then go to 1.05 pi.
  for (double angle = 0.1; angle < 0.96 * std::numbers::pi; angle += 0.1)
    term.update_state(folded(angle));
  term.update_state(folded(0.95 * std::numbers::pi));
  const VectorXd beyond = folded(1.05 * std::numbers::pi);
  EXPECT_NEAR(term.hinge_angle_changes(beyond)[0], sign * 1.05 * std::numbers::pi, 1e-12);
  const double expected = k * std::pow(1.05 * std::numbers::pi, 2);
  EXPECT_NEAR(term.evaluate(beyond, nullptr, nullptr), expected, 1e-12 * expected);
  // The gradient is continuous across pi: on both sides it pushes the flap back open.
  VectorXd before = VectorXd::Zero(12), after = VectorXd::Zero(12);
  term.evaluate(folded(0.99 * std::numbers::pi), &before, nullptr);
  term.evaluate(folded(1.01 * std::numbers::pi), &after, nullptr);
  const auto rate = [&](double angle, const VectorXd& g) {  // dE/d(angle) through node 3
    return g.segment<3>(9).dot(Vec3(0.0, std::sin(angle), std::cos(angle)));
  };
  const double rate_before = rate(0.99 * std::numbers::pi, before);
  const double rate_after = rate(1.01 * std::numbers::pi, after);
  EXPECT_NEAR(rate_before, 2.0 * k * 0.99 * std::numbers::pi, 1e-9);
  EXPECT_NEAR(rate_after, 2.0 * k * 1.01 * std::numbers::pi, 1e-9);
  // Without the history (a fresh term) the same state reads as a fold of -0.95 pi.
  const BendingTerm fresh(mesh, {0, 1}, 0.4, 0.6, 0.5);
  EXPECT_NEAR(fresh.hinge_angle_changes(beyond)[0], -sign * 0.95 * std::numbers::pi, 1e-12);
}

TEST(BendingInput, RejectsBadParametersAndMeshes) {
  const Mesh mesh = rectangle_quad_mesh(2, 2, 1, 1);
  const auto all = all_shells(mesh);
  EXPECT_THROW(BendingTerm(mesh, all, 0.0, 0.6, 0.5), fem::ConfigError);
  EXPECT_THROW(BendingTerm(mesh, all, 0.4, -1.0, 0.5), fem::ConfigError);
  EXPECT_THROW(BendingTerm(mesh, all, 0.4, 0.6, 0.51), fem::ConfigError);
  EXPECT_THROW(BendingTerm(mesh, {0, 7}, 0.4, 0.6, 0.5), fem::ConfigError);

  Mesh repeated = mesh;
  repeated.shells[0].nodes = {0, 1, 1, 3};
  EXPECT_THROW(BendingTerm(repeated, all, 0.4, 0.6, 0.5), fem::ConfigError);

  Mesh fin = rectangle_triangle_mesh(1, 1, 1, 1);  // a third triangle on the diagonal 0-3
  fin.nodes.emplace_back(0.5, 0.5, 1.0);
  fem::ShellElement third;
  third.nodes = {0, 3, 4, -1};
  fin.shells.push_back(third);
  const auto error = config_error([&] { BendingTerm(fin, all_shells(fin), 0.4, 0.6, 0.5); });
  ASSERT_TRUE(error) << "non-manifold edge accepted";
  EXPECT_NE(std::string(error->what()).find("non-manifold"), std::string::npos);
}

}  // namespace
}  // namespace valveplan::test
