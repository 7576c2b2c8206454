// Bounding-volume hierarchy over triangles: build, closest-point and ray queries.
#include "fem/metrics/triangle_bvh.hpp"

#include <algorithm>
#include <cmath>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Closest point on the segment [a, b] to p, as the parameter s in [0, 1].
double segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0)) return 0.0;
  return std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
}

/// Squared distance from p to the box [lower, upper].
double box_squared_distance(const Vec3& p, const Vec3& lower, const Vec3& upper) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double below = lower[axis] - p[axis], above = p[axis] - upper[axis];
    const double gap = std::max({below, above, 0.0});
    sum += gap * gap;
  }
  return sum;
}

}  // namespace

TrianglePoint closest_point_on_triangle(const Vec3& p, const TriangleCorners& triangle) {
  const Vec3& a = triangle[0];
  const Vec3& b = triangle[1];
  const Vec3& c = triangle[2];
  const Vec3 ab = b - a, ac = c - a;
  const double scale2 = std::max(ab.squaredNorm(), ac.squaredNorm());
  if (!(ab.cross(ac).squaredNorm() > 1e-24 * scale2 * scale2)) {
    // Degenerate (collinear or collapsed): the closest of the three edges.
    TrianglePoint best;
    double best_distance2 = kInfinity;
    for (int k = 0; k < 3; ++k) {
      const Vec3& from = triangle[k];
      const Vec3& to = triangle[(k + 1) % 3];
      const double s = segment_parameter(p, from, to);
      const Vec3 q = from + s * (to - from);
      const double distance2 = (p - q).squaredNorm();
      if (distance2 < best_distance2) {
        best_distance2 = distance2;
        best.point = q;
        if (s <= 0.0) {
          best.feature = TriangleFeature::vertex, best.feature_index = k;
        } else if (s >= 1.0) {
          best.feature = TriangleFeature::vertex, best.feature_index = (k + 1) % 3;
        } else {
          best.feature = TriangleFeature::edge, best.feature_index = k;
        }
      }
    }
    return best;
  }
  // Voronoi regions of the vertices, edges and face, in the order of Ericson §5.1.5.
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleFeature::vertex, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleFeature::vertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return {a + (d1 / (d1 - d3)) * ab, TriangleFeature::edge, 0};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleFeature::vertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return {a + (d2 / (d2 - d6)) * ac, TriangleFeature::edge, 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleFeature::edge, 1};
  const double inverse = 1.0 / (va + vb + vc);
  return {a + ab * (vb * inverse) + ac * (vc * inverse), TriangleFeature::face, 0};
}

double ray_triangle_parameter(const Vec3& origin, const Vec3& direction,
                              const TriangleCorners& triangle) {
  const Vec3 e1 = triangle[1] - triangle[0];
  const Vec3 e2 = triangle[2] - triangle[0];
  const Vec3 p = direction.cross(e2);
  const double determinant = e1.dot(p);
  const double tolerance = 1e-14 * e1.norm() * e2.norm() * direction.norm();
  if (!(std::abs(determinant) > tolerance)) return kInfinity;  // parallel (or degenerate)
  const double inverse = 1.0 / determinant;
  const Vec3 t = origin - triangle[0];
  const double u = t.dot(p) * inverse;
  if (u < 0.0 || u > 1.0) return kInfinity;
  const Vec3 q = t.cross(e1);
  const double v = direction.dot(q) * inverse;
  if (v < 0.0 || u + v > 1.0) return kInfinity;
  return e2.dot(q) * inverse;
}

TriangleBvh::TriangleBvh(std::vector<TriangleCorners> triangles, int leaf_size)
    : triangles_(std::move(triangles)) {
  VP_CHECK(leaf_size >= 1, "BVH leaf size must be positive");
  const int n = triangle_count();
  if (n == 0) return;
  std::vector<Vec3> centroids(n);
  for (int i = 0; i < n; ++i) {
    for (const Vec3& corner : triangles_[i])
      VP_CHECK(corner.allFinite(), "BVH triangle with a non-finite corner");
    centroids[i] = (triangles_[i][0] + triangles_[i][1] + triangles_[i][2]) / 3.0;
  }
  order_.resize(n);
  for (int i = 0; i < n; ++i) order_[i] = i;
  nodes_.reserve(2 * (n / leaf_size + 1));
  build(0, n, leaf_size, centroids);
}

int TriangleBvh::build(int first, int count, int leaf_size, const std::vector<Vec3>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vec3 lower = Vec3::Constant(kInfinity), upper = Vec3::Constant(-kInfinity);
  Vec3 centroid_lower = lower, centroid_upper = upper;
  for (int k = first; k < first + count; ++k) {
    for (const Vec3& corner : triangles_[order_[k]]) {
      lower = lower.cwiseMin(corner);
      upper = upper.cwiseMax(corner);
    }
    centroid_lower = centroid_lower.cwiseMin(centroids[order_[k]]);
    centroid_upper = centroid_upper.cwiseMax(centroids[order_[k]]);
  }
  nodes_[index].lower = lower;
  nodes_[index].upper = upper;
  if (count <= leaf_size) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  (centroid_upper - centroid_lower).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count,
                   [&](int i, int j) { return centroids[i][axis] < centroids[j][axis]; });
  const int left = build(first, half, leaf_size, centroids);
  const int right = build(first + half, count - half, leaf_size, centroids);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

TriangleBvh::ClosestPoint TriangleBvh::closest_point(const Vec3& query, double search_radius,
                                                     int hint) const {
  ClosestPoint best;
  if (nodes_.empty()) return best;
  double best_distance2 = search_radius * search_radius;
  auto test = [&](int triangle) {
    const TrianglePoint candidate = closest_point_on_triangle(query, triangles_[triangle]);
    const double distance2 = (candidate.point - query).squaredNorm();
    if (distance2 < best_distance2) {
      best_distance2 = distance2;
      best.triangle = triangle;
      best.point = candidate.point;
      best.feature = candidate.feature;
      best.feature_index = candidate.feature_index;
    }
  };
  if (hint >= 0 && hint < triangle_count()) test(hint);
  struct Entry {
    int node;
    double distance2;
  };
  std::array<Entry, 128> stack;
  int size = 0;
  stack[size++] = {0, box_squared_distance(query, nodes_[0].lower, nodes_[0].upper)};
  while (size > 0) {
    const Entry entry = stack[--size];
    if (entry.distance2 >= best_distance2) continue;
    const Node& node = nodes_[entry.node];
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) test(order_[k]);
      continue;
    }
    const Node& left = nodes_[node.left];
    const Node& right = nodes_[node.right];
    Entry near{node.left, box_squared_distance(query, left.lower, left.upper)};
    Entry far{node.right, box_squared_distance(query, right.lower, right.upper)};
    if (far.distance2 < near.distance2) std::swap(near, far);
    VP_CHECK(size + 2 <= static_cast<int>(stack.size()), "BVH deeper than its stack");
    if (far.distance2 < best_distance2) stack[size++] = far;
    if (near.distance2 < best_distance2) stack[size++] = near;
  }
  if (best.triangle >= 0) best.distance = std::sqrt(best_distance2);
  return best;
}

double TriangleBvh::ray_box_entry(const Vec3& origin, const Vec3& inverse_direction,
                                  const Node& node, double t_min, double t_max) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::isinf(inverse_direction[axis])) {  // ray parallel to this slab
      if (origin[axis] < node.lower[axis] || origin[axis] > node.upper[axis]) return kInfinity;
      continue;
    }
    double t1 = (node.lower[axis] - origin[axis]) * inverse_direction[axis];
    double t2 = (node.upper[axis] - origin[axis]) * inverse_direction[axis];
    if (t1 > t2) std::swap(t1, t2);
    t_min = std::max(t_min, t1);
    t_max = std::min(t_max, t2);
    if (t_min > t_max) return kInfinity;
  }
  return t_min;
}

TriangleBvh::RayHit TriangleBvh::first_hit(const Vec3& origin, const Vec3& direction, double t_max,
                                           double t_min) const {
  RayHit best;
  if (nodes_.empty()) return best;
  Vec3 inverse;
  for (int axis = 0; axis < 3; ++axis)
    inverse[axis] = direction[axis] != 0.0 ? 1.0 / direction[axis] : kInfinity;
  double best_t = t_max;
  std::array<int, 128> stack;
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const Node& node = nodes_[stack[--size]];
    if (ray_box_entry(origin, inverse, node, t_min, best_t) == kInfinity) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const double t = ray_triangle_parameter(origin, direction, triangles_[order_[k]]);
        if (t > t_min && t <= best_t) {
          best_t = t;
          best.triangle = order_[k];
          best.distance = t;
        }
      }
      continue;
    }
    const double left = ray_box_entry(origin, inverse, nodes_[node.left], t_min, best_t);
    const double right = ray_box_entry(origin, inverse, nodes_[node.right], t_min, best_t);
    VP_CHECK(size + 2 <= static_cast<int>(stack.size()), "BVH deeper than its stack");
    // Push the farther child first so that the nearer one is searched first.
    if (left <= right) {
      if (right != kInfinity) stack[size++] = node.right;
      if (left != kInfinity) stack[size++] = node.left;
    } else {
      if (left != kInfinity) stack[size++] = node.left;
      stack[size++] = node.right;
    }
  }
  return best;
}

bool TriangleBvh::any_hit(const Vec3& origin, const Vec3& direction, double t_max,
                          double t_min) const {
  if (nodes_.empty()) return false;
  Vec3 inverse;
  for (int axis = 0; axis < 3; ++axis)
    inverse[axis] = direction[axis] != 0.0 ? 1.0 / direction[axis] : kInfinity;
  std::array<int, 128> stack;
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const Node& node = nodes_[stack[--size]];
    if (ray_box_entry(origin, inverse, node, t_min, t_max) == kInfinity) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const double t = ray_triangle_parameter(origin, direction, triangles_[order_[k]]);
        if (t > t_min && t <= t_max && t < kInfinity) return true;  // +inf: a miss
      }
      continue;
    }
    VP_CHECK(size + 2 <= static_cast<int>(stack.size()), "BVH deeper than its stack");
    stack[size++] = node.right;
    stack[size++] = node.left;
  }
  return false;
}

}  // namespace valveplan::fem
