// Sweep and prune on x (see the header).
#include "fem/terms/box_overlaps.hpp"

#include <algorithm>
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

SortedBoxes sorted_by_low_x(const std::vector<Box>& boxes) {
  SortedBoxes sorted;
  sorted.index.resize(boxes.size());
  std::iota(sorted.index.begin(), sorted.index.end(), 0);
  std::sort(sorted.index.begin(), sorted.index.end(), [&](int i, int j) {
    return boxes[i].low[0] < boxes[j].low[0] || (boxes[i].low[0] == boxes[j].low[0] && i < j);
  });
  sorted.low_x.reserve(boxes.size());
  sorted.high_x.reserve(boxes.size());
  sorted.yz.reserve(boxes.size());
  for (const int i : sorted.index) {
    const Box& box = boxes[i];
    sorted.low_x.push_back(box.low[0]);
    sorted.high_x.push_back(box.high[0]);
    sorted.yz.push_back({box.low[1], box.high[1], box.low[2], box.high[2]});
  }
  return sorted;
}

bool overlap_yz(const std::array<double, 4>& p, const std::array<double, 4>& q) {
  return p[0] <= q[1] && q[0] <= p[1] && p[2] <= q[3] && q[2] <= p[3];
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

std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a,
                                                  const std::vector<Box>& b) {
  const SortedBoxes sa = sorted_by_low_x(a), sb = sorted_by_low_x(b);
  const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
  std::vector<std::array<int, 2>> pairs;
  // Two boxes overlapping in x have either low_b in [low_a, high_a] or low_a in
  // (low_b, high_b]: each pair is found from exactly one side.
  for (long p = 0; p < na; ++p) {
    long k = std::lower_bound(sb.low_x.begin(), sb.low_x.end(), sa.low_x[p]) - sb.low_x.begin();
    for (; k < nb && sb.low_x[k] <= sa.high_x[p]; ++k)
      if (overlap_yz(sa.yz[p], sb.yz[k])) pairs.push_back({sa.index[p], sb.index[k]});
  }
  for (long q = 0; q < nb; ++q) {
    long k = std::upper_bound(sa.low_x.begin(), sa.low_x.end(), sb.low_x[q]) - sa.low_x.begin();
    for (; k < na && sa.low_x[k] <= sb.high_x[q]; ++k)
      if (overlap_yz(sb.yz[q], sa.yz[k])) pairs.push_back({sa.index[k], sb.index[q]});
  }
  sort_pairs(&pairs, a.size());
  return pairs;
}

std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a) {
  const SortedBoxes sorted = sorted_by_low_x(a);
  const std::size_t n = a.size();
  std::vector<std::array<int, 2>> pairs;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t l = k + 1; l < n && sorted.low_x[l] <= sorted.high_x[k]; ++l)
      if (overlap_yz(sorted.yz[k], sorted.yz[l]))
        pairs.push_back({std::min(sorted.index[k], sorted.index[l]),
                         std::max(sorted.index[k], sorted.index[l])});
  sort_pairs(&pairs, a.size());
  return pairs;
}

}  // namespace valveplan::fem
