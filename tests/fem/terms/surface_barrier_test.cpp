// The surface barrier law (fem/terms/surface_barrier.hpp): its derivatives in s = d^2 by
// central differences, C^2 at d^, unbounded at contact, the force at d^ / 2 the header
// quotes, and parameter validation.
#include "fem/terms/surface_barrier.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

TEST(SurfaceBarrier, DerivativesMatchFiniteDifferences) {
  const SurfaceBarrierParameters p;
  for (double d : {0.003, 0.01, 0.03, 0.05, 0.08, 0.099}) {
    const double s = d * d, h = 1e-6 * s;
    const BarrierValue b = surface_barrier(p, s);
    const BarrierValue plus = surface_barrier(p, s + h), minus = surface_barrier(p, s - h);
    EXPECT_NEAR(b.first, (plus.value - minus.value) / (2 * h), 1e-6 * std::abs(b.first)) << d;
    EXPECT_NEAR(b.second, (plus.first - minus.first) / (2 * h), 1e-6 * std::abs(b.second)) << d;
    EXPECT_GT(b.value, 0.0);
    EXPECT_LT(b.first, 0.0);  // repulsive: the energy falls as the distance grows
  }
}

TEST(SurfaceBarrier, VanishesSmoothlyAtTheBarrierDistanceAndBlowsUpAtContact) {
  const SurfaceBarrierParameters p;
  const double s = p.distance * p.distance;
  const BarrierValue inside = surface_barrier(p, s * (1 - 1e-9));
  EXPECT_NEAR(inside.value, 0.0, 1e-20);
  EXPECT_NEAR(inside.first, 0.0, 1e-10);
  EXPECT_NEAR(inside.second, 0.0, 1e-4 * std::abs(surface_barrier(p, 0.25 * s).second));
  const BarrierValue outside = surface_barrier(p, s);
  EXPECT_EQ(outside.value, 0.0);
  EXPECT_EQ(outside.first, 0.0);
  EXPECT_EQ(outside.second, 0.0);
  EXPECT_TRUE(std::isinf(surface_barrier(p, 0.0).value));
  // Near contact psi ~ kappa d^2 ln(d^ / d) and the force ~ kappa d^2 / d.
  const double tiny = 1e-6;
  EXPECT_NEAR(surface_barrier(p, tiny * tiny).value,
              p.stiffness * p.distance * p.distance * std::log(p.distance / tiny),
              1e-4 * surface_barrier(p, tiny * tiny).value);
  const double force_tiny = -2.0 * tiny * surface_barrier(p, tiny * tiny).first;
  EXPECT_NEAR(force_tiny, p.stiffness * p.distance * p.distance / tiny, 1e-3 * force_tiny);
  // Force -psi'(d) = -2 d E'(s) at d^ / 2: 1.19 kappa d^ (the header's 0.012 N).
  const double d = 0.5 * p.distance;
  const double force = -2.0 * d * surface_barrier(p, d * d).first;
  EXPECT_NEAR(force, (std::log(2.0) + 0.5) * p.stiffness * p.distance, 1e-12);
  EXPECT_NEAR(force, 0.0119, 1e-4);
}

TEST(SurfaceBarrier, RefusesBadParameters) {
  SurfaceBarrierParameters p;
  p.distance = 0.0;
  EXPECT_THROW(p.validate(), ConfigError);
  p = {};
  p.stiffness = -1.0;
  EXPECT_THROW(p.validate(), ConfigError);
  p = {};
  p.distance = NAN;
  EXPECT_THROW(p.validate(), ConfigError);
  EXPECT_NO_THROW(SurfaceBarrierParameters{}.validate());
}

}  // namespace
}  // namespace valveplan::fem
