// Verification: two parallel sheets pressed together by pressure settle at the separation
// the contact force law predicts (2 pi d C1 (R_out - d)^3 / 3 = p) within 2 %, and never
// pass through each other although the whole load is applied in one increment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/solver/model_builder.hpp"
#include "fem/solver/model_problem.hpp"
#include "fem/terms/contact_potential.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

// Separation d in [R_in, R_out) with 2 pi d C1 (R_out - d)^3 / 3 = p, by bisection
// (the traction decreases with d on [R_out / 4, R_out)).
double predicted_separation(const ContactPotential& potential, double pressure, double r_in,
                            double r_out) {
  double lo = std::max(r_in, 0.25 * r_out), hi = r_out;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (potential.parallel_sheet_traction(mid) > pressure ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void settle_from(double gap, ElementShape shape);

class ParallelSheets : public ::testing::TestWithParam<ElementShape> {};

TEST_P(ParallelSheets, SettleAtThePredictedSeparationWithoutPassingThrough) {
  // Starting gaps near R_out, where the contact stiffness is tiny, so the first Newton
  // step of the full load would carry the top sheet far through the bottom one.
  for (const double gap : {0.45, 0.49}) {
    SCOPED_TRACE("initial gap " + std::to_string(gap));
    settle_from(gap, GetParam());
  }
}

void settle_from(double gap, ElementShape shape) {
  const double pressure_kpa = 13.332;
  const Mesh mesh = test::parallel_sheets_mesh(2.0, 0.125, gap, shape);
  const Scenario scenario = test::parallel_sheets_scenario(pressure_kpa);
  ModelBuild build = build_model(scenario, mesh);
  SolverWorkspace workspace;
  double time = 0.0;
  VectorXd y = build.model->free_part(build.model->reference());
  {
    // The unlimited first Newton step of the full load would tunnel: the top sheet would
    // end below the bottom one. The contact term's step limit must cut it.
    const ModelProblem problem(*build.model, 1.0);
    VectorXd residual;
    SparseMatrix tangent;
    problem.evaluate(y, &residual, &tangent);
    LinearSolver solver;
    ASSERT_TRUE(solver.factorize(tangent, problem.is_symmetric()).ok);
    VectorXd direction;
    ASSERT_TRUE(solver.solve(-residual, &direction).ok);
    const VectorXd x_full = build.model->full_state(y + direction, 1.0);
    double lowest = 1e30;
    for (int node : mesh.node_sets.at("top_nodes")) lowest = std::min(lowest, x_full[3 * node + 2]);
    EXPECT_LT(lowest, 0.0) << "the test needs a first step that would pass through";
    EXPECT_LT(problem.max_step(y, y + direction), 1.0);
  }
  int iterations = 0;
  for (const auto& step : build.steps) {
    const StepOutcome outcome = run_step(*build.model, step, build.stepping, &workspace, &time, &y);
    ASSERT_TRUE(outcome.converged) << outcome.message;
    iterations += outcome.newton_iterations;
    // The quadratic rate near the solution.
    const auto& h = outcome.increments.back().newton.residual_history;
    ASSERT_GE(h.size(), 3u);
    const double tail = h[h.size() - 1] / h[h.size() - 2];
    EXPECT_LT(tail, 1e-2);
  }
  const VectorXd x = build.model->full_state(y, time);
  const ContactParameters parameters;  // DESIGN §2 values, as in the scenario
  const ContactPotential potential(parameters);
  const double expected =
      predicted_separation(potential, pressure_kpa * 1e-3, parameters.r_in, parameters.r_out);
  double min_z = 1e30, max_z = -1e30;
  for (int node : mesh.node_sets.at("top_nodes")) {
    min_z = std::min(min_z, x[3 * node + 2]);
    max_z = std::max(max_z, x[3 * node + 2]);
  }
  std::printf(
      "parallel sheets from gap %.2f: predicted d = %.5f mm, top sheet z in [%.5f, %.5f], "
      "%d Newton\n",
      gap, expected, min_z, max_z, iterations);
  EXPECT_GT(min_z, 0.0);  // never passed through the bottom sheet
  EXPECT_NEAR(min_z, expected, 0.02 * expected);
  EXPECT_NEAR(max_z, expected, 0.02 * expected);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ParallelSheets,
                         ::testing::Values(ElementShape::quad, ElementShape::triangle),
                         [](const auto& test_param) {
                           return test_param.param == ElementShape::quad ? "quad" : "triangle";
                         });

}  // namespace
}  // namespace valveplan::fem
