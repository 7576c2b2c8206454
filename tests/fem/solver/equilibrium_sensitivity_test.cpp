// Sensitivities of converged equilibria (EquilibriumSensitivity) against finite differences
// of re-solved equilibria: dx/dp by one solve with the state's tangent must match
// (x(p + h) - x(p - h)) / 2h of two warm-started re-solves, for the pressure on two sheets
// in contact (under the contact pair filter carried), for the stiffness of a chord that
// holds an inflated disc down, and for the prescribed displacement of that chord's anchor
// (a parameter that moves a constrained DOF); the adjoint of the centre's height gives the
// same derivatives as the forward solves. The residual's derivative of a parameter the
// energy is linear in does not depend on the difference step. The run's last factorization,
// handed over, serves the solves as a factorization of the state's tangent would.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "fem/core/shape_meshes.hpp"
#include "fem/solver/equilibrium_sensitivity.hpp"
#include "fem/solver/simulation.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

// The equilibrium of scenario_at(value) started from `from` with its history.
VectorXd resolved(const ScenarioOfParameter& scenario_at, double value, const Mesh& mesh,
                  const SimulationResult& from) {
  const Scenario scenario = scenario_at(value);
  SimulationStart start{from.positions.back(), scenario.steps.back().end_time, from.history};
  const SimulationResult result = simulate(scenario, mesh, {}, &start);
  EXPECT_TRUE(result.converged) << result.message;
  return result.converged ? result.positions.back() : VectorXd();
}

// dx/dp by the sensitivity against central differences of re-solves at value -/+ h.
void expect_derivative_matches_resolves(const ScenarioOfParameter& scenario_at, double value,
                                        double h, const Mesh& mesh, double tolerance) {
  const SimulationResult base = simulate(scenario_at(value), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  const EquilibriumSensitivity sensitivity(scenario_at(value), mesh, base);
  const VectorXd derivative = sensitivity.state_derivative(scenario_at, value, h);
  const VectorXd minus = resolved(scenario_at, value - h, mesh, base);
  const VectorXd plus = resolved(scenario_at, value + h, mesh, base);
  ASSERT_EQ(minus.size(), derivative.size());
  ASSERT_EQ(plus.size(), derivative.size());
  const VectorXd differences = (plus - minus) / (2.0 * h);
  const double scale = differences.lpNorm<Eigen::Infinity>();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT((derivative - differences).lpNorm<Eigen::Infinity>(), tolerance * scale)
      << "|dx/dp| " << scale;
}

// The gradient of x[dof] on the sensitivity's free DOFs: the unit vector of its free index.
// False when `dof` is not free.
bool unit_free_gradient(const EquilibriumSensitivity& sensitivity, int dof, VectorXd* gradient) {
  const std::vector<int>& free = sensitivity.free_dofs();
  const auto found = std::find(free.begin(), free.end(), dof);
  if (found == free.end()) return false;
  *gradient = VectorXd::Zero(static_cast<int>(free.size()));
  (*gradient)[static_cast<int>(found - free.begin())] = 1.0;
  return true;
}

// d x[dof] / dp by the adjoint of x[dof] (one solve, -lambda . dr/dp) against the forward
// solve of each parameter (at its value, difference step 0.01).
void expect_adjoint_matches_forward(
    const EquilibriumSensitivity& sensitivity, int dof,
    const std::vector<std::pair<const ScenarioOfParameter*, double>>& parameters) {
  VectorXd gradient;
  ASSERT_TRUE(unit_free_gradient(sensitivity, dof, &gradient));
  const VectorXd lambda = sensitivity.adjoint(gradient);
  for (const auto& [parameter, value] : parameters) {
    const double forward = sensitivity.state_derivative(*parameter, value, 0.01)[dof];
    const double by_adjoint = -lambda.dot(sensitivity.residual_derivative(*parameter, value, 0.01));
    EXPECT_NEAR(by_adjoint, forward, 1e-8 * std::abs(forward));
    EXPECT_GT(std::abs(forward), 1e-6);
  }
}

TEST(EquilibriumSensitivity, PressureOnSheetsInContactMatchesResolves) {
  const Mesh mesh = test::parallel_sheets_mesh(2.0, 0.125, 0.45, ElementShape::quad);
  const ScenarioOfParameter pressed = [](double kpa) {
    return test::parallel_sheets_scenario(kpa);
  };
  expect_derivative_matches_resolves(pressed, 13.332, 0.01, mesh, 1e-5);

  // The adjoint of a corner of the top sheet. Its tangent is nearly symmetric (the edges'
  // in-plane DOFs are fixed), so this checks the formula; the transpose matters on the
  // valve, whose leaflets have free edges (ValveClosureSlow: 9 % off with K for K^T).
  const SimulationResult base = simulate(pressed(13.332), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  const EquilibriumSensitivity sensitivity(pressed(13.332), mesh, base);
  const int corner = mesh.node_sets.at("top_nodes").front();
  expect_adjoint_matches_forward(sensitivity, 3 * corner + 2, {{&pressed, 13.332}});
}

// The inflation disc with a chord from its centre to an anchor 5 mm below it.
Mesh tethered_disc() {
  Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const int centre = mesh.node_sets.at("center").front();
  mesh.nodes.push_back(mesh.nodes[centre] - Vec3(0.0, 0.0, 5.0));
  mesh.node_sets["anchor"] = {mesh.node_count() - 1};
  mesh.springs.push_back({centre, mesh.node_count() - 1});
  mesh.spring_sets["chord"] = {0};
  return mesh;
}

Scenario tethered_scenario(double stiffness, double anchor_drop) {
  Scenario scenario = test::inflation_scenario();
  BoundarySpec anchor;
  anchor.node_set = "anchor";
  anchor.displacement = {0.0, 0.0, -anchor_drop};
  scenario.boundaries.push_back(anchor);
  SpringSpec chord;
  chord.spring_set = "chord";
  chord.stiffness = stiffness;
  scenario.springs.push_back(chord);
  return scenario;
}

TEST(EquilibriumSensitivity, ChordStiffnessAndAnchorMatchResolves) {
  const Mesh mesh = tethered_disc();
  const ScenarioOfParameter stiffness = [](double k) { return tethered_scenario(k, 0.5); };
  expect_derivative_matches_resolves(stiffness, 1.0, 1e-3, mesh, 1e-5);
  const ScenarioOfParameter drop = [](double d) { return tethered_scenario(1.0, d); };
  expect_derivative_matches_resolves(drop, 0.5, 0.01, mesh, 1e-5);

  // The anchor's own derivative is that of its prescribed place: -1 in z.
  const SimulationResult base = simulate(drop(0.5), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  const EquilibriumSensitivity sensitivity(drop(0.5), mesh, base);
  const VectorXd derivative = sensitivity.state_derivative(drop, 0.5, 0.01);
  const int anchor = mesh.node_sets.at("anchor").front();
  EXPECT_NEAR(derivative[3 * anchor + 2], -1.0, 1e-12);
  EXPECT_EQ(derivative[3 * anchor], 0.0);
  const int centre = mesh.node_sets.at("center").front();
  EXPECT_LT(derivative[3 * centre + 2], 0.0);  // a lower anchor pulls the dome down

  // The adjoint of the centre's height gives its derivative in each parameter from one
  // solve, as the forward solve gives it per parameter.
  expect_adjoint_matches_forward(sensitivity, 3 * centre + 2, {{&stiffness, 1.0}, {&drop, 0.5}});

  // Linear in the stiffness: the residual's derivative is the same for any step.
  const VectorXd small = sensitivity.residual_derivative(stiffness, 1.0, 1e-3);
  const VectorXd large = sensitivity.residual_derivative(stiffness, 1.0, 0.5);
  EXPECT_LT((small - large).lpNorm<Eigen::Infinity>(), 1e-8 * large.lpNorm<Eigen::Infinity>());
  EXPECT_GT(large.lpNorm<Eigen::Infinity>(), 0.0);
}

// The inflation disc on a compliant rim (each rim node on springs to its reference place,
// as a compliant annulus): the rim moves, so the follower pressure's tangent is clearly
// not symmetric there, and the adjoint needs K^T.
Scenario compliant_disc_scenario(double kpa) {
  Scenario scenario = test::inflation_scenario();
  scenario.boundaries.clear();
  scenario.anchors.push_back({"rim", 0.3});
  scenario.pressure->value_kpa = kpa;
  return scenario;
}

TEST(EquilibriumSensitivity, TheAdjointOfANonSymmetricTangentUsesItsTranspose) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const ScenarioOfParameter pressure = [](double kpa) { return compliant_disc_scenario(kpa); };
  expect_derivative_matches_resolves(pressure, 13.332, 0.01, mesh, 1e-5);

  const SimulationResult base = simulate(pressure(13.332), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  const EquilibriumSensitivity sensitivity(pressure(13.332), mesh, base);
  const SparseMatrix& k = sensitivity.tangent();
  const SparseMatrix asymmetry = k - SparseMatrix(k.transpose());
  const double k_norm = k.norm();
  ASSERT_GT(asymmetry.norm(), 1e-3 * k_norm) << "the tangent is symmetric: no test of K^T";

  // A rim node's radial place: the adjoint against the forward solve.
  const int rim = mesh.node_sets.at("rim").front();
  expect_adjoint_matches_forward(sensitivity, 3 * rim, {{&pressure, 13.332}});

  // The same with K for K^T is measurably off, so the check above could fail.
  VectorXd gradient;
  ASSERT_TRUE(unit_free_gradient(sensitivity, 3 * rim, &gradient));
  VectorXd untransposed;
  ASSERT_TRUE(sensitivity.linear_solver()
                  .solve_with_held_factor(k, gradient, &untransposed, 1e-12, 400)
                  .ok);
  const VectorXd dr = sensitivity.residual_derivative(pressure, 13.332, 0.01);
  const double forward = sensitivity.state_derivative(pressure, 13.332, 0.01)[3 * rim];
  EXPECT_GT(std::abs(-untransposed.dot(dr) - forward), 1e-4 * std::abs(forward));
}

TEST(EquilibriumSensitivity, RefusesAStateThatDoesNotBalanceTheScenario) {
  const Mesh mesh = tethered_disc();
  const SimulationResult base = simulate(tethered_scenario(1.0, 0.5), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  // The state of a 0.5 mm drop is no equilibrium with the anchor 1 mm down.
  EXPECT_EQ(test::config_error_key(
                [&] { EquilibriumSensitivity(tethered_scenario(1.0, 1.0), mesh, base); }),
            "result");
  // Nor is it of another mesh.
  const Mesh other = disc_mesh(10.0, 4, ElementShape::quad);
  EXPECT_EQ(test::config_error_key(
                [&] { EquilibriumSensitivity(test::inflation_scenario(), other, base); }),
            "result");
}

TEST(EquilibriumSensitivity, RefusesAParameterValueTheStateWasNotSolvedAt) {
  const Mesh mesh = tethered_disc();
  const ScenarioOfParameter drop = [](double d) { return tethered_scenario(1.0, d); };
  const SimulationResult base = simulate(drop(0.5), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  const EquilibriumSensitivity sensitivity(drop(0.5), mesh, base);
  // Solved with the anchor 0.5 mm down: 0.6 is not its value, 0.5 with a large step is.
  EXPECT_EQ(test::config_error_key([&] { sensitivity.state_derivative(drop, 0.6, 0.01); }),
            "parameter");
  EXPECT_EQ(test::config_error_key([&] { sensitivity.residual_derivative(drop, 0.52, 0.01); }),
            "parameter");
  EXPECT_NO_THROW(sensitivity.state_derivative(drop, 0.5, 0.2));
}

TEST(EquilibriumSensitivity, RefusesARunThatDidNotConverge) {
  const Mesh mesh = tethered_disc();
  SimulationResult failed;
  failed.message = "increment below the minimum";
  EXPECT_EQ(test::config_error_key(
                [&] { EquilibriumSensitivity(tethered_scenario(1.0, 0.5), mesh, failed); }),
            "result");
}

// The run's own last factorization (simulate's linear_solver handed to the sensitivity)
// serves its solves without a factorization here, and gives the derivatives and adjoints a
// factorization of the state's tangent gives.
void expect_run_factorization_serves(const ScenarioOfParameter& scenario_at, double value, double h,
                                     const Mesh& mesh, int dof) {
  LinearSolver run_solver;
  const SimulationResult base = simulate(scenario_at(value), mesh, {}, nullptr, &run_solver);
  ASSERT_TRUE(base.converged) << base.message;
  ASSERT_TRUE(run_solver.has_factorization());
  const EquilibriumSensitivity handed(scenario_at(value), mesh, base, &run_solver);
  const EquilibriumSensitivity own(scenario_at(value), mesh, base);
  const VectorXd by_run = handed.state_derivative(scenario_at, value, h);
  EXPECT_FALSE(handed.factorized()) << "the run's factorization did not serve";
  EXPECT_TRUE(own.factorized());
  const VectorXd by_own = own.state_derivative(scenario_at, value, h);
  const double scale = by_own.lpNorm<Eigen::Infinity>();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT((by_run - by_own).lpNorm<Eigen::Infinity>(), 1e-8 * scale);
  VectorXd gradient;
  ASSERT_TRUE(unit_free_gradient(own, dof, &gradient));
  const VectorXd lambda_own = own.adjoint(gradient);
  EXPECT_LT((handed.adjoint(gradient) - lambda_own).lpNorm<Eigen::Infinity>(),
            1e-8 * lambda_own.lpNorm<Eigen::Infinity>());
  // Asked for the tangent's factorization, it factorizes after all.
  EXPECT_TRUE(handed.linear_solver().has_factorization());
  EXPECT_TRUE(handed.factorized());
}

TEST(EquilibriumSensitivity, TheRunsLastFactorizationServesItsSolves) {
  // A non-symmetric tangent (follower pressure on a moving rim) and a symmetric one with a
  // prescribed displacement.
  const Mesh disc = disc_mesh(10.0, 4, ElementShape::quad);
  const ScenarioOfParameter pressure = [](double kpa) { return compliant_disc_scenario(kpa); };
  expect_run_factorization_serves(pressure, 13.332, 0.01, disc,
                                  3 * disc.node_sets.at("rim").front());
  const Mesh tethered = tethered_disc();
  const ScenarioOfParameter drop = [](double d) { return tethered_scenario(1.0, d); };
  expect_run_factorization_serves(drop, 0.5, 0.01, tethered,
                                  3 * tethered.node_sets.at("center").front() + 2);
}

TEST(EquilibriumSensitivity, AFactorOfAnotherSizeIsNotUsed) {
  const Mesh mesh = tethered_disc();
  const SimulationResult base = simulate(tethered_scenario(1.0, 0.5), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  LinearSolver other;
  const SimulationResult coarse = simulate(
      test::inflation_scenario(), disc_mesh(10.0, 3, ElementShape::quad), {}, nullptr, &other);
  ASSERT_TRUE(coarse.converged) << coarse.message;
  ASSERT_TRUE(other.has_factorization());
  const EquilibriumSensitivity sensitivity(tethered_scenario(1.0, 0.5), mesh, base, &other);
  EXPECT_TRUE(sensitivity.factorized());
}

TEST(EquilibriumSensitivity, AFactorThatDoesNotServeIsReplacedByTheTangentsOwn) {
  // A factor of the right size but of a diagonal matrix spread over twelve decades: as a
  // preconditioner it scrambles the tangent, and GMRES does not converge with it.
  const Mesh mesh = tethered_disc();
  const ScenarioOfParameter drop = [](double d) { return tethered_scenario(1.0, d); };
  const SimulationResult base = simulate(drop(0.5), mesh);
  ASSERT_TRUE(base.converged) << base.message;
  const EquilibriumSensitivity own(drop(0.5), mesh, base);
  const int n = static_cast<int>(own.free_dofs().size());
  SparseMatrix scrambled(n, n);
  for (int i = 0; i < n; ++i) scrambled.insert(i, i) = std::pow(10.0, (i * 7919 % 13) - 6.0);
  LinearSolver wrong;
  ASSERT_TRUE(wrong.factorize(scrambled, true).ok);
  VectorXd probe;
  ASSERT_FALSE(wrong
                   .solve_with_held_factor(own.tangent(), VectorXd::Ones(n), &probe, 1e-10,
                                           EquilibriumSensitivity::run_solver_iterations)
                   .ok)
      << "the scrambled factor serves: no test of the fallback";
  const EquilibriumSensitivity handed(drop(0.5), mesh, base, &wrong);
  EXPECT_FALSE(handed.factorized());
  const VectorXd derivative = handed.state_derivative(drop, 0.5, 0.01);
  EXPECT_TRUE(handed.factorized());
  const VectorXd expected = own.state_derivative(drop, 0.5, 0.01);
  EXPECT_LT((derivative - expected).lpNorm<Eigen::Infinity>(),
            1e-8 * expected.lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace valveplan::fem
