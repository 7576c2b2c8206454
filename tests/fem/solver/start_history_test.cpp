// A run started from a converged state with the terms' history it was solved under
// (SimulationStart::history, SimulationResult::history): two sheets pressed together by
// pressure, started again at the end with their history, are in balance (no Newton
// iteration) at the same state; started under 10 % more pressure they reach the cold run's
// equilibrium at that pressure in fewer iterations; a history of another model is refused,
// by its size or its terms' names.
#include <gtest/gtest.h>

#include "fem/solver/simulation.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

TEST(StartHistory, AClosedContactStateStartsInBalanceWithItsHistory) {
  const Mesh mesh = test::parallel_sheets_mesh(2.0, 0.125, 0.45, ElementShape::quad);
  const Scenario scenario = test::parallel_sheets_scenario(13.332);
  const SimulationResult cold = simulate(scenario, mesh);
  ASSERT_TRUE(cold.converged) << cold.message;
  ASSERT_FALSE(cold.history.empty());
  ASSERT_GT(cold.newton_iterations, 3);

  SimulationStart start{cold.positions.back(), 1.0, cold.history};
  const SimulationResult again = simulate(scenario, mesh, {}, &start);
  ASSERT_TRUE(again.converged) << again.message;
  EXPECT_EQ(again.newton_iterations, 0);
  EXPECT_EQ((again.positions.back() - cold.positions.back()).lpNorm<Eigen::Infinity>(), 0.0);
  ASSERT_EQ(again.history.size(), cold.history.size());
  for (std::size_t k = 0; k < cold.history.size(); ++k) {
    EXPECT_EQ(again.history[k].reals, cold.history[k].reals) << k;
    EXPECT_EQ(again.history[k].integers, cold.history[k].integers) << k;
  }

  // Warm: 10 % more pressure from the closed state, against the ramp to it.
  const Scenario harder = test::parallel_sheets_scenario(1.1 * 13.332);
  const SimulationResult ramp = simulate(harder, mesh);
  ASSERT_TRUE(ramp.converged) << ramp.message;
  const SimulationResult warm = simulate(harder, mesh, {}, &start);
  ASSERT_TRUE(warm.converged) << warm.message;
  EXPECT_LT(warm.newton_iterations, ramp.newton_iterations);
  EXPECT_LT((warm.positions.back() - ramp.positions.back()).lpNorm<Eigen::Infinity>(), 1e-6);
  const double moved = (ramp.positions.back() - cold.positions.back()).lpNorm<Eigen::Infinity>();
  EXPECT_GT(moved, 1e-4);  // the harder press is another state

  // A history with a term missing, or a term's that does not fit.
  const auto refused = [&](const std::vector<TermHistory>& history) {
    SimulationStart bad{cold.positions.back(), 1.0, history};
    EXPECT_EQ(test::config_error_key([&] { simulate(scenario, mesh, {}, &bad); }), "start.history");
  };
  std::vector<TermHistory> missing = cold.history;
  missing.pop_back();
  refused(missing);
  std::vector<TermHistory> wrong = cold.history;
  for (TermHistory& term : wrong)
    if (!term.reals.empty()) term.reals.pop_back();
  refused(wrong);
  // Each term's history names its term; two of them swapped are refused by name, even
  // where both are empty and would fit.
  ASSERT_GE(cold.history.size(), 2u);
  for (const TermHistory& term : cold.history) EXPECT_FALSE(term.term.empty());
  std::vector<TermHistory> swapped = cold.history;
  std::size_t a = 0, b = 1;
  while (b < swapped.size() && swapped[b].term == swapped[a].term) ++b;
  ASSERT_LT(b, swapped.size());
  std::swap(swapped[a].term, swapped[b].term);
  refused(swapped);
  std::vector<TermHistory> unnamed = cold.history;  // as an older result file reads
  for (TermHistory& term : unnamed) term.term.clear();
  SimulationStart older{cold.positions.back(), 1.0, unnamed};
  EXPECT_EQ(simulate(scenario, mesh, {}, &older).newton_iterations, 0);
}

}  // namespace
}  // namespace valveplan::fem
