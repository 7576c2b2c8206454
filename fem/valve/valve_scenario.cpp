// Valve scenario defaults (see the header).
#include "fem/valve/valve_scenario.hpp"

#include <algorithm>
#include <set>

#include "fem/core/check.hpp"
#include "fem/valve/annulus_csv.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "fem/valve/valve_import.hpp"

namespace valveplan::fem {
namespace {

std::set<int> members_of(const Mesh& mesh, const std::string& spring_set) {
  std::set<int> members;
  if (spring_set.empty()) {
    for (size_t s = 0; s < mesh.springs.size(); ++s) members.insert(static_cast<int>(s));
  } else if (const auto it = mesh.spring_sets.find(spring_set); it != mesh.spring_sets.end()) {
    members.insert(it->second.begin(), it->second.end());
  }
  return members;
}

/// The chord groups' springs with the file's entries replacing whole groups.
std::vector<SpringSpec> chord_springs(const std::vector<SpringSpec>& given,
                                      const ValveModel& valve) {
  const Mesh& mesh = valve.mesh;
  std::vector<SpringSpec> defaults = chord_spring_specs(valve);
  std::vector<bool> replaced(defaults.size(), false);
  for (size_t i = 0; i < given.size(); ++i) {
    const std::set<int> covered = members_of(mesh, given[i].spring_set);
    for (size_t g = 0; g < defaults.size(); ++g) {
      const std::set<int> group = members_of(mesh, defaults[g].spring_set);
      const size_t shared = static_cast<size_t>(std::count_if(
          group.begin(), group.end(), [&](int s) { return covered.count(s) > 0; }));
      if (shared == 0) continue;
      if (shared != group.size())
        throw ConfigError("springs[" + std::to_string(i) + "].spring_set",
                          "covers part of the chord group '" + defaults[g].spring_set +
                              "'; give whole groups (or \"chordae\" for all)");
      replaced[g] = true;
    }
  }
  std::vector<SpringSpec> springs = given;
  for (size_t g = 0; g < defaults.size(); ++g)
    if (!replaced[g]) springs.push_back(defaults[g]);
  return springs;
}

}  // namespace

ValveModel load_valve(const Scenario& scenario) {
  VP_CHECK(scenario.valve.has_value(), "load_valve needs a valve scenario");
  const ValveSpec& spec = *scenario.valve;
  if (spec.builtin && !spec.annulus_file.empty())
    return builtin_valve(spec.source, spec.generator,
                         read_valve_skeleton(spec.annulus_file, spec.papillary_file));
  if (spec.builtin) return builtin_valve(spec.source, spec.generator);
  return read_valve(spec.source, spec.landmarks.empty()
                                     ? std::nullopt
                                     : std::optional<std::filesystem::path>(spec.landmarks));
}

Scenario complete_valve_scenario(Scenario scenario, const ValveModel& valve) {
  VP_CHECK(scenario.valve.has_value(), "complete_valve_scenario needs a valve scenario");
  const ValveSpec& spec = *scenario.valve;
  const Mesh& mesh = valve.mesh;
  if (scenario.boundaries.empty()) {
    auto fix = [&](const std::string& set) {
      BoundarySpec boundary;
      boundary.node_set = set;
      scenario.boundaries.push_back(boundary);
    };
    if (mesh.node_sets.count("papillary_tips")) fix("papillary_tips");
    if (spec.annulus == AnnulusSupport::pinned)
      fix("annulus");
    else
      scenario.anchors.push_back(AnchorSpec{"annulus", spec.annulus_stiffness});
  }
  if (!scenario.pressure) {
    PressureSpec pressure;
    pressure.value_kpa = default_closure_pressure_mmhg * kpa_per_mmhg;
    pressure.surface = mesh.shell_sets.count("leaflets") ? "leaflets" : "";
    scenario.pressure = pressure;
  }
  if (!mesh.springs.empty()) scenario.springs = chord_springs(scenario.springs, valve);
  if (!scenario.solver.step_trust_radius)
    scenario.solver.step_trust_radius = valve_trust_radius_edges * median_shell_edge(mesh);
  std::array<double, 3>& atrial = scenario.metrics.atrial_direction;
  if (atrial[0] == 0.0 && atrial[1] == 0.0 && atrial[2] == 0.0) {
    const Vec3 z = valve.landmarks.frame.z_axis();
    atrial = {z.x(), z.y(), z.z()};
  }
  MetricsSpec& metrics = scenario.metrics;
  if (metrics.coaptation_anterior.empty() && metrics.coaptation_posterior.empty() &&
      metrics.coaptation_line_set.empty() && mesh.shell_sets.count("anterior") &&
      mesh.shell_sets.count("posterior") && mesh.node_sets.count("commissures") &&
      mesh.node_sets.at("commissures").size() == 2) {
    metrics.coaptation_anterior = {"anterior"};
    metrics.coaptation_posterior = {"posterior"};
    if (mesh.shell_sets.count("commissural"))
      metrics.coaptation_posterior.emplace_back("commissural");
    metrics.coaptation_line_set = "commissures";
  }
  if (scenario.metrics.regions.empty())
    for (const char* region : {"A1", "A2", "A3", "P1", "P2", "P3", "commissural_anterolateral",
                               "commissural_posteromedial", "anterior", "posterior"})
      if (mesh.shell_sets.count(region)) scenario.metrics.regions.emplace_back(region);
  return scenario;
}

}  // namespace valveplan::fem
