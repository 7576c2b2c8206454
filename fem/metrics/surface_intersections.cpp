// Crossing shells at a state (see the header).
#include "fem/metrics/surface_intersections.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fem/core/check.hpp"
#include "fem/metrics/triangle_bvh.hpp"
#include "fem/terms/spatial_hash.hpp"

namespace valveplan::fem {
namespace {

struct ShellGeometry {
  int shell = -1;
  ShellElement element;
  std::vector<TriangleCorners> triangles;  ///< one (tri3) or two (quad4, split 0-2)
  Vec3 centroid = Vec3::Zero();
  double radius = 0.0;  ///< largest corner distance from the centroid [mm]
};

// Whether the segment p -> q crosses the triangle (parameter in [0, 1]).
bool segment_crosses(const Vec3& p, const Vec3& q, const TriangleCorners& triangle) {
  const double t = ray_triangle_parameter(p, q - p, triangle);
  return t >= 0.0 && t <= 1.0;
}

// Whether one triangle's edge crosses the other (either way round).
bool triangles_cross(const TriangleCorners& a, const TriangleCorners& b) {
  for (int k = 0; k < 3; ++k) {
    if (segment_crosses(a[k], a[(k + 1) % 3], b)) return true;
    if (segment_crosses(b[k], b[(k + 1) % 3], a)) return true;
  }
  return false;
}

bool share_node(const ShellElement& a, const ShellElement& b) {
  for (int k = 0; k < a.node_count(); ++k)
    for (int l = 0; l < b.node_count(); ++l)
      if (a.nodes[k] == b.nodes[l]) return true;
  return false;
}

}  // namespace

std::vector<ShellIntersection> shell_intersections(const Mesh& mesh, const VectorXd& x,
                                                   const std::vector<int>& shells) {
  std::vector<int> list = shells;
  if (list.empty())
    for (int e = 0; e < static_cast<int>(mesh.shells.size()); ++e) list.push_back(e);
  std::vector<ShellGeometry> geometry;
  geometry.reserve(list.size());
  double largest_radius = 0.0;
  for (const int shell : list) {
    VP_CHECK(shell >= 0 && shell < static_cast<int>(mesh.shells.size()), "shell out of range");
    const ShellElement& element = mesh.shells[shell];
    const int count = element.node_count();
    ShellGeometry g;
    g.shell = shell;
    g.element = element;
    std::array<Vec3, 4> corner;
    for (int a = 0; a < count; ++a) {
      VP_CHECK(3 * element.nodes[a] + 2 < x.size(), "state shorter than the mesh");
      corner[a] = x.segment<3>(3 * element.nodes[a]);
      VP_CHECK(corner[a].allFinite(), "shell intersections at a non-finite state");
      g.centroid += corner[a] / count;
    }
    g.triangles.push_back({corner[0], corner[1], corner[2]});
    if (count == 4) g.triangles.push_back({corner[0], corner[2], corner[3]});
    for (int a = 0; a < count; ++a) g.radius = std::max(g.radius, (corner[a] - g.centroid).norm());
    largest_radius = std::max(largest_radius, g.radius);
    geometry.push_back(std::move(g));
  }
  std::vector<ShellIntersection> found;
  if (geometry.size() < 2 || !(largest_radius > 0.0)) return found;
  std::vector<Vec3> centroids;
  centroids.reserve(geometry.size());
  for (const ShellGeometry& g : geometry) centroids.push_back(g.centroid);
  // Two shells can touch only when their centroids are closer than the sum of their radii
  // (<= 2 x the largest): one cell of that size holds every candidate of a query.
  const double cell = 2.0 * largest_radius * (1.0 + 1e-9);
  const SpatialHash hash(centroids, cell);
  for (int a = 0; a < static_cast<int>(geometry.size()); ++a) {
    const ShellGeometry& ga = geometry[a];
    hash.for_each_within(ga.centroid, (ga.radius + largest_radius) * (1.0 + 1e-9),
                         [&](int b, double squared) {
                           if (b == a) return;
                           const ShellGeometry& gb = geometry[b];
                           if (ga.shell > gb.shell) return;  // each pair once
                           if (std::sqrt(squared) > ga.radius + gb.radius) return;
                           if (share_node(ga.element, gb.element)) return;
                           for (const TriangleCorners& ta : ga.triangles)
                             for (const TriangleCorners& tb : gb.triangles)
                               if (triangles_cross(ta, tb)) {
                                 found.push_back({ga.shell, gb.shell});
                                 return;
                               }
                         });
  }
  std::sort(found.begin(), found.end(), [](const ShellIntersection& p, const ShellIntersection& q) {
    return p.first != q.first ? p.first < q.first : p.second < q.second;
  });
  return found;
}

}  // namespace valveplan::fem
