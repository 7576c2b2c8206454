// Orifice regions (fem/metrics/orifice_regions.hpp) on hand-built patches inside a square
// annulus 20 mm wide in z = 0, its walls standing on it:
//  - a patch folded over itself with no tissue around: every line of sight crosses it
//    twice, and the open shadow counts each line once (the union, not the sum);
//  - two leaflet sheets that overlap as seen from above, one 1.5 mm over the other: closed
//    along the seeds' direction (z), open only to lines tilted by more than ~20 deg, whose
//    window widens with the tilt up to the search's 60 deg cap: the search finds it there,
//    with the area the geometry gives;
//  - the same sheets overlapping more than the cap can see past: no region.
#include "fem/metrics/orifice_regions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/fem/metrics/square_annulus_scene.hpp"

namespace valveplan::fem {
namespace {

constexpr double kThickness = 0.396;  // DESIGN.md §2 [mm]

/// Adds the rectangle [x0, x1] x [y0, y1] at height z as n x n quads (two triangles each,
/// normals along +z when `up`, else -z) to `patch`; returns its first triangle index.
int add_panel(OrificePatch* patch, double x0, double x1, double y0, double y1, double z, int n,
              bool up) {
  const int first_node = static_cast<int>(patch->nodes.size());
  const int first_triangle = static_cast<int>(patch->triangles.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      patch->nodes.emplace_back(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n, z);
  auto node = [&](int i, int j) { return first_node + j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (up) {
        patch->triangles.push_back({a, b, c});
        patch->triangles.push_back({a, c, d});
      } else {
        patch->triangles.push_back({a, c, b});
        patch->triangles.push_back({a, d, c});
      }
    }
  patch->fixed.resize(patch->nodes.size(), 0);
  return first_triangle;
}

/// The thickened sheet [x0, x1] x [-10, 10] (across the annulus) at height z.
void add_sheet(std::vector<TriangleCorners>* tissue, double x0, double x1, double z) {
  for (const double side : {-0.5 * kThickness, 0.5 * kThickness}) {
    tissue->push_back({Vec3(x0, -10, z + side), Vec3(x1, -10, z + side), Vec3(x1, 10, z + side)});
    tissue->push_back({Vec3(x0, -10, z + side), Vec3(x1, 10, z + side), Vec3(x0, 10, z + side)});
  }
  for (const double x : {x0, x1}) {  // the walls at the free edges
    const double lo = z - 0.5 * kThickness, hi = z + 0.5 * kThickness;
    tissue->push_back({Vec3(x, -10, lo), Vec3(x, 10, lo), Vec3(x, 10, hi)});
    tissue->push_back({Vec3(x, -10, lo), Vec3(x, 10, hi), Vec3(x, -10, hi)});
  }
}

/// The tissue in the square annulus.
struct Scene : test::SquareAnnulusScene {
  explicit Scene(const std::vector<TriangleCorners>& tissue)
      : SquareAnnulusScene(tissue, kThickness) {}
};

TEST(OrificeRegions, AFoldedPatchCountsEachLineOfSightOnce) {
  // Panel 1 at z = 0 (normal +z, confirmed: the seeds, direction +z), a strip standing at
  // x = 2 and panel 2 folded back over panel 1 at z = 0.5 (normal -z): all open, no tissue.
  OrificePatch patch;
  const int first = add_panel(&patch, -2, 2, -1, 1, 0.0, 8, true);
  add_panel(&patch, -2, 2, -1, 1, 0.5, 8, false);
  // The standing strip joins the panels' x = 2 edges (shared nodes make them neighbours).
  const int n = 8, row = n + 1;
  for (int j = 0; j < n; ++j) {
    const int a = j * row + n, b = (j + 1) * row + n;                          // panel 1, x = 2
    const int c = row * row + (j + 1) * row + n, d = row * row + j * row + n;  // panel 2
    patch.triangles.push_back({a, b, c});
    patch.triangles.push_back({a, c, d});
  }
  const int cells = static_cast<int>(patch.triangles.size());
  std::vector<char> confirmed(cells, 0), off_leaflets(cells, 1);
  for (int t = first; t < first + 2 * n * n; ++t) confirmed[t] = 1;
  const Scene scene({});
  const GrownRegions grown =
      grow_orifice_regions(patch, confirmed, off_leaflets, scene.blockers, 4, 0.0, Vec3::UnitZ());
  ASSERT_EQ(grown.regions.size(), 1u);
  // Along z the union is the 4 x 2 mm panel (8 mm^2), where the sum over the cells would
  // be 16. Tilting by theta shows the fold's offset 0.5 sin(theta) too: at most 8 cos +
  // 0.5 sin x the panel's diagonal 4.47, whose largest value is 8.31 mm^2 (tan = 0.28).
  const double widest = std::hypot(8.0, 0.5 * std::hypot(4.0, 2.0));
  EXPECT_GT(grown.regions[0].area_mm2, 8.0 * 0.98);
  EXPECT_LT(grown.regions[0].area_mm2, widest * 1.02);
  EXPECT_EQ(grown.regions[0].cell_count, cells);
}

/// A flat patch across x in [-3, 3], y in [-2, 2] at z = 0.75 between sheet A (z = 0,
/// x <= a_edge) and sheet B (z = 1.5, x >= b_edge), the patch's cells all confirmed.
GrownRegions overlapping_sheets(double a_edge, double b_edge) {
  std::vector<TriangleCorners> tissue;
  add_sheet(&tissue, -10.0, a_edge, 0.0);
  add_sheet(&tissue, b_edge, 10.0, 1.5);
  const Scene scene(tissue);
  OrificePatch patch;
  add_panel(&patch, -3, 3, -2, 2, 0.75, 24, true);
  const int cells = static_cast<int>(patch.triangles.size());
  const std::vector<char> confirmed(cells, 1), off_leaflets(cells, 1);
  return grow_orifice_regions(patch, confirmed, off_leaflets, scene.blockers, 4, 0.0,
                              Vec3::UnitZ());
}

TEST(OrificeRegions, TheSearchFindsAnOpeningSeenOnlyObliquely) {
  // Overlap 0.4 mm (A's edge at x = 0.2, B's at -0.2), 1.5 mm apart. A line tilted by theta
  // from z in the x-z plane passes between the thickened sheets over a width (1.5 - h) sin
  // theta - 0.4 cos theta across it: closed below theta = 20 deg, widest at the 60 deg cap,
  // 0.756 mm, over the patch's 4 mm in y: 3.02 mm^2 (2.90 at 58 deg).
  const GrownRegions grown = overlapping_sheets(0.2, -0.2);
  ASSERT_EQ(grown.regions.size(), 1u);
  const double width_at_cap = (1.5 - kThickness) * std::sin(M_PI / 3) - 0.4 * std::cos(M_PI / 3);
  EXPECT_NEAR(width_at_cap, 0.756, 1e-3);
  EXPECT_GT(grown.regions[0].area_mm2, 2.85);
  EXPECT_LT(grown.regions[0].area_mm2, 4.0 * width_at_cap * 1.02);
  const Vec3& d = grown.regions[0].direction;
  EXPECT_GT(std::acos(std::abs(d.z())), 55.0 * M_PI / 180.0);  // tilted to the cap
  EXPECT_LT(std::abs(d.y()), 0.1);                             // in the x-z plane
}

TEST(OrificeRegions, AnOverlapNoLineWithinTheCapPassesIsClosed) {
  // Overlap 3 mm: a line must tilt by atan(3.2 / 1.1) = 71 deg to pass, beyond the cap.
  const GrownRegions grown = overlapping_sheets(1.5, -1.5);
  EXPECT_TRUE(grown.regions.empty());
}

}  // namespace
}  // namespace valveplan::fem
