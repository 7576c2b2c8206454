// LinearSolver: Cholesky with pattern reuse, shifted factorization of indefinite matrices,
// GMRES for non-symmetric ones, against dense solves.
#include "fem/solver/linear_solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <array>
#include <random>

namespace valveplan::fem {
namespace {

// 1D Laplacian (SPD) of size n plus `diagonal_shift` * I.
SparseMatrix laplacian(int n, double diagonal_shift) {
  Triplets t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + diagonal_shift);
    if (i > 0) t.emplace_back(i, i - 1, -1.0);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1.0);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// 2D Laplacian (5-point, SPD) on a side x side grid plus `diagonal_shift` * I: its
// factor has supernodes several columns wide with rows below them.
SparseMatrix grid_laplacian(int side, double diagonal_shift) {
  Triplets t;
  auto index = [side](int i, int j) { return i * side + j; };
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      t.emplace_back(index(i, j), index(i, j), 4.0 + diagonal_shift);
      if (i > 0) t.emplace_back(index(i, j), index(i - 1, j), -1.0);
      if (i + 1 < side) t.emplace_back(index(i, j), index(i + 1, j), -1.0);
      if (j > 0) t.emplace_back(index(i, j), index(i, j - 1), -1.0);
      if (j + 1 < side) t.emplace_back(index(i, j), index(i, j + 1), -1.0);
    }
  SparseMatrix a(side * side, side * side);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

// `a` plus a localized antisymmetric part, as follower pressure produces: +value at
// (i, i + 1) and -value at (i + 1, i) for every `stride`-th i.
SparseMatrix with_skew(const SparseMatrix& a, int stride, double value) {
  const int n = static_cast<int>(a.rows());
  Triplets skew;
  for (int i = 0; i + 1 < n; i += stride) {
    skew.emplace_back(i, i + 1, value);
    skew.emplace_back(i + 1, i, -value);
  }
  SparseMatrix s(n, n);
  s.setFromTriplets(skew.begin(), skew.end());
  return a + s;
}

VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

TEST(LinearSolver, CholeskySolvesSpdAndReusesPattern) {
  const SparseMatrix a = laplacian(200, 0.01);
  const VectorXd b = random_vector(200, 1);
  LinearSolver solver;
  LinearSolveReport f = solver.factorize(a, true);
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(f.positive_definite);
  EXPECT_FALSE(f.pattern_reused);
  VectorXd x;
  ASSERT_TRUE(solver.solve(b, &x).ok);
  EXPECT_LT((a * x - b).norm(), 1e-10 * b.norm());
  // Same pattern, other values: analysis is reused and the result is still exact.
  const SparseMatrix a2 = laplacian(200, 0.5);
  f = solver.factorize(a2, true);
  EXPECT_TRUE(f.pattern_reused);
  ASSERT_TRUE(solver.solve(b, &x).ok);
  EXPECT_LT((a2 * x - b).norm(), 1e-10 * b.norm());
}

// 2D grid Laplacian (m x m, SPD with the shift) plus k (e_a - e_b)(e_a - e_b)^T per coupled
// pair (a, b): pairs add entries to the pattern as contact pairs do.
SparseMatrix grid_with_couplings(int m, const std::vector<std::array<int, 2>>& pairs) {
  Triplets t;
  const auto at = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(at(i, j), at(i, j), 4.01);
      if (i > 0) t.emplace_back(at(i, j), at(i - 1, j), -1.0);
      if (i + 1 < m) t.emplace_back(at(i, j), at(i + 1, j), -1.0);
      if (j > 0) t.emplace_back(at(i, j), at(i, j - 1), -1.0);
      if (j + 1 < m) t.emplace_back(at(i, j), at(i, j + 1), -1.0);
    }
  for (const auto& [a, b] : pairs) {
    t.emplace_back(a, a, 0.5);
    t.emplace_back(b, b, 0.5);
    t.emplace_back(a, b, -0.5);
    t.emplace_back(b, a, -0.5);
  }
  SparseMatrix k(m * m, m * m);
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

TEST(LinearSolver, NewPatternsReuseTheOrderingWhileTheFlopsStayClose) {
  constexpr int m = 30, n = m * m;
  const VectorXd b = random_vector(n, 5);
  Timings timings;
  LinearSolver solver;
  solver.set_timings(&timings);
  // Every pattern solved exactly (against a solver that searches an ordering each time).
  const auto solve_and_check = [&](const SparseMatrix& k) {
    ASSERT_TRUE(solver.factorize(k, true).ok);
    VectorXd x;
    ASSERT_TRUE(solver.solve(b, &x).ok);
    EXPECT_LT((k * x - b).norm(), 1e-10 * b.norm());
    LinearSolverOptions searching;
    searching.reorder_flops_growth = 0.0;
    LinearSolver fresh(searching);
    ASSERT_TRUE(fresh.factorize(k, true).ok);
    VectorXd y;
    ASSERT_TRUE(fresh.solve(b, &y).ok);
    EXPECT_LT((x - y).norm(), 1e-10 * y.norm());
  };
  solve_and_check(grid_with_couplings(m, {}));
  EXPECT_EQ(timings.analyses, 1);
  EXPECT_EQ(timings.ordering_searches, 1);
  // A few couplings of neighbours across a diagonal: the old ordering is kept.
  solve_and_check(grid_with_couplings(m, {{0, m + 1}, {5 * m + 7, 6 * m + 8}}));
  solve_and_check(grid_with_couplings(m, {{0, m + 1}, {10 * m + 3, 11 * m + 2}}));
  EXPECT_EQ(timings.analyses, 3);
  EXPECT_EQ(timings.ordering_searches, 1);
  // Couplings across the whole grid change the graph: the kept ordering's fill grows beyond
  // the limit and a new one is searched.
  std::vector<std::array<int, 2>> across;
  for (int i = 0; i < m; ++i) across.push_back({i * m + i, (m - 1 - i) * m + (m - 1 - i) / 2});
  solve_and_check(grid_with_couplings(m, across));
  EXPECT_EQ(timings.analyses, 4);
  EXPECT_EQ(timings.ordering_searches, 2);
  // The same pattern again: no analysis at all.
  solve_and_check(grid_with_couplings(m, across));
  EXPECT_EQ(timings.analyses, 4);
}

TEST(LinearSolver, IndefiniteMatrixIsShifted) {
  const SparseMatrix a = laplacian(50, -0.9);  // eigenvalues in (-0.9, 3.1): indefinite
  LinearSolver solver;
  const LinearSolveReport f = solver.factorize(a, true, true);
  ASSERT_TRUE(f.ok);
  EXPECT_FALSE(f.positive_definite);
  EXPECT_GT(f.shift, 0.0);
  // Without a shift it falls back to LU and solves the indefinite system exactly.
  LinearSolver exact;
  const LinearSolveReport g = exact.factorize(a, true, false);
  ASSERT_TRUE(g.ok);
  EXPECT_TRUE(g.used_lu);
  const VectorXd b = random_vector(50, 2);
  VectorXd x;
  ASSERT_TRUE(exact.solve(b, &x).ok);
  EXPECT_LT((a * x - b).norm(), 1e-9 * b.norm());
}

// The shift of the ladder's lowest rung on which CHOLMOD factors `a` (none, then
// 1e-10 mean|diag| x 10^k, k < 12), found by trying every rung from the bottom; -1 if none
// (the solver then falls back to LU).
double lowest_factoring_shift(const SparseMatrix& a) {
  double mean_diagonal = a.diagonal().cwiseAbs().mean();
  if (!(mean_diagonal > 0.0)) mean_diagonal = 1.0;  // as the solver does
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Upper> cholesky;
  cholesky.analyzePattern(a);
  double shift = 1e-10 * mean_diagonal;
  for (int rung = -1; rung < 12; ++rung) {
    const double s = rung < 0 ? 0.0 : shift;
    if (rung >= 0) shift *= 10.0;
    cholesky.setShift(s);
    cholesky.factorize(a);
    if (cholesky.info() == Eigen::Success) return s;
  }
  return -1.0;
}

TEST(LinearSolver, ShiftSearchStartsNearTheLastShiftAndFindsTheSameRung) {
  // Eigenvalues in (-0.9, 3.1), mean diagonal 1.1: the ladder 1.1e-10 x 10^k first factors
  // at k = 10 (shift 1.1). From the bottom, in doubling strides: rungs -1, 0, 2, 6 fail,
  // 11 factors, then bisection: 8 and 9 fail, 10 factors.
  const SparseMatrix indefinite = laplacian(50, -0.9);
  Timings timings;
  LinearSolver solver;
  solver.set_timings(&timings);
  LinearSolveReport f = solver.factorize(indefinite, true);
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.shift, 1.1, 1e-9);
  EXPECT_EQ(f.shift, lowest_factoring_shift(indefinite));
  EXPECT_EQ(timings.cholesky_attempts, 8);
  // Again: one rung below fails, the last rung factors.
  f = solver.factorize(indefinite, true);
  EXPECT_NEAR(f.shift, 1.1, 1e-9);
  EXPECT_EQ(timings.cholesky_attempts, 10);
  // A positive definite matrix: rung 9 and 8 factor, then no shift at all.
  f = solver.factorize(laplacian(50, 0.2), true);
  EXPECT_TRUE(f.positive_definite);
  EXPECT_EQ(f.shift, 0.0);
  EXPECT_EQ(timings.cholesky_attempts, 13);
  // The indefinite one again, after the unshifted one: no shift fails, rung 9 (just below
  // the last shifted rung) fails, 10 factors.
  f = solver.factorize(indefinite, true);
  EXPECT_NEAR(f.shift, 1.1, 1e-9);
  EXPECT_EQ(timings.cholesky_attempts, 16);
  // One that factors a rung lower (9, shift 0.195; mean diagonal 1.95) but not two (8,
  // 0.0195; lowest eigenvalue -0.046): 9 factors, 8 fails. The search ends on a failure and
  // keeps the factor of its success, without computing it a third time.
  const SparseMatrix milder = laplacian(50, -0.05);
  f = solver.factorize(milder, true);
  EXPECT_NEAR(f.shift, 0.195, 1e-9);
  EXPECT_EQ(timings.cholesky_attempts, 18);
  const VectorXd rhs = random_vector(50, 4);
  VectorXd held;
  ASSERT_TRUE(solver.solve(rhs, &held).ok);
  const Eigen::MatrixXd shifted =
      Eigen::MatrixXd(milder) + f.shift * Eigen::MatrixXd::Identity(50, 50);
  EXPECT_LT((shifted * held - rhs).norm(), 1e-10 * rhs.norm());
  // Along any sequence the shift is the lowest rung that factors (every rung tried from the
  // bottom), and the factor the one of a solver without history, here for matrices needing
  // anything from no shift to the top rungs.
  for (const double offset :
       {-0.5, -0.45, -1e-3, 0.1, -2.0, -1e-6, -0.9, -0.05, -1e-3, -3.0, -1e-9, 0.5, -0.3, -0.31}) {
    const SparseMatrix a = laplacian(50, offset);
    LinearSolver fresh;
    const LinearSolveReport expected = fresh.factorize(a, true);
    f = solver.factorize(a, true);
    EXPECT_EQ(f.used_lu ? -1.0 : f.shift, lowest_factoring_shift(a)) << offset;
    ASSERT_EQ(f.ok, expected.ok) << offset;
    EXPECT_EQ(f.shift, expected.shift) << offset;
    EXPECT_EQ(f.positive_definite, expected.positive_definite) << offset;
    EXPECT_EQ(f.used_lu, expected.used_lu) << offset;
    const VectorXd b = random_vector(50, 3);
    VectorXd x, y;
    ASSERT_TRUE(solver.solve(b, &x).ok);
    ASSERT_TRUE(fresh.solve(b, &y).ok);
    EXPECT_EQ((x - y).norm(), 0.0) << offset;  // the same factor
  }
}

// Factors non-symmetric `a` (its symmetric part) and solves a x = b by GMRES: ok, with some
// iterations, a residual within residual_tolerance ||b|| and x within error_tolerance of the
// dense LU solution. Returns the report.
LinearSolveReport expect_gmres_solves(LinearSolver* solver, const SparseMatrix& a,
                                      const VectorXd& b, double residual_tolerance,
                                      double error_tolerance) {
  EXPECT_TRUE(solver->factorize(a, false).ok);
  VectorXd x;
  const LinearSolveReport r = solver->solve(b, &x);
  EXPECT_TRUE(r.ok);
  if (!r.ok) return r;
  EXPECT_GT(r.gmres_iterations, 0);
  EXPECT_LT((a * x - b).norm(), residual_tolerance * b.norm());
  const Eigen::VectorXd dense = Eigen::MatrixXd(a).lu().solve(b);
  EXPECT_LT((x - dense).norm(), error_tolerance * dense.norm());
  return r;
}

TEST(LinearSolver, NonSymmetricSolvedByPreconditionedGmres) {
  const int n = 300;
  LinearSolver solver;
  expect_gmres_solves(&solver, with_skew(laplacian(n, 0.05), 7, 0.3), random_vector(n, 3), 1e-9,
                      1e-8);
}

// GMRES (classical Gram-Schmidt with a second pass when needed, products on a row-major
// copy) solves a 2D problem with a strong skew part to the tight default tolerance (1e-12).
TEST(LinearSolver, GmresReachesTheTightToleranceOnA2dProblem) {
  const SparseMatrix a = with_skew(grid_laplacian(30, 0.01), 3, 0.4);
  const VectorXd b = random_vector(900, 6);
  LinearSolver solver;
  const LinearSolveReport r = expect_gmres_solves(&solver, a, b, 1e-11, 1e-9);
  EXPECT_LT(r.gmres_iterations, 60);
  // The symmetric part's factor solves in double precision.
  const Eigen::MatrixXd full = Eigen::MatrixXd(a);
  const Eigen::VectorXd expected = (0.5 * (full + full.transpose())).llt().solve(b);
  EXPECT_LT((solver.solve_symmetric_part(b) - expected).norm(), 1e-12 * expected.norm());
}

// A later matrix solved with the factorization held (of an earlier one) as GMRES's
// preconditioner: to the tolerance asked when it converges within the iterations allowed,
// reported not ok when it does not, or with no factorization held.
TEST(LinearSolver, HeldFactorPreconditionsALaterMatrix) {
  const int n = 300;
  const SparseMatrix earlier = with_skew(laplacian(n, 0.05), 7, 0.3);
  const SparseMatrix later = with_skew(laplacian(n, 0.06), 5, 0.35);
  const VectorXd b = random_vector(n, 4);
  LinearSolver solver;
  VectorXd x;
  EXPECT_FALSE(solver.solve_with_held_factor(later, b, &x, 1e-10, 100).ok);
  ASSERT_TRUE(solver.factorize(earlier, false).ok);
  const LinearSolveReport r = solver.solve_with_held_factor(later, b, &x, 1e-10, 100);
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.gmres_iterations, 0);
  EXPECT_LE(r.gmres_iterations, 100);
  EXPECT_LT((later * x - b).norm(), 1e-10 * b.norm());
  const Eigen::VectorXd dense = Eigen::MatrixXd(later).lu().solve(b);
  EXPECT_LT((x - dense).norm(), 1e-8 * dense.norm());
  // Two iterations do not reach 1e-10 on a matrix the factor does not match.
  EXPECT_FALSE(solver.solve_with_held_factor(later, b, &x, 1e-10, 2).ok);
  // The factorization held is unchanged: solve() still solves the earlier matrix.
  ASSERT_TRUE(solver.solve(b, &x).ok);
  EXPECT_LT((earlier * x - b).norm(), 1e-9 * b.norm());
}

// The preconditioner factors (A + A^T) / 2: both when every entry of A has its mirror
// (the tangents; one pass over A) and when some do not (a general sum).
TEST(LinearSolver, NonSymmetricMatrixFactorsItsSymmetricPart) {
  const int n = 60;
  const SparseMatrix mirrored = with_skew(laplacian(n, 0.05), 5, 0.3);
  Triplets one_sided;
  one_sided.emplace_back(3, 17, 0.2);    // above the diagonal, nothing at (17, 3)
  one_sided.emplace_back(40, 22, -0.1);  // below, nothing at (22, 40)
  SparseMatrix extra(n, n);
  extra.setFromTriplets(one_sided.begin(), one_sided.end());
  const SparseMatrix unmirrored = mirrored + extra;
  for (const SparseMatrix* a : {&mirrored, &unmirrored}) {
    LinearSolver solver;
    const LinearSolveReport f = solver.factorize(*a, false);
    ASSERT_TRUE(f.ok);
    ASSERT_TRUE(f.positive_definite);
    const VectorXd b = random_vector(n, 5);
    const Eigen::MatrixXd dense = Eigen::MatrixXd(*a);
    const Eigen::VectorXd expected = (0.5 * (dense + dense.transpose())).llt().solve(b);
    EXPECT_LT((solver.solve_symmetric_part(b) - expected).norm(), 1e-12 * expected.norm());
  }
}

// The factorization and the solves run serial (CHOLMOD's teams and OpenBLAS on one thread)
// and hand the caller's OpenMP settings back: the terms' loops after them keep their threads.
TEST(LinearSolver, RunsSerialAndRestoresTheCallersThreadSettings) {
  const int saved_threads = omp_get_max_threads();
  const int saved_levels = omp_get_max_active_levels();
  omp_set_num_threads(2);
  omp_set_max_active_levels(2);
  const int n = 300;
  const SparseMatrix a = with_skew(laplacian(n, -0.5), 5, 0.2);  // indefinite: shifted
  const VectorXd b = random_vector(n, 5);
  LinearSolver solver;
  const LinearSolveReport f = solver.factorize(a, false);
  ASSERT_TRUE(f.ok);
  EXPECT_GT(f.shift, 0.0);
  EXPECT_EQ(omp_get_max_threads(), 2);
  EXPECT_EQ(omp_get_max_active_levels(), 2);
  VectorXd x;
  ASSERT_TRUE(solver.solve(b, &x).ok);
  EXPECT_LT((a * x - b).norm(), 1e-9 * b.norm());
  EXPECT_EQ(omp_get_max_threads(), 2);
  EXPECT_EQ(omp_get_max_active_levels(), 2);
  const VectorXd y = solver.solve_symmetric_part(b);
  EXPECT_TRUE(y.allFinite());
  EXPECT_EQ(omp_get_max_threads(), 2);
  EXPECT_EQ(omp_get_max_active_levels(), 2);
  omp_set_num_threads(saved_threads);
  omp_set_max_active_levels(saved_levels);
}

}  // namespace
}  // namespace valveplan::fem
