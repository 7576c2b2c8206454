// The tangent assembler's fast path (terms sending Hessian values straight into the
// compressed tangent, plan built from their blocks) against the triplet path, on the
// clamped inflation disc with membrane, bending and follower pressure: the same matrix to
// the last bit, with one and with two OpenMP threads (the terms' buffered parallel
// branch), and a new plan when the contributing terms change. The mixed path (fixed-pattern
// terms through the plan, a term whose pattern follows its pairs through triplets) against
// a plain setFromTriplets of every term's triplets, as its pairs change and return.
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

/// Same pattern, and values equal to within relative_tolerance x the largest |b| (0: bit
/// for bit).
void expect_same_matrix(const SparseMatrix& a, const SparseMatrix& b,
                        double relative_tolerance = 0.0) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  ASSERT_TRUE(a.isCompressed() && b.isCompressed());
  for (Eigen::Index j = 0; j <= a.outerSize(); ++j)
    ASSERT_EQ(a.outerIndexPtr()[j], b.outerIndexPtr()[j]);
  const double tolerance =
      relative_tolerance *
      Eigen::Map<const VectorXd>(b.valuePtr(), b.nonZeros()).cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k) {
    ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]);
    if (tolerance == 0.0)
      ASSERT_EQ(a.valuePtr()[k], b.valuePtr()[k]) << "entry " << k;
    else
      ASSERT_NEAR(a.valuePtr()[k], b.valuePtr()[k], tolerance) << "entry " << k;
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
    expect_same_matrix(tangent, expected);
    // Again into the same matrix (its storage is reused).
    problem.evaluate(y, nullptr, &tangent);
    EXPECT_TRUE(assembler.reused());
    expect_same_matrix(tangent, expected);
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
  expect_same_matrix(tangent, expected);
  without_pressure.evaluate(y, nullptr, &tangent);
  EXPECT_TRUE(assembler.reused());
  expect_same_matrix(tangent, expected);
}

/// A term whose Hessian pattern changes with its node pairs, as a contact term's does:
/// E = k/2 sum |x_a - x_b|^2 over `pairs`.
class PairCouplingTerm : public EnergyTerm {
 public:
  std::vector<std::array<int, 2>> pairs;
  std::string_view name() const override { return "pair_coupling"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override {
    constexpr double k = 0.3;
    double energy = 0.0;
    for (const auto& [a, b] : pairs) {
      const Vec3 d = x.segment<3>(3 * a) - x.segment<3>(3 * b);
      energy += 0.5 * k * d.squaredNorm();
      if (grad) {
        grad->segment<3>(3 * a) += k * d;
        grad->segment<3>(3 * b) -= k * d;
      }
      if (hess)
        for (int r = 0; r < 3; ++r) {
          hess->emplace_back(3 * a + r, 3 * a + r, k);
          hess->emplace_back(3 * b + r, 3 * b + r, k);
          hess->emplace_back(3 * a + r, 3 * b + r, -k);
          hess->emplace_back(3 * b + r, 3 * a + r, -k);
        }
    }
    return energy;
  }
};

/// Full-index triplets restricted to the free DOFs and summed by Eigen's setFromTriplets.
SparseMatrix free_matrix(const Model& model, const Triplets& all) {
  const std::vector<int>& index = model.free_index();
  Triplets free;
  for (const Triplet& t : all)
    if (index[t.row()] >= 0 && index[t.col()] >= 0)
      free.emplace_back(index[t.row()], index[t.col()], t.value());
  const auto n = static_cast<Eigen::Index>(model.free_dofs().size());
  SparseMatrix matrix(n, n);
  matrix.setFromTriplets(free.begin(), free.end());
  return matrix;
}

/// The tangent over the free DOFs from every contributing term's triplets, summed by Eigen.
SparseMatrix triplet_tangent(const Model& model, double time, const EnergyTerm& extra,
                             const VectorXd& y) {
  const VectorXd x = model.full_state(y, time);
  Triplets all;
  for (const auto& entry : model.terms()) {
    const double weight = model.term_weight(entry, time);
    if (!entry.active || weight == 0.0) continue;
    Triplets own;
    entry.term->evaluate(x, nullptr, &own);
    for (const Triplet& t : own) all.emplace_back(t.row(), t.col(), weight * t.value());
  }
  extra.evaluate(x, nullptr, &all);
  return free_matrix(model, all);
}

TEST_P(TangentAssemblerTest, MixedPathGivesTheTripletTangentAsThePairsChange) {
  const Mesh mesh = disc_mesh(10.0, 10, ElementShape::quad);
  ModelBuild build = build_model(test::inflation_scenario(), mesh);
  const Model& model = *build.model;
  const int nodes = mesh.node_count();
  PairCouplingTerm coupling;
  TangentAssembler assembler;
  const ModelProblem problem(model, 0.7, {&coupling}, &assembler);
  const VectorXd y = perturbed_free_state(model, 4);
  // Pairs across the disc (not neighbours: entries outside the plan's pattern).
  const std::vector<std::array<int, 2>> first{{0, nodes / 2}, {3, nodes - 5}};
  const std::vector<std::array<int, 2>> second{{7, nodes / 3}, {0, nodes / 2}, {11, nodes - 9}};
  struct Call {
    const std::vector<std::array<int, 2>>* pairs;
    bool reused;
  };
  for (const Call& call : {Call{&first, false}, Call{&first, true}, Call{&second, false},
                           Call{&second, true}, Call{&first, false}}) {
    coupling.pairs = *call.pairs;
    SparseMatrix tangent;
    VectorXd residual;
    problem.evaluate(y, &residual, &tangent);
    EXPECT_EQ(assembler.reused(), call.reused);
    const SparseMatrix expected = triplet_tangent(model, 0.7, coupling, y);
    EXPECT_GT(expected.nonZeros(), 0);
    expect_same_matrix(tangent, expected, 1e-13);
  }
  // The plain triplet path after the mixed one builds its own pattern.
  SparseMatrix tangent;
  assembler.begin();
  coupling.evaluate(model.full_state(y, 0.7), nullptr, &assembler.triplets());
  assembler.assemble(model.free_index(), static_cast<int>(y.size()), &tangent);
  EXPECT_FALSE(assembler.reused());
  Triplets own;
  coupling.evaluate(model.full_state(y, 0.7), nullptr, &own);
  expect_same_matrix(tangent, free_matrix(model, own), 1e-13);
}

INSTANTIATE_TEST_SUITE_P(Threads, TangentAssemblerTest, ::testing::Values(1, 2),
                         [](const auto& test_param) {
                           return std::to_string(test_param.param) + "_threads";
                         });

}  // namespace
}  // namespace valveplan::fem
