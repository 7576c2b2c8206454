// The triangle BVH (fem/metrics/triangle_bvh.hpp) against brute force on random triangle
// soups and a wavy surface: closest points (distance and point), first ray hits and
// occlusion, the closest-feature classification on one triangle, and the thickened
// leaflet solid of fem/metrics/leaflet_surface.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fem/core/shape_meshes.hpp"
#include "fem/metrics/leaflet_surface.hpp"
#include "fem/metrics/triangle_bvh.hpp"

namespace valveplan::fem {
namespace {

std::vector<TriangleCorners> random_soup(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> centre(-10.0, 10.0), offset(-1.0, 1.0);
  std::vector<TriangleCorners> triangles;
  for (int i = 0; i < count; ++i) {
    const Vec3 c(centre(rng), centre(rng), centre(rng));
    triangles.push_back({c + Vec3(offset(rng), offset(rng), offset(rng)),
                         c + Vec3(offset(rng), offset(rng), offset(rng)),
                         c + Vec3(offset(rng), offset(rng), offset(rng))});
  }
  return triangles;
}

TEST(TriangleBvh, ClosestPointMatchesBruteForce) {
  std::mt19937 rng(7);
  const std::vector<TriangleCorners> triangles = random_soup(2000, rng);
  const TriangleBvh bvh(triangles);
  std::uniform_real_distribution<double> coordinate(-14.0, 14.0);
  for (int q = 0; q < 500; ++q) {
    const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
    double best = std::numeric_limits<double>::infinity();
    for (const TriangleCorners& t : triangles)
      best = std::min(best, (closest_point_on_triangle(p, t).point - p).norm());
    const TriangleBvh::ClosestPoint found =
        bvh.closest_point(p, std::numeric_limits<double>::infinity(), q % 7);
    ASSERT_GE(found.triangle, 0);
    EXPECT_NEAR(found.distance, best, 1e-12);
    EXPECT_NEAR((found.point - p).norm(), best, 1e-12);
    // A search radius below the answer finds nothing; above it, the same answer.
    EXPECT_EQ(bvh.closest_point(p, 0.999 * best).triangle, -1);
    EXPECT_NEAR(bvh.closest_point(p, 1.001 * best).distance, best, 1e-12);
  }
}

TEST(TriangleBvh, RayHitsMatchBruteForce) {
  std::mt19937 rng(11);
  const std::vector<TriangleCorners> triangles = random_soup(2000, rng);
  const TriangleBvh bvh(triangles);
  std::uniform_real_distribution<double> coordinate(-12.0, 12.0), component(-1.0, 1.0);
  int hits = 0;
  for (int q = 0; q < 500; ++q) {
    const Vec3 origin(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 direction = Vec3(component(rng), component(rng), component(rng)).normalized();
    const double t_max = 15.0;
    double best = std::numeric_limits<double>::infinity();
    for (const TriangleCorners& t : triangles) {
      const double s = ray_triangle_parameter(origin, direction, t);
      if (s > 0.0 && s <= t_max) best = std::min(best, s);
    }
    const TriangleBvh::RayHit hit = bvh.first_hit(origin, direction, t_max);
    // An unbounded ray: a miss is a miss (a triangle's "no hit" is t = +inf).
    const double unbounded = std::numeric_limits<double>::infinity();
    if (std::isinf(best)) {
      EXPECT_EQ(hit.triangle, -1);
      EXPECT_FALSE(bvh.any_hit(origin, direction, t_max));
      if (std::isinf(bvh.first_hit(origin, direction, unbounded).distance)) {
        EXPECT_FALSE(bvh.any_hit(origin, direction, unbounded));
      }
    } else {
      ++hits;
      EXPECT_NEAR(hit.distance, best, 1e-12);
      EXPECT_TRUE(bvh.any_hit(origin, direction, t_max));
      EXPECT_TRUE(bvh.any_hit(origin, direction, unbounded));
      EXPECT_FALSE(bvh.any_hit(origin, direction, 0.999 * best));
    }
  }
  EXPECT_GT(hits, 50);  // the test exercises both outcomes
}

TEST(TriangleBvh, ClosestFeatureOfOneTriangle) {
  const TriangleCorners t{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  TrianglePoint q = closest_point_on_triangle(Vec3(0.5, 0.5, 1.0), t);
  EXPECT_EQ(q.feature, TriangleFeature::face);
  EXPECT_NEAR((q.point - Vec3(0.5, 0.5, 0.0)).norm(), 0.0, 1e-15);
  q = closest_point_on_triangle(Vec3(1.0, -1.0, 0.3), t);
  EXPECT_EQ(q.feature, TriangleFeature::edge);
  EXPECT_EQ(q.feature_index, 0);
  q = closest_point_on_triangle(Vec3(2.0, 2.0, 0.0), t);
  EXPECT_EQ(q.feature, TriangleFeature::edge);
  EXPECT_EQ(q.feature_index, 1);
  EXPECT_NEAR((q.point - Vec3(1.0, 1.0, 0.0)).norm(), 0.0, 1e-15);
  q = closest_point_on_triangle(Vec3(-1.0, 1.0, 0.0), t);
  EXPECT_EQ(q.feature, TriangleFeature::edge);
  EXPECT_EQ(q.feature_index, 2);
  q = closest_point_on_triangle(Vec3(-1.0, -1.0, 5.0), t);
  EXPECT_EQ(q.feature, TriangleFeature::vertex);
  EXPECT_EQ(q.feature_index, 0);
  q = closest_point_on_triangle(Vec3(3.0, -0.5, 0.0), t);
  EXPECT_EQ(q.feature, TriangleFeature::vertex);
  EXPECT_EQ(q.feature_index, 1);
  // A collapsed triangle reduces to its segment.
  const TriangleCorners flat{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  EXPECT_NEAR((closest_point_on_triangle(Vec3(1.5, 1.0, 0.0), flat).point - Vec3(1.5, 0, 0)).norm(),
              0.0, 1e-15);
}

TEST(LeafletSurface, BoundaryFlagsAndThickenedSolid) {
  // A 4 x 4 quad sheet with alternating orientation of its cells: the quads split into
  // triangles, the 16 outer edges are boundary, the solid is two offsets plus side walls.
  Mesh mesh = rectangle_mesh(4.0, 4.0, 4, 4, 0.0, ElementShape::quad);
  for (std::size_t e = 0; e < mesh.shells.size(); e += 2)
    std::swap(mesh.shells[e].nodes[1], mesh.shells[e].nodes[3]);  // flip every other cell
  std::vector<int> shells(mesh.shells.size());
  for (std::size_t e = 0; e < shells.size(); ++e) shells[e] = static_cast<int>(e);
  const LeafletSurface surface = leaflet_surface(mesh, mesh.reference_positions(), shells);
  ASSERT_EQ(surface.triangle_count(), 32);
  int boundary_edges = 0;
  for (const auto& flags : surface.boundary_edge)
    for (bool b : flags) boundary_edges += b;
  EXPECT_EQ(boundary_edges, 16);
  const double h = 0.4;
  const std::vector<TriangleCorners> solid = thickened_leaflets(surface, h);
  EXPECT_EQ(solid.size(), 2u * 32u + 2u * 16u);
  // Consistent orientation despite the flipped cells: every offset lies at z = +-h/2.
  for (std::size_t t = 0; t < 64; ++t)
    for (const Vec3& p : solid[t]) EXPECT_NEAR(std::abs(p.z()), 0.5 * h, 1e-12);
  // A vertical ray through the sheet hits the top offset first; a ray beside it misses.
  const TriangleBvh bvh(solid);
  const TriangleBvh::RayHit hit = bvh.first_hit(Vec3(1.3, 2.2, 5.0), Vec3(0, 0, -1), 20.0);
  EXPECT_NEAR(hit.distance, 5.0 - 0.5 * h, 1e-12);
  EXPECT_FALSE(bvh.any_hit(Vec3(4.1, 2.2, 5.0), Vec3(0, 0, -1), 20.0));
  // A horizontal ray at mid-thickness enters through a side wall.
  EXPECT_NEAR(bvh.first_hit(Vec3(-1.0, 2.2, 0.05), Vec3(1, 0, 0), 20.0).distance, 1.0, 1e-12);
  EXPECT_THROW(leaflet_surface(mesh, mesh.reference_positions(), {999}), ConfigError);
}

}  // namespace
}  // namespace valveplan::fem
