// The terms' history (EnergyTerm::history / restore_history): the contact pair filter an
// accepted state was solved under, and the bending term's unwrapped hinge angles. A term
// given another's history gives the energy the other gave under it, although the filter
// it formed itself at that state differs; histories that do not fit are refused by key.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/core/check.hpp"
#include "fem/terms/bending_term.hpp"
#include "fem/terms/contact_term.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::fem {
namespace {

// Two 3 x 3 mm sheets of 0.5 mm quads, built 5 mm apart: at the reference every pair of
// their Gauss points faces (|d^.n| >= 5 / sqrt(5^2 + 18) > 0.6).
test::TwoSheets two_sheets() { return test::TwoSheets(6, 3.0, false); }

double energy(const ContactTerm& term, const VectorXd& x, VectorXd* gradient) {
  *gradient = VectorXd::Zero(x.size());
  return term.evaluate(x, gradient, nullptr);
}

TEST(ContactHistory, ARestoredFilterGivesTheEnergyTheStateWasSolvedUnder) {
  const test::TwoSheets sheets = two_sheets();
  ContactTerm solved(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  // 0.2 mm apart and slid 0.3 mm: pairs offset by 0.27-0.46 mm in the plane are within
  // R_out (0.5) but oblique (|d^.n| < 0.6) there. They faced at the reference.
  const VectorXd x = sheets.state(0.2, Vec3(0.3, 0.0, 0.0));
  VectorXd gradient_before, gradient_after, gradient;
  const double before = energy(solved, x, &gradient_before);  // under the reference filter
  const TermHistory reference = solved.history();
  solved.update_state(x);  // the filter formed at x drops the oblique pairs
  const double after = energy(solved, x, &gradient_after);
  ASSERT_GT(before, 0.0);
  EXPECT_LT(after, 0.95 * before) << "the test needs a filter that changes at x";
  // history() is the filter x was solved under, the reference's: the same as before.
  const TermHistory history = solved.history();
  EXPECT_EQ(history.reals, reference.reals);
  EXPECT_EQ(history.integers, reference.integers);
  ASSERT_EQ(history.reals.size(), 6 * solved.gauss_points().size());
  EXPECT_EQ(history.integers.front(), 0);  // point selection

  ContactTerm restarted(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  restarted.update_state(x);
  EXPECT_NEAR(energy(restarted, x, &gradient), after, 1e-12 * after);
  restarted.restore_history(history);
  EXPECT_NEAR(energy(restarted, x, &gradient), before, 1e-12 * before);
  EXPECT_LT((gradient - gradient_before).norm(), 1e-12 * gradient_before.norm());
  // Kept through a retried increment, as an accepted state's filter.
  restarted.restart_increment();
  EXPECT_NEAR(energy(restarted, x, &gradient), before, 1e-12 * before);
  EXPECT_EQ(restarted.history().reals, history.reals);
}

TEST(ContactHistory, AdmissionsAtIteratesAreCarriedAndHistoriesThatDoNotFitAreRefused) {
  const test::TwoSheets sheets = two_sheets();
  ContactParameters elements;
  elements.selection = ContactPairSelection::elements;
  ContactTerm solved(sheets.mesh, {sheets.lower, sheets.upper}, false, elements);
  // Accepted far apart and slid beyond facing, then an iterate close and aligned admits.
  const VectorXd far = sheets.state(5.0, Vec3(4.0, 0.0, 0.0)), close = sheets.state(0.2);
  solved.update_state(far);
  VectorXd gradient;
  EXPECT_EQ(energy(solved, close, &gradient), 0.0);  // no pair passes the filter of `far`
  ASSERT_TRUE(solved.update_iterate(close));
  const double admitted = energy(solved, close, &gradient);
  ASSERT_GT(admitted, 0.0);
  solved.update_state(sheets.state(5.0, Vec3(4.0, 0.0, 0.0)));
  const TermHistory history = solved.history();
  EXPECT_EQ(history.integers.front(), 1);
  EXPECT_GT(history.integers.size(), 1u);  // the admitted element pairs

  ContactTerm restarted(sheets.mesh, {sheets.lower, sheets.upper}, false, elements);
  restarted.update_state(far);
  EXPECT_EQ(energy(restarted, close, &gradient), 0.0);
  restarted.restore_history(history);
  EXPECT_NEAR(energy(restarted, close, &gradient), admitted, 1e-12 * admitted);

  const auto refused = [](ContactTerm& term, const TermHistory& bad) {
    EXPECT_EQ(test::config_error_key([&] { term.restore_history(bad); }), "start.history");
  };
  TermHistory short_reals = history;
  short_reals.reals.pop_back();
  refused(restarted, short_reals);
  TermHistory out_of_range = history;
  out_of_range.integers.back() = 10000;
  refused(restarted, out_of_range);
  ContactTerm points(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  refused(points, history);  // another selection
}

TEST(BendingHistory, TheUnwrappedAnglesAreCarried) {
  // A strip of two quads folded about their shared edge.
  Mesh mesh;
  test::append_sheet(&mesh, Vec3::Zero(), Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.0, 0.0), 2, 1);
  const std::vector<int> shells = test::all_shells(mesh);
  BendingTerm folded(mesh, shells, 0.396, 1.0, 0.5);
  VectorXd x = mesh.reference_positions();
  for (int node : {2, 5}) x[3 * node + 2] = 0.8;  // the far column lifted: a fold of ~39 deg
  folded.update_state(x);
  const TermHistory history = folded.history();
  ASSERT_EQ(static_cast<int>(history.reals.size()), folded.hinge_count());
  EXPECT_TRUE(history.integers.empty());
  const std::vector<double> changes = folded.hinge_angle_changes(x);
  for (std::size_t k = 0; k < changes.size(); ++k) EXPECT_DOUBLE_EQ(history.reals[k], changes[k]);
  BendingTerm restarted(mesh, shells, 0.396, 1.0, 0.5);
  EXPECT_NE(restarted.history().reals, history.reals);
  restarted.restore_history(history);
  EXPECT_EQ(restarted.history().reals, history.reals);
  TermHistory wrong = history;
  wrong.reals.push_back(0.0);
  EXPECT_THROW(restarted.restore_history(wrong), ConfigError);
}

}  // namespace
}  // namespace valveplan::fem
