// Sensitivities of a converged equilibrium (see the header).
#include "fem/solver/equilibrium_sensitivity.hpp"

#include <Eigen/UmfPackSupport>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fem/core/check.hpp"
#include "fem/solver/model_builder.hpp"
#include "fem/solver/model_problem.hpp"

namespace valveplan::fem {
namespace {

// GMRES on the tangent, preconditioned by its own factorization: a few iterations where
// the symmetric part needed a shift or the tangent is not symmetric (follower pressure),
// one where it factored as it is.
constexpr double solve_tolerance = 1e-10;
constexpr int solve_iterations = 400;

// The state must balance the scenario's forces to this fraction of them (a run converges
// to 1e-8 of them, SteppingOptions::relative_tolerance): a state of another scenario, or
// of another history, would give derivatives of nothing.
constexpr double equilibrium_tolerance = 1e-6;

// The model of `scenario` under the term activation of its last step (that of a run's last
// state).
ModelBuild last_step_model(const Scenario& scenario, const Mesh& mesh) {
  ModelBuild build = build_model(scenario, mesh);
  for (const StepDefinition& step : build.steps)
    for (const auto& [group, active] : step.group_activation)
      build.model->set_group_active(group, active);
  return build;
}

// The terms' state at `state`, under `history` (the filter it was solved under) when given.
void place_terms(Model* model, const VectorXd& state, const std::vector<TermHistory>& history) {
  model->update_state(state);
  if (!history.empty()) model->restore_history(history);
}

}  // namespace

struct EquilibriumSensitivity::Evaluation {
  VectorXd residual;  ///< on the free DOFs [N]
  VectorXd state;     ///< full DOF vector: the free DOFs' values, the constraints' places
};

EquilibriumSensitivity::Evaluation EquilibriumSensitivity::evaluate_at(
    const Scenario& scenario) const {
  const ModelBuild build = last_step_model(scenario, mesh_);
  Model& model = *build.model;
  if (model.free_dofs() != free_dofs_)
    throw ConfigError("parameter", "the scenario at another value constrains other DOFs");
  Evaluation evaluation;
  evaluation.state = model.full_state(free_state_, time_);
  place_terms(&model, evaluation.state, history_);
  const ModelProblem problem(model, time_);
  const double energy = problem.evaluate(free_state_, &evaluation.residual, nullptr);
  if (!std::isfinite(energy) || !evaluation.residual.allFinite())
    throw ConfigError("parameter",
                      "the state is inadmissible in the scenario at another value of the "
                      "parameter (infinite energy): take a smaller step");
  return evaluation;
}

EquilibriumSensitivity::EquilibriumSensitivity(const Scenario& scenario, const Mesh& mesh,
                                               const SimulationResult& result,
                                               const LinearSolver* run_solver)
    : mesh_(mesh) {
  if (!result.converged || result.positions.empty() || result.steps.empty())
    throw ConfigError("result", "sensitivities need a converged run (" + result.message + ")");
  time_ = result.steps.back().end_time;
  history_ = result.history;
  state_ = result.positions.back();
  const ModelBuild build = last_step_model(scenario, mesh_);
  Model& model = *build.model;
  if (state_.size() != model.dof_count())
    throw ConfigError("result", "the result is of another mesh (" + std::to_string(state_.size()) +
                                    " DOFs against the model's " +
                                    std::to_string(model.dof_count()) + ")");
  free_dofs_ = model.free_dofs();
  free_state_ = model.free_part(state_);
  place_terms(&model, state_, history_);
  const ModelProblem problem(model, time_);
  VectorXd residual;
  const double energy = problem.evaluate(free_state_, &residual, &tangent_);
  const double forces = problem.force_scale(free_state_);
  force_scale_ = forces;
  if (!std::isfinite(energy) || !(residual.norm() <= equilibrium_tolerance * forces))
    throw ConfigError("result",
                      "the result's last state is not an equilibrium of the scenario "
                      "(|r| = " +
                          std::to_string(residual.norm()) + " N against forces of " +
                          std::to_string(forces) + " N): the result of another scenario?");
  symmetric_ = problem.is_symmetric();
  // A factor the held solve can use: a Cholesky factor of the free DOFs' size.
  if (run_solver && run_solver->has_held_factor(tangent_.rows()))
    run_solver_ = run_solver;
  else
    factorize();
}

void EquilibriumSensitivity::factorize() const {
  if (factorized_) return;
  factorization_ = linear_solver_.factorize(tangent_, symmetric_);
  if (!factorization_.ok)
    throw std::runtime_error("the tangent at the equilibrium cannot be factorized: " +
                             factorization_.message);
  factorized_ = true;
}

const LinearSolver& EquilibriumSensitivity::linear_solver() const {
  factorize();
  return linear_solver_;
}

const LinearSolveReport& EquilibriumSensitivity::factorization() const {
  factorize();
  return factorization_;
}

EquilibriumSensitivity::~EquilibriumSensitivity() = default;

EquilibriumSensitivity::Evaluation EquilibriumSensitivity::difference(
    const ScenarioOfParameter& scenario_at, double value, double step) const {
  VP_CHECK(step > 0.0, "the parameter's step must be positive");
  const Evaluation minus = evaluate_at(scenario_at(value - step));
  const Evaluation plus = evaluate_at(scenario_at(value + step));
  // The mean of the two residuals is the residual at `value` to O(step^2): zero if the state
  // balances scenario_at(value). A value the state was not solved for (another stiffness
  // than the run's) would give the derivative at another point of nothing; the mean is then
  // the first-order change over the mismatch, which beyond a tenth of the step stands out
  // against the residuals' own difference.
  const double mean = (0.5 * (minus.residual + plus.residual)).norm();
  const double change = (plus.residual - minus.residual).norm();
  if (!(mean <= equilibrium_tolerance * force_scale_ + 0.1 * change))
    throw ConfigError("parameter",
                      "the state is not an equilibrium of the scenario at the value given "
                      "(|r| = " +
                          std::to_string(mean) + " N there against forces of " +
                          std::to_string(force_scale_) +
                          " N): the value the run was solved at, or a smaller step?");
  return {(plus.residual - minus.residual) / (2.0 * step),
          (plus.state - minus.state) / (2.0 * step)};
}

VectorXd EquilibriumSensitivity::residual_derivative(const ScenarioOfParameter& scenario_at,
                                                     double value, double step) const {
  return difference(scenario_at, value, step).residual;
}

VectorXd EquilibriumSensitivity::state_derivative(const ScenarioOfParameter& scenario_at,
                                                  double value, double step) const {
  const Evaluation derivatives = difference(scenario_at, value, step);
  const VectorXd rhs = -derivatives.residual;
  // The constrained DOFs' own derivative (zero unless the parameter moves them).
  VectorXd derivative = derivatives.state;
  const VectorXd free_derivative = solve_with(tangent_, rhs, false);
  for (std::size_t i = 0; i < free_dofs_.size(); ++i)
    derivative[free_dofs_[i]] = free_derivative[static_cast<int>(i)];
  return derivative;
}

VectorXd EquilibriumSensitivity::adjoint(const VectorXd& free_gradient) const {
  VP_CHECK(free_gradient.size() == tangent_.rows(), "the gradient is not of the free DOFs");
  if (symmetric_) return solve_with(tangent_, free_gradient, false);
  const SparseMatrix transposed = tangent_.transpose();
  return solve_with(transposed, free_gradient, true);
}

VectorXd EquilibriumSensitivity::solve_with(const SparseMatrix& matrix, const VectorXd& rhs,
                                            bool transposed) const {
  VectorXd solution = VectorXd::Zero(rhs.size());
  if (rhs.squaredNorm() == 0.0) return solution;
  if (!factorized_) {
    // The run's last factor: of the symmetric part of a nearby (damped, maybe shifted)
    // tangent, which preconditions the tangent and its transpose alike, and on the
    // prolapse's closed state as well as the tangent's own (73 GMRES iterations each, at
    // the same shift).
    const LinearSolveReport report = run_solver_->solve_with_held_factor(
        matrix, rhs, &solution, solve_tolerance, run_solver_iterations);
    if (report.ok) return solution;
    factorize();
    solution.setZero();
  }
  if (factorization_.used_lu) {
    // No Cholesky factor to precondition with (the tangent was too indefinite to shift):
    // the LU factorization solves K exactly, and K^T by its own LU.
    if (!transposed || symmetric_) {
      const LinearSolveReport report = linear_solver_.solve(rhs, &solution);
      if (!report.ok)
        throw std::runtime_error("the LU solve with the equilibrium's tangent failed: " +
                                 report.message);
      return solution;
    }
    const Eigen::UmfPackLU<SparseMatrix> lu(matrix);
    if (lu.info() == Eigen::Success) solution = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !solution.allFinite())
      throw std::runtime_error("the LU solve with the equilibrium's transposed tangent failed");
    return solution;
  }
  // The factor is of the symmetric part, which the transpose shares.
  LinearSolveReport report = linear_solver_.solve_with_held_factor(
      matrix, rhs, &solution, solve_tolerance, solve_iterations);
  // A non-symmetric tangent's own solve: GMRES, then UMFPACK LU when that stagnates (a
  // symmetric one's would be of the shifted matrix; the held solve has no transpose).
  if (!report.ok && !symmetric_ && !transposed) report = linear_solver_.solve(rhs, &solution);
  if (!report.ok)
    throw std::runtime_error("the solve with the equilibrium's tangent failed: " + report.message);
  return solution;
}

}  // namespace valveplan::fem
