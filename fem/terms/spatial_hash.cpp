// Hash-grid broad phase (see the header).
#include "fem/terms/spatial_hash.hpp"

#include <algorithm>
#include <cmath>

namespace valveplan::fem {

SpatialHash::SpatialHash(const std::vector<Vec3>& points, double cell_size)
    : cell_size_(cell_size) {
  VP_CHECK(std::isfinite(cell_size) && cell_size > 0.0, "cell size must be finite and > 0");
  // The internal cells are a hair larger than cell_size so that rounding in p / cell can
  // never put two points closer than cell_size more than one cell apart.
  inverse_cell_size_ = 1.0 / (cell_size * (1.0 + 1e-10));
  const std::size_t n = points.size();
  std::size_t buckets = 1;
  while (buckets < 2 * n) buckets *= 2;
  bucket_mask_ = buckets - 1;

  // Counting sort of the points by bucket: count, prefix sum, place.
  std::vector<std::size_t> bucket(n);
  std::vector<std::array<std::int64_t, 3>> cells(n);
  bucket_begin_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    VP_CHECK(points[i].allFinite(), "broad phase given a non-finite point");
    cells[i] = cell_of(points[i]);
    bucket[i] = bucket_of(cells[i]);
    ++bucket_begin_[bucket[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) bucket_begin_[b + 1] += bucket_begin_[b];
  std::vector<int> next(bucket_begin_.begin(), bucket_begin_.end() - 1);
  entries_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    entries_[next[bucket[i]]++] = Entry{cells[i], points[i], static_cast<int>(i)};
}

std::array<std::int64_t, 3> SpatialHash::cell_of(const Vec3& p) const {
  std::array<std::int64_t, 3> cell{};
  for (int k = 0; k < 3; ++k) {
    const double scaled = std::floor(p[k] * inverse_cell_size_);
    VP_CHECK(std::abs(scaled) < 1e15, "point too far from the origin for the cell size");
    cell[k] = static_cast<std::int64_t>(scaled);
  }
  return cell;
}

std::size_t SpatialHash::bucket_of(const std::array<std::int64_t, 3>& cell) const {
  // Large odd multipliers spread neighbouring cells over the table (Teschner et al. 2003).
  const auto x = static_cast<std::uint64_t>(cell[0]) * 73856093ULL;
  const auto y = static_cast<std::uint64_t>(cell[1]) * 19349663ULL;
  const auto z = static_cast<std::uint64_t>(cell[2]) * 83492791ULL;
  std::uint64_t h = x ^ y ^ z;
  h ^= h >> 29;  // fold high bits into the masked low bits
  return static_cast<std::size_t>(h) & bucket_mask_;
}

std::vector<std::array<int, 2>> SpatialHash::pairs_within(double radius) const {
  std::vector<std::array<int, 2>> pairs;
  for_each_pair_within(radius, [&](int i, int j, double) {
    pairs.push_back({std::min(i, j), std::max(i, j)});
  });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

std::vector<std::array<int, 2>> brute_force_pairs_within(const std::vector<Vec3>& points,
                                                         double radius) {
  std::vector<std::array<int, 2>> pairs;
  const double radius_squared = radius * radius;
  const int n = static_cast<int>(points.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((points[j] - points[i]).squaredNorm() < radius_squared) pairs.push_back({i, j});
  return pairs;
}

}  // namespace valveplan::fem
