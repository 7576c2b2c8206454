// Sparse linear solves for Newton's method: CHOLMOD supernodal Cholesky of the tangent
// with symbolic-analysis reuse while the sparsity pattern is unchanged (and reuse of the
// fill-reducing ordering while it changes a little), a diagonal shift
// when the tangent is not positive definite, and for non-symmetric tangents (follower
// pressure) GMRES preconditioned by the Cholesky factor of the symmetric part, falling
// back to UMFPACK LU. The solver keeps its last factorization so that callers can reuse
// it (sensitivities by back-substitution, DESIGN §7).
#pragma once

#include <memory>
#include <string>

#include "fem/core/types.hpp"
#include "fem/solver/timings.hpp"

namespace valveplan::fem {

/// How a solve went.
struct LinearSolveReport {
  bool ok = false;
  bool positive_definite = false;  ///< the (symmetric part of the) matrix factored without shift
  double shift = 0.0;              ///< diagonal shift that was needed [same units as the matrix]
  bool used_lu = false;            ///< UMFPACK LU fallback was used
  int gmres_iterations = 0;        ///< 0 when the matrix was symmetric
  bool pattern_reused = false;     ///< symbolic analysis reused
  std::string message;
};

struct LinearSolverOptions {
  double asymmetry_tolerance = 1e-12;  ///< ||K - K^T||_max / ||K||_max below which K is symmetric
  double gmres_tolerance = 1e-12;      ///< relative residual of the GMRES solve
  int gmres_max_iterations = 200;
  int max_shift_attempts = 12;  ///< shift grows x10 from 1e-10 * mean |diag|
  /// A new sparsity pattern reuses the fill-reducing ordering of the last ordering search
  /// while the factorization flops CHOLMOD predicts with it stay within this factor of those
  /// that search predicted; beyond it (or with 0) AMD and METIS search again.
  double reorder_flops_growth = 1.1;
};

/// Solves K d = b. Holds a factorization; one instance per concurrent solve (not shared).
class LinearSolver {
 public:
  explicit LinearSolver(LinearSolverOptions options = {});
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Factorizes K (square, free DOFs only). `symmetric_hint` false means K may be
  /// non-symmetric. If allow_shift, a shift is added until the symmetric part factors.
  LinearSolveReport factorize(const SparseMatrix& matrix, bool symmetric_hint,
                              bool allow_shift = true);
  /// Solves with the last factorization. Symmetric K: the Cholesky solve (of K + shift I
  /// when a shift was needed: a regularized descent direction). Non-symmetric K: GMRES on
  /// the unshifted K, preconditioned by the (shifted if needed) Cholesky factor of its
  /// symmetric part, i.e. the exact Newton direction (a regularized one would make Newton
  /// converge only linearly on follower loads); UMFPACK LU when GMRES stagnates.
  /// `relative_tolerance` > 0 loosens GMRES to ||K d - b|| <= it * ||b|| (an inexact Newton
  /// step; never tighter than the options' gmres_tolerance); <= 0 uses the options'.
  /// Requires a successful factorize().
  LinearSolveReport solve(const VectorXd& rhs, VectorXd* solution,
                          double relative_tolerance = 0.0) const;
  /// GMRES on `matrix` (any square matrix of the factored one's size, e.g. a later tangent)
  /// preconditioned by the factorization held, at most max_iterations; ok only when
  /// ||matrix x - rhs|| <= relative_tolerance ||rhs||. Not ok without a Cholesky factor.
  LinearSolveReport solve_with_held_factor(const SparseMatrix& matrix, const VectorXd& rhs,
                                           VectorXd* solution, double relative_tolerance,
                                           int max_iterations) const;
  /// Back-substitution with the Cholesky factor of the last symmetric (part of the) matrix.
  VectorXd solve_symmetric_part(const VectorXd& rhs) const;
  bool has_factorization() const;
  /// Whether solve_with_held_factor can run on matrices of `rows` rows: a Cholesky factor
  /// (not LU) of that size is held.
  bool has_held_factor(Eigen::Index rows) const;
  /// Accumulates factorization and solve times into *timings (null: stop accounting).
  void set_timings(Timings* timings);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace valveplan::fem
