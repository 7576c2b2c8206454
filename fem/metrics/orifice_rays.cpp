// Ray tests of the ROA metric: annulus wall, cone confirmation, sub-triangle fractions.
#include "fem/metrics/orifice_rays.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace valveplan::fem {

std::vector<TriangleCorners> annulus_wall(const std::vector<Vec3>& loop, const Vec3& u,
                                          double length) {
  std::vector<TriangleCorners> wall;
  const int n = static_cast<int>(loop.size());
  for (int j = 0; j < n; ++j) {
    const Vec3& a = loop[j];
    const Vec3& b = loop[(j + 1) % n];
    if ((b - a).squaredNorm() == 0.0) continue;
    const Vec3 down = -length * u, up = length * u;
    wall.push_back({a + down, b + down, b + up});
    wall.push_back({a + down, b + up, a + up});
  }
  return wall;
}

double RayBlockers::length(const Vec3& origin, const Vec3& direction) const {
  if (fixed_length > 0.0) return fixed_length;
  const double height = (origin - centroid).dot(u);
  const double rise = direction.dot(u);
  double t = longest;
  if (rise > 0.0) t = std::min(t, std::max(0.0, highest - height) / rise);
  if (rise < 0.0) t = std::min(t, std::max(0.0, height - lowest) / -rise);
  return t;
}

bool RayBlockers::clear(const Vec3& origin, const Vec3& direction) const {
  const double t = length(origin, direction);
  const TriangleBvh::RayHit hit = wall->first_hit(origin, direction, t);
  if (hit.triangle < 0) return !solid->any_hit(origin, direction, t);
  if (solid->any_hit(origin, direction, hit.distance)) return false;
  // On along the wall, just inside it, to the slab's face in the ray's heading.
  const double rise = direction.dot(u);
  if (rise == 0.0) return false;
  Vec3 q = origin + hit.distance * direction;
  Vec3 inward = centroid - q;
  inward -= inward.dot(u) * u;
  if (inward.norm() > 0.0) q += wall_inset * inward.normalized();
  const double height = (q - centroid).dot(u);
  const double leg = rise > 0.0 ? highest - height : height - lowest;
  return leg <= 0.0 || !solid->any_hit(q, rise > 0.0 ? u : Vec3(-u), leg);
}

std::vector<Vec3> cone_directions(const Vec3& axis, double half_angle, int count) {
  std::vector<Vec3> directions{axis};
  if (count <= 1) return directions;
  // Any unit vector orthogonal to the axis, then the third of a right-handed basis.
  const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = axis.cross(helper).normalized();
  const Vec3 e2 = axis.cross(e1);
  const double c = std::cos(half_angle), s = std::sin(half_angle);
  for (int k = 0; k < count - 1; ++k) {
    const double azimuth = 2.0 * std::numbers::pi * k / (count - 1);
    directions.push_back(c * axis + s * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2));
  }
  return directions;
}

bool passes_both_ways(const RayBlockers& blockers, const Vec3& origin, const Vec3& normal,
                      double half_angle, int ray_count, double clear_fraction) {
  const int needed = std::max(1, static_cast<int>(std::ceil(clear_fraction * ray_count - 1e-12)));
  for (const double sign : {1.0, -1.0}) {
    const std::vector<Vec3> rays = cone_directions(sign * normal, half_angle, ray_count);
    int clear = 0, remaining = ray_count;
    for (const Vec3& direction : rays) {
      if (blockers.clear(origin, direction)) ++clear;
      --remaining;
      if (clear >= needed) break;
      if (clear + remaining < needed) return false;
    }
    if (clear < needed) return false;
  }
  return true;
}

double orifice_fraction(const RayBlockers& blockers, const TriangleCorners& triangle,
                        const Vec3& direction, int subdivisions) {
  const int s = subdivisions;
  const Vec3& a = triangle[0];
  const Vec3 ab = triangle[1] - a, ac = triangle[2] - a;
  int clear = 0;
  auto sample = [&](double u, double v) {
    const Vec3 p = a + (u / s) * ab + (v / s) * ac;
    if (blockers.clear(p, direction) && blockers.clear(p, -direction)) ++clear;
  };
  // Centroids of the s^2 sub-triangles: "upward" ones at (i + 1/3, j + 1/3), i + j <= s - 1,
  // "downward" ones at (i + 2/3, j + 2/3), i + j <= s - 2 (in units of 1/s).
  for (int i = 0; i < s; ++i)
    for (int j = 0; i + j < s; ++j) {
      sample(i + 1.0 / 3.0, j + 1.0 / 3.0);
      if (i + j < s - 1) sample(i + 2.0 / 3.0, j + 2.0 / 3.0);
    }
  return static_cast<double>(clear) / (s * s);
}

}  // namespace valveplan::fem
