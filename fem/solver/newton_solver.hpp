// Newton's method with a backtracking line search on a Problem (STYLE.md: the solver
// knows only a Problem and a LinearSolver; returns a report, never aborts, never prints).
//
// Each iteration: factor the tangent K (CHOLMOD; a diagonal shift where K is indefinite),
// solve K d = -r, cap the step at the problem's max_step (contact tunnelling), then halve
// it until the merit satisfies Armijo's condition m(y + a d) <= m(y) + c a r.d, or - when
// the merit change is below its round-off - the residual norm decreases.
// Converged when ||r||_2 <= residual_tolerance.
#pragma once

#include <string>
#include <vector>

#include "fem/solver/linear_solver.hpp"
#include "fem/solver/problem.hpp"

namespace valveplan::fem {

enum class NewtonStatus {
  converged,
  max_iterations,
  line_search_failed,
  linear_solve_failed,
  inadmissible_start,  ///< the start has infinite energy or a non-finite residual
  /// not solved: the start's residual is out of all proportion to the forces it should
  /// balance (a support transition's share, see run_support_transition)
  start_far_from_balance
};

const char* to_string(NewtonStatus status);

struct NewtonOptions {
  int max_iterations = 30;
  double residual_tolerance = 1e-8;  ///< absolute, on ||r||_2 [N]
  int max_backtracks = 30;
  double armijo = 1e-4;
  double step_safety = 0.9;  ///< fraction of max_step actually taken when it limits
  bool allow_shift = true;   ///< regularize indefinite tangents with a diagonal shift
};

struct NewtonReport {
  NewtonStatus status = NewtonStatus::max_iterations;
  int iterations = 0;
  double residual = 0.0;                 ///< final ||r||_2
  std::vector<double> residual_history;  ///< ||r||_2 at each iterate, first = start
  std::vector<double> step_lengths;      ///< accepted line-search fraction per iteration
  int shifted_iterations = 0;            ///< iterations whose tangent needed a shift
  std::string message;
  bool converged() const { return status == NewtonStatus::converged; }
};

/// Minimizes / solves the problem from *y (updated in place to the last accepted iterate).
/// `linear_solver` keeps the factorization of the last tangent.
NewtonReport solve_newton(const Problem& problem, VectorXd* y, LinearSolver* linear_solver,
                          const NewtonOptions& options);

}  // namespace valveplan::fem
