// Tests of the plane-stress membrane law: closed-form uniaxial and equibiaxial Cauchy
// stress of the incompressible Lee-Sacks membrane, convergence of the nearly incompressible
// mode as K grows, exact derivatives, small-strain constants, admissibility, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/material/membrane_law.hpp"
#include "tests/support/cases/membrane_fixtures.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

using test::lee_sacks;
using test::neo_hookean;
using test::uniaxial_lateral_component;

/// σ11 = F11 S11 F11 / J for a diagonal in-plane state c = (λ1^2, λ2^2, 0).
double cauchy_stress_11(const Vec3& c, const MembranePointResponse& r) {
  const double jacobian = std::sqrt(c[0] * c[1] * r.thickness_component);
  return c[0] * 2.0 * r.gradient[0] / jacobian;
}

double uniaxial_closed_form(double stretch) {
  const double i1 = stretch * stretch + 2.0 / stretch;
  return 2.0 * (stretch * stretch - 1.0 / stretch) * lee_sacks_energy_derivative(i1, {});
}

double equibiaxial_closed_form(double stretch) {
  const double i1 = 2.0 * stretch * stretch + std::pow(stretch, -4.0);
  return 2.0 * (stretch * stretch - std::pow(stretch, -4.0)) * lee_sacks_energy_derivative(i1, {});
}

std::vector<double> stretches() {
  std::vector<double> out;
  for (int k = 0; k <= 8; ++k) out.push_back(1.0 + 0.05 * k);
  return out;
}

TEST(MembraneLawClosedForm, IncompressibleLeeSacksUniaxial) {
  const MembraneLaw law = MembraneLaw::incompressible(lee_sacks());
  for (double stretch : stretches()) {
    const double c22 = uniaxial_lateral_component(law, stretch);
    EXPECT_NEAR(c22, 1.0 / stretch, 1e-12) << "λ2 = λ^(-1/2) at λ = " << stretch;
    const Vec3 c(stretch * stretch, c22, 0.0);
    const MembranePointResponse r = law.evaluate(c);
    ASSERT_TRUE(r.admissible);
    EXPECT_NEAR(r.thickness_component, 1.0 / stretch, 1e-12);
    const double expected = uniaxial_closed_form(stretch);
    EXPECT_NEAR(cauchy_stress_11(c, r), expected, 1e-8 * std::abs(expected) + 1e-14)
        << "λ = " << stretch;
  }
  // A value to anchor the closed form itself: λ = 1.3.
  EXPECT_NEAR(uniaxial_closed_form(1.3),
              2.0 * (1.69 - 1.0 / 1.3) *
                  (0.1 + 2.9684 * 0.2661 * (1.69 + 2.0 / 1.3 - 3.0) *
                             std::exp(0.2661 * std::pow(1.69 + 2.0 / 1.3 - 3.0, 2))),
              1e-14);
}

TEST(MembraneLawClosedForm, IncompressibleLeeSacksEquibiaxial) {
  const MembraneLaw law = MembraneLaw::incompressible(lee_sacks());
  for (double stretch : stretches()) {
    const Vec3 c(stretch * stretch, stretch * stretch, 0.0);
    const MembranePointResponse r = law.evaluate(c);
    ASSERT_TRUE(r.admissible);
    EXPECT_NEAR(r.thickness_component, std::pow(stretch, -4.0), 1e-14);
    const double expected = equibiaxial_closed_form(stretch);
    EXPECT_NEAR(cauchy_stress_11(c, r), expected, 1e-8 * std::abs(expected) + 1e-14)
        << "λ = " << stretch;
    EXPECT_NEAR(r.gradient[0], r.gradient[1], 1e-14);  // S11 = S22
    EXPECT_NEAR(r.gradient[2], 0.0, 1e-15);            // no shear
  }
  // At λ = 1.4 the paper's law gives a stress of several MPa (strongly exponential).
  EXPECT_GT(equibiaxial_closed_form(1.4), 3.0);
}

/// Relative error of the nearly incompressible σ11 against the incompressible closed form.
double equibiaxial_error(double bulk_modulus, double stretch) {
  const MembraneLaw law = MembraneLaw::nearly_incompressible(lee_sacks(), bulk_modulus);
  const Vec3 c(stretch * stretch, stretch * stretch, 0.0);
  const MembranePointResponse r = law.evaluate(c);
  EXPECT_TRUE(r.admissible);
  return std::abs(cauchy_stress_11(c, r) / equibiaxial_closed_form(stretch) - 1.0);
}

double uniaxial_error(double bulk_modulus, double stretch) {
  const MembraneLaw law = MembraneLaw::nearly_incompressible(lee_sacks(), bulk_modulus);
  const Vec3 c(stretch * stretch, uniaxial_lateral_component(law, stretch), 0.0);
  const MembranePointResponse r = law.evaluate(c);
  EXPECT_TRUE(r.admissible);
  return std::abs(cauchy_stress_11(c, r) / uniaxial_closed_form(stretch) - 1.0);
}

TEST(MembraneLawConvergence, NearlyIncompressibleApproachesIncompressibleAsBulkModulusGrows) {
  for (auto error_of : {equibiaxial_error, uniaxial_error}) {
    for (double stretch : {1.1, 1.25, 1.4}) {
      std::vector<double> errors;
      for (double bulk_modulus : {5.0, 50.0, 500.0, 5000.0})
        errors.push_back(error_of(bulk_modulus, stretch));
      for (size_t k = 1; k < errors.size(); ++k) {
        EXPECT_LT(errors[k], errors[k - 1]) << "λ = " << stretch;
        if (k >= 2) {  // asymptotic regime: error ∝ 1/K, i.e. ~10x per decade of K
          EXPECT_GT(errors[k - 1] / errors[k], 6.0) << "λ = " << stretch;
          EXPECT_LT(errors[k - 1] / errors[k], 13.0) << "λ = " << stretch;
        }
      }
      EXPECT_LT(errors.back(), 5e-3) << "λ = " << stretch;
    }
  }
}

TEST(MembraneLawConvergence, ThicknessStretchApproachesIncompressibleValue) {
  const Vec3 c(1.5, 1.2, 0.2);
  const double incompressible = 1.0 / (c[0] * c[1] - c[2] * c[2]);
  double previous = std::numeric_limits<double>::infinity();
  for (double bulk_modulus : {5.0, 50.0, 500.0, 5000.0}) {
    const MembranePointResponse r =
        MembraneLaw::nearly_incompressible(lee_sacks(), bulk_modulus).evaluate(c);
    const double difference = std::abs(r.thickness_component - incompressible);
    EXPECT_LT(difference, previous);
    previous = difference;
  }
  EXPECT_LT(previous / incompressible, 1e-3);
}

TEST(MembraneLaw, ReferenceStateIsStressFree) {
  for (const MembraneLaw& law : {MembraneLaw::incompressible(lee_sacks()),
                                 MembraneLaw::nearly_incompressible(lee_sacks(), 5.0),
                                 MembraneLaw::nearly_incompressible(neo_hookean(), 0.7)}) {
    const MembranePointResponse r = law.evaluate(Vec3(1.0, 1.0, 0.0));
    ASSERT_TRUE(r.admissible);
    EXPECT_NEAR(r.energy_density, 0.0, 1e-15);
    EXPECT_LT(r.gradient.norm(), 1e-14);
    EXPECT_NEAR(r.thickness_component, 1.0, 1e-14);
  }
}

TEST(MembraneLaw, DerivativesMatchFiniteDifferencesAtThePoint) {
  const std::vector<Vec3> states = {{1.5, 1.2, 0.2}, {0.7, 0.8, -0.1}, {1.96, 0.6, 0.3}};
  for (const MembraneLaw& law : {MembraneLaw::incompressible(lee_sacks()),
                                 MembraneLaw::nearly_incompressible(lee_sacks(), 5.0),
                                 MembraneLaw::nearly_incompressible(neo_hookean(), 5.0)}) {
    for (const Vec3& c : states) {
      const MembranePointResponse r = law.evaluate(c);
      ASSERT_TRUE(r.admissible);
      const double h = 1e-5;
      for (int i = 0; i < 3; ++i) {
        const Vec3 e = h * Vec3::Unit(i);
        const MembranePointResponse plus = law.evaluate(c + e), minus = law.evaluate(c - e);
        const double gradient_fd = (plus.energy_density - minus.energy_density) / (2.0 * h);
        EXPECT_NEAR(r.gradient[i], gradient_fd, 1e-8 * (1.0 + std::abs(gradient_fd)));
        const Vec3 hessian_fd = (plus.gradient - minus.gradient) / (2.0 * h);
        EXPECT_LT((r.hessian.col(i) - hessian_fd).norm(), 1e-7 * (1.0 + hessian_fd.norm()));
      }
      EXPECT_LT((r.hessian - r.hessian.transpose()).norm(), 1e-14 * r.hessian.norm());
    }
  }
}

TEST(MembraneLaw, SmallStrainConstantsMatchTheLinearizedResponse) {
  for (const MembraneLaw& law : {MembraneLaw::incompressible(lee_sacks()),
                                 MembraneLaw::nearly_incompressible(lee_sacks(), 5.0),
                                 MembraneLaw::nearly_incompressible(neo_hookean(), 0.5)}) {
    const SmallStrainElasticity constants = law.small_strain_elasticity();
    const double strain = 1e-6;
    const double stretch = 1.0 + strain;
    const double c22 = uniaxial_lateral_component(law, stretch);
    const Vec3 c(stretch * stretch, c22, 0.0);
    const MembranePointResponse r = law.evaluate(c);
    EXPECT_NEAR(cauchy_stress_11(c, r) / strain, constants.young_modulus,
                1e-4 * constants.young_modulus);
    EXPECT_NEAR(-(std::sqrt(c22) - 1.0) / strain, constants.poisson_ratio, 1e-4);
  }
  const SmallStrainElasticity exact =
      MembraneLaw::incompressible(lee_sacks()).small_strain_elasticity();
  EXPECT_DOUBLE_EQ(exact.young_modulus, 0.6);  // 3 c0
  EXPECT_DOUBLE_EQ(exact.poisson_ratio, 0.5);
  const SmallStrainElasticity near =
      MembraneLaw::nearly_incompressible(lee_sacks(), 5.0).small_strain_elasticity();
  EXPECT_NEAR(near.young_modulus, 9.0 * 5.0 * 0.2 / 15.2, 1e-15);
  EXPECT_NEAR(near.poisson_ratio, 14.6 / 30.4, 1e-15);
}

TEST(MembraneLaw, InadmissibleStatesAreReportedNotThrown) {
  for (const MembraneLaw& law : {MembraneLaw::incompressible(lee_sacks()),
                                 MembraneLaw::nearly_incompressible(lee_sacks(), 5.0)}) {
    for (const Vec3& c :
         {Vec3(1.0, 1.0, 1.0), Vec3(1.0, 1.0, 1.5), Vec3(0.0, 1.0, 0.0), Vec3(-1.0, -1.0, 0.0),
          Vec3(std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0),
          Vec3(1e4, 1e4, 0.0)}) {  // the exponential overflows
      MembranePointResponse r;
      EXPECT_NO_THROW(r = law.evaluate(c));
      EXPECT_FALSE(r.admissible) << c.transpose();
      EXPECT_EQ(r.energy_density, std::numeric_limits<double>::infinity());
    }
  }
}

TEST(MembraneLaw, ValidationNamesTheBadKey) {
  EXPECT_EQ(test::config_error_key([] { MembraneLaw::nearly_incompressible(lee_sacks(), 0.0); }),
            "bulk_modulus")
      << "K = 0";
  EXPECT_THROW(MembraneLaw::nearly_incompressible(lee_sacks(), -5.0), ConfigError);
  EXPECT_THROW(
      MembraneLaw::nearly_incompressible(lee_sacks(), std::numeric_limits<double>::infinity()),
      ConfigError);
  EXPECT_THROW(MembraneLaw::nearly_incompressible(lee_sacks(), 5.0, {0, 1e-14}), ConfigError);
  EXPECT_NO_THROW(MembraneLaw::incompressible(lee_sacks()).validate());
  EXPECT_EQ(MembraneLaw::incompressible(lee_sacks()).bulk_modulus(), 0.0);
  EXPECT_EQ(MembraneLaw::nearly_incompressible(lee_sacks(), 5.0).mode(),
            PlaneStressMode::nearly_incompressible);
}

}  // namespace
}  // namespace valveplan::fem
