// Sweep and prune in slabs (fem/terms/box_overlaps.hpp) against an all-pairs search on random boxes
// of mixed sizes, with touching faces and repeated lower bounds.
#include "fem/terms/box_overlaps.hpp"

#include <gtest/gtest.h>

#include <random>

namespace valveplan::fem {
namespace {

bool overlap(const Box& p, const Box& q) {
  return (p.low.array() <= q.high.array()).all() && (q.low.array() <= p.high.array()).all();
}

std::vector<Box> random_boxes(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> where(0.0, 10.0), size(0.0, 1.5);
  std::vector<Box> boxes;
  for (int i = 0; i < n; ++i) {
    Box b;
    // Every fifth box shares its lower x with the previous one (ties in the sort).
    b.low = Vec3(i % 5 == 4 ? boxes.back().low[0] : where(*rng), where(*rng), where(*rng));
    if (i % 7 == 6) b.low[1] = boxes.back().high[1];  // touching in y
    b.high = b.low + Vec3(size(*rng), size(*rng), size(*rng));
    boxes.push_back(b);
  }
  return boxes;
}

TEST(BoxOverlaps, TwoListsMatchAllPairs) {
  std::mt19937 rng(3);
  const std::vector<Box> a = random_boxes(300, &rng), b = random_boxes(200, &rng);
  std::vector<std::array<int, 2>> expected;
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 200; ++j)
      if (overlap(a[i], b[j])) expected.push_back({i, j});
  ASSERT_GT(expected.size(), 100u);
  EXPECT_EQ(overlapping_boxes(a, b), expected);
  // The same boxes as both lists: every overlapping (i, j), including i == j.
  const std::vector<std::array<int, 2>> both = overlapping_boxes(a, a);
  int diagonal = 0;
  for (const auto& p : both) diagonal += p[0] == p[1];
  EXPECT_EQ(diagonal, 300);
}

TEST(BoxOverlaps, OneListMatchesAllPairs) {
  std::mt19937 rng(4);
  const std::vector<Box> a = random_boxes(400, &rng);
  std::vector<std::array<int, 2>> expected;
  for (int i = 0; i < 400; ++i)
    for (int j = i + 1; j < 400; ++j)
      if (overlap(a[i], a[j])) expected.push_back({i, j});
  ASSERT_GT(expected.size(), 100u);
  EXPECT_EQ(overlapping_boxes(a), expected);
}

// The valve's case: many small boxes on a sheet, a few long ones (swept by fast points)
// across many slabs of y, and boxes of zero height; each pair once, none missed.
TEST(BoxOverlaps, LongAndFlatBoxesAcrossSlabsMatchAllPairs) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> where(0.0, 30.0), size(0.2, 1.0);
  std::vector<Box> a;
  for (int i = 0; i < 600; ++i) {
    Box b;
    b.low = Vec3(where(rng), where(rng), 0.1 * where(rng));
    b.high = b.low + Vec3(size(rng), i % 9 == 0 ? 0.0 : size(rng), size(rng));
    if (i % 50 == 0) b.high[1] = b.low[1] + 20.0;  // long in y
    if (i % 50 == 1) b.high[0] = b.low[0] + 20.0;  // long in x
    a.push_back(b);
  }
  const std::vector<Box> b(a.begin() + 100, a.begin() + 400);
  std::vector<std::array<int, 2>> self_expected, cross_expected;
  for (int i = 0; i < 600; ++i) {
    for (int j = i + 1; j < 600; ++j)
      if (overlap(a[i], a[j])) self_expected.push_back({i, j});
    for (int j = 0; j < 300; ++j)
      if (overlap(a[i], b[j])) cross_expected.push_back({i, j});
  }
  ASSERT_GT(self_expected.size(), 200u);
  EXPECT_EQ(overlapping_boxes(a), self_expected);
  EXPECT_EQ(overlapping_boxes(a, b), cross_expected);
  // Degenerate lists: empty, and every box of zero height at one y (a single slab).
  EXPECT_TRUE(overlapping_boxes(std::vector<Box>{}).empty());
  EXPECT_TRUE(overlapping_boxes(std::vector<Box>{}, b).empty());
  std::vector<Box> flat = a;
  for (Box& box : flat) box.low[1] = box.high[1] = 3.0;
  std::vector<std::array<int, 2>> flat_expected;
  for (int i = 0; i < 600; ++i)
    for (int j = i + 1; j < 600; ++j)
      if (overlap(flat[i], flat[j])) flat_expected.push_back({i, j});
  EXPECT_EQ(overlapping_boxes(flat), flat_expected);
}

TEST(BoxOverlaps, AroundHoldsThePointsAndTheMargin) {
  const std::array<Vec3, 2> points{Vec3(0, 1, 2), Vec3(-1, 3, 0)};
  const Box b = Box::around(points, 0.5);
  EXPECT_EQ(b.low, Vec3(-1.5, 0.5, -0.5));
  EXPECT_EQ(b.high, Vec3(0.5, 3.5, 2.5));
}

}  // namespace
}  // namespace valveplan::fem
