// Result file layout (see the header).
#include "fem/io/result_layout.hpp"

#include "fem/core/check.hpp"

namespace valveplan::fem {

std::string result_paths::step(int k) { return "/steps/" + std::to_string(k); }
std::string result_paths::restart_term(int k) {
  return std::string(restart) + "/term_" + std::to_string(k);
}

const std::vector<double>& element_field_values(const ElementFields& fields, size_t index) {
  switch (index) {
    case 0: return fields.first_principal_stress_kpa;
    case 1: return fields.first_principal_strain;
    case 2: return fields.contact_fraction;
    case 3: return fields.contact_pressure_kpa;
    default: VP_CHECK(false, "no element field " + std::to_string(index));
  }
  return fields.first_principal_strain;  // not reached
}

ResultLayout make_result_layout(const Scenario& scenario, const Mesh& mesh,
                                const SimulationResult& result) {
  ResultLayout layout;
  for (int e = 0; e < static_cast<int>(mesh.shells.size()); ++e)
    (mesh.shells[e].is_quad() ? layout.quad_shells : layout.triangle_shells).push_back(e);
  layout.state_count = static_cast<int>(result.positions.size());
  for (int k = 0; k < layout.state_count; ++k) {
    VP_CHECK(result.positions[k].size() == 3 * mesh.node_count(),
             "state " + std::to_string(k) + " has the wrong number of DOFs");
    bool fields = false;
    if (k < static_cast<int>(result.fields.size())) {
      const ElementFields& f = result.fields[k];
      const size_t shells = mesh.shells.size();
      bool all_empty = true;
      fields = true;
      for (size_t i = 0; i < element_field_names.size(); ++i) {
        const std::vector<double>& values = element_field_values(f, i);
        fields = fields && values.size() == shells;
        all_empty = all_empty && values.empty();
      }
      VP_CHECK(fields || all_empty,
               "element fields of state " + std::to_string(k) + " do not match the shell count");
    }
    layout.has_fields.push_back(fields);
    if (k < static_cast<int>(result.steps.size())) {
      layout.state_names.push_back(result.steps[k].name);
      layout.state_times.push_back(result.steps[k].end_time);
    } else {
      const StepSpec& step =
          k < static_cast<int>(scenario.steps.size()) ? scenario.steps[k] : StepSpec{};
      layout.state_names.push_back(step.name);
      layout.state_times.push_back(step.end_time);
    }
  }
  return layout;
}

std::vector<double> select_elements(const std::vector<double>& values,
                                    const std::vector<int>& shells) {
  std::vector<double> out;
  out.reserve(shells.size());
  for (int e : shells) out.push_back(values.at(e));
  return out;
}

}  // namespace valveplan::fem
