// The surface barrier term (see the header).
#include "fem/terms/surface_barrier_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "fem/core/check.hpp"
#include "fem/terms/box_overlaps.hpp"
#include "fem/terms/primitive_distance.hpp"

namespace valveplan::fem {
namespace {

PrimitiveDistance pair_distance(const std::array<Vec3, 4>& y, bool edge_edge, bool derivatives) {
  return edge_edge ? edge_edge_distance(y[0], y[1], y[2], y[3], derivatives)
                   : point_triangle_distance(y[0], y[1], y[2], y[3], derivatives);
}

std::array<Vec3, 4> gather(const VectorXd& x, const std::array<int, 4>& nodes) {
  return {node_position(x, nodes[0]), node_position(x, nodes[1]), node_position(x, nodes[2]),
          node_position(x, nodes[3])};
}

/// A bound on |d'(t)| of a pair's distance along y(t) = y0 + t dy: the largest speed of
/// each primitive's points relative to the pair's mean motion, summed.
double relative_speed_bound(const std::array<Vec3, 4>& dy, bool edge_edge) {
  const Vec3 mean = 0.25 * (dy[0] + dy[1] + dy[2] + dy[3]);
  const int split = edge_edge ? 2 : 1;  // first primitive's points are [0, split)
  double first = 0.0, second = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double speed = (dy[k] - mean).norm();
    if (k < split)
      first = std::max(first, speed);
    else
      second = std::max(second, speed);
  }
  return first + second;
}

/// The gap between the two primitives' bounding boxes (a lower bound on their distance).
double box_gap(const std::array<Vec3, 4>& y, bool edge_edge) {
  const int split = edge_edge ? 2 : 1;
  Vec3 low_a = y[0], high_a = y[0], low_b = y[split], high_b = y[split];
  for (int k = 1; k < split; ++k) {
    low_a = low_a.cwiseMin(y[k]);
    high_a = high_a.cwiseMax(y[k]);
  }
  for (int k = split + 1; k < 4; ++k) {
    low_b = low_b.cwiseMin(y[k]);
    high_b = high_b.cwiseMax(y[k]);
  }
  const Vec3 gap = (low_b - high_a).cwiseMax(low_a - high_b).cwiseMax(Vec3::Zero());
  return gap.norm();
}

/// Conservative advancement along y(t) = y0 + t dy, t in [0, 1], for one pair: the first t
/// (from below, to within 10 % of the target) at which its distance may reach `target`, or 1.
/// `bound` is relative_speed_bound(dy, edge_edge).
double advance(const std::array<Vec3, 4>& y0, const std::array<Vec3, 4>& dy, bool edge_edge,
               double d0, double target, double bound) {
  double t = 0.0, d = d0;
  for (int round = 0; round < 128; ++round) {
    if (d - target >= bound * (1.0 - t)) return 1.0;  // cannot reach the target before t = 1
    t += (d - target) / bound;
    std::array<Vec3, 4> y;
    for (int k = 0; k < 4; ++k) y[k] = y0[k] + t * dy[k];
    d = std::sqrt(pair_distance(y, edge_edge, false).squared);
    if (d - target <= 0.1 * target) return t;
  }
  return t;
}

}  // namespace

SurfaceBarrierTerm::SurfaceBarrierTerm(const Mesh& mesh, const std::vector<int>& shells,
                                       const SurfaceBarrierParameters& parameters)
    : parameters_(parameters),
      mesh_node_count_(mesh.node_count()),
      reference_(mesh.reference_positions()) {
  parameters_.validate();
  std::map<int, std::vector<int>> shells_of_node;  // mesh node -> local shells holding it
  std::map<std::array<int, 2>, std::array<int, 2>> edges;  // edge -> its (up to 2) shells
  auto add_triangle = [&](int local, int a, int b, int c) {
    triangles_.push_back({a, b, c});
    triangle_shell_.push_back(local);
    for (auto [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      auto [it, added] = edges.try_emplace({std::min(p, q), std::max(p, q)}, std::array{-1, -1});
      std::array<int, 2>& holders = it->second;
      if (holders[0] != local && holders[1] != local) holders[holders[0] < 0 ? 0 : 1] = local;
    }
  };
  for (int local = 0; local < static_cast<int>(shells.size()); ++local) {
    const int s = shells[local];
    VP_CHECK(s >= 0 && s < static_cast<int>(mesh.shells.size()), "unknown shell index");
    const ShellElement& shell = mesh.shells[s];
    for (int a = 0; a < shell.node_count(); ++a) {
      VP_CHECK(shell.nodes[a] >= 0 && shell.nodes[a] < mesh.node_count(), "unknown shell node");
      shells_of_node[shell.nodes[a]].push_back(local);
    }
    add_triangle(local, shell.nodes[0], shell.nodes[1], shell.nodes[2]);
    if (shell.is_quad()) add_triangle(local, shell.nodes[0], shell.nodes[2], shell.nodes[3]);
  }
  for (const auto& [node, holders] : shells_of_node) {
    vertices_.push_back(node);
    vertex_shells_.push_back(holders);
  }
  for (const auto& [edge, holders] : edges) {
    edges_.push_back(edge);
    edge_shells_.push_back(holders);
  }
  // Shells sharing a node with each shell (itself included), sorted.
  neighbours_.resize(shells.size());
  for (const auto& [node, holders] : shells_of_node)
    for (int a : holders) neighbours_[a].insert(neighbours_[a].end(), holders.begin(), holders.end());
  for (std::vector<int>& list : neighbours_) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
}

bool SurfaceBarrierTerm::adjacent(int first_shell, int second_shell) const {
  const std::vector<int>& list = neighbours_[first_shell];
  return std::binary_search(list.begin(), list.end(), second_shell);
}

bool SurfaceBarrierTerm::excluded_point_triangle(const std::array<int, 2>& pair) const {
  for (int s : vertex_shells_[pair[0]])
    if (adjacent(triangle_shell_[pair[1]], s)) return true;
  return false;
}

bool SurfaceBarrierTerm::excluded_edge_edge(const std::array<int, 2>& pair) const {
  for (int a : edge_shells_[pair[0]])
    for (int b : edge_shells_[pair[1]])
      if (a >= 0 && b >= 0 && adjacent(a, b)) return true;
  return false;
}

SurfaceBarrierParameters SurfaceBarrierTerm::pair_parameters(const std::array<int, 4>& nodes,
                                                           bool edge_edge) const {
  SurfaceBarrierParameters pair = parameters_;
  const double reference = std::sqrt(pair_distance(gather(reference_, nodes), edge_edge, false).squared);
  pair.distance = std::min(pair.distance, reference_distance_fraction * reference);
  return pair;
}

void SurfaceBarrierTerm::check_size(const VectorXd& x) const {
  VP_CHECK(x.size() >= 3 * mesh_node_count_, "state shorter than 3 x mesh nodes");
}

std::array<int, 4> SurfaceBarrierTerm::point_triangle_nodes(const std::array<int, 2>& pair) const {
  const std::array<int, 3>& t = triangles_[pair[1]];
  return {vertices_[pair[0]], t[0], t[1], t[2]};
}

std::array<int, 4> SurfaceBarrierTerm::edge_edge_nodes(const std::array<int, 2>& pair) const {
  const std::array<int, 2>&e = edges_[pair[0]], &f = edges_[pair[1]];
  return {e[0], e[1], f[0], f[1]};
}

SurfaceBarrierTerm::Candidates SurfaceBarrierTerm::candidates(
    const std::vector<const VectorXd*>& frames, double margin) const {
  auto box = [&](auto nodes) {
    std::vector<Vec3> points;
    for (const VectorXd* x : frames)
      for (int n : nodes) points.push_back(node_position(*x, n));
    return Box::around(points, margin);
  };
  std::vector<Box> vertex_boxes, triangle_boxes, edge_boxes;
  vertex_boxes.reserve(vertices_.size());
  for (int v : vertices_) vertex_boxes.push_back(box(std::array<int, 1>{v}));
  triangle_boxes.reserve(triangles_.size());
  for (const auto& t : triangles_) triangle_boxes.push_back(box(t));
  edge_boxes.reserve(edges_.size());
  for (const auto& e : edges_) edge_boxes.push_back(box(e));

  Candidates result;
  for (const auto& pair : overlapping_boxes(vertex_boxes, triangle_boxes))
    if (!excluded_point_triangle(pair)) result.point_triangle.push_back(pair);
  for (const auto& pair : overlapping_boxes(edge_boxes))
    if (!excluded_edge_edge(pair)) result.edge_edge.push_back(pair);
  return result;
}

double SurfaceBarrierTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  check_size(x);
  const double dhat_squared = parameters_.distance * parameters_.distance;
  const Candidates c = candidates({&x}, 0.5 * parameters_.distance);
  double energy = 0.0;
  auto visit = [&](const std::array<int, 4>& nodes, bool edge_edge) {
    const std::array<Vec3, 4> y = gather(x, nodes);
    const double squared = pair_distance(y, edge_edge, false).squared;
    if (squared >= dhat_squared) return true;
    const SurfaceBarrierParameters pair = pair_parameters(nodes, edge_edge);
    if (squared >= pair.distance * pair.distance) return true;
    const BarrierValue b = surface_barrier(pair, squared);
    if (!std::isfinite(b.value)) return false;
    energy += b.value;
    if (grad == nullptr && hess == nullptr) return true;
    const PrimitiveDistance pd = pair_distance(y, edge_edge, true);
    const std::array<int, 12> dofs = node_dofs<4>(nodes);
    if (grad != nullptr)
      for (int k = 0; k < 12; ++k) (*grad)[dofs[k]] += b.first * pd.gradient[k];
    if (hess != nullptr) {
      const Mat12 local =
          b.second * pd.gradient * pd.gradient.transpose() + b.first * pd.hessian;
      scatter_hessian<12>(local, dofs, hess);
    }
    return true;
  };
  for (const auto& pair : c.point_triangle)
    if (!visit(point_triangle_nodes(pair), false)) return std::numeric_limits<double>::infinity();
  for (const auto& pair : c.edge_edge)
    if (!visit(edge_edge_nodes(pair), true)) return std::numeric_limits<double>::infinity();
  return energy;
}

double SurfaceBarrierTerm::max_step(const VectorXd& x0, const VectorXd& x1) const {
  check_size(x0);
  check_size(x1);
  const Candidates c =
      candidates({&x0, &x1}, 0.5 * step_distance_fraction * parameters_.distance);
  double limit = 1.0;
  // A pair whose distance d0 cannot fall by (1 - eta) d0 on the step (it would need more
  // relative speed than the bound) is not advanced: its target is at most eta d0, so
  // advance() would return 1. The boxes' gap, a lower bound on d0, settles most pairs
  // before the exact distance and the reference distance of the pair's own d-hat.
  const double keep = 1.0 - step_distance_fraction;
  auto visit = [&](const std::array<int, 4>& nodes, bool edge_edge) {
    const std::array<Vec3, 4> y0 = gather(x0, nodes), y1 = gather(x1, nodes);
    std::array<Vec3, 4> dy;
    for (int k = 0; k < 4; ++k) dy[k] = y1[k] - y0[k];
    const double bound = relative_speed_bound(dy, edge_edge);
    const double gap = box_gap(y0, edge_edge);
    if (gap > 0.0 && keep * gap >= bound) return;
    const double d0 = std::sqrt(pair_distance(y0, edge_edge, false).squared);
    if (!(d0 > 0.0)) {
      limit = 0.0;
      return;
    }
    if (keep * d0 >= bound) return;
    const double target =
        step_distance_fraction * std::min(d0, pair_parameters(nodes, edge_edge).distance);
    limit = std::min(limit, advance(y0, dy, edge_edge, d0, target, bound));
  };
  for (const auto& pair : c.point_triangle) visit(point_triangle_nodes(pair), false);
  for (const auto& pair : c.edge_edge) visit(edge_edge_nodes(pair), true);
  return limit;
}

std::vector<BarrierPair> SurfaceBarrierTerm::active_pairs(const VectorXd& x) const {
  check_size(x);
  const Candidates c = candidates({&x}, 0.5 * parameters_.distance);
  std::vector<BarrierPair> pairs;
  auto visit = [&](const std::array<int, 4>& nodes, bool edge_edge) {
    const double squared = pair_distance(gather(x, nodes), edge_edge, false).squared;
    if (squared >= parameters_.distance * parameters_.distance) return;
    const double dhat = pair_parameters(nodes, edge_edge).distance;
    if (squared < dhat * dhat) pairs.push_back({edge_edge, nodes, std::sqrt(squared), dhat});
  };
  for (const auto& pair : c.point_triangle) visit(point_triangle_nodes(pair), false);
  for (const auto& pair : c.edge_edge) visit(edge_edge_nodes(pair), true);
  return pairs;
}

}  // namespace valveplan::fem
