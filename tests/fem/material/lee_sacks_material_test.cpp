// Tests of the pointwise laws: Lee-Sacks and neo-Hookean energies and derivatives against
// their closed forms, the uncoupled split W = W_iso(C̄) + K/2 (ln J)^2, and parameter
// validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fem/material/lee_sacks_material.hpp"
#include "fem/material/neo_hookean_material.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

MembraneTensor<MaterialScalar> variables(double c11, double c22, double c12, double c33) {
  return {MaterialScalar::variable(c11, ComponentIndex::c11),
          MaterialScalar::variable(c22, ComponentIndex::c22),
          MaterialScalar::variable(c12, ComponentIndex::c12),
          MaterialScalar::variable(c33, ComponentIndex::c33)};
}

TEST(LeeSacksMaterial, DefaultsAreThePaperConstantsInMegapascal) {
  const LeeSacksParameters p;
  EXPECT_DOUBLE_EQ(p.c0, 0.2);
  EXPECT_DOUBLE_EQ(p.c1, 2.9684);
  EXPECT_DOUBLE_EQ(p.c2, 0.2661);
  const LeeSacksMaterial material;
  EXPECT_EQ(material.name(), "lee-sacks");
  EXPECT_DOUBLE_EQ(material.small_strain_shear_modulus(), 0.2);
}

TEST(LeeSacksMaterial, EnergyMatchesClosedForm) {
  const LeeSacksParameters p;
  EXPECT_DOUBLE_EQ(lee_sacks_energy(3.0, p), 0.0);
  const double i1 = 3.7;
  const double expected = 0.1 * 0.7 + 0.5 * 2.9684 * (std::exp(0.2661 * 0.49) - 1.0);
  EXPECT_NEAR(lee_sacks_energy(i1, p), expected, 1e-15);
  // dψ/dĪ1 against a central difference of ψ.
  const double h = 1e-6;
  const double fd = (lee_sacks_energy(i1 + h, p) - lee_sacks_energy(i1 - h, p)) / (2.0 * h);
  EXPECT_NEAR(lee_sacks_energy_derivative(i1, p), fd, 1e-8);
  EXPECT_DOUBLE_EQ(lee_sacks_energy_derivative(3.0, p), 0.1);  // c0 / 2
}

TEST(LeeSacksMaterial, IsochoricEnergyDerivativesFollowTheChainRule) {
  // W_iso(C) = ψ(I1) with I1 = C11 + C22 + C33: ∂W/∂Cii = ψ', ∂W/∂C12 = 0,
  // ∂²W/∂Cii∂Cjj = ψ'' for i, j in {11, 22, 33}.
  const LeeSacksMaterial material;
  const MaterialScalar w = material.isochoric_energy(variables(1.4, 1.1, 0.3, 0.7), {});
  const double i1 = 1.4 + 1.1 + 0.7;
  const LeeSacksParameters p;
  const double first = lee_sacks_energy_derivative(i1, p);
  const double h = 1e-5;
  const double second =
      (lee_sacks_energy_derivative(i1 + h, p) - lee_sacks_energy_derivative(i1 - h, p)) / (2.0 * h);
  EXPECT_NEAR(w.v, lee_sacks_energy(i1, p), 1e-15);
  for (int i : {ComponentIndex::c11, ComponentIndex::c22, ComponentIndex::c33}) {
    EXPECT_NEAR(w.g[i], first, 1e-14);
    for (int j : {ComponentIndex::c11, ComponentIndex::c22, ComponentIndex::c33})
      EXPECT_NEAR(w.h(i, j), second, 1e-8);
  }
  EXPECT_EQ(w.g[ComponentIndex::c12], 0.0);
}

TEST(NeoHookeanMaterial, EnergyAndModulus) {
  const NeoHookeanMaterial material(NeoHookeanParameters{0.35});
  EXPECT_EQ(material.name(), "neo-hookean");
  EXPECT_DOUBLE_EQ(material.small_strain_shear_modulus(), 0.35);
  const MaterialScalar w = material.isochoric_energy(variables(1.2, 0.9, 0.1, 1.3), {});
  EXPECT_NEAR(w.v, 0.175 * (1.2 + 0.9 + 1.3 - 3.0), 1e-15);
  EXPECT_NEAR(w.g[ComponentIndex::c33], 0.175, 1e-15);
  EXPECT_EQ(w.h.norm(), 0.0);
}

TEST(UncoupledStrainEnergy, PureDilationStoresOnlyVolumetricEnergy) {
  // C = s I: C̄ = I, so W = K/2 (ln J)^2 with J = s^(3/2).
  const LeeSacksMaterial material;
  const double s = 1.1;
  const double bulk_modulus = 5.0;
  const MaterialScalar w = uncoupled_strain_energy(material, variables(s, s, 0.0, s), bulk_modulus);
  const double log_j = 1.5 * std::log(s);
  EXPECT_NEAR(w.v, 0.5 * bulk_modulus * log_j * log_j, 1e-14);
  // Hydrostatic: ∂W/∂Cii = K ln J / (2 s) for each diagonal component.
  for (int i : {ComponentIndex::c11, ComponentIndex::c22, ComponentIndex::c33})
    EXPECT_NEAR(w.g[i], bulk_modulus * log_j / (2.0 * s), 1e-13);
}

TEST(UncoupledStrainEnergy, IsochoricPartIgnoresVolumeChange) {
  // Scaling C by s changes only U: W(sC) − U(J(sC)) = W_iso(C̄) for det C = 1.
  const LeeSacksMaterial material;
  const double c11 = 1.3, c22 = 0.9, c12 = 0.2;
  const double c33 = 1.0 / (c11 * c22 - c12 * c12);
  const double s = 0.93;
  const MaterialScalar unit = uncoupled_strain_energy(material, variables(c11, c22, c12, c33), 5.0);
  const MaterialScalar scaled =
      uncoupled_strain_energy(material, variables(s * c11, s * c22, s * c12, s * c33), 5.0);
  const double log_j = 1.5 * std::log(s);
  EXPECT_NEAR(scaled.v - 0.5 * 5.0 * log_j * log_j, unit.v, 1e-13);
}

TEST(MaterialValidation, RejectsOutOfRangeParametersNamingTheKey) {
  EXPECT_EQ(test::config_error_key([] {
              LeeSacksMaterial(LeeSacksParameters{0.0, 2.9684, 0.2661});
            }),
            "lee_sacks.c0");
  EXPECT_EQ(test::config_error_key([] {
              LeeSacksMaterial(LeeSacksParameters{-0.1, 2.9684, 0.2661});
            }),
            "lee_sacks.c0");
  EXPECT_EQ(test::config_error_key([] {
              LeeSacksMaterial(LeeSacksParameters{0.2, -1.0, 0.2661});
            }),
            "lee_sacks.c1");
  EXPECT_EQ(test::config_error_key([] {
              LeeSacksMaterial(LeeSacksParameters{0.2, 2.9684, -0.1});
            }),
            "lee_sacks.c2");
  EXPECT_EQ(
      test::config_error_key([] {
        LeeSacksMaterial(LeeSacksParameters{std::numeric_limits<double>::quiet_NaN(), 1.0, 1.0});
      }),
      "lee_sacks.c0");
  EXPECT_EQ(test::config_error_key([] { NeoHookeanMaterial(NeoHookeanParameters{0.0}); }),
            "neo_hookean.shear_modulus");
  EXPECT_NO_THROW(LeeSacksMaterial(LeeSacksParameters{0.2, 0.0, 0.0}));
}

}  // namespace
}  // namespace valveplan::fem
