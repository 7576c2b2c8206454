// The one finite-difference suite over every energy term (STYLE.md "Tests"): gradient
// against the value and Hessian against the gradient, relative error below each case's
// tolerance (1e-6) at every listed state.
#include <gtest/gtest.h>

#include <random>

#include "tests/support/finite_difference.hpp"
#include "tests/support/term_cases.hpp"

namespace valveplan::test {
namespace {

class EnergyTermFd : public ::testing::TestWithParam<TermCase> {};

TEST_P(EnergyTermFd, GradientAndHessianMatchFiniteDifferences) {
  const TermCase& c = GetParam();
  ASSERT_FALSE(c.states.empty());
  std::mt19937 rng(12345);
  for (size_t s = 0; s < c.states.size(); ++s) {
    const DerivativeErrors e = check_derivatives(*c.term, c.states[s], rng, 6, c.step);
    EXPECT_LT(e.gradient, c.tolerance) << c.name << " state " << s << ": " << e.detail;
    EXPECT_LT(e.hessian, c.tolerance) << c.name << " state " << s << ": " << e.detail;
  }
}

// The assembly fast path (evaluate_scatter) must send exactly the values of evaluate()'s
// triplets, in their order, with the same value and gradient; and a term that claims a
// fixed Hessian pattern must append the same (row, column) sequence at every state, the
// one its hessian_blocks() describe.
TEST_P(EnergyTermFd, ScatterPathSendsTheTripletValues) {
  const TermCase& c = GetParam();
  if (!c.term->has_fixed_hessian_pattern()) GTEST_SKIP() << c.name << ": pattern varies with x";
  fem::Triplets first_pattern;
  for (size_t s = 0; s < c.states.size(); ++s) {
    const fem::VectorXd& x = c.states[s];
    fem::VectorXd gradient = fem::VectorXd::Zero(x.size());
    fem::Triplets triplets;
    const double value = c.term->evaluate(x, &gradient, &triplets);
    if (s == 0) {
      first_pattern = triplets;
      // The blocks describe exactly this sequence.
      fem::HessianBlocks blocks;
      c.term->hessian_blocks(&blocks);
      size_t k = 0;
      for (size_t b = 0; b < blocks.count(); ++b) {
        const size_t begin = blocks.offsets[b], m = blocks.offsets[b + 1] - begin;
        for (size_t col = 0; col < m; ++col)
          for (size_t row = 0; row < m; ++row, ++k) {
            ASSERT_LT(k, triplets.size()) << c.name << ": blocks describe too many triplets";
            ASSERT_EQ(triplets[k].row(), blocks.dofs[begin + row]) << c.name << " triplet " << k;
            ASSERT_EQ(triplets[k].col(), blocks.dofs[begin + col]) << c.name << " triplet " << k;
          }
      }
      ASSERT_EQ(k, triplets.size()) << c.name << ": blocks describe too few triplets";
    }
    ASSERT_EQ(triplets.size(), first_pattern.size()) << c.name << " state " << s;
    for (size_t k = 0; k < triplets.size(); ++k) {
      ASSERT_EQ(triplets[k].row(), first_pattern[k].row()) << c.name << " triplet " << k;
      ASSERT_EQ(triplets[k].col(), first_pattern[k].col()) << c.name << " triplet " << k;
    }
    // Slot k for triplet k, with one eliminated triplet (slot -1) that must be skipped.
    std::vector<int> slots(triplets.size());
    for (size_t k = 0; k < slots.size(); ++k) slots[k] = static_cast<int>(k);
    if (!slots.empty()) slots[slots.size() / 2] = -1;
    std::vector<double> values(triplets.size(), 0.0);
    fem::HessianScatter scatter;
    scatter.values = values.data();
    scatter.slots = slots.data();
    scatter.weight = 2.0;
    fem::VectorXd scatter_gradient = fem::VectorXd::Zero(x.size());
    const double scatter_value = c.term->evaluate_scatter(x, &scatter_gradient, scatter);
    EXPECT_EQ(scatter_value, value) << c.name << " state " << s;
    EXPECT_LE((scatter_gradient - gradient).norm(), 1e-14 * (1.0 + gradient.norm()))
        << c.name << " state " << s;
    for (size_t k = 0; k < triplets.size(); ++k) {
      const double expected = slots[k] < 0 ? 0.0 : 2.0 * triplets[k].value();
      ASSERT_EQ(values[k], expected) << c.name << " state " << s << " triplet " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllTerms, EnergyTermFd, ::testing::ValuesIn(all_term_cases()),
                         [](const auto& test_param) { return test_param.param.name; });

TEST(EnergyTermFdCoverage, EveryTermFamilyHasCases) {
  EXPECT_FALSE(membrane_term_cases().empty());
  EXPECT_FALSE(bending_term_cases().empty());
  EXPECT_FALSE(spring_term_cases().empty());
  EXPECT_FALSE(pressure_term_cases().empty());
  EXPECT_FALSE(contact_term_cases().empty());
  EXPECT_FALSE(surface_barrier_term_cases().empty());
  EXPECT_FALSE(inertia_term_cases().empty());
}

}  // namespace
}  // namespace valveplan::test
