// The tangent assembler's fast path (terms sending Hessian values straight into the
// compressed tangent, plan built from their blocks) against the triplet path, on the
// clamped inflation disc with membrane, bending and follower pressure: the same matrix to
// the last bit, with one and with two OpenMP threads (the terms' buffered parallel
// branch), and a new plan when the contributing terms change.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "fem/core/shape_meshes.hpp"
#include "fem/solver/model_builder.hpp"
#include "fem/solver/model_problem.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

/// A state off the reference (so that every term has non-trivial derivatives).
VectorXd perturbed_free_state(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  VectorXd y = model.free_part(model.reference());
  for (Eigen::Index i = 0; i < y.size(); ++i) y[i] += noise(rng);
  return y;
}

void expect_identical(const SparseMatrix& a, const SparseMatrix& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  ASSERT_TRUE(a.isCompressed() && b.isCompressed());
  for (Eigen::Index j = 0; j <= a.outerSize(); ++j)
    ASSERT_EQ(a.outerIndexPtr()[j], b.outerIndexPtr()[j]);
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k) {
    ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]);
    ASSERT_EQ(a.valuePtr()[k], b.valuePtr()[k]) << "entry " << k;
  }
}

class TangentAssemblerTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    saved_threads_ = omp_get_max_threads();
    omp_set_num_threads(GetParam());
  }
  void TearDown() override { omp_set_num_threads(saved_threads_); }
  int saved_threads_ = 1;
};

TEST_P(TangentAssemblerTest, FastPathGivesTheTripletPathsTangent) {
  const Mesh mesh = disc_mesh(10.0, 10, ElementShape::quad);  // 1,200 quads: parallel terms
  ModelBuild build = build_model(test::inflation_scenario(), mesh);
  const Model& model = *build.model;
  TangentAssembler assembler;
  const ModelProblem problem(model, 0.7, {}, &assembler);
  const ModelProblem reference_problem(model, 0.7);  // a fresh assembler per call: triplets

  for (unsigned seed : {1u, 2u}) {
    const VectorXd y = perturbed_free_state(model, seed);
    SparseMatrix expected, tangent;
    VectorXd expected_residual, residual;
    const double expected_value = reference_problem.evaluate(y, &expected_residual, &expected);
    const double value = problem.evaluate(y, &residual, &tangent);
    // The first call builds the plan from the terms' blocks; later ones reuse it.
    EXPECT_EQ(assembler.reused(), seed != 1u);
    EXPECT_EQ(value, expected_value);
    EXPECT_EQ((residual - expected_residual).norm(), 0.0);
    expect_identical(tangent, expected);
    // Again into the same matrix (its storage is reused).
    problem.evaluate(y, nullptr, &tangent);
    EXPECT_TRUE(assembler.reused());
    expect_identical(tangent, expected);
  }
}

TEST_P(TangentAssemblerTest, ChangedTermsGetANewPlan) {
  const Mesh mesh = disc_mesh(10.0, 6, ElementShape::quad);
  ModelBuild build = build_model(test::inflation_scenario(), mesh);
  Model& model = *build.model;
  TangentAssembler assembler;
  const VectorXd y = perturbed_free_state(model, 3);
  SparseMatrix tangent, expected;
  const ModelProblem with_pressure(model, 1.0, {}, &assembler);
  with_pressure.evaluate(y, nullptr, &tangent);
  with_pressure.evaluate(y, nullptr, &tangent);
  EXPECT_TRUE(assembler.reused());

  model.set_group_active(pressure_group, false);
  const ModelProblem without_pressure(model, 1.0, {}, &assembler);
  without_pressure.evaluate(y, nullptr, &tangent);
  EXPECT_FALSE(assembler.reused());
  ModelProblem(model, 1.0).evaluate(y, nullptr, &expected);
  expect_identical(tangent, expected);
  without_pressure.evaluate(y, nullptr, &tangent);
  EXPECT_TRUE(assembler.reused());
  expect_identical(tangent, expected);
}

INSTANTIATE_TEST_SUITE_P(Threads, TangentAssemblerTest, ::testing::Values(1, 2),
                         [](const auto& test_param) {
                           return std::to_string(test_param.param) + "_threads";
                         });

}  // namespace
}  // namespace valveplan::fem
