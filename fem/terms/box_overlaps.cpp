// Sweep and prune on x within slabs of y (see the header).
#include "fem/terms/box_overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace valveplan::fem {
namespace {

/// Boxes in order of their lower x bound (ties by index), stored contiguously in that
/// order, so that a sweep reads the boxes it scans one after the other instead of through
/// an index (a cache miss per candidate).
struct SortedBoxes {
  std::vector<int> index;                 ///< the box at each sorted position
  std::vector<double> low_x, high_x;      ///< x bounds at each sorted position
  std::vector<std::array<double, 4>> yz;  ///< low y, high y, low z, high z
};

/// Slabs of y of one width from `origin`: slab s holds y in [origin + s w, origin + (s+1) w).
struct Slabs {
  double origin = 0.0, width = 1.0;
  int count = 1;
  int of(double y) const {
    const double s = std::floor((y - origin) / width);
    if (!(s > 0.0)) return 0;  // NaN too
    return s >= count - 1 ? count - 1 : static_cast<int>(s);
  }
};

/// Slabs over the y range of `lists`, twice as wide as the median box is tall (so a
/// typical box lies in one or two), at most max_slabs of them.
Slabs slabs_for(const std::vector<const std::vector<Box>*>& lists) {
  constexpr int max_slabs = 1024;
  std::vector<double> heights;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const std::vector<Box>* list : lists)
    for (const Box& b : *list) {
      const double height = b.high[1] - b.low[1];
      if (!std::isfinite(height)) continue;  // a non-finite state: any slab will do
      low = std::min(low, b.low[1]);
      high = std::max(high, b.high[1]);
      heights.push_back(height);
    }
  Slabs slabs;
  if (heights.empty() || !(high > low)) return slabs;
  const auto middle = heights.begin() + static_cast<long>(heights.size() / 2);
  std::nth_element(heights.begin(), middle, heights.end());
  const double span = high - low;
  slabs.origin = low;
  slabs.width = std::max(2.0 * *middle, span / max_slabs);
  slabs.count = std::min(max_slabs, static_cast<int>(span / slabs.width) + 1);
  return slabs;
}

/// Each slab's boxes (those whose y interval meets it), each slab in order of lower x
/// bound (ties by index).
std::vector<SortedBoxes> by_slab(const std::vector<Box>& boxes, const Slabs& slabs) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return boxes[i].low[0] < boxes[j].low[0] || (boxes[i].low[0] == boxes[j].low[0] && i < j);
  });
  std::vector<SortedBoxes> out(slabs.count);
  for (const int i : order) {
    const Box& box = boxes[i];
    for (int s = slabs.of(box.low[1]), last = slabs.of(box.high[1]); s <= last; ++s) {
      SortedBoxes& slab = out[s];
      slab.index.push_back(i);
      slab.low_x.push_back(box.low[0]);
      slab.high_x.push_back(box.high[0]);
      slab.yz.push_back({box.low[1], box.high[1], box.low[2], box.high[2]});
    }
  }
  return out;
}

bool overlap_yz(const std::array<double, 4>& p, const std::array<double, 4>& q) {
  return p[0] <= q[1] && q[0] <= p[1] && p[2] <= q[3] && q[2] <= p[3];
}

// Two boxes of slab s that overlap in x: whether they overlap in y and z and slab s is the
// one that reports them (that of the lower y bound of their intersection, see below).
bool reported_in(const Slabs& slabs, int s, const std::array<double, 4>& p,
                 const std::array<double, 4>& q) {
  return overlap_yz(p, q) && slabs.of(std::max(p[0], q[0])) == s;
}

// Lexicographic order in O(k + n): a counting sort by first index (stable), then each run
// of one first index sorted by the second (runs are short: a box's partners).
void sort_pairs(std::vector<std::array<int, 2>>* pairs, std::size_t first_count) {
  std::vector<std::size_t> begin(first_count + 1, 0);
  for (const auto& p : *pairs) ++begin[p[0] + 1];
  for (std::size_t i = 0; i < first_count; ++i) begin[i + 1] += begin[i];
  std::vector<std::array<int, 2>> sorted(pairs->size());
  std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
  for (const auto& p : *pairs) sorted[fill[p[0]]++] = p;
  for (std::size_t i = 0; i < first_count; ++i)
    std::sort(sorted.begin() + begin[i], sorted.begin() + begin[i + 1]);
  pairs->swap(sorted);
}

}  // namespace

// A box spanning several slabs is listed in each; a pair is reported only in the slab of
// the lower y bound of its intersection, max(low y), which lies in both boxes' intervals:
// in exactly one slab both are listed in.
std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a,
                                                  const std::vector<Box>& b) {
  const Slabs slabs = slabs_for({&a, &b});
  const std::vector<SortedBoxes> slabs_a = by_slab(a, slabs), slabs_b = by_slab(b, slabs);
  std::vector<std::array<int, 2>> pairs;
  for (int s = 0; s < slabs.count; ++s) {
    const SortedBoxes &sa = slabs_a[s], &sb = slabs_b[s];
    const long na = static_cast<long>(sa.index.size()), nb = static_cast<long>(sb.index.size());
    // Two boxes overlapping in x have either low_b in [low_a, high_a] or low_a in
    // (low_b, high_b]: each pair is found from exactly one side.
    for (long p = 0; p < na; ++p) {
      long k = std::lower_bound(sb.low_x.begin(), sb.low_x.end(), sa.low_x[p]) - sb.low_x.begin();
      for (; k < nb && sb.low_x[k] <= sa.high_x[p]; ++k)
        if (reported_in(slabs, s, sa.yz[p], sb.yz[k])) pairs.push_back({sa.index[p], sb.index[k]});
    }
    for (long q = 0; q < nb; ++q) {
      long k = std::upper_bound(sa.low_x.begin(), sa.low_x.end(), sb.low_x[q]) - sa.low_x.begin();
      for (; k < na && sa.low_x[k] <= sb.high_x[q]; ++k)
        if (reported_in(slabs, s, sb.yz[q], sa.yz[k])) pairs.push_back({sa.index[k], sb.index[q]});
    }
  }
  sort_pairs(&pairs, a.size());
  return pairs;
}

std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a) {
  const Slabs slabs = slabs_for({&a});
  const std::vector<SortedBoxes> slabs_a = by_slab(a, slabs);
  std::vector<std::array<int, 2>> pairs;
  for (int s = 0; s < slabs.count; ++s) {
    const SortedBoxes& sorted = slabs_a[s];
    const std::size_t n = sorted.index.size();
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t l = k + 1; l < n && sorted.low_x[l] <= sorted.high_x[k]; ++l)
        if (reported_in(slabs, s, sorted.yz[k], sorted.yz[l]))
          pairs.push_back({std::min(sorted.index[k], sorted.index[l]),
                           std::max(sorted.index[k], sorted.index[l])});
  }
  sort_pairs(&pairs, a.size());
  return pairs;
}

}  // namespace valveplan::fem
