// Construction of the ring patch over the annulus, its drop onto the thickened leaflets
// and its shrink-wrap onto them.
#include "fem/metrics/orifice_patch.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

constexpr double kDamping = 1e-4;  ///< eps of the file comment

/// The closed polyline with cumulative arc lengths (size n + 1, last = perimeter).
struct Polyline {
  std::vector<Vec3> points;
  std::vector<double> arc;

  explicit Polyline(const std::vector<Vec3>& loop) : points(loop), arc(loop.size() + 1, 0.0) {
    const int n = static_cast<int>(points.size());
    for (int j = 0; j < n; ++j) arc[j + 1] = arc[j] + (points[(j + 1) % n] - points[j]).norm();
  }
  double perimeter() const { return arc.back(); }
  /// The point at arc-length fraction t in [0, 1].
  Vec3 at(double t) const {
    const double s = std::clamp(t, 0.0, 1.0) * perimeter();
    const int n = static_cast<int>(points.size());
    const int j = std::clamp(
        static_cast<int>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin()) - 1, 0, n - 1);
    const double length = arc[j + 1] - arc[j];
    const double f = length > 0.0 ? (s - arc[j]) / length : 0.0;
    return (1.0 - f) * points[j] + f * points[(j + 1) % n];
  }
};

/// Zips two closed rings (node indices with ascending parameters in [0, 1)) into triangles.
void zip_rings(const std::vector<int>& inner, const std::vector<double>& inner_t,
               const std::vector<int>& outer, const std::vector<double>& outer_t,
               std::vector<std::array<int, 3>>* triangles) {
  const int m = static_cast<int>(inner.size()), n = static_cast<int>(outer.size());
  int i = 0, j = 0;
  while (i < m || j < n) {
    const double next_inner = i + 1 < m ? inner_t[i + 1] : inner_t[0] + 1.0;
    const double next_outer = j + 1 < n ? outer_t[j + 1] : outer_t[0] + 1.0;
    if (j == n || (i < m && next_inner < next_outer)) {
      triangles->push_back({inner[i % m], outer[j % n], inner[(i + 1) % m]});
      ++i;
    } else {
      triangles->push_back({inner[i % m], outer[j % n], outer[(j + 1) % n]});
      ++j;
    }
  }
}

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

/// Unique undirected edges of a triangle list.
std::vector<std::array<int, 2>> unique_edges(const std::vector<std::array<int, 3>>& triangles) {
  std::unordered_set<std::uint64_t> seen;
  std::vector<std::array<int, 2>> edges;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (seen.insert(edge_key(a, b)).second) edges.push_back({a, b});
    }
  return edges;
}

}  // namespace

AnnulusFrame annulus_frame(const std::vector<Vec3>& loop) {
  const int n = static_cast<int>(loop.size());
  if (n < 3) throw ConfigError("roa.annulus", "the annulus loop needs at least 3 nodes");
  AnnulusFrame frame;
  Vec3 weighted = Vec3::Zero();
  for (int j = 0; j < n; ++j) {
    const double length = (loop[(j + 1) % n] - loop[j]).norm();
    frame.perimeter += length;
    weighted += 0.5 * length * (loop[j] + loop[(j + 1) % n]);
  }
  if (!(frame.perimeter > 0.0))
    throw ConfigError("roa.annulus", "the annulus loop has zero length");
  frame.centroid = weighted / frame.perimeter;
  Vec3 newell = Vec3::Zero();
  for (int j = 0; j < n; ++j)
    newell += (loop[j] - frame.centroid).cross(loop[(j + 1) % n] - frame.centroid);
  if (!(newell.norm() > 1e-12 * frame.perimeter * frame.perimeter))
    throw ConfigError("roa.annulus", "the annulus loop encloses no area (collinear nodes?)");
  frame.normal = newell.normalized();
  for (const Vec3& p : loop) {
    const Vec3 r = p - frame.centroid;
    frame.mean_radius += (r - r.dot(frame.normal) * frame.normal).norm() / n;
  }
  return frame;
}

OrificePatch initial_orifice_patch(const std::vector<Vec3>& loop, const AnnulusFrame& frame,
                                   double resolution) {
  VP_CHECK(resolution > 0.0, "positive patch resolution expected");
  const Polyline polyline(loop);
  const double perimeter = polyline.perimeter();
  OrificePatch patch;
  // Boundary ring: every polyline segment cut into ceil(length / resolution) pieces.
  std::vector<int> boundary;
  std::vector<double> boundary_t;
  const int n = static_cast<int>(loop.size());
  for (int j = 0; j < n; ++j) {
    const double length = polyline.arc[j + 1] - polyline.arc[j];
    if (!(length > 1e-9 * perimeter)) continue;  // repeated node
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / resolution - 1e-9)));
    for (int q = 0; q < pieces; ++q) {
      const double f = static_cast<double>(q) / pieces;
      boundary.push_back(static_cast<int>(patch.nodes.size()));
      boundary_t.push_back((polyline.arc[j] + f * length) / perimeter);
      patch.nodes.push_back((1.0 - f) * loop[j] + f * loop[(j + 1) % n]);
      patch.fixed.push_back(1);
    }
  }
  const int boundary_count = static_cast<int>(boundary.size());
  VP_CHECK(boundary_count >= 3, "annulus loop with fewer than 3 distinct points");
  const int ring_count = std::max(2, static_cast<int>(std::ceil(frame.mean_radius / resolution)));
  std::vector<int> inner{static_cast<int>(patch.nodes.size())};
  std::vector<double> inner_t{0.0};
  patch.nodes.push_back(frame.centroid);
  patch.fixed.push_back(0);
  for (int k = 1; k <= ring_count; ++k) {
    std::vector<int> ring;
    std::vector<double> ring_t;
    if (k == ring_count) {
      ring = boundary;
      ring_t = boundary_t;
    } else {
      const double rho = static_cast<double>(k) / ring_count;
      const int count = std::max(6, static_cast<int>(std::ceil(rho * boundary_count)));
      const double offset = 0.5 * (k % 2);
      for (int i = 0; i < count; ++i) {
        const double t = (i + offset) / count;
        ring.push_back(static_cast<int>(patch.nodes.size()));
        ring_t.push_back(t);
        patch.nodes.push_back(frame.centroid + rho * (polyline.at(t) - frame.centroid));
        patch.fixed.push_back(0);
      }
    }
    if (k == 1) {
      const int m = static_cast<int>(ring.size());
      for (int i = 0; i < m; ++i) patch.triangles.push_back({inner[0], ring[i], ring[(i + 1) % m]});
    } else {
      zip_rings(inner, inner_t, ring, ring_t, &patch.triangles);
    }
    inner = std::move(ring);
    inner_t = std::move(ring_t);
  }
  // Orient along +n (the initial patch is a cone over the annulus, a graph over its plane).
  for (auto& t : patch.triangles) {
    const Vec3 normal =
        (patch.nodes[t[1]] - patch.nodes[t[0]]).cross(patch.nodes[t[2]] - patch.nodes[t[0]]);
    if (normal.dot(frame.normal) < 0.0) std::swap(t[1], t[2]);
  }
  return patch;
}

std::vector<char> drop_onto_leaflets(OrificePatch* patch, const AnnulusFrame& frame,
                                     const TriangleBvh& solid, const Vec3& u, double lid_height,
                                     double drop_length) {
  const int node_count = static_cast<int>(patch->nodes.size());
  // Lid: every free node moved to height lid_height along u, then dropped along -u.
  std::vector<int> spanned_index(node_count, -1);
  std::vector<int> spanned;
  std::vector<double> height(node_count);
  for (int i = 0; i < node_count; ++i) {
    Vec3& p = patch->nodes[i];
    height[i] = (p - frame.centroid).dot(u);
    if (patch->fixed[i]) continue;
    const Vec3 origin = p + (lid_height - height[i]) * u;
    const TriangleBvh::RayHit hit = solid.first_hit(origin, -u, drop_length);
    if (hit.triangle >= 0) {
      height[i] = lid_height - hit.distance;
      p = origin - hit.distance * u;
    } else {
      spanned_index[i] = static_cast<int>(spanned.size());
      spanned.push_back(i);
    }
  }
  std::vector<char> over_hole(node_count, 0);
  for (int i : spanned) over_hole[i] = 1;
  const int count = static_cast<int>(spanned.size());
  if (count == 0) return over_hole;
  // Harmonic fill of the heights over the holes: sum_j (s_i - s_j) = 0 for every spanned
  // node i over its edge neighbours j, the landed and boundary nodes held.
  Triplets entries;
  VectorXd rhs = VectorXd::Zero(count);
  for (const auto& e : unique_edges(patch->triangles)) {
    for (int side = 0; side < 2; ++side) {
      const int a = e[side], b = e[1 - side];
      const int i = spanned_index[a];
      if (i < 0) continue;
      entries.emplace_back(i, i, 1.0);
      if (spanned_index[b] >= 0)
        entries.emplace_back(i, spanned_index[b], -1.0);
      else
        rhs[i] += height[b];
    }
  }
  SparseMatrix matrix(count, count);
  matrix.setFromTriplets(entries.begin(), entries.end());
  for (int i = 0; i < count; ++i) matrix.coeffRef(i, i) += 1e-12;  // isolated components
  Eigen::SimplicialLDLT<SparseMatrix> solver(matrix);
  VP_CHECK(solver.info() == Eigen::Success, "harmonic fill not positive definite");
  const VectorXd fill = solver.solve(rhs);
  for (int i = 0; i < count; ++i) {
    Vec3& p = patch->nodes[spanned[i]];
    p += (fill[i] - height[spanned[i]]) * u;
  }
  return over_hole;
}

ShrinkWrapReport shrink_wrap(OrificePatch* patch, const TriangleBvh& leaflets,
                             const std::vector<char>& over_hole,
                             const ShrinkWrapSettings& settings) {
  const double h = settings.thickness, wrap = settings.wrap_distance;
  const double beta = settings.step_fraction, mu = settings.smoothing_weight;
  const int node_count = static_cast<int>(patch->nodes.size());
  VP_CHECK(static_cast<int>(over_hole.size()) == node_count, "one hole flag per patch node");
  std::vector<int> free_index(node_count, -1);
  std::vector<int> free_nodes;
  for (int i = 0; i < node_count; ++i)
    if (!patch->fixed[i]) {
      free_index[i] = static_cast<int>(free_nodes.size());
      free_nodes.push_back(i);
    }
  const int free_count = static_cast<int>(free_nodes.size());
  ShrinkWrapReport report;
  if (free_count == 0) return report;
  // Graph Laplacian of the patch edges over the free nodes (fixed neighbours go to the
  // right-hand side); the pattern is fixed, only the diagonal weights change.
  const std::vector<std::array<int, 2>> edges = unique_edges(patch->triangles);
  std::vector<double> degree(free_count, 0.0);
  std::vector<std::vector<int>> fixed_neighbours(free_count);
  Triplets pattern;
  for (const auto& e : edges) {
    const int a = free_index[e[0]], b = free_index[e[1]];
    if (a >= 0) degree[a] += 1.0;
    if (b >= 0) degree[b] += 1.0;
    if (a >= 0 && b >= 0) {
      pattern.emplace_back(a, b, -mu);
      pattern.emplace_back(b, a, -mu);
    } else if (a >= 0) {
      fixed_neighbours[a].push_back(e[1]);
    } else if (b >= 0) {
      fixed_neighbours[b].push_back(e[0]);
    }
  }
  for (int i = 0; i < free_count; ++i) pattern.emplace_back(i, i, 0.0);
  SparseMatrix matrix(free_count, free_count);
  matrix.setFromTriplets(pattern.begin(), pattern.end());
  std::vector<double*> diagonal(free_count);
  for (int i = 0; i < free_count; ++i) diagonal[i] = &matrix.coeffRef(i, i);
  Eigen::SimplicialLDLT<SparseMatrix> solver;
  solver.analyzePattern(matrix);

  std::vector<int> hint(free_count, -1);
  std::vector<double> weight(free_count), distance(free_count);
  Eigen::MatrixX3d target(free_count, 3), rhs(free_count, 3);
  std::vector<Vec3> anchor(free_count);  // tangential anchors: the positions on entry
  for (int i = 0; i < free_count; ++i) anchor[i] = patch->nodes[free_nodes[i]];
  std::vector<Vec3> previous_gradient(free_count, Vec3::Zero());
  std::vector<double> relaxation(free_count, 1.0);
  std::vector<Vec3> moves(free_count, Vec3::Zero());  // each free node's last move
  std::vector<double> under_relaxation(free_count, 1.0);
  const double negligible = settings.tolerance * h;  // a move that cannot hold up convergence
  for (int iteration = 0; iteration < settings.max_iterations; ++iteration) {
    int attracted = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : attracted) if (free_count > 256)
    for (int i = 0; i < free_count; ++i) {
      const Vec3 p = patch->nodes[free_nodes[i]];
      const TriangleBvh::ClosestPoint closest =
          leaflets.closest_point(p, std::numeric_limits<double>::infinity(), hint[i]);
      hint[i] = closest.triangle;
      const double d = closest.distance;
      distance[i] = d;
      weight[i] = 0.0;
      target.row(i) = p.transpose();
      if (over_hole[free_nodes[i]] || closest.triangle < 0 || !(d > 1e-12 * h)) continue;
      const Vec3 g = (p - closest.point) / d;
      weight[i] = 1.0;
      ++attracted;
      // Between two surfaces (in the crease where the layers of two leaflets meet) the
      // closest point jumps from one to the other and g with it; halving the step of a
      // node whose g turned by more than 60 degrees damps that two-cycle.
      if (g.dot(previous_gradient[i]) < 0.5 && previous_gradient[i] != Vec3::Zero())
        relaxation[i] *= 0.5;
      previous_gradient[i] = g;
      const Vec3 normal_target =
          d > wrap ? Vec3(p - beta * (d - wrap) * g) : Vec3(closest.point + wrap * g);
      const Vec3 to_anchor = anchor[i] - p;
      const Vec3 step = normal_target + to_anchor - to_anchor.dot(g) * g - p;
      target.row(i) = (p + relaxation[i] * step).transpose();
    }
    for (int i = 0; i < free_count; ++i) {
      *diagonal[i] = weight[i] + kDamping + mu * degree[i];
      Vec3 b = weight[i] * target.row(i).transpose() + kDamping * patch->nodes[free_nodes[i]];
      for (int j : fixed_neighbours[i]) b += mu * patch->nodes[j];
      rhs.row(i) = b.transpose();
    }
    solver.factorize(matrix);
    VP_CHECK(solver.info() == Eigen::Success, "shrink-wrap system not positive definite");
    const Eigen::MatrixX3d solution = solver.solve(rhs);
    for (int i = 0; i < free_count; ++i) {
      Vec3& p = patch->nodes[free_nodes[i]];
      Vec3 move = solution.row(i).transpose() - p;
      // A node that would move back along its last move is in a two-cycle: its move is
      // under-relaxed (halved each time), which leaves the fixed point where it was. Only
      // moves longer than the tolerance count: a node at rest reverses its sub-tolerance
      // jitter about every third iteration, and halving on that froze it.
      const double move_length = move.norm(), last_length = moves[i].norm();
      if (move_length > negligible && last_length > negligible &&
          move.dot(moves[i]) < -0.5 * move_length * last_length)
        under_relaxation[i] *= 0.5;
      move *= under_relaxation[i];
      const double allowed = std::max(0.9 * (distance[i] - wrap), 0.25 * h);
      const double length = move.norm();
      if (length > allowed) move *= allowed / length;
      p += move;
      moves[i] = move;
    }
    // Convergence on the shape: the move along the patch's vertex normal (sliding within
    // the patch, as smoothing evens out the cells, does not change the surface).
    std::vector<Vec3> normals(node_count, Vec3::Zero());
    for (const auto& t : patch->triangles) {
      const Vec3 n =
          (patch->nodes[t[1]] - patch->nodes[t[0]]).cross(patch->nodes[t[2]] - patch->nodes[t[0]]);
      for (int a : t) normals[a] += n;
    }
    double largest = 0.0;
    for (int i = 0; i < free_count; ++i) {
      // Nodes inside the thickened layer are skipped: in a gap thinner than h (coapting
      // leaflets) no place is d_w from both sides and they never settle, but they stay
      // within 0.7 h of the leaflets, where they decide nothing.
      if (distance[i] < wrap) continue;
      const Vec3& n = normals[free_nodes[i]];
      const double normal_move =
          n.norm() > 0.0 ? std::abs(moves[i].dot(n.normalized())) : moves[i].norm();
      largest = std::max(largest, normal_move);
    }
    report.iterations = iteration + 1;
    report.last_largest_move = largest;
    report.attracted_nodes = attracted;
    if (iteration >= 2 && largest < negligible) {
      report.converged = true;
      break;
    }
  }
  report.under_relaxed_nodes = static_cast<int>(std::count_if(
      under_relaxation.begin(), under_relaxation.end(), [](double f) { return f < 1.0; }));
  return report;
}

}  // namespace valveplan::fem
