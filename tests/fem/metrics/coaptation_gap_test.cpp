// Coaptation gap on cuts (fem/metrics/coaptation_gap.hpp) on leaflets with known answers:
// two flat strips side by side g apart leave g in every cut (the prisms end in flat walls);
// a strip lying a height delta over another (a window opening sideways, closed as seen
// from above) leaves delta - h, and none when delta <= h; the ROA's trough leaflets
// (tests/fem/metrics/orifice_test_meshes.hpp) leave g - h sin(tau), tau the slope of their
// free-edge cells (the upper corners of the walls lean in), concave and convex; a cut past
// the leaflets' ends has no sides; a rigid motion of the whole leaves the answer; the
// sections' heights above a plane (the billow profile) are those of the strips.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fem/metrics/coaptation_gap.hpp"
#include "tests/fem/metrics/orifice_test_meshes.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

constexpr double kThickness = 0.396;  // DESIGN.md §2 [mm]

struct Sides {
  test::LeafletCase leaflets;
  std::vector<int> a, b;
};

/// Adds to `mesh` the flat strip x in [-length/2, length/2], y in [y0, y1] at height z,
/// cells x cells quads; returns its shells.
std::vector<int> add_strip(Mesh* mesh, double length, double y0, double y1, double z, int cells) {
  const int first = mesh->node_count();
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      mesh->nodes.emplace_back(-0.5 * length + length * i / cells, y0 + (y1 - y0) * j / cells, z);
  std::vector<int> shells;
  auto node = [&](int i, int j) { return first + j * (cells + 1) + i; };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      shells.push_back(static_cast<int>(mesh->shells.size()));
      mesh->shells.push_back({{node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}});
    }
  return shells;
}

/// The troughs' leaflet A (first half of the shells) and leaflet B.
Sides trough_sides(const test::LeafletCase& troughs) {
  Sides sides;
  sides.leaflets = troughs;
  const int half = static_cast<int>(troughs.shells.size()) / 2;
  for (int e = 0; e < 2 * half; ++e) (e < half ? sides.a : sides.b).push_back(e);
  return sides;
}

CoaptationGapProfile profile_of(const Sides& sides, const Vec3& start, const Vec3& end,
                                double spacing = 0.1) {
  return coaptation_gap_profile(sides.leaflets.mesh, sides.leaflets.mesh.reference_positions(),
                                sides.a, sides.b, start, end, kThickness, spacing);
}

/// Two 16 mm strips in z = 0, A over y in [0.75, 6] and B over [-6, -0.75]: 1.5 mm apart.
Sides strips_side_by_side() {
  Sides sides;
  sides.a = add_strip(&sides.leaflets.mesh, 16.0, 0.75, 6.0, 0.0, 16);
  sides.b = add_strip(&sides.leaflets.mesh, 16.0, -6.0, -0.75, 0.0, 16);
  return sides;
}

TEST(CoaptationGap, StripsSideBySideLeaveTheirGapInEveryCut) {
  // 16 mm long, 1.5 mm apart: 24 mm^2, every cut open by 1.5 mm between the walls.
  const Sides sides = strips_side_by_side();
  const CoaptationGapProfile p = profile_of(sides, Vec3(-8, 0, 0), Vec3(8, 0, 0));
  ASSERT_EQ(p.cuts.size(), 160u);
  for (const CoaptationCut& cut : p.cuts) {
    ASSERT_TRUE(cut.sides_present);
    EXPECT_NEAR(cut.gap, 1.5, 1e-9);
    EXPECT_NEAR(cut.point_a.y(), 0.75, 1e-9);  // on A's wall, straight across from B's
    EXPECT_NEAR(cut.point_b.y(), -0.75, 1e-9);
    EXPECT_NEAR(cut.point_a.z(), cut.point_b.z(), 1e-9);
    EXPECT_LE(std::abs(cut.point_a.z()), 0.5 * kThickness + 1e-9);
  }
  EXPECT_NEAR(p.area_mm2, 24.0, 1e-6);
  EXPECT_NEAR(p.area_cm2, 0.24, 1e-8);
  EXPECT_NEAR(p.open_length, 16.0, 1e-9);
}

TEST(CoaptationGap, AStripOverAnotherLeavesASidewaysWindow) {
  // B overlaps A by 2 mm as seen from above, delta = 1 mm higher: closed along the axis,
  // open sideways by delta - h.
  Sides sides;
  sides.a = add_strip(&sides.leaflets.mesh, 10.0, 0.0, 5.0, 0.0, 10);
  sides.b = add_strip(&sides.leaflets.mesh, 10.0, -5.0, 2.0, 1.0, 14);
  const CoaptationGapProfile p = profile_of(sides, Vec3(-5, 0, 0), Vec3(5, 0, 0), 0.25);
  ASSERT_EQ(p.cuts.size(), 40u);
  for (const CoaptationCut& cut : p.cuts) EXPECT_NEAR(cut.gap, 1.0 - kThickness, 1e-9);
  // Without a plane, no heights; with the plane z = -0.5 (up +z), B billows 1.5 above it.
  EXPECT_TRUE(std::isinf(p.highest_b));
  const CoaptationGapProfile heights = coaptation_gap_profile(
      sides.leaflets.mesh, sides.leaflets.mesh.reference_positions(), sides.a, sides.b,
      Vec3(-5, 0, 0), Vec3(5, 0, 0), kThickness, 0.25, Vec3(0, 0, -0.5), Vec3(0, 0, 2));
  for (const CoaptationCut& cut : heights.cuts) {
    EXPECT_NEAR(cut.height_a, 0.5, 1e-9);
    EXPECT_NEAR(cut.height_b, 1.5, 1e-9);
  }
  EXPECT_NEAR(heights.highest_a, 0.5, 1e-9);
  EXPECT_NEAR(heights.highest_b, 1.5, 1e-9);
  EXPECT_NEAR(heights.area_mm2, p.area_mm2, 1e-12);  // the plane changes nothing else
  EXPECT_NEAR(p.area_mm2, 10.0 * (1.0 - kThickness), 1e-6);
  // Resting on each other (delta = h) or pressed into each other (delta < h): closed.
  for (const double delta : {kThickness, 0.5 * kThickness}) {
    Sides resting;
    resting.a = add_strip(&resting.leaflets.mesh, 10.0, 0.0, 5.0, 0.0, 10);
    resting.b = add_strip(&resting.leaflets.mesh, 10.0, -5.0, 2.0, delta, 14);
    const CoaptationGapProfile closed = profile_of(resting, Vec3(-5, 0, 0), Vec3(5, 0, 0), 0.25);
    EXPECT_LE(closed.area_mm2, 1e-9) << delta;
    EXPECT_EQ(closed.open_length > 0.0, false) << delta;
  }
}

/// Slope [rad] of the free-edge cells of trough_pair's leaflet A (row j = 0 to j = 1).
double free_edge_slope(const test::LeafletCase& troughs, int cells_x) {
  const Vec3 edge = troughs.mesh.nodes[0], next = troughs.mesh.nodes[cells_x + 1];
  return std::atan2(std::abs(next.z() - edge.z()), std::abs(next.y() - edge.y()));
}

TEST(CoaptationGap, TroughsLeaveTheirGapLessTheLeanOfTheirWalls) {
  // Concave troughs, nearly horizontal at the free edges, and convex ones sloping down
  // into the gap: each wall's upper corner leans in by (h/2) sin(tau).
  for (const bool convex : {false, true}) {
    const double gap = convex ? 2.0 : 1.5;
    const test::LeafletCase troughs =
        test::trough_pair(10.0, 6.0, convex ? 3.0 : 4.0, gap, 20, 48, 0.0, convex);
    const double tau = free_edge_slope(troughs, 20);
    const CoaptationGapProfile p =
        profile_of(trough_sides(troughs), Vec3(-5, 0, 0), Vec3(5, 0, 0), 0.5);
    ASSERT_EQ(p.cuts.size(), 20u);
    for (const CoaptationCut& cut : p.cuts)
      EXPECT_NEAR(cut.gap, gap - kThickness * std::sin(tau), 1e-9) << convex;
    if (convex) {
      EXPECT_GT(tau, 0.5);  // the case tests a real lean
    }
  }
}

TEST(CoaptationGap, CutsBeyondTheLeafletsHaveNoSides) {
  // The line runs 4 mm past each end of the 16 mm strips: 40 of 240 cuts on each side
  // find no leaflet, gap 0, and the area is still 16 x 1.5.
  const Sides sides = strips_side_by_side();
  const CoaptationGapProfile p = profile_of(sides, Vec3(-12, 0, 0), Vec3(12, 0, 0));
  ASSERT_EQ(p.cuts.size(), 240u);
  int without = 0;
  for (const CoaptationCut& cut : p.cuts)
    if (!cut.sides_present) {
      ++without;
      EXPECT_EQ(cut.gap, 0.0);
    }
  EXPECT_EQ(without, 80);
  EXPECT_NEAR(p.area_mm2, 24.0, 1e-6);
}

TEST(CoaptationGap, IsInvariantUnderARigidMotion) {
  const test::LeafletCase troughs = test::trough_pair(16.0, 6.0, 4.0, 1.5, 32, 16);
  Sides sides = trough_sides(troughs);
  const double expected = 1.5 - kThickness * std::sin(free_edge_slope(troughs, 32));
  const Mat3 rotation =
      Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const Vec3 shift(3.0, -1.0, 20.0);
  for (Vec3& node : sides.leaflets.mesh.nodes) node = rotation * node + shift;
  const CoaptationGapProfile p =
      profile_of(sides, rotation * Vec3(-8, 0, 0) + shift, rotation * Vec3(8, 0, 0) + shift);
  for (const CoaptationCut& cut : p.cuts) EXPECT_NEAR(cut.gap, expected, 1e-9);
  EXPECT_NEAR(p.area_mm2, 16.0 * expected, 1e-6);
}

TEST(CoaptationGap, RefusesBadInput) {
  const Sides sides = trough_sides(test::trough_pair(16.0, 6.0, 4.0, 1.5, 8, 4));
  const Mesh& mesh = sides.leaflets.mesh;
  const VectorXd x = mesh.reference_positions();
  const Vec3 a(-8, 0, 0), b(8, 0, 0);
  EXPECT_EQ(
      test::config_error_key([&] { coaptation_gap_profile(mesh, x, {}, sides.b, a, b, 0.4, 0.1); }),
      "coaptation_gap.side_a");
  EXPECT_EQ(test::config_error_key(
                [&] { coaptation_gap_profile(mesh, x, sides.a, {100000}, a, b, 0.4, 0.1); }),
            "coaptation_gap.side_b");
  EXPECT_EQ(test::config_error_key(
                [&] { coaptation_gap_profile(mesh, x, sides.a, sides.b, a, a, 0.4, 0.1); }),
            "coaptation_gap.line");
  EXPECT_EQ(test::config_error_key(
                [&] { coaptation_gap_profile(mesh, x, sides.a, sides.b, a, b, 0.0, 0.1); }),
            "coaptation_gap.thickness");
  EXPECT_EQ(test::config_error_key(
                [&] { coaptation_gap_profile(mesh, x, sides.a, sides.b, a, b, 0.4, -1.0); }),
            "coaptation_gap.spacing");
}

}  // namespace
}  // namespace valveplan::fem
