// The coaptation gap along the commissural line: prism sections per cut, and the closest
// approach of the two sides' section polygons.
#include "fem/metrics/coaptation_gap.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "fem/core/check.hpp"
#include "fem/metrics/leaflet_surface.hpp"

namespace valveplan::fem {
namespace {

using Vec2 = Eigen::Vector2d;

/// The 9 edges of a prism with corners 0-2 (bottom) and 3-5 (top).
constexpr int kPrismEdges[9][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5},
                                   {5, 3}, {0, 3}, {1, 4}, {2, 5}};

/// A convex polygon in a cut's (u, v) coordinates, counter-clockwise, with its box.
struct Section {
  std::vector<Vec2> corners;
  Vec2 low, high;
};

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Convex hull (Andrew's monotone chain) of `points`, counter-clockwise, collinear and
/// repeated points dropped (1 or 2 points for a degenerate section).
std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (auto it = points.rbegin() + 1; it != points.rend(); ++it) {  // upper chain
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], *it - hull[k - 2]) <= 0.0) --k;
    hull[k++] = *it;
  }
  hull.resize(k - 1);
  return hull;
}

/// Closest point of segment [a, b] to p.
Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

/// Whether p lies inside or on the convex counter-clockwise polygon `corners` (>= 3).
bool inside(const Vec2& p, const std::vector<Vec2>& corners) {
  if (corners.size() < 3) return false;
  for (std::size_t i = 0; i < corners.size(); ++i)
    if (cross(corners[(i + 1) % corners.size()] - corners[i], p - corners[i]) < 0.0) return false;
  return true;
}

/// Distance between two convex polygons (0 when they overlap), with the closest points.
double polygon_distance(const Section& a, const Section& b, Vec2* on_a, Vec2* on_b) {
  if (inside(a.corners[0], b.corners)) {
    *on_a = *on_b = a.corners[0];
    return 0.0;
  }
  if (inside(b.corners[0], a.corners)) {
    *on_a = *on_b = b.corners[0];
    return 0.0;
  }
  // Disjoint, or edges crossing: the closest approach is between a corner of one and an
  // edge of the other, unless two edges cross (then 0).
  double best = std::numeric_limits<double>::infinity();
  const std::size_t na = a.corners.size(), nb = b.corners.size();
  for (std::size_t i = 0; i < na; ++i) {
    const Vec2& p0 = a.corners[i];
    const Vec2& p1 = a.corners[(i + 1) % na];
    for (std::size_t j = 0; j < nb; ++j) {
      const Vec2& q0 = b.corners[j];
      const Vec2& q1 = b.corners[(j + 1) % nb];
      const double d0 = cross(p1 - p0, q0 - p0), d1 = cross(p1 - p0, q1 - p0);
      const double d2 = cross(q1 - q0, p0 - q0), d3 = cross(q1 - q0, p1 - q0);
      if (((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) &&
          ((d2 < 0.0 && d3 > 0.0) || (d2 > 0.0 && d3 < 0.0))) {
        *on_a = *on_b = q0 + d2 / (d2 - d3) * (q1 - q0);
        return 0.0;
      }
      auto consider = [&](const Vec2& pa, const Vec2& pb) {
        const double d = (pa - pb).norm();
        if (d < best) {
          best = d;
          *on_a = pa;
          *on_b = pb;
        }
      };
      consider(p0, closest_on_segment(p0, q0, q1));
      consider(closest_on_segment(q0, p0, p1), q0);
    }
  }
  return best;
}

double box_distance(const Section& a, const Section& b) {
  const Vec2 gap = (a.low - b.high).cwiseMax(b.low - a.high).cwiseMax(0.0);
  return gap.norm();
}

void check_side(const Mesh& mesh, const std::vector<int>& side, const char* key) {
  if (side.empty()) throw ConfigError(key, "no shells");
  for (int s : side)
    if (s < 0 || s >= static_cast<int>(mesh.shells.size()))
      throw ConfigError(key, "shell index " + std::to_string(s) + " out of range [0, " +
                                 std::to_string(mesh.shells.size()) + ")");
}

}  // namespace

CoaptationGapProfile coaptation_gap_profile(const Mesh& mesh, const VectorXd& x,
                                            const std::vector<int>& side_a,
                                            const std::vector<int>& side_b, const Vec3& start,
                                            const Vec3& end, double thickness, double spacing,
                                            const Vec3& plane_origin, const Vec3& up_direction) {
  const auto clock_start = std::chrono::steady_clock::now();
  check_side(mesh, side_a, "coaptation_gap.side_a");
  check_side(mesh, side_b, "coaptation_gap.side_b");
  if (!(thickness > 0.0)) throw ConfigError("coaptation_gap.thickness", "must be > 0");
  if (!(spacing > 0.0)) throw ConfigError("coaptation_gap.spacing", "must be > 0");
  const double length = (end - start).norm();
  if (!(length > 0.0)) throw ConfigError("coaptation_gap.line", "start and end coincide");
  const Vec3 e = (end - start) / length;
  const Vec3 up = up_direction.norm() > 0.0 ? Vec3(up_direction.normalized()) : Vec3::Zero();
  const Vec3 u = e.unitOrthogonal(), v = e.cross(u);
  const int cut_count = static_cast<int>(std::floor(length / spacing));

  CoaptationGapProfile profile;
  profile.spacing = spacing;
  profile.cuts.resize(cut_count);
  for (int k = 0; k < cut_count; ++k) profile.cuts[k].position = (k + 0.5) * spacing;

  // Each side's prisms, listed per cut they straddle.
  std::array<std::vector<std::vector<std::array<Vec3, 6>>>, 2> prisms_by_cut;
  const std::array<const std::vector<int>*, 2> sides{&side_a, &side_b};
  for (int side = 0; side < 2; ++side) {
    prisms_by_cut[side].resize(cut_count);
    const LeafletSurface surface = leaflet_surface(mesh, x, *sides[side]);
    for (const TriangleCorners& t : surface.triangles) {
      const Vec3 normal = (t[1] - t[0]).cross(t[2] - t[0]);
      if (normal.norm() == 0.0) continue;  // a degenerate triangle has no prism
      const Vec3 offset = 0.5 * thickness * normal.normalized();
      const std::array<Vec3, 6> prism{t[0] - offset, t[1] - offset, t[2] - offset,
                                      t[0] + offset, t[1] + offset, t[2] + offset};
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const Vec3& p : prism) {
        const double s = (p - start).dot(e);
        low = std::min(low, s);
        high = std::max(high, s);
      }
      const int first = std::max(0, static_cast<int>(std::ceil(low / spacing - 0.5)));
      const int last = std::min(cut_count - 1, static_cast<int>(std::floor(high / spacing - 0.5)));
      for (int k = first; k <= last; ++k) prisms_by_cut[side][k].push_back(prism);
    }
  }

  for (int k = 0; k < cut_count; ++k) {
    CoaptationCut& cut = profile.cuts[k];
    const Vec3 origin = start + cut.position * e;
    std::array<std::vector<Section>, 2> sections;
    for (int side = 0; side < 2; ++side)
      for (const std::array<Vec3, 6>& prism : prisms_by_cut[side][k]) {
        std::array<double, 6> d;
        for (int i = 0; i < 6; ++i) d[i] = (prism[i] - origin).dot(e);
        std::vector<Vec2> points;
        for (const auto& edge : kPrismEdges) {
          const double d0 = d[edge[0]], d1 = d[edge[1]];
          if ((d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0)) continue;
          const Vec3 p =
              d0 == d1 ? prism[edge[0]]
                       : Vec3(prism[edge[0]] + d0 / (d0 - d1) * (prism[edge[1]] - prism[edge[0]]));
          points.emplace_back((p - origin).dot(u), (p - origin).dot(v));
        }
        // The mid-surface's height along `up` where it crosses the cut (billow profile).
        if (up != Vec3::Zero())
          for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3;
            const double d0 = 0.5 * (d[i] + d[i + 3]), d1 = 0.5 * (d[j] + d[j + 3]);
            if ((d0 > 0.0 && d1 > 0.0) || (d0 < 0.0 && d1 < 0.0)) continue;
            const Vec3 m0 = 0.5 * (prism[i] + prism[i + 3]), m1 = 0.5 * (prism[j] + prism[j + 3]);
            const Vec3 p = d0 == d1 ? m0 : Vec3(m0 + d0 / (d0 - d1) * (m1 - m0));
            double& highest = side == 0 ? cut.height_a : cut.height_b;
            highest = std::max(highest, (p - plane_origin).dot(up));
          }
        Section section;
        section.corners = convex_hull(points);
        if (section.corners.empty()) continue;
        section.low = section.high = section.corners[0];
        for (const Vec2& c : section.corners) {
          section.low = section.low.cwiseMin(c);
          section.high = section.high.cwiseMax(c);
        }
        sections[side].push_back(std::move(section));
      }
    if (sections[0].empty() || sections[1].empty()) continue;  // gap 0: not between the sides
    cut.sides_present = true;
    double best = std::numeric_limits<double>::infinity();
    Vec2 best_a = Vec2::Zero(), best_b = Vec2::Zero();
    for (const Section& a : sections[0]) {
      for (const Section& b : sections[1]) {
        if (box_distance(a, b) >= best) continue;
        Vec2 on_a, on_b;
        const double d = polygon_distance(a, b, &on_a, &on_b);
        if (d < best) {
          best = d;
          best_a = on_a;
          best_b = on_b;
        }
      }
      if (best == 0.0) break;
    }
    cut.gap = best;
    cut.point_a = origin + best_a.x() * u + best_a.y() * v;
    cut.point_b = origin + best_b.x() * u + best_b.y() * v;
    profile.area_mm2 += best * spacing;
    if (best > 0.0) profile.open_length += spacing;
  }
  for (const CoaptationCut& cut : profile.cuts) {
    profile.highest_a = std::max(profile.highest_a, cut.height_a);
    profile.highest_b = std::max(profile.highest_b, cut.height_b);
  }
  profile.area_cm2 = profile.area_mm2 / 100.0;
  profile.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return profile;
}

}  // namespace valveplan::fem
