// Turns a Scenario and its Mesh into a Model (terms, weights, constraints, curves), the
// protocol's steps and the stepping options. Shared by `simulate`, the benchmarks and,
// later, the repair and optimization layers, which add their own terms to the result.
#pragma once

#include <memory>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/io/scenario.hpp"
#include "fem/solver/model.hpp"
#include "fem/solver/protocol.hpp"
#include "fem/terms/contact_term.hpp"
#include "fem/terms/membrane_term.hpp"

namespace valveplan::fem {

/// Everything a run needs, built from a scenario. The terms are owned by the model; the
/// typed pointers below refer into it for output (stress recovery, contact maps).
struct ModelBuild {
  std::unique_ptr<Model> model;
  std::shared_ptr<const MembraneTerm> membrane;  ///< null when the mesh has no shells
  std::shared_ptr<const ContactTerm> contact;    ///< null when contact is off
  std::vector<StepDefinition> steps;
  SteppingOptions stepping;
};

/// Term group names used for activation per step.
inline constexpr const char* pressure_group = "pressure";
inline constexpr const char* contact_group = "contact";

/// Builds the model. Assumes validate_scenario(scenario, mesh) passed.
ModelBuild build_model(const Scenario& scenario, const Mesh& mesh);

}  // namespace valveplan::fem
