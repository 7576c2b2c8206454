// Two parallel flat sheets in contact (fem/terms/contact_term.hpp): the traction on the
// central region against the closed form T(d) = 2 pi d C1 (R_out - d)^3 / 3, the 100 mmHg
// calibration, the w_tol cut, the step limit against tunnelling, and thread independence.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "fem/core/check.hpp"
#include "fem/terms/contact_term.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::fem {
namespace {

using test::TwoSheets;

struct CentralTraction {
  double mean = 0.0;           ///< mean z-traction of upper-sheet Gauss points [MPa]
  double largest_error = 0.0;  ///< largest relative deviation of one point from `expected`
  double nodal = 0.0;          ///< -dE/dz summed over central upper nodes / their area [MPa]
};

/// Traction on the upper sheet's central region |x|, |y| <= half_width, from the traction
/// output and from the gradient (nodal forces over the nodes' tributary area h^2).
CentralTraction central_traction(const TwoSheets& sheets, const ContactTerm& term,
                                 const VectorXd& x, double half_width, double h, double expected) {
  CentralTraction out;
  const std::vector<ContactPointTraction> tractions = term.contact_tractions(x);
  const std::vector<Vec3> positions = term.gauss_point_positions(x);
  int count = 0;
  for (std::size_t i = 0; i < tractions.size(); ++i) {
    if (tractions[i].surface != 1) continue;
    if (std::abs(positions[i].x()) > half_width || std::abs(positions[i].y()) > half_width)
      continue;
    out.mean += tractions[i].traction.z();
    out.largest_error =
        std::max(out.largest_error, std::abs(tractions[i].traction.z() / expected - 1.0));
    ++count;
  }
  out.mean /= count;
  VectorXd gradient = VectorXd::Zero(x.size());
  term.evaluate(x, &gradient, nullptr);
  double force = 0.0;
  int nodes = 0;
  for (int node = sheets.upper_first_node; node < sheets.mesh.node_count(); ++node) {
    const Vec3 p = node_position(x, node);
    if (std::abs(p.x()) > half_width + 1e-9 || std::abs(p.y()) > half_width + 1e-9) continue;
    force -= gradient[3 * node + 2];
    ++nodes;
  }
  out.nodal = force / (nodes * h * h);
  return out;
}

TEST(ContactSheets, CentralTractionMatchesParallelSheetFormula) {
  const TwoSheets sheets(24, 6.0, false);  // element size 0.25 mm
  ContactParameters parameters;
  parameters.w_tol = 0.0;  // the closed form integrates the whole disc r < R_out
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
  for (double gap : {0.25, 0.3, 0.4}) {
    const VectorXd x = sheets.state(gap);
    term.update_state(x);
    const double expected = term.potential().parallel_sheet_traction(gap);
    const CentralTraction t = central_traction(sheets, term, x, 1.5, 0.25, expected);
    std::printf(
        "d = %.2f mm: T = %.6f MPa, Gauss-point mean %.6f (%+.3f %%), worst point "
        "%.3f %%, nodal %.6f (%+.3f %%)\n",
        gap, expected, t.mean, 100.0 * (t.mean / expected - 1.0), 100.0 * t.largest_error, t.nodal,
        100.0 * (t.nodal / expected - 1.0));
    EXPECT_NEAR(t.mean / expected, 1.0, 0.02) << "d = " << gap;
    EXPECT_LT(t.largest_error, 0.02) << "d = " << gap;
    EXPECT_NEAR(t.nodal / expected, 1.0, 0.02) << "d = " << gap;
  }
}

TEST(ContactSheets, TriangleSheetsMatchTheFormulaToo) {
  const TwoSheets sheets(24, 6.0, true);
  ContactParameters parameters;
  parameters.w_tol = 0.0;
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
  const VectorXd x = sheets.state(0.3);
  term.update_state(x);
  const double expected = term.potential().parallel_sheet_traction(0.3);
  const CentralTraction t = central_traction(sheets, term, x, 1.5, 0.25, expected);
  std::printf("tri3, d = 0.30 mm: mean %+.3f %%, worst point %.3f %%, nodal %+.3f %%\n",
              100.0 * (t.mean / expected - 1.0), 100.0 * t.largest_error,
              100.0 * (t.nodal / expected - 1.0));
  EXPECT_NEAR(t.mean / expected, 1.0, 0.02);
  EXPECT_NEAR(t.nodal / expected, 1.0, 0.02);
}

// On 1 mm elements (the valves' default) the 2 x 2 rule samples the partner sheet at
// ~0.5 mm, the force law's whole range R_out: the traction then depends on how the two
// sheets' Gauss points line up. Higher contact quadrature resolves it.
TEST(ContactSheets, CoarseElementsNeedAHigherQuadratureForTheTraction) {
  const TwoSheets sheets(8, 8.0, false);  // element size 1 mm
  std::vector<double> worst;
  for (const int order : {2, 3, 4}) {
    ContactParameters parameters;
    parameters.w_tol = 0.0;
    parameters.quadrature = order;
    ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
    double largest = 0.0;
    for (const Vec3& shift : {Vec3(0.0, 0.0, 0.0), Vec3(0.5, 0.0, 0.0), Vec3(0.3, 0.2, 0.0)}) {
      const VectorXd x = sheets.state(0.3, shift);
      term.update_state(x);
      const double expected = term.potential().parallel_sheet_traction(0.3);
      const CentralTraction t = central_traction(sheets, term, x, 1.5, 1.0, expected);
      largest = std::max(largest, std::abs(t.mean / expected - 1.0));
    }
    std::printf("quadrature %d: mean traction of the central points off by up to %.2f %%\n",
                order, 100.0 * largest);
    worst.push_back(largest);
  }
  EXPECT_GT(worst[0], 0.05);
  EXPECT_LT(worst[1], worst[0]);
  EXPECT_LT(worst[2], worst[1]);
}

// Each rule integrates the reference area exactly, whatever the order.
TEST(ContactSheets, QuadratureWeightsSumToTheArea) {
  for (const bool triangles : {false, true}) {
    const TwoSheets sheets(3, 6.0, triangles);
    for (const int order : {2, 3, 4}) {
      ContactParameters parameters;
      parameters.quadrature = order;
      const ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
      double area = 0.0;
      for (const ContactGaussPoint& point : term.gauss_points()) area += point.weight;
      EXPECT_NEAR(area, 2.0 * 36.0, 1e-12) << "order " << order << " triangles " << triangles;
    }
  }
  // Automatic (0): from the element size h, n = clamp(ceil(2 h / R_out), 2, 4).
  for (const auto& [cells, quad_points] : {std::pair{3, 16u}, std::pair{8, 9u}, std::pair{24, 4u}}) {
    const TwoSheets sheets(cells, 6.0, false);  // h = 2, 0.75, 0.25 mm
    const ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
    EXPECT_EQ(term.gauss_points().size(), 2u * cells * cells * quad_points) << cells;
  }
  ContactParameters bad;
  bad.quadrature = 5;
  EXPECT_THROW(bad.validate(), ConfigError);
}

TEST(ContactSheets, DefaultParametersHoldSystolicPressureAtPointThreeMillimetres) {
  const TwoSheets sheets(24, 6.0, false);
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const VectorXd x = sheets.state(0.3);
  term.update_state(x);
  const double expected = term.potential().parallel_sheet_traction(0.3);
  const CentralTraction t = central_traction(sheets, term, x, 1.5, 0.25, expected);
  std::printf("defaults, d = 0.30 mm: %.3f kPa (formula %.3f kPa, 100 mmHg = 13.332 kPa)\n",
              1e3 * t.mean, 1e3 * expected);
  EXPECT_NEAR(t.mean / expected, 1.0, 0.02);  // w_tol = 0.6 cuts at d / 0.6 = R_out: no cut
  EXPECT_NEAR(t.mean / 0.013332, 1.0, 0.03);
  // Contact area: every Gauss point of both sheets sees the other sheet.
  const double area = contact_area(term.contact_tractions(x));
  EXPECT_NEAR(area, 2.0 * 36.0, 1e-9);
  EXPECT_NEAR(contact_area(term.contact_tractions(sheets.state(0.6))), 0.0, 0.0);
}

TEST(ContactSheets, NormalToleranceCutsObliquePairs) {
  // At d = 0.25 the test |d^ . n| >= 0.6 drops pairs beyond r = d / 0.6 = 0.417 mm:
  // T = 2 pi d (Phi(d) - Phi(d / w_tol)), 3.7 % below the uncut traction.
  const TwoSheets sheets(24, 6.0, false);
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const double gap = 0.25;
  const VectorXd x = sheets.state(gap);
  term.update_state(x);
  const ContactPotential& potential = term.potential();
  const double uncut = potential.parallel_sheet_traction(gap);
  const double cut = 2.0 * std::numbers::pi * gap *
                     (potential.radial(gap).value - potential.radial(gap / 0.6).value);
  const CentralTraction t = central_traction(sheets, term, x, 1.5, 0.25, cut);
  std::printf("w_tol 0.6, d = 0.25 mm: mean %.6f, cut formula %.6f (%+.3f %%), uncut %.6f\n",
              t.mean, cut, 100.0 * (t.mean / cut - 1.0), uncut);
  EXPECT_NEAR(t.mean / cut, 1.0, 0.03);
  EXPECT_LT(t.mean, 0.985 * uncut);
}

TEST(ContactSheets, StepThroughTheOtherSheetIsCutShortOnItsSide) {
  const TwoSheets sheets(8, 2.0, false);
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const VectorXd x0 = sheets.state(0.4);
  const VectorXd x1 = sheets.state(-1.0);
  term.update_state(x0);
  const double alpha = term.max_step(x0, x1);
  // Directly opposed pairs close 0.4 -> 0.2 (half) at t = 0.2 / 1.4; the tangent-plane rule
  // gives half of the crossing time 0.4 / 1.4: both 1/7.
  EXPECT_NEAR(alpha, 1.0 / 7.0, 1e-12);
  const VectorXd x = x0 + alpha * (x1 - x0);
  for (int node = sheets.upper_first_node; node < sheets.mesh.node_count(); ++node)
    EXPECT_GT(x[3 * node + 2], 0.19);
  EXPECT_TRUE(std::isfinite(term.evaluate(x, nullptr, nullptr)));
  EXPECT_GT(term.evaluate(x, nullptr, nullptr), term.evaluate(x0, nullptr, nullptr));
  // Upward (separating) step and a modest approach are not limited.
  EXPECT_EQ(term.max_step(x0, sheets.state(2.0)), 1.0);
  EXPECT_EQ(term.max_step(x0, sheets.state(0.3)), 1.0);
  // Starting out of range (0.8 mm) and jumping through: pairs may close to R_out / 2 only.
  const double from_far = term.max_step(sheets.state(0.8), x1);
  EXPECT_LT(from_far, 1.0);
  const VectorXd y = sheets.state(0.8) + from_far * (x1 - sheets.state(0.8));
  EXPECT_GT(y[3 * sheets.upper_first_node + 2], 0.2);
}

TEST(ContactSheets, TangentialSlideIsNotLimited) {
  const TwoSheets sheets(8, 2.0, false);
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const VectorXd x0 = sheets.state(0.3);
  term.update_state(x0);
  EXPECT_EQ(term.max_step(x0, sheets.state(0.3, Vec3(0.2, 0.0, 0.0))), 1.0);
  EXPECT_EQ(term.max_step(x0, sheets.state(0.3, Vec3(1.0, 0.7, 0.0))), 1.0);
  EXPECT_EQ(term.max_step(x0, x0), 1.0);
}

TEST(ContactSheets, ResultDoesNotDependOnThreadCount) {
  const TwoSheets sheets(16, 4.0, true);  // 1024 elements: the parallel path runs
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  VectorXd x = sheets.state(0.27, Vec3(0.03, 0.05, 0.0));
  term.update_state(x);
  const int threads = omp_get_max_threads();
  auto run = [&](int count, VectorXd* gradient) {
    omp_set_num_threads(count);
    *gradient = VectorXd::Zero(x.size());
    Triplets hessian;
    const double value = term.evaluate(x, gradient, &hessian);
    SparseMatrix matrix(x.size(), x.size());
    matrix.setFromTriplets(hessian.begin(), hessian.end());
    return std::make_pair(value, matrix);
  };
  VectorXd g1, g2;
  const auto [e1, h1] = run(1, &g1);
  const auto [e2, h2] = run(2, &g2);
  omp_set_num_threads(threads);
  EXPECT_GT(e1, 0.0);
  EXPECT_NEAR(e1, e2, 1e-14 * e1);
  EXPECT_LT((g1 - g2).norm(), 1e-13 * g1.norm());
  EXPECT_LT((h1 - h2).norm(), 1e-13 * h1.norm());
  // Action and reaction: the contact forces on the two sheets sum to zero.
  Vec3 total = Vec3::Zero();
  for (int node = 0; node < sheets.mesh.node_count(); ++node) total += g1.segment<3>(3 * node);
  EXPECT_LT(total.norm(), 1e-12 * g1.norm());
}

/// Energy, gradient and Hessian (as one sparse matrix) of `term` at x.
struct Evaluation {
  double value = 0.0;
  VectorXd gradient;
  SparseMatrix hessian;
};
Evaluation evaluate_all(const ContactTerm& term, const VectorXd& x) {
  Evaluation e;
  e.gradient = VectorXd::Zero(x.size());
  Triplets triplets;
  e.value = term.evaluate(x, &e.gradient, &triplets);
  e.hessian.resize(x.size(), x.size());
  e.hessian.setFromTriplets(triplets.begin(), triplets.end());
  return e;
}

TEST(ContactSheets, CandidateListGivesTheSpatialHashsResults) {
  const TwoSheets sheets(16, 4.0, true);
  ContactTerm listed(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  ContactTerm hashed(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  hashed.set_candidate_skin(0.0);
  const VectorXd x0 = sheets.state(0.35, Vec3(0.03, 0.05, 0.0));
  listed.update_state(x0);
  hashed.update_state(x0);
  // Points moved by up to 0.05 mm, and a sheet tilted by 0.06 mm over its width (pairs come
  // within range and some fail the normal test at x0, so update_iterate admits pairs).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.025, 0.025);
  VectorXd x = x0;
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += noise(rng);
  for (int node = sheets.upper_first_node; node < sheets.mesh.node_count(); ++node)
    x[3 * node + 2] -= 0.015 * sheets.mesh.nodes[node].x();
  ASSERT_TRUE(listed.candidates_cover(x));
  ASSERT_FALSE(hashed.candidates_cover(x));
  EXPECT_EQ(listed.update_iterate(x), hashed.update_iterate(x));
  const auto same = [](const Evaluation& a, const Evaluation& b) {
    EXPECT_GT(b.value, 0.0);
    EXPECT_NEAR(a.value, b.value, 1e-13 * b.value);
    EXPECT_LT((a.gradient - b.gradient).norm(), 1e-13 * b.gradient.norm());
    EXPECT_LT((a.hessian - b.hessian).norm(), 1e-13 * b.hessian.norm());
  };
  same(evaluate_all(listed, x), evaluate_all(hashed, x));
  // A step within the skin (the list) and one beyond it (the hash in both).
  VectorXd step = VectorXd::Zero(x.size());
  for (int node = sheets.upper_first_node; node < sheets.mesh.node_count(); ++node)
    step[3 * node + 2] = -0.05;
  ASSERT_TRUE(listed.candidates_cover(x + step));
  EXPECT_EQ(listed.max_step(x, x + step), hashed.max_step(x, x + step));
  const VectorXd through = sheets.state(-1.0);
  const double limit = hashed.max_step(x, through);
  EXPECT_LT(limit, 1.0);
  EXPECT_EQ(listed.max_step(x, through), limit);
  // One node of the upper sheet thrown through the lower one: its points leave the skin,
  // the others stay listed (their pairs from the list, the thrown ones' by the hash).
  VectorXd poke = x;
  poke[3 * (sheets.upper_first_node + 17 * 8 + 8) + 2] -= 1.0;
  ASSERT_FALSE(listed.candidates_cover(poke));
  const double poked = hashed.max_step(x, poke);
  EXPECT_LT(poked, 1.0);
  EXPECT_EQ(listed.max_step(x, poke), poked);
  // States beyond the skin fall back to the hash.
  const VectorXd far = sheets.state(0.3, Vec3(0.3, 0.0, 0.0));
  ASSERT_FALSE(listed.candidates_cover(far));
  same(evaluate_all(listed, far), evaluate_all(hashed, far));
}

TEST(ContactSheets, CandidateListHoldsPairsThatBothCloseInByTheSkin) {
  // From 0.95 mm apart (beyond R_out + skin, within R_out + 2 skin) each sheet moves 0.96
  // skin towards the other: now 0.47 mm apart, every pair in range, still covered.
  const TwoSheets sheets(8, 2.0, false);
  const ContactParameters parameters;
  const double skin = ContactTerm::candidate_skin_fraction * parameters.r_out;
  const double start = parameters.r_out + 1.8 * skin, move = 0.96 * skin;
  ContactTerm listed(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
  ContactTerm hashed(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
  hashed.set_candidate_skin(0.0);
  const VectorXd x0 = sheets.state(start);
  listed.update_state(x0);
  hashed.update_state(x0);
  VectorXd x = sheets.state(start - move);
  for (int node = 0; node < sheets.upper_first_node; ++node) x[3 * node + 2] += move;
  ASSERT_LT(start - 2.0 * move, parameters.r_out);
  ASSERT_TRUE(listed.candidates_cover(x));
  const Evaluation a = evaluate_all(listed, x), b = evaluate_all(hashed, x);
  EXPECT_GT(b.value, 0.0);
  EXPECT_NEAR(a.value, b.value, 1e-13 * b.value);
  EXPECT_LT((a.gradient - b.gradient).norm(), 1e-13 * b.gradient.norm());
  // The straight step there from x0 is limited the same way.
  EXPECT_EQ(listed.max_step(x0, x), hashed.max_step(x0, x));
}

TEST(ContactSheets, ElementPairsCountTheirObliquePairsToo) {
  // One quad per sheet, 0.6 mm square, the upper one 0.25 mm above and shifted 0.4 mm
  // along x. Pairs of points 0.33-0.43 mm apart along the sheets are within R_out but
  // outside the w_tol cone (|d^ . n| < 0.6), while points near the overlap's middle face
  // each other. So the element pair is admitted, and every pair of its points in range
  // counts (rule 4), the oblique ones too.
  const double h = 0.6, gap = 0.25, shift = 0.4;
  Mesh mesh;
  const std::vector<int> lower = test::append_sheet(&mesh, Vec3(-0.5 * h, -0.5 * h, 0.0),
                                                    Vec3(h, 0, 0), Vec3(0, h, 0), 1, 1, false);
  const int upper_first_node = mesh.node_count();
  const std::vector<int> upper = test::append_sheet(&mesh, Vec3(-0.5 * h, -0.5 * h, 5.0),
                                                    Vec3(h, 0, 0), Vec3(0, h, 0), 1, 1, false);
  VectorXd x = mesh.reference_positions();
  for (int node = upper_first_node; node < mesh.node_count(); ++node) {
    x[3 * node] += shift;
    x[3 * node + 2] = gap;
  }
  ContactParameters parameters;
  parameters.selection = ContactPairSelection::elements;
  ContactTerm term(mesh, {lower, upper}, false, parameters);
  term.update_state(x);
  const std::vector<Vec3> y = term.gauss_point_positions(x);
  const std::vector<ContactGaussPoint>& points = term.gauss_points();
  double all_in_range = 0.0, facing_only = 0.0;
  int in_range = 0, oblique = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (points[i].surface != 0 || points[j].surface != 1) continue;
      const Vec3 d = y[i] - y[j];
      const double r = d.norm();
      if (r >= parameters.r_out) continue;
      const double e = points[i].weight * points[j].weight * term.potential().radial(r).value;
      all_in_range += e;
      ++in_range;
      if (std::abs(d.z()) / r >= parameters.w_tol)
        facing_only += e;
      else
        ++oblique;
      EXPECT_TRUE(term.admissible_pair(static_cast<int>(i), static_cast<int>(j)));
    }
  EXPECT_GT(oblique, 0);
  EXPECT_GT(all_in_range, 1.001 * facing_only);  // the oblique pairs add ~0.8 %
  EXPECT_NEAR(term.evaluate(x, nullptr, nullptr), all_in_range, 1e-12 * all_in_range);
  EXPECT_EQ(term.active_pairs(x).size(), static_cast<std::size_t>(in_range));
  // Selected by points, only the facing pairs count.
  ContactTerm by_points(mesh, {lower, upper}, false, ContactParameters{});
  by_points.update_state(x);
  EXPECT_NEAR(by_points.evaluate(x, nullptr, nullptr), facing_only, 1e-12 * facing_only);
  EXPECT_EQ(by_points.active_pairs(x).size(), static_cast<std::size_t>(in_range - oblique));
}

TEST(ContactSheets, ElementPairsAreAdmittedWithinRout) {
  const TwoSheets sheets(4, 2.0, false);
  ContactParameters parameters;
  parameters.selection = ContactPairSelection::elements;
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
  const VectorXd near = sheets.state(0.3);
  const double closed = [&] {
    ContactTerm accepted(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
    accepted.update_state(near);
    return accepted.evaluate(near, nullptr, nullptr);
  }();
  ASSERT_GT(closed, 0.0);
  // Accepted just within R_out: the points nearly above one another face within range, so
  // some element pairs are admitted; an iterate at the near state admits the rest.
  term.update_state(sheets.state(0.95 * parameters.r_out));
  const double some = term.evaluate(near, nullptr, nullptr);
  EXPECT_GT(some, 0.0);
  EXPECT_LT(some, closed);
  EXPECT_TRUE(term.update_iterate(near));
  EXPECT_NEAR(term.evaluate(near, nullptr, nullptr), closed, 1e-12 * closed);
  // Accepted beyond it: nothing is admitted until an iterate within R_out.
  term.update_state(sheets.state(1.05 * parameters.r_out));
  EXPECT_EQ(term.evaluate(near, nullptr, nullptr), 0.0);
  EXPECT_FALSE(term.update_iterate(sheets.state(1.02 * parameters.r_out)));
  EXPECT_TRUE(term.update_iterate(near));
  EXPECT_NEAR(term.evaluate(near, nullptr, nullptr), closed, 1e-12 * closed);
  term.restart_increment();
  EXPECT_EQ(term.evaluate(near, nullptr, nullptr), 0.0);
}

}  // namespace
}  // namespace valveplan::fem
