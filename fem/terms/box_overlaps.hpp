// Broad phase over axis-aligned boxes of any size (sweep and prune on x): the candidate
// pairs of primitives (points, segments, triangles, swept or inflated) whose boxes overlap.
// Boxes are sorted by their lower x bound; each box then scans the boxes whose lower x bound
// falls within its own x interval and keeps those that also overlap it in y and z. Cost
// O(n log n + k_x), k_x the pairs overlapping in x alone: for a sheet of extent L and boxes
// of size b that is about n^2 b / L, a few hundred partners per box for a valve at 1 mm.
#pragma once

#include <array>
#include <vector>

#include "fem/core/types.hpp"

namespace valveplan::fem {

/// A closed axis-aligned box [low, high] [mm].
struct Box {
  Vec3 low = Vec3::Zero();
  Vec3 high = Vec3::Zero();
  /// The smallest box holding `points`, grown by `margin` [mm] on every side.
  template <class Points>
  static Box around(const Points& points, double margin) {
    Box box{points[0], points[0]};
    for (const Vec3& p : points) {
      box.low = box.low.cwiseMin(p);
      box.high = box.high.cwiseMax(p);
    }
    box.low.array() -= margin;
    box.high.array() += margin;
    return box;
  }
};

/// Every (i, j) with a[i] and b[j] overlapping (closed intervals on all three axes), sorted
/// lexicographically.
std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a,
                                                  const std::vector<Box>& b);

/// Every (i, j), i < j, with a[i] and a[j] overlapping, sorted lexicographically.
std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a);

}  // namespace valveplan::fem
