// Checks shared by the valve tests: surface topology (manifold edges, consistent element
// orientation, boundary loops), element areas and normals, set partitions, distance to a
// polyline loop. Header-only,
// computed independently of the generator's own bookkeeping (from shells and nodes only).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "fem/core/mesh.hpp"

namespace valveplan::test {

/// Topology of a shell surface from its directed element edges.
struct SurfaceTopology {
  int edge_count = 0;          ///< undirected edges
  int non_manifold_edges = 0;  ///< edges used by more than two elements
  int inconsistent_edges = 0;  ///< interior edges traversed in the same direction twice
  std::vector<std::vector<int>> boundary_loops;  ///< chained boundary edges, in edge direction
  bool boundary_chains_closed = true;
};

inline SurfaceTopology surface_topology(const fem::Mesh& mesh) {
  std::map<std::pair<int, int>, int> directed;  // (a, b) -> uses
  for (const fem::ShellElement& e : mesh.shells) {
    const int count = e.node_count();
    for (int k = 0; k < count; ++k) ++directed[{e.nodes[k], e.nodes[(k + 1) % count]}];
  }
  SurfaceTopology topology;
  std::set<std::pair<int, int>> undirected;
  std::map<int, int> boundary_next;  // boundary edge a -> b
  for (const auto& [edge, uses] : directed) {
    const auto [a, b] = edge;
    undirected.insert({std::min(a, b), std::max(a, b)});
    const auto reverse = directed.find({b, a});
    const int reverse_uses = reverse == directed.end() ? 0 : reverse->second;
    if (uses + reverse_uses > 2) ++topology.non_manifold_edges;
    if (uses > 1) ++topology.inconsistent_edges;
    if (reverse_uses == 0 && uses == 1) boundary_next[a] = b;
  }
  topology.edge_count = static_cast<int>(undirected.size());
  std::set<int> visited;
  for (const auto& [start, ignored] : boundary_next) {
    if (visited.count(start)) continue;
    std::vector<int> loop;
    int node = start;
    while (!visited.count(node)) {
      visited.insert(node);
      loop.push_back(node);
      const auto next = boundary_next.find(node);
      if (next == boundary_next.end()) {
        topology.boundary_chains_closed = false;
        break;
      }
      node = next->second;
    }
    if (node != start) topology.boundary_chains_closed = false;
    topology.boundary_loops.push_back(loop);
  }
  return topology;
}

/// Area of a shell [mm^2] (quads as two triangles on the 0-2 diagonal).
inline double shell_area(const fem::Mesh& mesh, const fem::ShellElement& e) {
  const fem::Vec3& x0 = mesh.nodes[e.nodes[0]];
  const fem::Vec3& x1 = mesh.nodes[e.nodes[1]];
  const fem::Vec3& x2 = mesh.nodes[e.nodes[2]];
  double area = 0.5 * (x1 - x0).cross(x2 - x0).norm();
  if (e.is_quad()) area += 0.5 * (x2 - x0).cross(mesh.nodes[e.nodes[3]] - x0).norm();
  return area;
}

/// Unit normal (x1 - x0) x (x2 - x0) direction of a shell.
inline fem::Vec3 shell_normal(const fem::Mesh& mesh, const fem::ShellElement& e) {
  const fem::Vec3& x0 = mesh.nodes[e.nodes[0]];
  return (mesh.nodes[e.nodes[1]] - x0).cross(mesh.nodes[e.nodes[2]] - x0).normalized();
}

/// True when the second triangle of a quad (0, 2, 3) turns the same way as the first
/// (0, 1, 2): the quad is not folded over its diagonal.
inline bool quad_unfolded(const fem::Mesh& mesh, const fem::ShellElement& e) {
  const fem::Vec3& x0 = mesh.nodes[e.nodes[0]];
  const fem::Vec3 first = (mesh.nodes[e.nodes[1]] - x0).cross(mesh.nodes[e.nodes[2]] - x0);
  const fem::Vec3 second = (mesh.nodes[e.nodes[2]] - x0).cross(mesh.nodes[e.nodes[3]] - x0);
  return first.dot(second) > 0.0;
}

/// True when the sets are pairwise disjoint and their union is exactly `whole`.
inline bool partitions(const std::vector<std::vector<int>>& parts, const std::vector<int>& whole) {
  std::multiset<int> together;
  for (const auto& part : parts) together.insert(part.begin(), part.end());
  const std::multiset<int> expected(whole.begin(), whole.end());
  return together == expected && std::set<int>(whole.begin(), whole.end()).size() == whole.size();
}

/// True when `loop` equals `expected` up to a cyclic shift, in either direction.
inline bool same_cycle(std::vector<int> loop, const std::vector<int>& expected) {
  if (loop.size() != expected.size() || loop.empty()) return false;
  for (int pass = 0; pass < 2; ++pass) {
    const auto start = std::find(loop.begin(), loop.end(), expected.front());
    if (start != loop.end()) {
      std::rotate(loop.begin(), start, loop.end());
      if (loop == expected) return true;
    }
    std::reverse(loop.begin(), loop.end());
  }
  return false;
}

/// Distance from p to the closed polyline `loop` [mm].
inline double distance_to_loop(const fem::Vec3& p, const std::vector<fem::Vec3>& loop) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const fem::Vec3 a = loop[k], b = loop[(k + 1) % loop.size()];
    const double length2 = (b - a).squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(b - a) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * (b - a))).norm());
  }
  return best;
}

}  // namespace valveplan::test
