// The hash-grid broad phase (fem/terms/spatial_hash.hpp): exactly the pairs of a
// brute-force search on random clouds (uniform, clustered, sheet-like, at offsets far from
// the origin), per-point queries, and a linear-time sanity check.
#include "fem/terms/spatial_hash.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>

namespace valveplan::fem {
namespace {

std::vector<Vec3> uniform_cloud(int n, double box, const Vec3& offset, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.0, box);
  std::vector<Vec3> points(n);
  for (Vec3& p : points) p = offset + Vec3(u(*rng), u(*rng), u(*rng));
  return points;
}

TEST(SpatialHash, PairsEqualBruteForceOnRandomClouds) {
  std::mt19937 rng(2024);
  struct Cloud {
    int n;
    double box;
    Vec3 offset;
  };
  for (const Cloud& c : {Cloud{500, 3.0, Vec3::Zero()}, Cloud{1500, 5.0, Vec3(-2.5, -2.5, -2.5)},
                         Cloud{800, 1.0, Vec3(1e3, -7e2, 3e2)}, Cloud{40, 10.0, Vec3::Zero()}}) {
    const std::vector<Vec3> points = uniform_cloud(c.n, c.box, c.offset, &rng);
    for (double radius : {0.5, 0.3}) {
      const SpatialHash hash(points, 0.5);
      const auto expected = brute_force_pairs_within(points, radius);
      EXPECT_EQ(hash.pairs_within(radius), expected) << "n = " << c.n << " r = " << radius;
      if (c.n >= 500) {  // the sparse cloud may have none
        EXPECT_FALSE(expected.empty());
      }
    }
  }
}

TEST(SpatialHash, PairsEqualBruteForceOnSheetsAndLatticePoints) {
  // Two noisy parallel sheets 0.3 apart, plus points exactly on cell faces (lattice).
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Vec3> points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (double z : {0.0, 0.3})
        points.emplace_back(0.1 * i + noise(rng), 0.1 * j, z + noise(rng));
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) points.emplace_back(0.5 * i, 0.5 * j, 0.5);
  const SpatialHash hash(points, 0.5);
  EXPECT_EQ(hash.pairs_within(0.5), brute_force_pairs_within(points, 0.5));
  EXPECT_EQ(hash.point_count(), static_cast<int>(points.size()));
}

TEST(SpatialHash, QueryVisitsEachNeighbourOnceWithItsSquaredDistance) {
  std::mt19937 rng(9);
  const std::vector<Vec3> points = uniform_cloud(300, 2.0, Vec3::Zero(), &rng);
  const SpatialHash hash(points, 0.6);
  const Vec3 q(1.0, 1.0, 1.0);
  std::vector<int> visited(points.size(), 0);
  hash.for_each_within(q, 0.6, [&](int j, double squared) {
    ++visited[j];
    EXPECT_DOUBLE_EQ(squared, (points[j] - q).squaredNorm());
  });
  for (std::size_t j = 0; j < points.size(); ++j)
    EXPECT_EQ(visited[j], (points[j] - q).norm() < 0.6 ? 1 : 0) << "point " << j;
  EXPECT_THROW(hash.for_each_within(q, 0.7, [](int, double) {}), std::logic_error);
}

// Radii above the cell size (the step limit's fast movers): the same points as brute force,
// each once, through the cell walk (radii of 2 and 2.75 cells: 125 to 343 cells, fewer than
// the 400 points) and the whole-cloud fallback (radius 40 cells).
TEST(SpatialHash, LargeRadiusQueryMatchesBruteForce) {
  std::mt19937 rng(11);
  const std::vector<Vec3> points = uniform_cloud(400, 3.0, Vec3::Zero(), &rng);
  const SpatialHash hash(points, 0.2);
  for (const double radius : {0.4, 0.55, 8.0}) {
    const Vec3 q(1.3, 1.6, 1.1);
    std::vector<int> visited(points.size(), 0);
    hash.for_each_within_any(q, radius, [&](int j, double squared) {
      ++visited[j];
      EXPECT_DOUBLE_EQ(squared, (points[j] - q).squaredNorm());
    });
    int inside = 0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      const bool near = (points[j] - q).norm() < radius;
      inside += near;
      EXPECT_EQ(visited[j], near ? 1 : 0) << "point " << j << ", radius " << radius;
    }
    EXPECT_GT(inside, 0) << radius;
  }
}

TEST(SpatialHash, BuildAndSearchScaleLinearly) {
  // Constant density: 4x the points in 4x the volume. O(n) predicts a time ratio of 4;
  // the bound is loose (timing noise on a shared machine) but rejects O(n^2) (ratio 16).
  std::mt19937 rng(3);
  auto seconds = [&](int n) {
    const double box = 6.0 * std::cbrt(n / 20000.0);
    const std::vector<Vec3> points = uniform_cloud(n, box, Vec3::Zero(), &rng);
    double best = 1e300;
    std::size_t pairs = 0;
    for (int repeat = 0; repeat < 3; ++repeat) {
      const auto start = std::chrono::steady_clock::now();
      const SpatialHash hash(points, 0.5);
      pairs = hash.pairs_within(0.5).size();
      best = std::min(
          best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    EXPECT_GT(pairs, static_cast<std::size_t>(n));
    return best;
  };
  const double small = seconds(20000);
  const double large = seconds(80000);
  const double ratio = large / small;
  std::printf("broad phase: 20000 points %.4f s, 80000 points %.4f s, ratio %.2f\n", small, large,
              ratio);
  EXPECT_LT(ratio, 9.0);
}

}  // namespace
}  // namespace valveplan::fem
