// Sparse linear solves: CHOLMOD supernodal Cholesky (through Eigen's CholmodSupport),
// GMRES for non-symmetric tangents, UMFPACK LU as the last resort.
#include "fem/solver/linear_solver.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <cmath>
#include <optional>

#include "fem/core/check.hpp"

namespace valveplan::fem {

struct LinearSolver::Impl {
  LinearSolverOptions options;
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> cholesky;
  std::optional<Eigen::UmfPackLU<SparseMatrix>> lu;
  SparseMatrix matrix;  // the (unshifted) matrix, kept for GMRES
  bool symmetric = true;
  bool factored = false;
  bool using_lu = false;
  double shift = 0.0;
  // Pattern of the last analysed matrix (for symbolic reuse).
  std::vector<int> outer, inner;
  bool analysed = false;
  Timings* timings = nullptr;

  bool same_pattern(const SparseMatrix& a) const {
    if (!analysed || a.outerSize() + 1 != static_cast<Eigen::Index>(outer.size())) return false;
    if (a.nonZeros() != static_cast<Eigen::Index>(inner.size())) return false;
    return std::equal(outer.begin(), outer.end(), a.outerIndexPtr()) &&
           std::equal(inner.begin(), inner.end(), a.innerIndexPtr());
  }
  void remember_pattern(const SparseMatrix& a) {
    outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
    inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
    analysed = true;
  }

  VectorXd precondition(const VectorXd& v) const { return cholesky.solve(v); }

  // Right-preconditioned restarted GMRES on `matrix` with the Cholesky preconditioner.
  // Returns iterations, or -1 when not converged.
  int gmres(const VectorXd& b, VectorXd* x) const {
    const int n = static_cast<int>(b.size());
    const int restart = 40;
    const double b_norm = std::max(b.norm(), 1e-300);
    *x = precondition(b);
    int total = 0;
    while (total < options.gmres_max_iterations) {
      VectorXd r = b - matrix * (*x);
      double beta = r.norm();
      if (beta <= options.gmres_tolerance * b_norm) return total;
      Eigen::MatrixXd v(n, restart + 1), z(n, restart);
      Eigen::MatrixXd h = Eigen::MatrixXd::Zero(restart + 1, restart);
      Eigen::VectorXd g = Eigen::VectorXd::Zero(restart + 1);
      Eigen::VectorXd cs = Eigen::VectorXd::Zero(restart), sn = Eigen::VectorXd::Zero(restart);
      v.col(0) = r / beta;
      g[0] = beta;
      int k = 0;
      for (; k < restart && total < options.gmres_max_iterations; ++k, ++total) {
        z.col(k) = precondition(v.col(k));
        VectorXd w = matrix * z.col(k);
        for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
          h(i, k) = w.dot(v.col(i));
          w -= h(i, k) * v.col(i);
        }
        h(k + 1, k) = w.norm();
        if (h(k + 1, k) > 0) v.col(k + 1) = w / h(k + 1, k);
        for (int i = 0; i < k; ++i) {  // apply earlier Givens rotations
          const double t = cs[i] * h(i, k) + sn[i] * h(i + 1, k);
          h(i + 1, k) = -sn[i] * h(i, k) + cs[i] * h(i + 1, k);
          h(i, k) = t;
        }
        const double denom = std::hypot(h(k, k), h(k + 1, k));
        cs[k] = h(k, k) / denom;
        sn[k] = h(k + 1, k) / denom;
        h(k, k) = denom;
        h(k + 1, k) = 0.0;
        g[k + 1] = -sn[k] * g[k];
        g[k] = cs[k] * g[k];
        if (std::abs(g[k + 1]) <= options.gmres_tolerance * b_norm) {
          ++k;
          ++total;
          break;
        }
      }
      const Eigen::VectorXd y =
          h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
      *x += z.leftCols(k) * y;
    }
    const double final_residual = (b - matrix * (*x)).norm();
    return final_residual <= 1e3 * options.gmres_tolerance * b_norm ? total : -1;
  }
};

LinearSolver::LinearSolver(LinearSolverOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  // Failed factorizations are expected (indefinite tangents) and handled: keep CHOLMOD quiet.
  impl_->cholesky.cholmod().print = 0;
  impl_->cholesky.cholmod().error_handler = nullptr;
  // Orderings: AMD and METIS nested dissection, keep the one with less fill (METIS wins on
  // shell meshes with hinge stencils, about a third fewer flops). Analysis runs only when
  // the pattern changes.
  impl_->cholesky.cholmod().nmethods = 2;
  impl_->cholesky.cholmod().method[0].ordering = CHOLMOD_AMD;
  impl_->cholesky.cholmod().method[1].ordering = CHOLMOD_METIS;
}
LinearSolver::~LinearSolver() = default;

bool LinearSolver::has_factorization() const { return impl_->factored; }

void LinearSolver::set_timings(Timings* timings) { impl_->timings = timings; }

namespace {
// Adds the time since `start` to *seconds when accounting is on.
void account(Timings* timings, double Timings::*field,
             std::chrono::steady_clock::time_point start) {
  if (timings)
    timings->*field +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

LinearSolveReport LinearSolver::factorize(const SparseMatrix& matrix, bool symmetric_hint,
                                          bool allow_shift) {
  VP_CHECK(matrix.rows() == matrix.cols(), "square matrix expected");
  Impl& s = *impl_;
  const auto start = std::chrono::steady_clock::now();
  struct Account {
    Timings* timings;
    std::chrono::steady_clock::time_point start;
    ~Account() {
      account(timings, &Timings::factorization_seconds, start);
      if (timings) ++timings->factorizations;
    }
  } accounting{s.timings, start};
  LinearSolveReport report;
  s.factored = false;
  s.using_lu = false;
  s.lu.reset();
  SparseMatrix symmetric_part;
  s.symmetric = true;
  if (!symmetric_hint) {
    const SparseMatrix transpose = matrix.transpose();
    const double scale = std::max(matrix.coeffs().cwiseAbs().maxCoeff(), 1e-300);
    const SparseMatrix difference = matrix - transpose;
    const double asymmetry =
        difference.nonZeros() > 0 ? difference.coeffs().cwiseAbs().maxCoeff() : 0.0;
    if (asymmetry > s.options.asymmetry_tolerance * scale) {
      s.symmetric = false;
      symmetric_part = 0.5 * (matrix + transpose);
    }
  }
  const SparseMatrix& to_factor = s.symmetric ? matrix : symmetric_part;
  s.matrix = matrix;

  report.pattern_reused = s.same_pattern(to_factor);
  if (!report.pattern_reused) {
    s.cholesky.analyzePattern(to_factor);
    s.remember_pattern(to_factor);
  }
  double mean_diagonal = to_factor.diagonal().cwiseAbs().mean();
  if (!(mean_diagonal > 0)) mean_diagonal = 1.0;
  s.shift = 0.0;
  s.cholesky.setShift(0.0);
  s.cholesky.factorize(to_factor);
  report.positive_definite = s.cholesky.info() == Eigen::Success;
  if (!report.positive_definite && allow_shift) {
    double shift = 1e-10 * mean_diagonal;
    for (int attempt = 0; attempt < s.options.max_shift_attempts; ++attempt, shift *= 10.0) {
      s.cholesky.setShift(shift);
      s.cholesky.factorize(to_factor);
      if (s.cholesky.info() == Eigen::Success) {
        s.shift = shift;
        break;
      }
    }
  }
  if (s.cholesky.info() != Eigen::Success) {
    // Indefinite beyond repair by shifting (or shifting not allowed): LU on the full matrix.
    s.lu.emplace();
    s.lu->compute(matrix);
    if (s.lu->info() != Eigen::Success) {
      report.message = "tangent is singular (CHOLMOD and UMFPACK both failed)";
      return report;
    }
    s.using_lu = true;
    report.used_lu = true;
  }
  report.shift = s.shift;
  report.ok = true;
  s.factored = true;
  return report;
}

LinearSolveReport LinearSolver::solve(const VectorXd& rhs, VectorXd* solution) const {
  const Impl& s = *impl_;
  VP_CHECK(s.factored, "solve() before a successful factorize()");
  struct Account {
    Timings* timings;
    std::chrono::steady_clock::time_point start;
    ~Account() { account(timings, &Timings::solve_seconds, start); }
  } accounting{s.timings, std::chrono::steady_clock::now()};
  LinearSolveReport report;
  report.shift = s.shift;
  report.used_lu = s.using_lu;
  if (s.using_lu) {
    *solution = s.lu->solve(rhs);
    report.ok = s.lu->info() == Eigen::Success;
    return report;
  }
  if (s.symmetric) {
    // Symmetric: the exact solve, or with a shift the regularized (descent) direction.
    *solution = s.cholesky.solve(rhs);
    report.ok = s.cholesky.info() == Eigen::Success && solution->allFinite();
    return report;
  }
  const int iterations = s.gmres(rhs, solution);
  report.gmres_iterations = iterations;
  if (iterations >= 0) {
    report.ok = true;
    return report;
  }
  // GMRES stagnated: exact LU solve of the non-symmetric matrix.
  Eigen::UmfPackLU<SparseMatrix> lu(s.matrix);
  if (lu.info() == Eigen::Success) {
    *solution = lu.solve(rhs);
    report.ok = lu.info() == Eigen::Success;
    report.used_lu = true;
  } else {
    report.message = "GMRES did not converge and UMFPACK failed";
  }
  return report;
}

VectorXd LinearSolver::solve_symmetric_part(const VectorXd& rhs) const {
  VP_CHECK(impl_->factored && !impl_->using_lu, "no Cholesky factorization available");
  return impl_->cholesky.solve(rhs);
}

}  // namespace valveplan::fem
