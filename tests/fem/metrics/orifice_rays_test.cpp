// When a ray of the ROA metric is clear (fem/metrics/orifice_rays.hpp): a flat leaflet
// slab of thickness h hanging across a square annulus 20 mm wide in z = 0 (u = +z), its
// wall standing on the annulus. A ray reaches the chamber it heads for when it leaves the
// slab or meets that chamber's wall with no tissue on the way along the wall; meeting the
// other chamber's wall, or a wall behind a leaflet that bulges across it, blocks it.
#include "fem/metrics/orifice_rays.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tests/fem/metrics/square_annulus_scene.hpp"

namespace valveplan::fem {
namespace {

constexpr double kThickness = 0.396;  // DESIGN.md §2 [mm]

/// The square [x0, x1] x [y0, y1] at height z as two triangles.
void add_square(std::vector<TriangleCorners>* triangles, double x0, double x1, double y0, double y1,
                double z) {
  triangles->push_back({Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z)});
  triangles->push_back({Vec3(x0, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)});
}

/// The leaflet slab across the annulus, plus a ledge at z = 3 across the wall at x = 10
/// (a leaflet bulging out of the annulus) when `ledge`.
std::vector<TriangleCorners> slab(bool ledge) {
  std::vector<TriangleCorners> tissue;
  add_square(&tissue, -10, 10, -10, 10, 0.5 * kThickness);
  add_square(&tissue, -10, 10, -10, 10, -0.5 * kThickness);
  if (ledge) add_square(&tissue, 8, 12, -3, 3, 3.0);
  return tissue;
}

/// The slab (and ledge) in the square annulus.
struct Scene : test::SquareAnnulusScene {
  explicit Scene(bool ledge) : SquareAnnulusScene(slab(ledge), kThickness) {}
};

TEST(OrificeRays, RaysThatLeaveTheSlabUnhitAreClearAndTissueBlocks) {
  const Scene scene(false);
  EXPECT_TRUE(scene.blockers.clear(Vec3(0, 0, 1), Vec3::UnitZ()));
  EXPECT_TRUE(scene.blockers.clear(Vec3(0, 0, -1), -Vec3::UnitZ()));
  EXPECT_FALSE(scene.blockers.clear(Vec3(0, 0, 1), -Vec3::UnitZ()));  // through the slab
  EXPECT_FALSE(scene.blockers.clear(Vec3(0, 0, -1), Vec3::UnitZ()));
}

TEST(OrificeRays, TheWallOfTheChamberARayHeadsForLetsItThrough) {
  const Scene scene(false);
  const Vec3 out_up = Vec3(1, 0, 0.3).normalized(), out_down = Vec3(1, 0, -0.3).normalized();
  // Above the leaflet, rising to the atrial wall 0.5 mm away: on up along it, clear.
  EXPECT_TRUE(scene.blockers.clear(Vec3(9.5, 0, 1), out_up));
  // Below it, falling to the ventricular wall: on down along it, clear.
  EXPECT_TRUE(scene.blockers.clear(Vec3(9.5, 0, -1), out_down));
  // Below it, rising to the ventricular wall: the way up along the wall meets the
  // leaflet's root at the annulus.
  EXPECT_FALSE(scene.blockers.clear(Vec3(9.5, 0, -1), out_up));
  // Above it, falling to the atrial wall: the way down meets the root too.
  EXPECT_FALSE(scene.blockers.clear(Vec3(9.5, 0, 1), out_down));
}

TEST(OrificeRays, ALeafletAcrossTheWallBarsTheWayAlongIt) {
  // The ledge crosses the wall at z = 3: a ray meeting the wall under it is in a pocket
  // below tissue, not in the atrium; beside the ledge (|y| > 3) the way up is free.
  const Scene scene(true);
  const Vec3 out_up = Vec3(1, 0, 0.3).normalized();
  EXPECT_FALSE(scene.blockers.clear(Vec3(9.5, 0, 1), out_up));
  EXPECT_TRUE(scene.blockers.clear(Vec3(9.5, 5, 1), out_up));
}

TEST(OrificeRays, FixedLengthRaysStopShortOfTheWall) {
  Scene scene(false);
  scene.blockers.fixed_length = 0.3;  // ends 0.2 mm short of the wall: nothing met
  EXPECT_TRUE(scene.blockers.clear(Vec3(9.5, 0, -1), Vec3(1, 0, 0.3).normalized()));
  scene.blockers.fixed_length = 2.0;  // meets the ventricular wall, rising: blocked
  EXPECT_FALSE(scene.blockers.clear(Vec3(9.5, 0, -1), Vec3(1, 0, 0.3).normalized()));
}

}  // namespace
}  // namespace valveplan::fem
