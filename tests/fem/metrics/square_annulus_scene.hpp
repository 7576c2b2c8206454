// The ROA metric's ray blockers (fem/metrics/orifice_rays.hpp) around leaflet tissue given
// as triangles, in a square annulus 20 mm wide in z = 0 with the atrium at +z: its wall
// stands on the annulus 40 mm up and down, the valve's slab is |z| <= 5 mm, rays are capped
// at 40 mm, and the way along the wall runs h/4 inside it. For the ray and region tests.
#pragma once

#include <vector>

#include "fem/metrics/orifice_rays.hpp"
#include "fem/metrics/triangle_bvh.hpp"

namespace valveplan::test {

struct SquareAnnulusScene {
  std::vector<fem::Vec3> loop{fem::Vec3(-10, -10, 0), fem::Vec3(10, -10, 0), fem::Vec3(10, 10, 0),
                              fem::Vec3(-10, 10, 0)};
  fem::TriangleBvh solid;
  fem::TriangleBvh wall;
  fem::RayBlockers blockers;  ///< points at solid and wall: the scene is not copied

  /// `tissue`: the thickened leaflets; `thickness`: h [mm].
  SquareAnnulusScene(const std::vector<fem::TriangleCorners>& tissue, double thickness)
      : solid(tissue), wall(fem::annulus_wall(loop, fem::Vec3::UnitZ(), 40.0)) {
    blockers.solid = &solid;
    blockers.wall = &wall;
    blockers.u = fem::Vec3::UnitZ();
    blockers.lowest = -5.0;
    blockers.highest = 5.0;
    blockers.longest = 40.0;
    blockers.wall_inset = 0.25 * thickness;
  }
  SquareAnnulusScene(const SquareAnnulusScene&) = delete;
  SquareAnnulusScene& operator=(const SquareAnnulusScene&) = delete;
};

}  // namespace valveplan::test
