// Point-triangle and edge-edge distances (fem/terms/primitive_distance.hpp): closed-form
// distances in each closest-feature regime, the minimum over a dense sampling of the
// parameter domain, and the gradient and Hessian against central differences in every
// regime (interior, side, corner).
#include "fem/terms/primitive_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace valveplan::fem {
namespace {

using Stencil = std::array<Vec3, 4>;

PrimitiveDistance distance_of(const Stencil& y, bool edge_edge, bool derivatives = true) {
  return edge_edge ? edge_edge_distance(y[0], y[1], y[2], y[3], derivatives)
                   : point_triangle_distance(y[0], y[1], y[2], y[3], derivatives);
}

Stencil moved(const Stencil& y, const Vec12& v, double h) {
  Stencil z = y;
  for (int k = 0; k < 4; ++k) z[k] += h * v.segment<3>(3 * k);
  return z;
}

/// Relative errors of the gradient (against the value) and Hessian (against the gradient)
/// along 12 unit DOF directions and 6 random ones, central differences with step h.
void expect_derivatives(const Stencil& y, bool edge_edge, std::mt19937* rng, const char* what) {
  const PrimitiveDistance at = distance_of(y, edge_edge);
  std::normal_distribution<double> normal;
  std::vector<Vec12> directions;
  for (int k = 0; k < 12; ++k) directions.push_back(Vec12::Unit(k));
  for (int k = 0; k < 6; ++k) {
    Vec12 v;
    for (int i = 0; i < 12; ++i) v[i] = normal(*rng);
    directions.push_back(v.normalized());
  }
  const double h = 1e-6;
  for (const Vec12& v : directions) {
    const PrimitiveDistance plus = distance_of(moved(y, v, h), edge_edge);
    const PrimitiveDistance minus = distance_of(moved(y, v, -h), edge_edge);
    ASSERT_EQ(plus.free_directions, at.free_directions) << what << ": regime changes within h";
    ASSERT_EQ(minus.free_directions, at.free_directions) << what << ": regime changes within h";
    const double slope = (plus.squared - minus.squared) / (2.0 * h);
    EXPECT_NEAR(at.gradient.dot(v), slope, 1e-7 * (1.0 + at.gradient.norm())) << what;
    const Vec12 curvature = (plus.gradient - minus.gradient) / (2.0 * h);
    EXPECT_LE((at.hessian * v - curvature).norm(), 1e-6 * (1.0 + at.hessian.norm())) << what;
  }
}

/// The minimum of |r|^2 over a grid of the parameter domain (an upper bound of the exact
/// minimum that approaches it as the grid refines).
double sampled_minimum(const Stencil& y, bool edge_edge, int n) {
  double best = INFINITY;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      Vec3 r;
      if (edge_edge) {
        r = (1 - u) * y[0] + u * y[1] - (1 - v) * y[2] - v * y[3];
      } else {
        if (u + v > 1.0) continue;
        r = y[0] - (1 - u - v) * y[1] - u * y[2] - v * y[3];
      }
      best = std::min(best, r.squaredNorm());
    }
  return best;
}

const Vec3 a(0.0, 0.0, 0.0), b(1.0, 0.0, 0.0), c(0.0, 1.0, 0.0);

TEST(PointTriangleDistance, ClosedFormInEachRegime) {
  // Above the interior: the height; closest point (0.2, 0.3) -> u = 0.2, v = 0.3.
  PrimitiveDistance d = point_triangle_distance({0.2, 0.3, 0.07}, a, b, c);
  EXPECT_NEAR(d.squared, 0.07 * 0.07, 1e-15);
  EXPECT_EQ(d.free_directions, 2);
  EXPECT_NEAR(d.parameters[0], 0.2, 1e-14);
  EXPECT_NEAR(d.parameters[1], 0.3, 1e-14);
  // Beyond the hypotenuse: distance to the segment b-c.
  d = point_triangle_distance({0.8, 0.8, 0.1}, a, b, c);
  const double beyond = (0.8 + 0.8 - 1.0) / std::sqrt(2.0);
  EXPECT_NEAR(d.squared, beyond * beyond + 0.01, 1e-14);
  EXPECT_EQ(d.free_directions, 1);
  // Beyond the corner a: distance to a.
  d = point_triangle_distance({-0.3, -0.4, 0.0}, a, b, c);
  EXPECT_NEAR(d.squared, 0.25, 1e-14);
  EXPECT_EQ(d.free_directions, 0);
  // Gradient at the interior: 2 (p - q) on p, split by barycentric weights on the corners.
  d = point_triangle_distance({0.2, 0.3, 0.07}, a, b, c);
  EXPECT_NEAR(d.gradient[2], 0.14, 1e-14);
  EXPECT_NEAR(d.gradient[5], -0.14 * 0.5, 1e-14);  // a's weight 1 - u - v = 0.5
  EXPECT_NEAR(d.gradient[8], -0.14 * 0.2, 1e-14);
  EXPECT_NEAR(d.gradient[11], -0.14 * 0.3, 1e-14);
}

TEST(EdgeEdgeDistance, ClosedFormSkewParallelAndEndpoints) {
  // Crossing skew segments 0.05 apart: closest at their midpoints.
  PrimitiveDistance d =
      edge_edge_distance({-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, -1.0, 0.05}, {0.0, 1.0, 0.05});
  EXPECT_NEAR(d.squared, 0.0025, 1e-15);
  EXPECT_EQ(d.free_directions, 2);
  EXPECT_NEAR(d.parameters[0], 0.5, 1e-14);
  EXPECT_NEAR(d.parameters[1], 0.5, 1e-14);
  // Parallel overlapping segments: the gap, from a side's minimizer.
  d = edge_edge_distance({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.5, 0.0, 0.08}, {1.5, 0.0, 0.08});
  EXPECT_NEAR(d.squared, 0.0064, 1e-15);
  EXPECT_LT(d.free_directions, 2);
  EXPECT_TRUE(d.hessian.allFinite());
  // Collinear-free, endpoint to endpoint: a1 = (1, 0, 0) to b0 = (1.3, 0.4, 0).
  d = edge_edge_distance({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.3, 0.4, 0.0}, {2.0, 1.0, 0.0});
  EXPECT_NEAR(d.squared, 0.25, 1e-14);
  EXPECT_EQ(d.free_directions, 0);
}

TEST(PrimitiveDistance, IsTheMinimumOverTheParameterDomain) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Stencil y;
    for (Vec3& p : y) p = Vec3(uniform(rng), uniform(rng), uniform(rng));
    for (bool edge_edge : {false, true}) {
      const double exact = distance_of(y, edge_edge, false).squared;
      const double sampled = sampled_minimum(y, edge_edge, 400);
      EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
      EXPECT_NEAR(std::sqrt(exact), std::sqrt(sampled), 2e-2) << "trial " << trial;
    }
  }
}

TEST(PrimitiveDistance, DerivativesMatchFiniteDifferencesInEveryRegime) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  // Hand-placed states of each regime, then random ones (skipped near a regime switch).
  expect_derivatives({Vec3(0.2, 0.3, 0.07), a, b, c}, false, &rng, "triangle interior");
  expect_derivatives({Vec3(0.8, 0.8, 0.1), a, b, c}, false, &rng, "triangle side");
  expect_derivatives({Vec3(-0.3, -0.4, 0.05), a, b, c}, false, &rng, "triangle corner");
  expect_derivatives({Vec3(-1, 0, 0), Vec3(1, 0.1, 0), Vec3(0.1, -1, 0.05), Vec3(0, 1, 0.07)},
                     true, &rng, "edges interior");
  expect_derivatives({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.3, -0.5, 0.1), Vec3(1.2, 1, 0.05)},
                     true, &rng, "edge end to edge");
  expect_derivatives({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1.3, 0.4, 0), Vec3(2, 1, 0.1)}, true,
                     &rng, "edge ends");
  int regimes[2][3] = {{0, 0, 0}, {0, 0, 0}};
  for (int trial = 0; trial < 300; ++trial) {
    Stencil y;
    for (Vec3& p : y) p = Vec3(uniform(rng), uniform(rng), uniform(rng));
    for (bool edge_edge : {false, true}) {
      const PrimitiveDistance at = distance_of(y, edge_edge);
      bool stable = true;  // the regime holds within 1e-4 along every DOF
      for (int k = 0; k < 12 && stable; ++k)
        for (double s : {1e-4, -1e-4})
          stable = stable &&
                   distance_of(moved(y, Vec12::Unit(k), s), edge_edge).free_directions ==
                       at.free_directions;
      if (!stable) continue;
      ++regimes[edge_edge][at.free_directions];
      expect_derivatives(y, edge_edge, &rng, edge_edge ? "random edges" : "random triangle");
    }
  }
  for (int kind = 0; kind < 2; ++kind)
    for (int free = 0; free < 3; ++free)
      EXPECT_GT(regimes[kind][free], 5) << "kind " << kind << " regime " << free;
}

}  // namespace
}  // namespace valveplan::fem
