// Broad phase over axis-aligned boxes of any size (sweep and prune on x within slabs of y):
// the candidate pairs of primitives (points, segments, triangles, swept or inflated) whose
// boxes overlap. The y range is cut into slabs twice as wide as the median box is tall; a
// box is listed in every slab its y interval meets, each slab's boxes sorted by their lower
// x bound; within a slab each box scans the boxes whose lower x bound falls within its own
// x interval and keeps those that also overlap it in y and z, and a pair is reported only
// in the slab holding the lower y bound of the two boxes' intersection (so once). Cost
// O(n log n + k), k the pairs of one slab overlapping in x. A single sweep on x over the
// whole valve at 1 mm met a few hundred boxes per box (n^2 b / L for a sheet of extent L
// and boxes of size b); the slabs cut that by about L / 2b.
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
