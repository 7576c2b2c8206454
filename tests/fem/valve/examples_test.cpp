// Every scenario under examples/ reads, and its valve or mesh loads and validates: the
// files the README points users to stay in step with the reader (the CT skeleton example
// needs ../shared/data beside the repository, as the other data tests do).
#include <gtest/gtest.h>

#include <filesystem>

#include "fem/io/mesh_reader.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace valveplan::fem {
namespace {

TEST(Examples, EveryScenarioLoadsAndValidates) {
  const std::filesystem::path root = std::filesystem::path(VALVEPLAN_SOURCE_DIR) / "examples";
  int scenarios = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    ++scenarios;
    const Scenario given = read_scenario(entry.path());
    if (given.valve) {
      const ValveModel valve = load_valve(given);
      EXPECT_GT(valve.mesh.shells.size(), 1000u);
      const Scenario complete = complete_valve_scenario(given, valve);
      EXPECT_NO_THROW(validate_scenario(complete, valve.mesh));
    } else {
      const Mesh mesh = read_mesh(given.mesh);
      EXPECT_NO_THROW(validate_scenario(given, mesh));
    }
  }
  EXPECT_GE(scenarios, 5);  // closure: normal, prolapse, dilated_compliant, ct_skeleton;
                            // inflation
}

}  // namespace
}  // namespace valveplan::fem
