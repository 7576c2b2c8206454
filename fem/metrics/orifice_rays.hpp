// Ray tests of the ROA metric (regurgitant_orifice_area.hpp, steps 5 and 6): what blocks
// a ray (the thickened leaflet solid and the annulus wall) and how far it must get, the
// cone confirmation of a candidate cell, and the orifice fraction of a cell from the rays
// of its sub-triangles.
#pragma once

#include <vector>

#include "fem/metrics/triangle_bvh.hpp"

namespace valveplan::fem {

/// The annulus wall: for each segment a_j -> a_j+1 of the closed loop, the quad
/// {a_j - L u, a_j+1 - L u, a_j+1 + L u, a_j + L u} as two triangles (u unit, L [mm]),
/// standing for the atrial and ventricular walls around the valve.
std::vector<TriangleCorners> annulus_wall(const std::vector<Vec3>& loop, const Vec3& u,
                                          double length);

/// Rays against the leaflet solid and the annulus wall, each as long as it takes to leave
/// the valve's slab: the layer lowest <= (p - centroid) . u <= highest, the leaflets'
/// extent along the atrial direction u plus a margin. A ray from p along the unit v has
/// length (highest - height(p)) / (v . u) upwards, (height(p) - lowest) / (-v . u)
/// downwards, capped at `longest` (rays nearly parallel to the slab); with fixed_length > 0
/// every ray has that length instead.
/// A ray is clear, it reaches the chamber it heads for (the atrium for v . u > 0, else the
/// ventricle) without passing leaflet tissue, when it meets no leaflet solid until it
/// leaves the slab or, when it meets the wall first, until the wall, and from there on up
/// (down) along the wall, wall_inset inside it, no leaflet solid to the slab's face. The
/// leaflets hang from the annulus, so the way along the wall is barred by their root when
/// the ray met the wall of the other chamber, and by the tissue itself where a leaflet
/// bulges across the wall; and a point from which a ray reaches each chamber lies in a
/// hole of the leaflet surface, whichever way the hole faces: a window under a billowing
/// leaflet that opens sideways (its rays run under the billow to the ventricular wall) is
/// found as surely as a gap facing the atrium.
struct RayBlockers {
  const TriangleBvh* solid = nullptr;
  const TriangleBvh* wall = nullptr;
  Vec3 u = Vec3::UnitZ();
  Vec3 centroid = Vec3::Zero();
  double lowest = 0.0, highest = 0.0;  ///< slab bounds [mm]
  double longest = 0.0;                ///< cap on the ray length [mm]
  double fixed_length = 0.0;           ///< > 0: rays of this length [mm]
  double wall_inset = 0.0;             ///< the way along the wall runs this far inside [mm]

  /// Length of the ray from `origin` along the unit `direction` [mm].
  double length(const Vec3& origin, const Vec3& direction) const;
  /// Whether that ray is clear (see above).
  bool clear(const Vec3& origin, const Vec3& direction) const;
};

/// The rays of one cone: the unit axis, then count - 1 unit directions at half_angle [rad]
/// from it, at azimuths 2 pi k / (count - 1).
std::vector<Vec3> cone_directions(const Vec3& axis, double half_angle, int count);

/// Step 5: whether at least clear_fraction of the cone rays around +normal and of those
/// around -normal from `origin` are clear.
bool passes_both_ways(const RayBlockers& blockers, const Vec3& origin, const Vec3& normal,
                      double half_angle, int ray_count, double clear_fraction);

/// Step 6: the share of the s^2 equal sub-triangles of `triangle` whose centroid's rays
/// along +direction and -direction are both clear.
double orifice_fraction(const RayBlockers& blockers, const TriangleCorners& triangle,
                        const Vec3& direction, int subdivisions);

}  // namespace valveplan::fem
