// Crossing shells (fem/metrics/surface_intersections.hpp): two sheets through each other
// with the crossed element pairs known, sheets apart or parallel and close, one flat
// sheet (neighbours share nodes), a restriction to one sheet, and a crumpled random sheet
// against an all-pairs search.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "fem/metrics/surface_intersections.hpp"
#include "fem/metrics/triangle_bvh.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::fem {
namespace {

TEST(ShellIntersections, CrossingSheetsReportTheCrossedPairs) {
  Mesh mesh;
  // A: the plane z = 0, x, y in [0, 4]; B: the plane x = 1.5, y in [0.25, 3.25],
  // z in [-1.5, 1.5]. They cross along x = 1.5, z = 0, y in [0.25, 3.25]: A's column
  // x in [1, 2] (shells 1, 5, 9, 13) against B's middle row (z in [-0.5, 0.5]) where the
  // y ranges overlap.
  const std::vector<int> a =
      test::append_sheet(&mesh, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 4, 4);
  const std::vector<int> b =
      test::append_sheet(&mesh, Vec3(1.5, 0.25, -1.5), Vec3(0, 1, 0), Vec3(0, 0, 1), 3, 3);
  const std::vector<ShellIntersection> found =
      shell_intersections(mesh, mesh.reference_positions());
  std::set<std::pair<int, int>> pairs;
  for (const ShellIntersection& s : found) pairs.insert({s.first, s.second});
  const int b0 = b[3], b1 = b[4], b2 = b[5];  // B's middle row, y from 0.25 up
  const std::set<std::pair<int, int>> expected = {{a[1], b0}, {a[5], b0}, {a[5], b1},
                                                  {a[9], b1}, {a[9], b2}, {a[13], b2}};
  EXPECT_EQ(pairs, expected);
  EXPECT_EQ(found.size(), expected.size());  // each pair once
  for (std::size_t k = 1; k < found.size(); ++k)
    EXPECT_TRUE(found[k - 1].first < found[k].first ||
                (found[k - 1].first == found[k].first && found[k - 1].second < found[k].second));
}

TEST(ShellIntersections, SheetsApartOrParallelDoNotCross) {
  Mesh mesh;
  test::append_sheet(&mesh, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 4, 4);
  // B above A (z from 0.3): it reaches down to 0.3 mm from A without touching it.
  test::append_sheet(&mesh, Vec3(1.5, 0.25, 0.3), Vec3(0, 1, 0), Vec3(0, 0, 1), 3, 3);
  // C parallel to A, 0.3 mm below it, offset half a cell.
  test::append_sheet(&mesh, Vec3(0.5, 0.5, -0.3), Vec3(1, 0, 0), Vec3(0, 1, 0), 4, 4);
  EXPECT_TRUE(shell_intersections(mesh, mesh.reference_positions()).empty());
}

TEST(ShellIntersections, RestrictedToTheListedShells) {
  Mesh mesh;
  const std::vector<int> a =
      test::append_sheet(&mesh, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 4, 4);
  const std::vector<int> b =
      test::append_sheet(&mesh, Vec3(1.5, 0.25, -1.5), Vec3(0, 1, 0), Vec3(0, 0, 1), 3, 3);
  const VectorXd x = mesh.reference_positions();
  EXPECT_TRUE(shell_intersections(mesh, x, a).empty());  // one flat sheet: neighbours only
  EXPECT_TRUE(shell_intersections(mesh, x, b).empty());
  EXPECT_EQ(shell_intersections(mesh, x, {a[5], b[4]}).size(), 1u);
}

// The crossing test of two triangles by brute force: any edge of one through the other.
bool cross(const TriangleCorners& s, const TriangleCorners& t) {
  for (int k = 0; k < 3; ++k) {
    const double u = ray_triangle_parameter(s[k], s[(k + 1) % 3] - s[k], t);
    const double w = ray_triangle_parameter(t[k], t[(k + 1) % 3] - t[k], s);
    if ((u >= 0.0 && u <= 1.0) || (w >= 0.0 && w <= 1.0)) return true;
  }
  return false;
}

TEST(ShellIntersections, CrumpledSheetMatchesAllPairsSearch) {
  Mesh mesh;
  test::append_sheet(&mesh, Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(0, 0.5, 0), 16, 16);
  // Fold the sheet over itself (x > 4 goes back above) and crumple it, so that it passes
  // through itself in places.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.35, 0.35);
  VectorXd x = mesh.reference_positions();
  for (int n = 0; n < mesh.node_count(); ++n) {
    Vec3 p = x.segment<3>(3 * n);
    if (p.x() > 4.0) p = Vec3(8.0 - p.x(), p.y(), 0.4);
    x.segment<3>(3 * n) = p + Vec3(noise(rng), noise(rng), noise(rng));
  }
  std::set<std::pair<int, int>> expected;
  const int count = static_cast<int>(mesh.shells.size());
  auto triangles = [&](int e) {
    const ShellElement& s = mesh.shells[e];
    std::array<Vec3, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = x.segment<3>(3 * s.nodes[k]);
    return std::array<TriangleCorners, 2>{TriangleCorners{c[0], c[1], c[2]},
                                          TriangleCorners{c[0], c[2], c[3]}};
  };
  for (int e = 0; e < count; ++e)
    for (int f = e + 1; f < count; ++f) {
      bool shared = false;
      for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) shared |= mesh.shells[e].nodes[k] == mesh.shells[f].nodes[l];
      if (shared) continue;
      bool crossing = false;
      for (const TriangleCorners& s : triangles(e))
        for (const TriangleCorners& t : triangles(f)) crossing |= cross(s, t);
      if (crossing) expected.insert({e, f});
    }
  ASSERT_GT(expected.size(), 10u);  // the crumpled fold does cross itself
  std::set<std::pair<int, int>> found;
  for (const ShellIntersection& s : shell_intersections(mesh, x)) found.insert({s.first, s.second});
  EXPECT_EQ(found, expected);
}

}  // namespace
}  // namespace valveplan::fem
