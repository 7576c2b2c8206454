// Grid indexing and scenario glue of a generated valve (see the header).
#include "fem/valve/valve_model.hpp"

#include "fem/core/check.hpp"

namespace valveplan::fem {

std::string_view valve_kind_name(ValveKind kind) {
  return kind == ValveKind::mitral ? "mitral" : "tricuspid";
}

int ValveModel::leaflet_node(int i, int j) const {
  const int n = circumferential_divisions;
  VP_CHECK(n > 0 && j >= 0 && j <= radial_divisions, "grid node out of range");
  return j * n + ((i % n) + n) % n;
}

int ValveModel::leaflet_shell(int i, int j) const {
  const int n = circumferential_divisions;
  VP_CHECK(n > 0 && j >= 0 && j < radial_divisions, "grid shell out of range");
  return j * n + ((i % n) + n) % n;
}

std::vector<SpringSpec> chord_spring_specs(const ValveModel& valve) {
  std::vector<SpringSpec> specs;
  for (const auto& [group, stiffness] : valve.chord_stiffness) {
    SpringSpec spec;
    spec.spring_set = group;
    spec.law = "tension-only";
    spec.stiffness = stiffness;
    const auto slack = valve.chord_slack.find(group);
    spec.slack = slack != valve.chord_slack.end() ? slack->second : 0.0;
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace valveplan::fem
