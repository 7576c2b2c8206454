// Sparse linear solves: CHOLMOD supernodal Cholesky (through Eigen's CholmodSupport),
// GMRES for non-symmetric tangents, UMFPACK LU as the last resort.
#include "fem/solver/linear_solver.hpp"

#include <omp.h>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <vector>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

// The factorization and the solves run on one thread, whatever OMP_NUM_THREADS says.
// CHOLMOD 3 (SuiteSparse 5) clears and fills supernodes in OpenMP loops with a fixed team of
// 4 threads (CHOLMOD_OMP_NUM_THREADS), and OpenBLAS (the OpenMP build Debian links)
// threads its kernels by nthreads-var; on a 2-core machine that is oversubscribed teams,
// one start-up per large supernode, and threads busy-waiting for team members libgomp did
// not start. This scope sets max-active-levels to 0 (every CHOLMOD team has one thread,
// decided without a system call: ~14,000 regions per factorization at 60k DOFs) and
// nthreads-var to 1 (OpenBLAS runs serial) for the factorization or solve; both are
// data-environment ICVs (OpenMP 5), so only the calling thread's are changed, and both are
// restored on exit: the energy terms' loops keep their threads. Measured (prolapse closure,
// default mesh, 6,300 DOFs, 2.5-3e8 flops per factorization, `valveplan-bench-closure`,
// 2-core machine, quiet): before this scope served every thread count, OMP_NUM_THREADS=2
// took 193 s (factorization 174 s) against 31.5 s with 1; with it, 30.1 s (210 Newton)
// against 32.0 s (218); and letting OpenBLAS use 2 threads (team size capped by
// OMP_THREAD_LIMIT=2) made each Cholesky attempt slower, 26.8 ms against 23.2 ms.
class ThreadSettingScope {
 public:
  ThreadSettingScope()
      : max_active_levels_(omp_get_max_active_levels()), threads_(omp_get_max_threads()) {
    omp_set_max_active_levels(0);
    omp_set_num_threads(1);
  }
  ~ThreadSettingScope() {
    omp_set_num_threads(threads_);
    omp_set_max_active_levels(max_active_levels_);
  }
  ThreadSettingScope(const ThreadSettingScope&) = delete;
  ThreadSettingScope& operator=(const ThreadSettingScope&) = delete;

 private:
  int max_active_levels_;
  int threads_;
};

struct Asymmetry {
  double largest_difference = 0.0;  ///< max |K(i,j) - K(j,i)|
  double largest_entry = 0.0;       ///< max |K(i,j)|
};

// ||K - K^T||_max and ||K||_max in one pass over the compressed columns (sorted rows),
// without forming K^T: each strictly lower entry (i, j) is paired with (j, i) through a
// cursor per column i that walks that column's strictly upper entries in row order; an entry
// without a mirror counts against zero. `a` compressed.
Asymmetry measure_asymmetry(const SparseMatrix& a) {
  VP_CHECK(a.isCompressed(), "a compressed matrix expected");
  const int n = static_cast<int>(a.cols());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  std::vector<int> cursor(outer, outer + n);
  Asymmetry result;
  const auto note_difference = [&](double d) {
    result.largest_difference = std::max(result.largest_difference, std::abs(d));
  };
  for (int j = 0; j < n; ++j) {
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      result.largest_entry = std::max(result.largest_entry, std::abs(value[p]));
      const int i = inner[p];
      if (i <= j) continue;
      int& c = cursor[i];  // (j, i) is in column i at row j < i
      while (c < outer[i + 1] && inner[c] < j) note_difference(value[c++]);
      if (c < outer[i + 1] && inner[c] == j)
        note_difference(value[p] - value[c++]);
      else
        note_difference(value[p]);
    }
  }
  for (int i = 0; i < n; ++i)  // strictly upper entries left without a mirror
    for (int c = cursor[i]; c < outer[i + 1] && inner[c] < i; ++c) note_difference(value[c]);
  return result;
}

// The upper triangle (diagonal included) of (A + A^T) / 2 for square A, with the values
// 0.5 * (A(i, j) + A(j, i)) that Eigen's 0.5 * (A + A^T) gives, without forming A^T or the
// lower half (the factorization reads only the upper one). One pass over A when every
// strictly lower entry has its mirror above (the tangents: element stencils are
// structurally symmetric); otherwise the upper triangle of Eigen's sum. `a` compressed.
SparseMatrix upper_symmetric_part(const SparseMatrix& a) {
  VP_CHECK(a.isCompressed(), "a compressed matrix expected");
  const int n = static_cast<int>(a.cols());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  const double* value = a.valuePtr();
  std::vector<int> begin(n + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1] && inner[p] <= j; ++p) ++begin[j + 1];
  for (int j = 0; j < n; ++j) begin[j + 1] += begin[j];
  SparseMatrix upper(n, n);
  upper.resizeNonZeros(begin[n]);
  int* up_outer = upper.outerIndexPtr();
  int* up_inner = upper.innerIndexPtr();
  double* up_value = upper.valuePtr();
  std::copy(begin.begin(), begin.end(), up_outer);
  for (int j = 0; j < n; ++j) {
    int q = begin[j];
    for (int p = outer[j]; p < outer[j + 1] && inner[p] <= j; ++p, ++q) {
      up_inner[q] = inner[p];
      up_value[q] = value[p];
      if (inner[p] == j) up_value[q] += value[p];  // the diagonal is its own mirror
    }
  }
  // Each strictly lower (i, j) adds to (j, i), in column i at row j; j grows along the
  // pass, so a cursor per column i walks its rows in order.
  std::vector<int> cursor(begin.begin(), begin.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      if (i <= j) continue;
      int& c = cursor[i];
      while (c < begin[i + 1] && up_inner[c] < j) ++c;
      if (c == begin[i + 1] || up_inner[c] != j)
        return SparseMatrix(
            (0.5 * (a + SparseMatrix(a.transpose()))).triangularView<Eigen::Upper>());
      up_value[c++] += value[p];
    }
  for (int k = 0; k < begin[n]; ++k) up_value[k] *= 0.5;
  return upper;
}

// CHOLMOD's ordering search runs METIS, which draws from GKlib's process-wide random
// generator, seeded anew at each call. Two searches at once interleave their draws, so
// the ordering would depend on the threads' timing, and with it the round-off of every
// later solve; on a valve closure, whose path is chaotic, that means the path and the
// closed state (ConcurrentRuns.* found orderings differing in 1e-15 of the disc's
// positions with six runs at once, none with AMD alone). So ordering searches are
// serialized process-wide: this mutex guards the library's global state, not ours. The
// searches are a few per cent of a closure; the rest of the analysis, the factorizations
// and the solves run concurrently.
std::mutex& ordering_search_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Eigen's supernodal CHOLMOD Cholesky with one addition: a symbolic analysis with a given
// fill-reducing permutation, which skips the ordering search (AMD and METIS) and costs only
// the elimination tree, column counts and supernodes.
class SupernodalCholesky : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Upper> {
 public:
  SupernodalCholesky() = default;
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;
  ~SupernodalCholesky() { free_spare(); }

  // analyzePattern() with the spare factor of factorize_permuted() following it.
  void analyze(const SparseMatrix& matrix) {
    {
      const std::lock_guard<std::mutex> lock(ordering_search_mutex());
      analyzePattern(matrix);
    }
    copy_spare();
  }
  // The analysis of analyzePattern() with CHOLMOD's ordering step replaced by `permutation`
  // (size n). CHOLMOD postorders it; permutation() then returns the postordered one.
  void analyze_with_permutation(const SparseMatrix& matrix, std::vector<int>* permutation) {
    VP_CHECK(static_cast<Eigen::Index>(permutation->size()) == matrix.rows(),
             "one permutation entry per row");
    if (m_cholmodFactor) {
      cholmod_free_factor(&m_cholmodFactor, &cholmod());
      m_cholmodFactor = nullptr;
    }
    cholmod_sparse a = Eigen::viewAsCholmod(matrix.selfadjointView<Eigen::Upper>());
    const int methods = cholmod().nmethods;
    const int first = cholmod().method[0].ordering;
    cholmod().nmethods = 1;
    cholmod().method[0].ordering = CHOLMOD_GIVEN;
    m_cholmodFactor = cholmod_analyze_p(&a, permutation->data(), nullptr, 0, &cholmod());
    cholmod().nmethods = methods;
    cholmod().method[0].ordering = first;
    m_isInitialized = true;
    m_info = m_cholmodFactor ? Eigen::Success : Eigen::NumericalIssue;
    m_analysisIsOk = m_cholmodFactor != nullptr;
    m_factorizationIsOk = false;
    copy_spare();
  }
  // The fill-reducing permutation of the current symbolic factor (empty before any).
  std::vector<int> permutation() const {
    if (!m_cholmodFactor || !m_cholmodFactor->Perm) return {};
    const int* p = static_cast<const int*>(m_cholmodFactor->Perm);
    return std::vector<int>(p, p + m_cholmodFactor->n);
  }
  // Flop count of the numeric factorization the current analysis predicts.
  double predicted_flops() { return cholmod().fl; }

  // The lower triangle of P A P' (P the analysis' permutation) for factorize_permuted():
  // what cholmod_factorize forms anew on every call, formed once for all the shifts tried
  // on one matrix. Requires a successful analysis of A's pattern.
  struct PermutedLower {
    cholmod_sparse* matrix = nullptr;
    cholmod_common* common = nullptr;
    PermutedLower() = default;
    PermutedLower(const PermutedLower&) = delete;
    PermutedLower& operator=(const PermutedLower&) = delete;
    ~PermutedLower() {
      if (matrix) cholmod_free_sparse(&matrix, common);
    }
  };
  void permute(const SparseMatrix& matrix, PermutedLower* out) {
    VP_CHECK(m_cholmodFactor != nullptr, "permute() before an analysis");
    cholmod_sparse a = Eigen::viewAsCholmod(matrix.selfadjointView<Eigen::Upper>());
    out->common = &cholmod();
    // A upper-stored: its (values-)transpose under P is tril(P A P'), as cholmod_factorize
    // forms it.
    out->matrix =
        cholmod_ptranspose(&a, 2, static_cast<int*>(m_cholmodFactor->Perm), nullptr, 0, &cholmod());
  }
  // The numeric factorization of P A P' + shift I from its lower triangle (permute()): the
  // supernodal step of cholmod_factorize alone, into a spare factor of the same analysis.
  // Positive definite: the spare becomes the factor solve() uses, and true is returned.
  // Not: false, and the factor held stays as it was, so a search over shifts keeps its best
  // factorization without computing it again. info() is Success while the factor held is
  // one of this matrix (forget_factor() at a new matrix).
  bool factorize_permuted(const PermutedLower& permuted, double shift) {
    double beta[2] = {shift, 0.0};
    const bool ran = permuted.matrix != nullptr && spare_ != nullptr &&
                     cholmod_super_numeric(permuted.matrix, nullptr, beta, spare_, &cholmod()) != 0;
    if (!ran || spare_->minor != spare_->n) return false;
    std::swap(spare_, m_cholmodFactor);
    m_info = Eigen::Success;
    m_factorizationIsOk = true;
    return true;
  }
  // Marks the factor held as not of the matrix about to be factored.
  void forget_factor() { m_info = Eigen::NumericalIssue; }

 private:
  void free_spare() {
    if (spare_) cholmod_free_factor(&spare_, &cholmod());
    spare_ = nullptr;
  }
  void copy_spare() {
    free_spare();
    if (m_cholmodFactor) spare_ = cholmod_copy_factor(m_cholmodFactor, &cholmod());
  }

  cholmod_factor* spare_ = nullptr;  // symbolic copy, or an attempt's numeric factor
};

}  // namespace

struct LinearSolver::Impl {
  LinearSolverOptions options;
  // Upper: CHOLMOD permutes an upper-stored matrix with one transpose, a lower one with two.
  SupernodalCholesky cholesky;
  std::optional<Eigen::UmfPackLU<SparseMatrix>> lu;
  SparseMatrix matrix;  // the (unshifted) matrix, kept for GMRES
  bool symmetric = true;
  bool factored = false;
  bool using_lu = false;
  double shift = 0.0;
  int last_rung = -1;  // rung of the shift ladder the last factorization used (-1: none)
  int last_shifted_rung = -1;  // the last rung >= 0 used (-1: none yet)
  // Pattern of the last analysed matrix (for symbolic reuse).
  std::vector<int> outer, inner;
  bool analysed = false;
  // Fill-reducing permutation of the last ordering search, reused while the pattern changes
  // only a little (see analyze()), and the flops its analysis predicted.
  std::vector<int> ordering;
  double ordering_flops = 0.0;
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

  // Symbolic analysis of a new pattern. Contact pairs that come and go change a few
  // couplings between nearby nodes, which leaves the last ordering nearly as good, and its
  // search (AMD and METIS) costs several times the rest of the analysis; so the last
  // ordering is reused while the predicted flops stay within reorder_flops_growth of the
  // search's, and searched again beyond.
  void analyze(const SparseMatrix& a) {
    const auto start = std::chrono::steady_clock::now();
    bool reused = false;
    if (options.reorder_flops_growth > 0.0 &&
        static_cast<Eigen::Index>(ordering.size()) == a.rows()) {
      std::vector<int> permutation = ordering;
      cholesky.analyze_with_permutation(a, &permutation);
      reused = cholesky.info() == Eigen::Success &&
               cholesky.predicted_flops() <= options.reorder_flops_growth * ordering_flops;
    }
    if (!reused) {
      cholesky.analyze(a);
      ordering = cholesky.permutation();
      ordering_flops = cholesky.predicted_flops();
    }
    remember_pattern(a);
    if (timings) {
      ++timings->analyses;
      timings->ordering_searches += !reused;
      timings->analysis_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  }

  VectorXd precondition(const VectorXd& v) const { return cholesky.solve(v); }

  // Right-preconditioned restarted GMRES on `a` with the Cholesky preconditioner, at most
  // max_iterations. Returns iterations, or -1 when not converged; *residual_norm (when
  // given) is ||b - a x|| at the x returned.
  //
  // The products run on a row-major copy of `a` (each entry of A z a dot product of a row
  // with z; the column-major product scatters into A z, a store per entry, and was three
  // quarters of GMRES's own time), and the Krylov basis is orthogonalized by classical
  // Gram-Schmidt as two matrix-vector products, repeated once when the first pass cancels
  // more than 1/√2 of the vector ("twice is enough", Giraud, Langou & Rozloznik 2005). On
  // the prolapse closure (perf, 2026-12-23) GMRES's own time fell from 11.7 % of the run to
  // 6.5 %, plus 2.1 % for the copy; the preconditioner's solves (CHOLMOD) are ~15 %.
  int gmres(const SparseMatrix& a, const VectorXd& b, VectorXd* x, double tolerance,
            int max_iterations, double* residual_norm) const {
    const int n = static_cast<int>(b.size());
    const int restart = 40;
    const double b_norm = std::max(b.norm(), 1e-300);
    const Eigen::SparseMatrix<double, Eigen::RowMajor, int> rows = a;
    *x = precondition(b);
    Eigen::MatrixXd v(n, restart + 1), z(n, restart);
    Eigen::MatrixXd h(restart + 1, restart);
    Eigen::VectorXd g(restart + 1), cs(restart), sn(restart), w(n), c(restart + 1);
    int total = 0;
    while (total < max_iterations) {
      VectorXd r = b - rows * (*x);
      double beta = r.norm();
      if (residual_norm) *residual_norm = beta;
      if (beta <= tolerance * b_norm) return total;
      h.setZero();
      g.setZero();
      v.col(0) = r / beta;
      g[0] = beta;
      int k = 0;
      for (; k < restart && total < max_iterations; ++k, ++total) {
        z.col(k) = precondition(v.col(k));
        w.noalias() = rows * z.col(k);
        const double w_norm = w.norm();
        auto basis = v.leftCols(k + 1);
        c.head(k + 1).noalias() = basis.transpose() * w;
        w.noalias() -= basis * c.head(k + 1);
        h.col(k).head(k + 1) = c.head(k + 1);
        double norm = w.norm();
        if (norm < std::sqrt(0.5) * w_norm) {
          c.head(k + 1).noalias() = basis.transpose() * w;
          w.noalias() -= basis * c.head(k + 1);
          h.col(k).head(k + 1) += c.head(k + 1);
          norm = w.norm();
        }
        h(k + 1, k) = norm;
        if (norm > 0) v.col(k + 1) = w / norm;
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
        if (std::abs(g[k + 1]) <= tolerance * b_norm) {
          ++k;
          ++total;
          break;
        }
      }
      const Eigen::VectorXd y =
          h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
      x->noalias() += z.leftCols(k) * y;
    }
    const double final_residual = (b - rows * (*x)).norm();
    if (residual_norm) *residual_norm = final_residual;
    return final_residual <= 1e3 * tolerance * b_norm ? total : -1;
  }
  // gmres(), counted in the timings (a solve and its iterations).
  int counted_gmres(const SparseMatrix& a, const VectorXd& b, VectorXd* x, double tolerance,
                    int max_iterations, double* residual_norm = nullptr) const {
    const int iterations = gmres(a, b, x, tolerance, max_iterations, residual_norm);
    if (timings) {
      ++timings->gmres_solves;
      timings->gmres_iterations += std::max(iterations, 0);
    }
    return iterations;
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

bool LinearSolver::has_held_factor(Eigen::Index rows) const {
  return impl_->factored && !impl_->using_lu && impl_->cholesky.rows() == rows;
}

void LinearSolver::set_timings(Timings* timings) { impl_->timings = timings; }

namespace {
// Adds the time since `start` to *seconds when accounting is on.
void account(Timings* timings, double Timings::*field,
             std::chrono::steady_clock::time_point start) {
  if (timings)
    timings->*field +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Adds the time of its scope to the timings' solve seconds (when accounting is on).
struct SolveAccount {
  Timings* timings;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  ~SolveAccount() { account(timings, &Timings::solve_seconds, start); }
};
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
  const ThreadSettingScope thread_setting;
  LinearSolveReport report;
  s.factored = false;
  s.using_lu = false;
  s.lu.reset();
  SparseMatrix symmetric_part;
  s.symmetric = true;
  if (!symmetric_hint) {
    // Both passes read the compressed columns; compress once (assembled tangents are).
    SparseMatrix compressed;
    if (!matrix.isCompressed()) compressed = matrix;
    const SparseMatrix& columns = matrix.isCompressed() ? matrix : compressed;
    const Asymmetry measure = measure_asymmetry(columns);
    if (measure.largest_difference >
        s.options.asymmetry_tolerance * std::max(measure.largest_entry, 1e-300)) {
      s.symmetric = false;
      symmetric_part = upper_symmetric_part(columns);
    }
  }
  const SparseMatrix& to_factor = s.symmetric ? matrix : symmetric_part;
  // GMRES and the LU fallback of solve() need the matrix itself; a symmetric one is solved
  // with the factor alone.
  if (s.symmetric)
    s.matrix.resize(0, 0);
  else
    s.matrix = matrix;

  report.pattern_reused = s.same_pattern(to_factor);
  if (!report.pattern_reused) s.analyze(to_factor);
  double mean_diagonal = to_factor.diagonal().cwiseAbs().mean();
  if (!(mean_diagonal > 0)) mean_diagonal = 1.0;
  // The shift ladder: no shift, then 1e-10 x mean|diag| x 10^k, k = 0 .. max_shift_attempts
  // - 1; the lowest rung that factors is used. K + s I factors for every s above -lambda_min
  // and for none below, so the search need not climb from the bottom every time: it starts
  // one rung below the last factorization's (the needed shift changes slowly along a Newton
  // solve) and climbs (see below), or steps down and then bisects, to the same rung a climb
  // from the bottom finds, in about two attempts instead of one per rung below it (a failed
  // attempt costs up to a whole factorization).
  const int top = allow_shift ? s.options.max_shift_attempts - 1 : -1;
  auto shift_of = [&](int rung) {
    double shift = 1e-10 * mean_diagonal;  // by repeated x10, as the climb from the bottom
    for (int k = 0; k < rung; ++k) shift *= 10.0;
    return rung < 0 ? 0.0 : shift;
  };
  int failed = -2;         // highest rung known to fail (-2: none)
  int factored = top + 1;  // lowest rung known to factor (top + 1: none)
  // Every attempt lies strictly between the highest rung known to fail and the lowest known
  // to factor, so a success lowers `factored`, and the factor held (the last success) is
  // always that of `factored`.
  SupernodalCholesky::PermutedLower permuted;
  s.cholesky.permute(to_factor, &permuted);
  s.cholesky.forget_factor();
  auto attempt = [&](int rung) {
    const bool success = s.cholesky.factorize_permuted(permuted, shift_of(rung));
    if (s.timings) ++s.timings->cholesky_attempts;
    (success ? factored : failed) = rung;
  };
  attempt(std::clamp(s.last_rung - 1, -1, top));
  bool stepped_down = false, hinted = false;
  int stride = 1;
  while (factored - failed > 1) {
    int next = (failed + factored) / 2;  // both known: bisect
    if (factored > top) {
      // Nothing factored yet: climb, first to just below the last shifted rung (after
      // unshifted factorizations the need for a shift comes back near it), then in strides
      // that double, so that a climb from the bottom takes a few attempts, not one per rung.
      if (!hinted && s.last_shifted_rung - 1 > failed) {
        next = s.last_shifted_rung - 1;
        hinted = true;
      } else {
        next = std::min(failed + stride, top);
        stride *= 2;
      }
    } else if (failed < -1) {
      next = stepped_down ? -1 : factored - 1;  // nothing failed yet: one rung down, then none
      stepped_down = true;
    }
    attempt(next);
  }
  const bool factors = factored <= top && s.cholesky.info() == Eigen::Success;
  s.shift = factors ? shift_of(factored) : 0.0;
  s.last_rung = factors ? factored : -1;
  if (factors && factored >= 0) s.last_shifted_rung = factored;
  report.positive_definite = factors && factored == -1;
  if (s.cholesky.info() != Eigen::Success) {
    // Indefinite beyond repair by shifting (or shifting not allowed): LU on the full matrix.
    s.lu.emplace();
    s.lu->compute(matrix);
    if (s.timings) ++s.timings->lu_factorizations;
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

LinearSolveReport LinearSolver::solve(const VectorXd& rhs, VectorXd* solution,
                                      double relative_tolerance) const {
  const Impl& s = *impl_;
  VP_CHECK(s.factored, "solve() before a successful factorize()");
  const SolveAccount accounting{s.timings};
  const ThreadSettingScope thread_setting;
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
  const double tolerance = relative_tolerance > 0.0
                               ? std::max(relative_tolerance, s.options.gmres_tolerance)
                               : s.options.gmres_tolerance;
  const int iterations =
      s.counted_gmres(s.matrix, rhs, solution, tolerance, s.options.gmres_max_iterations);
  report.gmres_iterations = iterations;
  if (iterations >= 0) {
    report.ok = true;
    return report;
  }
  // GMRES stagnated: exact LU solve of the non-symmetric matrix.
  Eigen::UmfPackLU<SparseMatrix> lu(s.matrix);
  if (s.timings) ++s.timings->lu_factorizations;
  if (lu.info() == Eigen::Success) {
    *solution = lu.solve(rhs);
    report.ok = lu.info() == Eigen::Success;
    report.used_lu = true;
  } else {
    report.message = "GMRES did not converge and UMFPACK failed";
  }
  return report;
}

LinearSolveReport LinearSolver::solve_with_held_factor(const SparseMatrix& matrix,
                                                       const VectorXd& rhs, VectorXd* solution,
                                                       double relative_tolerance,
                                                       int max_iterations) const {
  const Impl& s = *impl_;
  LinearSolveReport report;
  if (!s.factored || s.using_lu || matrix.rows() != static_cast<Eigen::Index>(rhs.size()))
    return report;
  const SolveAccount accounting{s.timings};
  const ThreadSettingScope thread_setting;
  const double tolerance = std::max(relative_tolerance, s.options.gmres_tolerance);
  double residual = 0.0;
  const int iterations =
      s.counted_gmres(matrix, rhs, solution, tolerance, max_iterations, &residual);
  report.gmres_iterations = std::max(iterations, 0);
  report.shift = s.shift;
  // Only a solve within the tolerance counts (not gmres()'s 1e3 x slack).
  report.ok = iterations >= 0 && solution->allFinite() &&
              residual <= tolerance * std::max(rhs.norm(), 1e-300);
  return report;
}

VectorXd LinearSolver::solve_symmetric_part(const VectorXd& rhs) const {
  VP_CHECK(impl_->factored && !impl_->using_lu, "no Cholesky factorization available");
  const ThreadSettingScope thread_setting;
  return impl_->cholesky.solve(rhs);
}

}  // namespace valveplan::fem
