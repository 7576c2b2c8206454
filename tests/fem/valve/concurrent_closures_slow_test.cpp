// Valve closures at once (DESIGN.md §7: an optimizer runs several forward models side by
// side): four closures of builtin:prolapse (2 mm mesh) on threads of one process take the
// serial closure's path step for step and end in its state bit for bit. Without the guard
// on CHOLMOD's ordering search (METIS draws from a process-wide random generator;
// fem/solver/linear_solver.cpp), six such closures at once took 215-300 Newton steps
// against 288 and ended up to 1.1 mm from the serial state (2026-12-24).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "fem/io/scenario_reader.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace valveplan::fem {
namespace {

TEST(ConcurrentClosuresSlow, ClosuresOnThreadsTakeTheSerialPath) {
  Scenario scenario = parse_scenario("valve = \"builtin:prolapse\"\n[generator]\nmesh_size = 2.0\n",
                                     "closure.toml");
  const ValveModel valve = load_valve(scenario);
  scenario = complete_valve_scenario(scenario, valve);
  const SimulationResult serial = simulate(scenario, valve.mesh);
  ASSERT_TRUE(serial.converged) << serial.message;

  std::vector<SimulationResult> at_once(4);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < at_once.size(); ++k)
    threads.emplace_back([&, k] { at_once[k] = simulate(scenario, valve.mesh); });
  for (std::thread& thread : threads) thread.join();
  for (std::size_t k = 0; k < at_once.size(); ++k) {
    ASSERT_TRUE(at_once[k].converged) << k << ": " << at_once[k].message;
    EXPECT_EQ(at_once[k].newton_iterations, serial.newton_iterations) << k;
    EXPECT_EQ((at_once[k].positions.back() - serial.positions.back()).lpNorm<Eigen::Infinity>(),
              0.0)
        << k;
  }
}

}  // namespace
}  // namespace valveplan::fem
