// The Kamensky force law and pair kernel (fem/terms/contact_potential.hpp): constants,
// continuity at R_in and R_out, Phi' = -f and Phi'' = -f' by finite differences, the pair
// kernel's gradient and Hessian in d, parameter validation and the k_c calibration.
#include "fem/terms/contact_potential.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fem/core/check.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

ContactPotential default_potential() { return ContactPotential(ContactParameters{}); }

TEST(ContactPotential, ConstantsMatchTheirFormulas) {
  const ContactPotential potential = default_potential();
  const double k_c = 1.3e-4, p = 4.0, r_in = 0.2, r_out = 0.5;
  const double c1 = p * k_c / (2.0 * (r_out - r_in) * std::pow(r_in, p + 1.0));
  EXPECT_NEAR(potential.c1(), c1, 1e-14 * c1);
  EXPECT_NEAR(potential.c1(), 2.708333333333333, 1e-12);  // 20833.3 k_c [N/mm^6]
  const double c2 = k_c / std::pow(r_in, p) - c1 * (r_in - r_out) * (r_in - r_out);
  EXPECT_NEAR(potential.c2(), c2, 1e-14 * std::abs(c2));
}

TEST(ContactPotential, ForceAndEnergyAreContinuousAtBothRadii) {
  const ContactPotential potential = default_potential();
  const double r_in = 0.2, r_out = 0.5, e = 1e-12;
  for (double r : {r_in, r_out}) {
    const double f_scale = std::abs(potential.force(r_in));
    EXPECT_NEAR(potential.force(r - e), potential.force(r + e), 1e-8 * f_scale) << "r = " << r;
    EXPECT_NEAR(potential.force_derivative(r - e), potential.force_derivative(r + e),
                1e-6 * std::abs(potential.force_derivative(r_in)))
        << "f' at r = " << r;
    const RadialPotential below = potential.radial(r - e), above = potential.radial(r + e);
    EXPECT_NEAR(below.value, above.value, 1e-9 * potential.radial(r_in).value) << "r = " << r;
  }
  EXPECT_EQ(potential.force(r_out), 0.0);
  EXPECT_EQ(potential.radial(r_out).value, 0.0);
  EXPECT_EQ(potential.radial(0.7).value, 0.0);
  // Branch values: f(R_in) = C1 (R_in - R_out)^2 from both sides, Phi(R_in) = C1 0.3^3 / 3.
  EXPECT_NEAR(potential.force(r_in), potential.c1() * 0.09, 1e-12);
  EXPECT_NEAR(potential.radial(r_in).value, potential.c1() * 0.027 / 3.0, 1e-14);
  EXPECT_GT(potential.force(0.1), potential.force(r_in));  // barrier grows inward
  EXPECT_TRUE(std::isinf(potential.radial(0.0).value));
}

TEST(ContactPotential, DerivativesMatchFiniteDifferences) {
  const ContactPotential potential = default_potential();
  const double h = 1e-6;
  for (double r : {0.05, 0.1, 0.15, 0.19, 0.21, 0.3, 0.42, 0.49}) {
    const RadialPotential phi = potential.radial(r);
    const double d_value =
        (potential.radial(r + h).value - potential.radial(r - h).value) / (2.0 * h);
    const double d_first =
        (potential.radial(r + h).first - potential.radial(r - h).first) / (2.0 * h);
    EXPECT_NEAR(phi.first, d_value, 1e-7 * std::abs(phi.first)) << "r = " << r;
    EXPECT_NEAR(phi.second, d_first, 1e-7 * std::abs(phi.second)) << "r = " << r;
    EXPECT_NEAR(phi.first, -potential.force(r), 1e-15 * std::abs(phi.first));
  }
}

TEST(ContactPotential, PairKernelGradientAndHessianMatchFiniteDifferences) {
  const ContactPotential potential = default_potential();
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double h = 1e-6;
  for (double r : {0.12, 0.18, 0.25, 0.35, 0.45}) {
    const Vec3 d = r * Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    const PairEnergy pair = contact_pair_energy(d, potential);
    for (int k = 0; k < 3; ++k) {
      const Vec3 step = h * Vec3::Unit(k);
      const PairEnergy plus = contact_pair_energy(d + step, potential);
      const PairEnergy minus = contact_pair_energy(d - step, potential);
      EXPECT_NEAR(pair.gradient[k], (plus.value - minus.value) / (2.0 * h),
                  1e-7 * pair.gradient.norm())
          << "r = " << r;
      const Vec3 column = (plus.gradient - minus.gradient) / (2.0 * h);
      EXPECT_LT((pair.hessian.col(k) - column).norm(), 1e-7 * pair.hessian.norm()) << "r = " << r;
    }
    EXPECT_LT((pair.hessian - pair.hessian.transpose()).norm(), 1e-14 * pair.hessian.norm());
  }
  const PairEnergy outside = contact_pair_energy(Vec3(0.3, 0.3, 0.3), potential);
  EXPECT_EQ(outside.value, 0.0);
  EXPECT_EQ(outside.gradient.norm(), 0.0);
}

TEST(ContactPotential, ValidateNamesTheOffendingKey) {
  auto key_of = [](const ContactParameters& p) {
    return test::config_error_key([&] { p.validate(); });
  };
  ContactParameters p;
  EXPECT_EQ(key_of(p), test::no_config_error);
  p = {};
  p.k_c = 0.0;
  EXPECT_EQ(key_of(p), "contact.k_c");
  p = {};
  p.p = 1.0;
  EXPECT_EQ(key_of(p), "contact.p");
  p = {};
  p.r_in = -0.1;
  EXPECT_EQ(key_of(p), "contact.r_in");
  p = {};
  p.r_out = 0.2;
  EXPECT_EQ(key_of(p), "contact.r_out");
  p = {};
  p.w_tol = 1.5;
  EXPECT_EQ(key_of(p), "contact.w_tol");
  p = {};
  p.w_tol = std::nan("");
  EXPECT_EQ(key_of(p), "contact.w_tol");
  EXPECT_THROW(ContactPotential(ContactParameters{.k_c = -1.0}), ConfigError);
}

TEST(ContactPotential, CalibratedScaleHoldsSheetsAtSystolicPressureNearPointThreeMillimetres) {
  const ContactPotential potential = default_potential();
  // T(d) = 2 pi d C1 (R_out - d)^3 / 3 for d >= R_in.
  for (double d : {0.25, 0.3, 0.4}) {
    const double expected =
        2.0 * std::numbers::pi * d * potential.c1() * std::pow(0.5 - d, 3) / 3.0;
    EXPECT_NEAR(potential.parallel_sheet_traction(d), expected, 1e-14);
  }
  const double systolic = 0.013332;  // 100 mmHg [MPa]
  EXPECT_NEAR(potential.parallel_sheet_traction(0.3), 104.72 * 1.3e-4, 1e-6);
  EXPECT_NEAR(potential.parallel_sheet_traction(0.3) / systolic, 1.0, 0.025);
  // Equilibrium separation at 100 mmHg by bisection (T decreases with d).
  double low = 0.2, high = 0.5;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (low + high);
    (potential.parallel_sheet_traction(mid) > systolic ? low : high) = mid;
  }
  EXPECT_NEAR(low, 0.302, 1e-3);
}

}  // namespace
}  // namespace valveplan::fem
