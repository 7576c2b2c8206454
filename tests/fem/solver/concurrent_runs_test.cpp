// Runs at once (DESIGN.md §7: an optimizer runs several forward models side by side): the
// engine keeps no global or static state, so simulations on threads of one process give
// exactly the results they give one after the other. Three different runs at once: two
// sheets pressed into contact (contact, surface barrier, follower pressure), a warm start
// of them under more pressure (the contact filter carried in), and the Lee-Sacks disc
// inflated with bending; each twice, so that two runs of the same model overlap too.
#include <gtest/gtest.h>

#include <functional>
#include <thread>
#include <vector>

#include "fem/core/shape_meshes.hpp"
#include "fem/solver/simulation.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

void expect_same_run(const SimulationResult& once, const SimulationResult& serial,
                     const char* what) {
  ASSERT_TRUE(once.converged) << what << ": " << once.message;
  EXPECT_EQ(once.newton_iterations, serial.newton_iterations) << what;
  ASSERT_EQ(once.positions.size(), serial.positions.size()) << what;
  for (std::size_t k = 0; k < serial.positions.size(); ++k)
    EXPECT_EQ((once.positions[k] - serial.positions[k]).lpNorm<Eigen::Infinity>(), 0.0)
        << what << ", state " << k;
  ASSERT_EQ(once.history.size(), serial.history.size()) << what;
  for (std::size_t k = 0; k < serial.history.size(); ++k) {
    EXPECT_EQ(once.history[k].reals, serial.history[k].reals) << what << ", term " << k;
    EXPECT_EQ(once.history[k].integers, serial.history[k].integers) << what << ", term " << k;
  }
}

TEST(ConcurrentRuns, RunsOnThreadsGiveTheResultsTheyGiveOneAfterTheOther) {
  const Mesh sheets = test::parallel_sheets_mesh(2.0, 0.125, 0.45, ElementShape::quad);
  const Scenario pressed = test::parallel_sheets_scenario(13.332);
  const Scenario harder = test::parallel_sheets_scenario(1.2 * 13.332);
  const Mesh disc = disc_mesh(10.0, 10, ElementShape::quad);
  const Scenario inflated = test::inflation_scenario();

  const SimulationResult cold = simulate(pressed, sheets);
  ASSERT_TRUE(cold.converged) << cold.message;
  const SimulationStart start{cold.positions.back(), 1.0, cold.history};
  const std::vector<std::function<SimulationResult()>> runs = {
      [&] { return simulate(pressed, sheets); },
      [&] {
        SimulationStart from = start;
        return simulate(harder, sheets, {}, &from);
      },
      [&] { return simulate(inflated, disc); },
  };
  std::vector<SimulationResult> serial;
  for (const auto& run : runs) serial.push_back(run());
  ASSERT_GT(serial[1].newton_iterations, 0);  // the warm start has work to do

  // Each run twice, all six at once.
  std::vector<SimulationResult> at_once(2 * runs.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < at_once.size(); ++k)
    threads.emplace_back([&, k] { at_once[k] = runs[k % runs.size()](); });
  for (std::thread& thread : threads) thread.join();

  const char* names[] = {"sheets", "warm start", "disc"};
  for (std::size_t k = 0; k < at_once.size(); ++k)
    expect_same_run(at_once[k], serial[k % runs.size()], names[k % runs.size()]);
}

}  // namespace
}  // namespace valveplan::fem
