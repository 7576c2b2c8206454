// Broad phase for contact: a uniform grid of cubic cells over a point cloud (the Gauss
// points of the contact surfaces), stored as a hash table so that memory and build time
// are O(n) whatever the extent of the cloud. A query visits the (at most 27) cells its
// ball's bounding box overlaps and keeps the points strictly closer than the radius, so
// for radius <= cell size it returns exactly the points a brute-force search returns
// (tests/fem/terms checks this on random clouds). Built once per evaluation (the mesh
// moves); read-only afterwards and safe to query from many threads.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/core/types.hpp"

namespace valveplan::fem {

class SpatialHash {
 public:
  /// Builds the grid over `points` [mm] with cubic cells of edge `cell_size` [mm] (> 0).
  /// Points must be finite (VP_CHECK). Cost O(n): cell keys, then a counting sort into a
  /// table of about 2n buckets.
  SpatialHash(const std::vector<Vec3>& points, double cell_size);

  double cell_size() const { return cell_size_; }
  int point_count() const { return static_cast<int>(entries_.size()); }

  /// Calls visit(j, squared_distance) once for every point j with |p_j - q| < radius [mm]
  /// (strict), including the query point itself when it is one of the points.
  /// Requires radius <= cell_size (VP_CHECK).
  template <class Visit>
  void for_each_within(const Vec3& q, double radius, Visit&& visit) const;

  /// The same for any radius > 0: visits the cells the ball's bounding box overlaps, or
  /// every point when those cells outnumber the points (a query far larger than the
  /// cloud's spacing).
  template <class Visit>
  void for_each_within_any(const Vec3& q, double radius, Visit&& visit) const;

  /// Calls visit(i, j, squared_distance) once for every unordered pair of distinct points
  /// with |p_i - p_j| < radius <= cell_size (VP_CHECK), in an order fixed by the grid (i
  /// and j in either order). Half the distance tests of a for_each_within() per point:
  /// each point meets the later points of its own cell and those of the 13 cells that
  /// follow its cell in (z, y, x) order among the 26 around it.
  template <class Visit>
  void for_each_pair_within(double radius, Visit&& visit) const;

  /// Every pair (i, j), i < j, with |p_i - p_j| < radius <= cell_size, sorted
  /// lexicographically.
  std::vector<std::array<int, 2>> pairs_within(double radius) const;

 private:
  struct Entry {
    std::array<std::int64_t, 3> cell;
    Vec3 position;
    int index;
  };
  std::array<std::int64_t, 3> cell_of(const Vec3& p) const;
  /// Visits the points strictly within `radius` of q among the cells low..high (per axis,
  /// inclusive), cell by cell in z, y, x order.
  template <class Visit>
  void visit_box(const Vec3& q, double radius, const std::array<std::int64_t, 3>& low,
                 const std::array<std::int64_t, 3>& high, Visit& visit) const;
  /// Calls visit(entry, squared_distance) for the entries of `cell` at positions >= from in
  /// its bucket that lie strictly within sqrt(radius_squared) of q.
  template <class Visit>
  void visit_cell(const std::array<std::int64_t, 3>& cell, int from, const Vec3& q,
                  double radius_squared, Visit&& visit) const;
  std::size_t bucket_of(const std::array<std::int64_t, 3>& cell) const;

  double cell_size_;
  double inverse_cell_size_;
  std::size_t bucket_mask_ = 0;    ///< bucket count - 1 (a power of two)
  std::vector<int> bucket_begin_;  ///< CSR offsets into entries_, size buckets + 1
  std::vector<Entry> entries_;     ///< points sorted by bucket
};

/// Reference O(n^2) search: every pair i < j with |p_i - p_j| < radius, sorted.
std::vector<std::array<int, 2>> brute_force_pairs_within(const std::vector<Vec3>& points,
                                                         double radius);

template <class Visit>
void SpatialHash::for_each_within(const Vec3& q, double radius, Visit&& visit) const {
  VP_CHECK(radius <= cell_size_, "query radius larger than the cell size");
  // radius <= the cell size: the box spans at most 3 cells per axis (27 in all).
  visit_box(q, radius, cell_of(q - Vec3::Constant(radius)), cell_of(q + Vec3::Constant(radius)),
            visit);
}

template <class Visit>
void SpatialHash::for_each_within_any(const Vec3& q, double radius, Visit&& visit) const {
  VP_CHECK(radius > 0.0, "query radius must be > 0");
  const std::array<std::int64_t, 3> low = cell_of(q - Vec3::Constant(radius));
  const std::array<std::int64_t, 3> high = cell_of(q + Vec3::Constant(radius));
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) cells *= static_cast<double>(high[k] - low[k] + 1);
  if (cells <= static_cast<double>(entries_.size())) {
    visit_box(q, radius, low, high, visit);
    return;
  }
  const double radius_squared = radius * radius;
  for (const Entry& e : entries_) {
    const double squared = (e.position - q).squaredNorm();
    if (squared < radius_squared) visit(e.index, squared);
  }
}

template <class Visit>
void SpatialHash::visit_cell(const std::array<std::int64_t, 3>& cell, int from, const Vec3& q,
                             double radius_squared, Visit&& visit) const {
  const std::size_t bucket = bucket_of(cell);
  for (int k = std::max(from, bucket_begin_[bucket]); k < bucket_begin_[bucket + 1]; ++k) {
    const Entry& e = entries_[k];
    // Other cells that share the bucket are skipped, so each point is seen once.
    // (Element-wise: std::array's operator!= is a memcmp call, ~10 % of a closure.)
    if (e.cell[0] != cell[0] || e.cell[1] != cell[1] || e.cell[2] != cell[2]) continue;
    const double squared = (e.position - q).squaredNorm();
    if (squared < radius_squared) visit(e, squared);
  }
}

template <class Visit>
void SpatialHash::for_each_pair_within(double radius, Visit&& visit) const {
  VP_CHECK(radius <= cell_size_, "query radius larger than the cell size");
  const double radius_squared = radius * radius;
  const int n = static_cast<int>(entries_.size());
  for (int a = 0; a < n; ++a) {
    const Entry& e = entries_[a];
    auto pair = [&](const Entry& f, double squared) { visit(e.index, f.index, squared); };
    // The own cell: the entries after this one in its bucket (a bucket holds whole cells).
    visit_cell(e.cell, a + 1, e.position, radius_squared, pair);
    // The 13 neighbours after the own cell in (z, y, x) order: (0, 0, 1), (0, 1, -1..1),
    // (1, -1..1, -1..1) as (dz, dy, dx).
    for (int dz = 0; dz <= 1; ++dz)
      for (int dy = dz == 0 ? 0 : -1; dy <= 1; ++dy)
        for (int dx = dz == 0 && dy == 0 ? 1 : -1; dx <= 1; ++dx)
          visit_cell({e.cell[0] + dx, e.cell[1] + dy, e.cell[2] + dz}, 0, e.position,
                     radius_squared, pair);
  }
}

template <class Visit>
void SpatialHash::visit_box(const Vec3& q, double radius, const std::array<std::int64_t, 3>& low,
                            const std::array<std::int64_t, 3>& high, Visit& visit) const {
  const double radius_squared = radius * radius;
  for (std::int64_t z = low[2]; z <= high[2]; ++z)
    for (std::int64_t y = low[1]; y <= high[1]; ++y)
      for (std::int64_t x = low[0]; x <= high[0]; ++x)
        visit_cell({x, y, z}, 0, q, radius_squared,
                   [&](const Entry& e, double squared) { visit(e.index, squared); });
}

}  // namespace valveplan::fem
