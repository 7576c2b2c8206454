// Newton's method with backtracking line search (see the header).
#include "fem/solver/newton_solver.hpp"

#include <cmath>
#include <limits>

namespace valveplan::fem {

const char* to_string(NewtonStatus status) {
  switch (status) {
    case NewtonStatus::converged:
      return "converged";
    case NewtonStatus::max_iterations:
      return "max_iterations";
    case NewtonStatus::line_search_failed:
      return "line_search_failed";
    case NewtonStatus::linear_solve_failed:
      return "linear_solve_failed";
    case NewtonStatus::inadmissible_start:
      return "inadmissible_start";
    case NewtonStatus::start_far_from_balance:
      return "start_far_from_balance";
  }
  return "unknown";
}

NewtonReport solve_newton(const Problem& problem, VectorXd* y, LinearSolver* linear_solver,
                          const NewtonOptions& options) {
  NewtonReport report;
  VectorXd residual(problem.size());
  // The trial tangent is swapped with the accepted one, so both keep their storage (the
  // assembler then refills it in place).
  SparseMatrix tangent, trial_tangent;
  double merit = problem.evaluate(*y, &residual, &tangent);
  if (!std::isfinite(merit) || !residual.allFinite()) {
    report.status = NewtonStatus::inadmissible_start;
    report.message = "the starting state is inadmissible";
    return report;
  }
  double residual_norm = residual.norm();
  report.residual_history.push_back(residual_norm);
  for (int iteration = 0;; ++iteration) {
    report.residual = residual_norm;
    // A norm that overflows (entries beyond ~1e154) is no convergence, whatever the
    // tolerance (an infinite one: forces that overflow at the start, ModelProblem).
    if (residual_norm <= options.residual_tolerance && std::isfinite(residual_norm)) {
      report.status = NewtonStatus::converged;
      report.iterations = iteration;
      return report;
    }
    if (iteration >= options.max_iterations) {
      report.status = NewtonStatus::max_iterations;
      report.iterations = iteration;
      report.message = "no convergence in " + std::to_string(iteration) + " iterations";
      return report;
    }
    const LinearSolveReport factor =
        linear_solver->factorize(tangent, problem.is_symmetric(), options.allow_shift);
    VectorXd direction;
    LinearSolveReport solve = factor;
    if (factor.ok) solve = linear_solver->solve(-residual, &direction);
    if (!factor.ok || !solve.ok || !direction.allFinite()) {
      report.status = NewtonStatus::linear_solve_failed;
      report.iterations = iteration;
      report.message = factor.ok ? solve.message : factor.message;
      return report;
    }
    if (factor.shift > 0.0) ++report.shifted_iterations;

    double alpha = 1.0;
    const double limit = problem.max_step(*y, *y + direction);
    if (limit < 1.0) alpha = options.step_safety * limit;
    const double slope = residual.dot(direction);
    VectorXd trial_residual(problem.size());
    bool accepted = false;
    for (int backtrack = 0; backtrack <= options.max_backtracks; ++backtrack, alpha *= 0.5) {
      const VectorXd trial = *y + alpha * direction;
      // The first trial (usually accepted) also assembles the tangent; later ones do not.
      const bool with_tangent = backtrack == 0;
      const double trial_merit =
          problem.evaluate(trial, &trial_residual, with_tangent ? &trial_tangent : nullptr);
      if (!std::isfinite(trial_merit) || !trial_residual.allFinite()) continue;
      const double change = trial_merit - merit;
      const double roundoff = 1e-12 * (std::abs(merit) + std::abs(trial_merit)) + 1e-300;
      const double trial_norm = trial_residual.norm();
      const bool armijo = slope < 0.0 && change <= options.armijo * alpha * slope;
      const bool flat_merit_but_better = std::abs(change) <= roundoff && trial_norm < residual_norm;
      // A non-symmetric problem's merit is a surrogate: a decreasing residual suffices.
      const bool residual_decrease =
          !problem.is_symmetric() && trial_norm <= (1.0 - 1e-4 * alpha) * residual_norm;
      if (armijo || flat_merit_but_better || residual_decrease) {
        *y = trial;
        merit = trial_merit;
        residual.swap(trial_residual);
        if (with_tangent)
          tangent.swap(trial_tangent);
        else
          problem.evaluate(*y, nullptr, &tangent);
        residual_norm = trial_norm;
        report.step_lengths.push_back(alpha);
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      report.status = NewtonStatus::line_search_failed;
      report.iterations = iteration + 1;
      report.message = "line search found no acceptable step";
      return report;
    }
    report.residual_history.push_back(residual_norm);
  }
}

}  // namespace valveplan::fem
