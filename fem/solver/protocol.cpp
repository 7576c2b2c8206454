// Adaptive pseudo-time stepping of one protocol step (see the header).
#include "fem/solver/protocol.hpp"

#include <algorithm>
#include <cmath>

#include "fem/solver/model_problem.hpp"
#include "fem/terms/inertia_term.hpp"

namespace valveplan::fem {
namespace {

// Newton on the static problem at time t from *y, with the tolerance relative to the
// forces in balance at the start.
NewtonReport solve_static(const ModelProblem& problem, const SteppingOptions& options,
                          LinearSolver* linear_solver, VectorXd* y, int max_iterations = 0) {
  NewtonOptions newton = options.newton;
  if (max_iterations > 0) newton.max_iterations = std::min(newton.max_iterations, max_iterations);
  const double scale = problem.force_scale(*y);
  newton.residual_tolerance =
      std::max(options.absolute_tolerance, options.relative_tolerance * scale);
  return solve_newton(problem, y, linear_solver, newton);
}

// One increment to time t from the converged *y; on success *y is the new equilibrium.
NewtonReport solve_increment(const Model& model, double t, const SteppingOptions& options,
                             SolverWorkspace* workspace, VectorXd* y, int* iterations,
                             int* rounds) {
  LinearSolver* linear_solver = &workspace->linear_solver;
  const ModelProblem static_problem(model, t, {}, &workspace->assembler, options.timings);
  VectorXd trial = *y;
  if (options.dof_masses.size() == model.dof_count()) {
    // Proximal (mass-damped) solves, re-anchored at each result, until the static solve
    // from the current iterate converges. The damping adapts: a round that fails is
    // retried from its anchor with 4x the damping (shorter move), a round that converges
    // easily halves it (longer moves), within [1/64, 4^6] of the given damping.
    InertiaTerm inertia(options.dof_masses, options.inertia_time_step, model.full_state(trial, t));
    double factor = 1.0;
    constexpr double min_factor = 1.0 / 64.0, max_factor = 4096.0;
    NewtonReport last;
    for (int round = 0; round < options.max_inertia_rounds; ++round) {
      *rounds = round + 1;
      const VectorXd anchor = trial;
      inertia.set_anchor(model.full_state(trial, t));
      inertia.set_time_step(options.inertia_time_step / std::sqrt(factor));
      const ModelProblem damped(model, t, {&inertia}, &workspace->damped_assembler,
                                options.timings);
      NewtonOptions newton = options.newton;
      newton.residual_tolerance = std::max(options.absolute_tolerance,
                                           options.relative_tolerance * damped.force_scale(trial));
      last = solve_newton(damped, &trial, linear_solver, newton);
      *iterations += last.iterations;
      if (!last.converged()) {
        trial = anchor;
        if (factor >= max_factor) return last;
        factor = std::min(max_factor, 4.0 * factor);
        continue;
      }
      if (last.iterations <= options.easy_iterations) factor = std::max(min_factor, 0.5 * factor);
      // Until the last round, a short static attempt: far from equilibrium another
      // proximal round is cheaper than a long Newton run on the undamped problem.
      const bool last_round = round + 1 == options.max_inertia_rounds;
      VectorXd candidate = trial;
      NewtonReport finish =
          solve_static(static_problem, options, linear_solver, &candidate,
                       last_round ? 0 : options.inertia_finish_iterations);
      *iterations += finish.iterations;
      if (finish.converged()) {
        *y = candidate;
        return finish;
      }
    }
    last.status = NewtonStatus::max_iterations;
    last.message = "pseudo-inertia rounds exhausted before static equilibrium";
    return last;
  }
  NewtonReport report = solve_static(static_problem, options, linear_solver, &trial);
  *iterations += report.iterations;
  if (report.converged()) *y = trial;
  return report;
}

}  // namespace

StepOutcome run_step(Model& model, const StepDefinition& step, const SteppingOptions& options,
                     SolverWorkspace* workspace, double* time, VectorXd* y,
                     const IncrementCallback& on_increment) {
  StepOutcome outcome;
  outcome.name = step.name;
  for (const auto& [group, active] : step.group_activation) model.set_group_active(group, active);

  const double span = step.end_time - *time;
  double increment = std::min(step.initial_increment, std::max(span, 0.0));
  const double epsilon = 1e-12 * std::max(1.0, std::abs(step.end_time));
  if (span <= epsilon) {
    // Zero-length step (e.g. a change of active terms only): re-equilibrate at *time.
    increment = 0.0;
  }
  bool first = true;
  while (first || *time < step.end_time - epsilon) {
    first = false;
    const double target = increment > 0.0 ? std::min(*time + increment, step.end_time) : *time;
    VectorXd trial = *y;
    int iterations = 0;
    IncrementRecord record;
    record.time = target;
    record.increment = target - *time;
    record.newton =
        solve_increment(model, target, options, workspace, &trial, &iterations, &record.rounds);
    record.iterations = iterations;
    outcome.newton_iterations += iterations;
    record.accepted = record.newton.converged();
    outcome.increments.push_back(record);
    if (options.on_attempt) options.on_attempt(record);
    if (record.accepted) {
      *time = target;
      *y = trial;
      outcome.residual = record.newton.residual;
      ++outcome.accepted_increments;
      model.update_state(model.full_state(*y, *time));
      if (on_increment) on_increment(*time);
      if (record.newton.iterations <= options.easy_iterations)
        increment = std::min(step.max_increment, increment * options.growth);
      continue;
    }
    ++outcome.failed_increments;
    increment *= options.cutback;
    if (increment < step.min_increment) {
      outcome.message = "increment below the minimum at t = " + std::to_string(*time) +
                        " (last Newton: " + to_string(record.newton.status) + ": " +
                        record.newton.message + ")";
      outcome.end_time = *time;
      return outcome;
    }
  }
  outcome.converged = true;
  outcome.end_time = *time;
  return outcome;
}

}  // namespace valveplan::fem
