// Sweep and prune on x (see the header).
#include "fem/terms/box_overlaps.hpp"

#include <algorithm>
#include <numeric>

namespace valveplan::fem {
namespace {

bool overlap_yz(const Box& p, const Box& q) {
  return p.low[1] <= q.high[1] && q.low[1] <= p.high[1] && p.low[2] <= q.high[2] &&
         q.low[2] <= p.high[2];
}

/// Indices of `boxes` sorted by lower x bound (ties by index).
std::vector<int> sorted_by_low_x(const std::vector<Box>& boxes) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    return boxes[i].low[0] < boxes[j].low[0] || (boxes[i].low[0] == boxes[j].low[0] && i < j);
  });
  return order;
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
  const std::vector<int> order_a = sorted_by_low_x(a), order_b = sorted_by_low_x(b);
  std::vector<double> low_a(a.size()), low_b(b.size());
  for (std::size_t k = 0; k < a.size(); ++k) low_a[k] = a[order_a[k]].low[0];
  for (std::size_t k = 0; k < b.size(); ++k) low_b[k] = b[order_b[k]].low[0];
  std::vector<std::array<int, 2>> pairs;
  // Two boxes overlapping in x have either low_b in [low_a, high_a] or low_a in
  // (low_b, high_b]: each pair is found from exactly one side.
  for (int i : order_a) {
    const Box& box = a[i];
    auto k = std::lower_bound(low_b.begin(), low_b.end(), box.low[0]) - low_b.begin();
    for (; k < static_cast<long>(b.size()) && low_b[k] <= box.high[0]; ++k)
      if (overlap_yz(box, b[order_b[k]])) pairs.push_back({i, order_b[k]});
  }
  for (int j : order_b) {
    const Box& box = b[j];
    auto k = std::upper_bound(low_a.begin(), low_a.end(), box.low[0]) - low_a.begin();
    for (; k < static_cast<long>(a.size()) && low_a[k] <= box.high[0]; ++k)
      if (overlap_yz(box, a[order_a[k]])) pairs.push_back({order_a[k], j});
  }
  sort_pairs(&pairs, a.size());
  return pairs;
}

std::vector<std::array<int, 2>> overlapping_boxes(const std::vector<Box>& a) {
  const std::vector<int> order = sorted_by_low_x(a);
  std::vector<std::array<int, 2>> pairs;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Box& box = a[order[k]];
    for (std::size_t l = k + 1; l < order.size() && a[order[l]].low[0] <= box.high[0]; ++l)
      if (overlap_yz(box, a[order[l]]))
        pairs.push_back({std::min(order[k], order[l]), std::max(order[k], order[l])});
  }
  sort_pairs(&pairs, a.size());
  return pairs;
}

}  // namespace valveplan::fem
