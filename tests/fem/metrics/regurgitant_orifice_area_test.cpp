// Regurgitant orifice area (fem/metrics/regurgitant_orifice_area.hpp) on surfaces with
// orifices of known area: a flat disc with a 6 x 1 mm slit, two trough leaflets whose
// horizontal free edges leave a 16 x 1.5 mm gap (and convex ones whose sloped edges leave
// the documented g - h sin(alpha)), a saddle-bent, triangulated, rigidly moved slit disc,
// two slits as two regions, and closed surfaces (the disc without the slit, troughs with a
// gap below h, overlapping troughs) that must give zero; plus option checks and the time
// on a ~3000-element valve-sized pair.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fem/metrics/regurgitant_orifice_area.hpp"
#include "tests/fem/metrics/orifice_test_meshes.hpp"

namespace valveplan::fem {
namespace {

constexpr double kThickness = 0.396;  // DESIGN.md §2 [mm]

RoaResult roa_of(const test::LeafletCase& leaflets, const RoaOptions& options = {}) {
  return regurgitant_orifice_area(leaflets.mesh, leaflets.mesh.reference_positions(),
                                  leaflets.shells, leaflets.annulus, kThickness, options);
}

void print(const char* name, const RoaResult& r, double expected_mm2) {
  std::printf(
      "%s: ROA %.4f cm^2 (expected %.4f, %+.2f %%), %zu region(s), %zu patch cells, "
      "%d shrink iterations (largest last move %.2e mm), %.3f s\n",
      name, r.area_cm2, expected_mm2 / 100.0,
      expected_mm2 > 0 ? 100.0 * (r.area_mm2 / expected_mm2 - 1.0) : 0.0, r.regions.size(),
      r.patch.triangles.size(), r.shrink.iterations, r.shrink.last_largest_move, r.seconds);
}

TEST(RegurgitantOrificeArea, FlatDiscWithSlitGivesTheSlitArea) {
  // Radius 10 mm, 0.5 mm grid in the centre, slit |x| < 3, |y| < 0.5: 6 mm^2 = 0.06 cm^2.
  const test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 10, 3.0, 0.5);
  const RoaResult r = roa_of(disc);
  print("disc with 6 x 1 mm slit", r, 6.0);
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_TRUE(r.shrink.converged);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_NEAR(r.area_cm2 / 0.06, 1.0, 0.03);
  EXPECT_NEAR(r.regions[0].centroid.x(), 0.0, 0.1);
  EXPECT_NEAR(r.regions[0].centroid.y(), 0.0, 0.1);
  EXPECT_NEAR(std::abs(r.regions[0].direction.z()), 1.0, 1e-3);
  int confirmed = 0;
  for (const OrificeCell& c : r.cells) confirmed += c.confirmed;
  EXPECT_EQ(r.seed_cells, confirmed);
  EXPECT_GT(r.seed_cells, 2);  // a 6 x 1 mm slit straight across: not marginal
}

TEST(RegurgitantOrificeArea, DiscWithoutSlitIsClosed) {
  const test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 10, 0.0, 0.0);
  const RoaResult r = roa_of(disc);
  print("closed disc", r, 0.0);
  EXPECT_EQ(r.area_cm2, 0.0);
  EXPECT_TRUE(r.regions.empty());
  int candidates = 0;
  for (const OrificeCell& c : r.cells) candidates += c.candidate;
  EXPECT_EQ(candidates, 0);
  EXPECT_EQ(r.seed_cells, 0);
}

TEST(RegurgitantOrificeArea, TroughLeafletsWithGapGiveTheGapArea) {
  // Free edges at z = -4 mm, 1.5 mm apart, 16 mm long: 24 mm^2 = 0.24 cm^2.
  const test::LeafletCase troughs = test::trough_pair(16.0, 10.0, 4.0, 1.5, 32, 22);
  const RoaResult r = roa_of(troughs);
  print("troughs with 1.5 mm gap", r, 24.0);
  EXPECT_TRUE(r.message.empty()) << r.message;
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_NEAR(r.area_cm2 / 0.24, 1.0, 0.03);
  EXPECT_NEAR(r.regions[0].centroid.y(), 0.0, 0.05);
  EXPECT_NEAR(r.regions[0].centroid.z(), -4.0, 0.3);
  EXPECT_GT(r.atrial_direction.z(), 0.99);  // leaflets below the annulus: atrium above
}

TEST(RegurgitantOrificeArea, GapNarrowerThanTheThicknessIsClosed) {
  const test::LeafletCase troughs = test::trough_pair(16.0, 10.0, 4.0, 0.3, 32, 22);
  const RoaResult r = roa_of(troughs);
  print("troughs with 0.3 mm gap", r, 0.0);
  EXPECT_EQ(r.area_cm2, 0.0);
}

TEST(RegurgitantOrificeArea, OverlappingLeafletsAreClosed) {
  // Free edges overlap by 2 mm, B lowered 0.3 mm below A (closest approach 0.16 mm).
  const test::LeafletCase troughs = test::trough_pair(16.0, 10.0, 4.0, -2.0, 32, 22, 0.3);
  const RoaResult r = roa_of(troughs);
  print("overlapping troughs", r, 0.0);
  EXPECT_EQ(r.area_cm2, 0.0);
}

TEST(RegurgitantOrificeArea, ReversedAnnulusAndFinerPatchAgree) {
  test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 10, 3.0, 0.5);
  std::reverse(disc.annulus.begin(), disc.annulus.end());
  RoaOptions fine;
  fine.resolution = 0.25;
  const RoaResult r = roa_of(disc, fine);
  print("disc with slit, reversed annulus, 0.25 mm patch", r, 6.0);
  EXPECT_NEAR(r.area_cm2 / 0.06, 1.0, 0.03);
}

TEST(RegurgitantOrificeArea, SlopedFreeEdgesGiveTheGapBetweenTheThickenedLeaflets) {
  // Convex troughs meet their free edges at alpha = asin(width / arc radius) = 46.8 deg;
  // the thickened leaflets' top corners stand (h/2) sin alpha into the 1.5 mm gap, so the
  // opening seen from the atrium is (g - h sin alpha) x 16 mm = 19.38 mm^2, whatever the
  // patch resolution.
  const double gap = 1.5, width = 10.0 - 0.5 * gap, depth = 4.0;
  const double slope = std::asin(width / ((width * width + depth * depth) / (2.0 * depth)));
  const double expected = (gap - kThickness * std::sin(slope)) * 16.0;
  const test::LeafletCase troughs = test::trough_pair(16.0, 10.0, depth, gap, 32, 22, 0.0, true);
  for (const double resolution : {0.2, 0.396, 0.6}) {
    RoaOptions options;
    options.resolution = resolution;
    const RoaResult r = roa_of(troughs, options);
    print("convex troughs, 1.5 mm gap at 46.8 deg", r, expected);
    EXPECT_TRUE(r.message.empty()) << r.message;
    EXPECT_NEAR(r.area_mm2 / expected, 1.0, 0.03) << "resolution " << resolution;
  }
}

TEST(RegurgitantOrificeArea, SaddleAnnulusRigidMotionAndTriangles) {
  // The slit disc bent into a saddle z = 2 (x^2 - y^2) / 100 mm, split into triangles and
  // moved rigidly. Seen along its normal the slit has its plan area, 6 mm^2, less the
  // thickness shadow of its edges, (h/2) sin(alpha) per unit edge length on each side
  // with the leaflet slope alpha at the edge: 0.02 at the 6 mm edges, 0.12 at the 1 mm
  // ones, so 6 - h (6 sin(atan 0.02) + sin(atan 0.12)) = 5.905 mm^2.
  test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 10, 3.0, 0.5);
  std::vector<ShellElement> triangles;
  for (const ShellElement& q : disc.mesh.shells) {
    triangles.push_back({{q.nodes[0], q.nodes[1], q.nodes[2], -1}});
    triangles.push_back({{q.nodes[0], q.nodes[2], q.nodes[3], -1}});
  }
  disc.mesh.shells = triangles;
  disc.shells.resize(triangles.size());
  for (std::size_t e = 0; e < triangles.size(); ++e) disc.shells[e] = static_cast<int>(e);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  VectorXd x = disc.mesh.reference_positions();
  for (int node = 0; node < disc.mesh.node_count(); ++node) {
    Vec3 p = node_position(x, node);
    p.z() = 2.0 * (p.x() * p.x() - p.y() * p.y()) / 100.0;
    x.segment<3>(3 * node) = rotation * p + Vec3(5.0, -3.0, 40.0);
  }
  const RoaResult r = regurgitant_orifice_area(disc.mesh, x, disc.shells, disc.annulus, kThickness);
  const double expected =
      6.0 - kThickness * (6.0 * std::sin(std::atan(0.02)) + std::sin(std::atan(0.12)));
  print("saddle disc with slit, triangles, rotated", r, expected);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_NEAR(r.area_mm2 / expected, 1.0, 0.03);
  EXPECT_NEAR((r.regions[0].centroid - Vec3(5.0, -3.0, 40.0)).norm(), 0.0, 0.3);
  // D within ~4 deg of the slit's normal (the search for the largest shadow stops at 2 deg
  // steps; the saddle tilts the slit's edges by up to 7 deg).
  EXPECT_NEAR(std::abs(r.regions[0].direction.dot(rotation * Vec3::UnitZ())), 1.0, 3e-3);
}

TEST(RegurgitantOrificeArea, TwoSlitsGiveTwoRegionsAndCellFlagsAddUp) {
  // Slits |x| < 3, |y| < 0.5 (6 mm^2) and a 2 x 1 mm one at y = 3 (2 mm^2).
  test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 10, 3.0, 0.5);
  std::vector<ShellElement> kept;
  for (const ShellElement& e : disc.mesh.shells) {
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 4; ++k) c += disc.mesh.nodes[e.nodes[k]] / 4.0;
    if (std::abs(c.x()) < 1.0 && std::abs(c.y() - 3.0) < 0.5) continue;
    kept.push_back(e);
  }
  disc.mesh.shells = kept;
  disc.shells.resize(kept.size());
  for (std::size_t e = 0; e < kept.size(); ++e) disc.shells[e] = static_cast<int>(e);
  const RoaResult r = roa_of(disc);
  print("disc with two slits", r, 8.0);
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_NEAR(r.regions[0].area_cm2 / 0.06, 1.0, 0.03);
  EXPECT_NEAR(r.regions[1].area_cm2 / 0.02, 1.0, 0.03);
  EXPECT_NEAR(r.regions[1].centroid.y(), 3.0, 0.1);
  // Per-cell output: fractions only in kept regions, and (flat slits: no cell hides
  // another) their projected areas add up to the total, which counts each line of sight
  // once, to within the sampling of the two (16 points per cell, a grid of h/4).
  double sum = 0.0;
  for (std::size_t t = 0; t < r.cells.size(); ++t) {
    const OrificeCell& c = r.cells[t];
    if (c.region < 0) {
      EXPECT_EQ(c.orifice_fraction, 0.0);
      continue;
    }
    EXPECT_GT(c.orifice_fraction, 0.0);
    const auto& n = r.patch.triangles[t];
    const Vec3 cross = (r.patch.nodes[n[1]] - r.patch.nodes[n[0]])
                           .cross(r.patch.nodes[n[2]] - r.patch.nodes[n[0]]);
    sum += c.orifice_fraction * 0.5 * std::abs(cross.dot(r.regions[c.region].direction));
  }
  EXPECT_NEAR(sum / r.area_mm2, 1.0, 0.02);
}

TEST(RegurgitantOrificeArea, BadInputIsRejected) {
  const test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 4, 3.0, 0.5);
  const VectorXd x = disc.mesh.reference_positions();
  RoaOptions bad;
  bad.cone_half_angle = 2.0;
  EXPECT_THROW(bad.validate(), ConfigError);
  EXPECT_THROW(regurgitant_orifice_area(disc.mesh, x, disc.shells, disc.annulus, kThickness, bad),
               ConfigError);
  EXPECT_THROW(regurgitant_orifice_area(disc.mesh, x, disc.shells, {0, 1}, kThickness),
               ConfigError);
  EXPECT_THROW(regurgitant_orifice_area(disc.mesh, x, {}, disc.annulus, kThickness), ConfigError);
  EXPECT_THROW(regurgitant_orifice_area(disc.mesh, x, disc.shells, disc.annulus, 0.0), ConfigError);
  EXPECT_THROW(regurgitant_orifice_area(disc.mesh, x, disc.shells, {0, 1, 99999}, kThickness),
               ConfigError);
  EXPECT_NO_THROW(RoaOptions{}.validate());
}

TEST(RegurgitantOrificeArea, TimeOnAValveSizedSurface) {
  // 34 x 28 mm annulus, 2 x 60 x 25 = 3000 quads, 2 mm gap: 68 mm^2.
  const test::LeafletCase troughs = test::trough_pair(34.0, 14.0, 6.0, 2.0, 60, 25);
  ASSERT_EQ(troughs.mesh.shells.size(), 3000u);
  const RoaResult r = roa_of(troughs);
  print("valve-sized troughs (3000 quads), 2 mm gap", r, 68.0);
  EXPECT_LT(r.seconds, 10.0);
  EXPECT_NEAR(r.area_cm2 / 0.68, 1.0, 0.05);
}

}  // namespace
}  // namespace valveplan::fem
