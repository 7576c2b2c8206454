// Running a scenario: validation against the mesh, then the protocol (see the header).
#include "fem/solver/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/metrics/contact_area_map.hpp"
#include "fem/metrics/element_stress.hpp"
#include "fem/solver/model_builder.hpp"

namespace valveplan::fem {
namespace {

template <class Map>
std::string available(const Map& sets) {
  if (sets.empty()) return "the mesh has none";
  std::ostringstream out;
  out << "available:";
  for (const auto& [name, members] : sets) out << " '" << name << "'";
  return out.str();
}

template <class Map>
void require_set(const Map& sets, const std::string& name, const std::string& key,
                 const char* kind) {
  if (sets.count(name) == 0)
    throw ConfigError(
        key, std::string("no ") + kind + " '" + name + "' in the mesh (" + available(sets) + ")");
}

// require_set for each of a list of names, under the key "key[i]".
template <class Map>
void require_sets(const Map& sets, const std::vector<std::string>& names, const std::string& key,
                  const char* kind) {
  for (size_t i = 0; i < names.size(); ++i)
    require_set(sets, names[i], key + "[" + std::to_string(i) + "]", kind);
}

ElementFields element_fields(const ModelBuild& build, const Mesh& mesh, const VectorXd& x) {
  ElementFields fields;
  fields.first_principal_stress_kpa.assign(mesh.shells.size(), 0.0);
  fields.first_principal_strain.assign(mesh.shells.size(), 0.0);
  fields.contact_fraction.assign(mesh.shells.size(), 0.0);
  fields.contact_pressure_kpa.assign(mesh.shells.size(), 0.0);
  if (!build.membrane) return fields;
  const std::vector<ElementStressStrain> values = membrane_stress_strain(*build.membrane, x);
  const auto& elements = build.membrane->elements();
  for (size_t k = 0; k < values.size(); ++k) {
    const int shell = elements[k].shell_index;
    fields.first_principal_stress_kpa[shell] = 1e3 * values[k].first_principal_stress;
    fields.first_principal_strain[shell] = values[k].first_principal_strain;
  }
  return fields;
}

// Where the start state has the constrained DOFs against where the model puts them at
// `time` (a full DOF vector, 0 at the free DOFs): a start solved with its supports elsewhere
// (papillary tips moved, a ring's displacement) moves them there by a support transition.
// Differences within rounding of the coordinates are taken as none.
VectorXd start_support_offsets(const Model& model, const VectorXd& start, double time) {
  const VectorXd placed = model.full_state(model.free_part(start), time);
  VectorXd offsets = start - placed;
  const double rounding = 1e-12 * std::max(1.0, placed.lpNorm<Eigen::Infinity>());
  for (int d = 0; d < model.dof_count(); ++d)
    if (model.free_index()[d] >= 0 || std::abs(offsets[d]) <= rounding) offsets[d] = 0.0;
  return offsets;
}

// One outcome of a support transition followed by the step's own: the counts summed, the
// rest the step's.
StepOutcome add_outcome(const StepOutcome& transition, StepOutcome step) {
  step.accepted_increments += transition.accepted_increments;
  step.failed_increments += transition.failed_increments;
  step.newton_iterations += transition.newton_iterations;
  step.increments.insert(step.increments.begin(), transition.increments.begin(),
                         transition.increments.end());
  return step;
}

}  // namespace

void validate_scenario(const Scenario& scenario, const Mesh& mesh) {
  std::set<std::string> curves{"ramp"};
  for (const auto& c : scenario.curves) curves.insert(c.name);
  auto require_curve = [&](const std::string& name, const std::string& key) {
    if (!name.empty() && curves.count(name) == 0)
      throw ConfigError(key, "no curve named '" + name + "'");
  };
  if (mesh.nodes.empty()) throw InputError(scenario.mesh.string(), 0, "the mesh has no nodes");
  for (size_t i = 0; i < scenario.boundaries.size(); ++i) {
    const std::string key = "boundary[" + std::to_string(i) + "]";
    require_set(mesh.node_sets, scenario.boundaries[i].node_set, key + ".node_set", "node set");
    require_curve(scenario.boundaries[i].curve, key + ".curve");
  }
  if (scenario.pressure) {
    if (mesh.shells.empty())
      throw ConfigError("pressure", "the mesh has no shell elements to load");
    if (!scenario.pressure->surface.empty())
      require_set(mesh.shell_sets, scenario.pressure->surface, "pressure.surface", "shell set");
    require_curve(scenario.pressure->curve, "pressure.curve");
  }
  std::vector<int> spring_owner(mesh.springs.size(), -1);
  for (size_t i = 0; i < scenario.springs.size(); ++i) {
    const std::string key = "springs[" + std::to_string(i) + "]";
    if (mesh.springs.empty()) throw ConfigError(key, "the mesh has no springs (T3D2 / lines)");
    const std::string& set = scenario.springs[i].spring_set;
    if (!set.empty()) require_set(mesh.spring_sets, set, key + ".spring_set", "spring set");
    std::vector<int> members;
    if (set.empty())
      for (size_t k = 0; k < mesh.springs.size(); ++k) members.push_back(static_cast<int>(k));
    else
      members = mesh.spring_sets.at(set);
    for (int spring : members) {
      if (spring_owner[spring] >= 0)
        throw ConfigError(key + ".spring_set",
                          "spring " + std::to_string(spring) + " is also in springs[" +
                              std::to_string(spring_owner[spring]) +
                              "]; each spring may have one law (it would be counted twice)");
      spring_owner[spring] = static_cast<int>(i);
    }
  }
  for (size_t i = 0; i < scenario.anchors.size(); ++i)
    require_set(mesh.node_sets, scenario.anchors[i].node_set,
                "anchor[" + std::to_string(i) + "].node_set", "node set");
  if (scenario.metrics.enabled) {
    require_set(mesh.node_sets, scenario.metrics.annulus_set, "metrics.annulus_set", "node set");
    if (mesh.node_sets.at(scenario.metrics.annulus_set).size() < 3)
      throw ConfigError("metrics.annulus_set", "the annulus loop needs at least 3 nodes");
    if (!scenario.metrics.leaflet_set.empty())
      require_set(mesh.shell_sets, scenario.metrics.leaflet_set, "metrics.leaflet_set",
                  "shell set");
    require_sets(mesh.shell_sets, scenario.metrics.regions, "metrics.regions", "shell set");
    const MetricsSpec& m = scenario.metrics;
    const bool any = !m.coaptation_anterior.empty() || !m.coaptation_posterior.empty() ||
                     !m.coaptation_line_set.empty();
    if (any) {
      const char* missing = m.coaptation_anterior.empty()    ? "metrics.coaptation_anterior"
                            : m.coaptation_posterior.empty() ? "metrics.coaptation_posterior"
                            : m.coaptation_line_set.empty()  ? "metrics.coaptation_line_set"
                                                             : nullptr;
      if (missing)
        throw ConfigError(missing,
                          "the coaptation gap needs coaptation_anterior, "
                          "coaptation_posterior and coaptation_line_set (or none)");
      require_sets(mesh.shell_sets, m.coaptation_anterior, "metrics.coaptation_anterior",
                   "shell set");
      require_sets(mesh.shell_sets, m.coaptation_posterior, "metrics.coaptation_posterior",
                   "shell set");
      require_set(mesh.node_sets, m.coaptation_line_set, "metrics.coaptation_line_set", "node set");
      if (mesh.node_sets.at(m.coaptation_line_set).size() != 2)
        throw ConfigError("metrics.coaptation_line_set",
                          "needs exactly 2 nodes (the line's ends, e.g. the commissures)");
    }
  }
  if (scenario.contact.enabled) {
    if (mesh.shells.empty()) throw ConfigError("contact", "the mesh has no shell elements");
    require_sets(mesh.shell_sets, scenario.contact.surfaces, "contact.surfaces", "shell set");
  }
  require_sets(mesh.node_sets, scenario.report_node_sets, "output.node_sets", "node set");
  if (mesh.shells.empty() && mesh.springs.empty())
    throw InputError(scenario.mesh.string(), 0, "the mesh has no elements");
}

ClinicalMetricsOptions metrics_options(const Scenario& scenario, const Mesh& mesh) {
  const MetricsSpec& spec = scenario.metrics;
  ClinicalMetricsOptions options;
  options.annulus_loop = mesh.node_sets.at(spec.annulus_set);
  options.leaflet_shells = spec.leaflet_set.empty() ? std::vector<int>{}
                                                    : mesh.shell_sets.at(spec.leaflet_set);
  if (spec.leaflet_set.empty())
    for (int e = 0; e < static_cast<int>(mesh.shells.size()); ++e)
      options.leaflet_shells.push_back(e);
  for (const std::string& region : spec.regions) options.regions[region] = mesh.shell_sets.at(region);
  options.thickness = scenario.thickness;
  options.roa.resolution = spec.roa_resolution;
  options.roa.atrial_direction =
      Vec3(spec.atrial_direction[0], spec.atrial_direction[1], spec.atrial_direction[2]);
  options.contact.pressure_threshold = 1e-3 * spec.contact_pressure_threshold_kpa;  // kPa -> MPa
  options.statistics.percentile = spec.percentile;
  options.statistics.area_weighted = spec.area_weighted;
  if (!spec.coaptation_line_set.empty()) {
    auto shells_of = [&](const std::vector<std::string>& sets) {
      std::vector<int> shells;
      for (const std::string& set : sets)
        for (int e : mesh.shell_sets.at(set)) shells.push_back(e);
      return shells;
    };
    options.coaptation.side_a = shells_of(spec.coaptation_anterior);
    options.coaptation.side_b = shells_of(spec.coaptation_posterior);
    const std::vector<int>& ends = mesh.node_sets.at(spec.coaptation_line_set);
    options.coaptation.start_node = ends.at(0);
    options.coaptation.end_node = ends.at(1);
    options.coaptation.spacing = spec.coaptation_spacing;
    options.coaptation.up = options.roa.atrial_direction;
  }
  return options;
}

namespace {

// Makes the start's state (free part *y at `time`) the accepted one the terms' filters
// (contact pairs) begin from, under the activation of `step`, the first step run, with its
// supports where the start has them and its terms' history restored; then brings those
// supports to the scenario's places (run_support_transition). Returns the transition's
// outcome: converged with no increments when nothing moved.
StepOutcome begin_at_start(Model& model, const StepDefinition& step, const SimulationStart& start,
                           const SteppingOptions& stepping, SolverWorkspace* workspace, double time,
                           VectorXd* y) {
  for (const auto& [group, active] : step.group_activation) model.set_group_active(group, active);
  const VectorXd offsets = start_support_offsets(model, start.positions, time);
  const bool moved = offsets.lpNorm<Eigen::Infinity>() > 0.0;
  if (moved) model.set_constraint_offsets(offsets);
  model.update_state(model.full_state(*y, time));
  if (!start.history.empty()) model.restore_history(start.history);
  if (moved) return run_support_transition(model, offsets, stepping, workspace, time, y);
  StepOutcome nothing_moved;
  nothing_moved.converged = true;
  return nothing_moved;
}

}  // namespace

SimulationResult simulate(const Scenario& scenario, const Mesh& mesh, const SimulationHooks& hooks,
                          const SimulationStart* start, LinearSolver* linear_solver) {
  const auto clock_start = std::chrono::steady_clock::now();
  SimulationResult result;
  ModelBuild build = build_model(scenario, mesh);
  Model& model = *build.model;
  build.stepping.timings = hooks.timings;
  build.stepping.on_attempt = hooks.on_attempt;
  build.stepping.on_step = hooks.on_step;
  // A start state need not be in balance: its forces must not set the tolerance alone.
  build.stepping.confirm_at_solution = start != nullptr;
  SolverWorkspace workspace(linear_solver);
  // A caller's solver outlives the run; the hooks' timings may not.
  struct StopAccounting {
    LinearSolver& solver;
    ~StopAccounting() { solver.set_timings(nullptr); }
  } stop_accounting{workspace.linear_solver()};
  workspace.linear_solver().set_timings(hooks.timings);
  const std::optional<ClinicalMetricsOptions> metrics =
      scenario.metrics.enabled ? std::optional(metrics_options(scenario, mesh)) : std::nullopt;
  VP_CHECK(!start || start->positions.size() == model.dof_count(),
           "the start state has the wrong number of DOFs");
  double time = start ? start->time : 0.0;
  VectorXd y = model.free_part(start ? start->positions : model.reference());
  bool started = start == nullptr;  // a start's state notified to the terms
  const double total = build.steps.empty() ? 1.0 : std::max(build.steps.back().end_time, 1e-300);
  result.converged = true;
  for (const StepDefinition& step : build.steps) {
    if (start && step.end_time < time - time_tolerance(time)) {
      for (const auto& [group, active] : step.group_activation)
        model.set_group_active(group, active);
      continue;
    }
    StepOutcome transition;  // a start's supports brought to the scenario's
    transition.converged = true;
    if (!started) {
      transition = begin_at_start(model, step, *start, build.stepping, &workspace, time, &y);
      started = true;
    }
    // A transition that ends at the step's end is the step's solve: a re-equilibration
    // after it would form the contact filter anew at its state and crawl to settle again
    // (SimulationStart).
    const bool step_done =
        !transition.increments.empty() && step.end_time <= time + time_tolerance(step.end_time);
    StepOutcome outcome = transition;
    if (transition.converged && step_done) {
      outcome.end_time = time;
      if (hooks.progress) hooks.progress(std::min(1.0, time / total), step.name);
    } else if (transition.converged) {
      outcome = add_outcome(
          transition, run_step(model, step, build.stepping, &workspace, &time, &y, [&](double t) {
            if (hooks.progress) hooks.progress(std::min(1.0, t / total), step.name);
          }));
    } else {
      outcome.end_time = time;
      outcome.message = "the supports' move from the start state failed: " + transition.message;
    }
    outcome.name = step.name;
    StepReport report;
    report.name = outcome.name;
    report.converged = outcome.converged;
    report.end_time = outcome.end_time;
    report.increments = outcome.accepted_increments;
    report.failed_increments = outcome.failed_increments;
    report.newton_iterations = outcome.newton_iterations;
    report.residual = outcome.residual;
    report.message = outcome.message;
    result.steps.push_back(report);
    result.newton_iterations += outcome.newton_iterations;
    if (!outcome.converged) {
      result.converged = false;
      result.message = "step '" + step.name + "' failed: " + outcome.message;
      break;
    }
    const VectorXd x = model.full_state(y, time);
    result.positions.push_back(x);
    result.history = model.history();
    ElementFields fields = element_fields(build, mesh, x);
    if (metrics) {
      ClinicalMetrics values =
          clinical_metrics(mesh, x, fields.first_principal_stress_kpa,
                           fields.first_principal_strain, build.contact.get(), *metrics);
      fields.contact_fraction = values.contact.element_contact_fraction;
      fields.contact_pressure_kpa = values.contact.element_pressure_kpa;
      result.metrics.push_back(std::move(values));
    } else if (build.contact) {
      ContactAreaResult contact = contact_area_map(mesh, *build.contact, x);
      fields.contact_fraction = std::move(contact.element_contact_fraction);
      fields.contact_pressure_kpa = std::move(contact.element_pressure_kpa);
    }
    result.fields.push_back(std::move(fields));
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

}  // namespace valveplan::fem
