// Building a Model from a Scenario (see the header). Units: the scenario's kPa become MPa.
#include "fem/solver/model_builder.hpp"

#include <algorithm>
#include <map>

#include "fem/core/check.hpp"
#include "fem/material/lee_sacks_material.hpp"
#include "fem/material/neo_hookean_material.hpp"
#include "fem/terms/anchor_spring_term.hpp"
#include "fem/terms/bending_term.hpp"
#include "fem/terms/inertia_term.hpp"
#include "fem/terms/pressure_term.hpp"
#include "fem/terms/spring_term.hpp"
#include "fem/terms/surface_barrier_term.hpp"

namespace valveplan::fem {
namespace {

constexpr double mpa_per_kpa = 1e-3;

std::vector<int> all_indices(size_t count) {
  std::vector<int> indices(count);
  for (size_t i = 0; i < count; ++i) indices[i] = static_cast<int>(i);
  return indices;
}

std::vector<int> shell_set_or_all(const Mesh& mesh, const std::string& name) {
  return name.empty() ? all_indices(mesh.shells.size()) : mesh.shell_sets.at(name);
}

MembraneLaw make_law(const MaterialSpec& spec) {
  std::shared_ptr<const Material> material;
  if (spec.type == "lee-sacks") {
    LeeSacksParameters p;
    p.c0 = spec.c0_kpa * mpa_per_kpa;
    p.c1 = spec.c1_kpa * mpa_per_kpa;
    p.c2 = spec.c2;
    material = std::make_shared<LeeSacksMaterial>(p);
  } else if (spec.type == "neo-hookean") {
    NeoHookeanParameters p;
    p.shear_modulus = spec.shear_modulus_kpa * mpa_per_kpa;
    material = std::make_shared<NeoHookeanMaterial>(p);
  } else {
    throw ConfigError("material.type", "unknown material '" + spec.type + "'");
  }
  return spec.incompressible
             ? MembraneLaw::incompressible(material)
             : MembraneLaw::nearly_incompressible(material, spec.bulk_modulus_kpa * mpa_per_kpa);
}

}  // namespace

ModelBuild build_model(const Scenario& scenario, const Mesh& mesh) {
  ModelBuild build;
  build.model = std::make_unique<Model>(mesh.reference_positions());
  Model& model = *build.model;

  std::map<std::string, int> curves;
  curves["ramp"] = model.add_curve(LoadCurve::ramp());
  for (const auto& c : scenario.curves) curves[c.name] = model.add_curve(LoadCurve(c.points));
  auto curve_index = [&](const std::string& name) { return name.empty() ? -1 : curves.at(name); };

  if (!mesh.shells.empty()) {
    const MembraneLaw law = make_law(scenario.material);
    const std::vector<int> shells = all_indices(mesh.shells.size());
    auto membrane = std::make_shared<MembraneTerm>(mesh, shells, scenario.thickness, law);
    build.membrane = membrane;
    model.add_term(membrane, 1.0, -1, "membrane");
    if (scenario.material.bending) {
      const SmallStrainElasticity elastic = law.small_strain_elasticity();
      model.add_term(std::make_shared<BendingTerm>(mesh, shells, scenario.thickness,
                                                   elastic.young_modulus, elastic.poisson_ratio),
                     1.0, -1, "bending");
    }
  }

  if (scenario.pressure) {
    const PressureSpec& p = *scenario.pressure;
    auto term = std::make_shared<PressureTerm>(mesh, shell_set_or_all(mesh, p.surface),
                                               p.value_kpa * mpa_per_kpa);
    model.add_term(term, p.reverse ? -1.0 : 1.0, curve_index(p.curve), pressure_group);
  }

  for (const auto& s : scenario.springs) {
    const std::vector<int> springs =
        s.spring_set.empty() ? all_indices(mesh.springs.size()) : mesh.spring_sets.at(s.spring_set);
    SpringParameters parameters;
    parameters.stiffness = s.stiffness;
    parameters.slack = s.law == "tension-only" ? s.slack : 0.0;
    parameters.law = s.law == "tension-only" ? SpringLaw::tension_only : SpringLaw::linear;
    model.add_term(std::make_shared<SpringTerm>(mesh, springs, parameters), 1.0, -1, "springs");
  }

  if (!scenario.anchors.empty()) {
    std::vector<Anchor> anchors;
    for (const AnchorSpec& a : scenario.anchors)
      for (int node : mesh.node_sets.at(a.node_set)) anchors.push_back({node, mesh.nodes[node], a.stiffness});
    model.add_term(std::make_shared<AnchorSpringTerm>(std::move(anchors)), 1.0, -1, "anchors");
  }

  if (scenario.contact.enabled) {
    const ContactSpec& c = scenario.contact;
    ContactParameters parameters;
    parameters.k_c = c.k_c;
    parameters.p = c.p;
    parameters.r_in = c.r_in;
    parameters.r_out = c.r_out;
    parameters.w_tol = c.w_tol;
    parameters.quadrature = c.quadrature;
    parameters.selection =
        c.pairs == "elements" ? ContactPairSelection::elements : ContactPairSelection::points;
    std::vector<std::vector<int>> surfaces;
    if (c.surfaces.empty()) surfaces.push_back(all_indices(mesh.shells.size()));
    for (const auto& name : c.surfaces) surfaces.push_back(mesh.shell_sets.at(name));
    auto contact = std::make_shared<ContactTerm>(mesh, surfaces, c.self_contact, parameters);
    contact->update_state(mesh.reference_positions());
    build.contact = contact;
    model.add_term(contact, 1.0, -1, contact_group);
    if (c.barrier) {
      SurfaceBarrierParameters barrier;
      barrier.distance = c.barrier_distance;
      barrier.stiffness = c.barrier_stiffness;
      std::vector<int> shells;
      for (const auto& surface : surfaces) shells.insert(shells.end(), surface.begin(), surface.end());
      std::sort(shells.begin(), shells.end());
      shells.erase(std::unique(shells.begin(), shells.end()), shells.end());
      model.add_term(std::make_shared<SurfaceBarrierTerm>(mesh, shells, barrier), 1.0, -1,
                     contact_group);
    }
  }

  std::vector<Model::DofConstraint> constraints;
  for (const auto& b : scenario.boundaries) {
    const int curve = curve_index(b.curve);
    for (int node : mesh.node_sets.at(b.node_set))
      for (int d = 0; d < 3; ++d)
        if (b.components[d]) constraints.push_back({3 * node + d, b.displacement[d], curve});
  }
  model.constrain(constraints);

  std::vector<StepSpec> steps = scenario.steps;
  if (steps.empty()) steps.emplace_back();
  for (const auto& s : steps) {
    StepDefinition step;
    step.name = s.name;
    step.end_time = s.end_time;
    step.initial_increment = s.initial_increment;
    step.min_increment = s.min_increment;
    step.max_increment = s.max_increment;
    step.group_activation = {{pressure_group, s.pressure}, {contact_group, s.contact}};
    build.steps.push_back(step);
  }

  SteppingOptions& stepping = build.stepping;
  stepping.newton.max_iterations = scenario.solver.max_iterations;
  stepping.relative_tolerance = scenario.solver.residual_tolerance;
  stepping.max_damped_steps = scenario.solver.max_damped_steps;
  stepping.held_factor_iterations = scenario.solver.held_factor_iterations;
  stepping.step_trust_radius = scenario.solver.step_trust_radius.value_or(0.0);
  stepping.step_control =
      scenario.solver.step_control == "energy" ? StepControl::energy : StepControl::residual;
  if (scenario.solver.mass_damping > 0.0) {
    // Pseudo-inertia as a foundation stiffness per unit area: m_i / dt^2 = c A_i, with the
    // lumped nodal areas A_i = ∫ N_i dA (the lumped masses of unit thickness and density).
    const VectorXd areas = lumped_nodal_masses(mesh, all_indices(mesh.shells.size()), 1.0, 1.0);
    stepping.dof_masses = scenario.solver.mass_damping * dof_masses_from_nodal(areas);
    stepping.inertia_time_step = 1.0;
  }
  return build;
}

}  // namespace valveplan::fem
