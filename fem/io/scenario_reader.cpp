// Scenario TOML reader (see the header; schema in docs/scenario.md). One function per
// table; each declares its keys, reads them with TomlTableReader, and checks the values
// that depend on each other (material type vs. its parameters, increments, curve times).
#include "fem/io/scenario_reader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/io/toml_table_reader.hpp"

namespace valveplan::fem {
namespace {

const auto positive = [](double v) { return v > 0.0; };
const auto non_negative = [](double v) { return v >= 0.0; };

std::string indexed(const std::string& name, size_t index) {
  return name + "[" + std::to_string(index) + "]";
}

/// Rejects a key that does not apply in the table's current mode.
void reject(const TomlTableReader& table, std::string_view key, const std::string& reason) {
  if (table.has(key)) table.fail(key, "not used " + reason);
}

MaterialSpec read_material(const TomlTableReader& table) {
  MaterialSpec material;
  material.type = table.string("type").value_or(material.type);
  if (material.type != "lee-sacks" && material.type != "neo-hookean")
    table.fail("type", "unknown material type \"" + material.type +
                           "\"; allowed: \"lee-sacks\", \"neo-hookean\"");
  const std::string for_type = "by material type \"" + material.type + "\"";
  if (material.type == "lee-sacks") {
    material.c0_kpa = table.real_in("c0_kpa", material.c0_kpa, positive, "> 0 [kPa]");
    material.c1_kpa = table.real_in("c1_kpa", material.c1_kpa, non_negative, ">= 0 [kPa]");
    material.c2 = table.real_in("c2", material.c2, non_negative, ">= 0 [-]");
    reject(table, "shear_modulus_kpa", for_type + " (it takes c0_kpa, c1_kpa, c2)");
  } else {
    material.shear_modulus_kpa =
        table.real_in("shear_modulus_kpa", material.shear_modulus_kpa, positive, "> 0 [kPa]");
    for (const char* key : {"c0_kpa", "c1_kpa", "c2"})
      reject(table, key, for_type + " (it takes shear_modulus_kpa)");
  }
  material.incompressible = table.boolean("incompressible").value_or(material.incompressible);
  if (material.incompressible)
    reject(table, "bulk_modulus_kpa", "when incompressible = true (set incompressible = false)");
  material.bulk_modulus_kpa =
      table.real_in("bulk_modulus_kpa", material.bulk_modulus_kpa, positive, "> 0 [kPa]");
  material.bending = table.boolean("bending").value_or(material.bending);
  return material;
}

BoundarySpec read_boundary(const TomlTableReader& table) {
  BoundarySpec boundary;
  const std::optional<std::string> node_set = table.string("node_set");
  if (!node_set || node_set->empty()) table.fail("node_set", "required: the node set to constrain");
  boundary.node_set = *node_set;
  if (const auto fix = table.strings("fix")) {
    if (fix->empty()) table.fail("fix", "needs at least one component of \"x\", \"y\", \"z\"");
    boundary.components = {false, false, false};
    for (const std::string& component : *fix) {
      const int d = component == "x" ? 0 : component == "y" ? 1 : component == "z" ? 2 : -1;
      if (d < 0)
        table.fail("fix",
                   "unknown component name \"" + component + "\"; allowed: \"x\", \"y\", \"z\"");
      if (boundary.components[d]) table.fail("fix", "component \"" + component + "\" listed twice");
      boundary.components[d] = true;
    }
  }
  if (const auto displacement = table.reals("displacement")) {
    if (displacement->size() != 3)
      table.fail("displacement", "expected 3 numbers [dx, dy, dz] in mm, got " +
                                     std::to_string(displacement->size()));
    for (int d = 0; d < 3; ++d) {
      boundary.displacement[d] = (*displacement)[d];
      if (!boundary.components[d] && boundary.displacement[d] != 0.0)
        table.fail("displacement", std::string("non-zero displacement for component \"") +
                                       "xyz"[d] + "\", which is not listed in fix");
    }
    boundary.curve = "ramp";
  }
  boundary.curve = table.string("curve").value_or(boundary.curve);
  return boundary;
}

PressureSpec read_pressure(const TomlTableReader& table) {
  PressureSpec pressure;
  const std::optional<double> kpa = table.real("value_kpa");
  const std::optional<double> mmhg = table.real("value_mmhg");
  if (kpa && mmhg) table.fail("value_mmhg", "give either value_kpa or value_mmhg, not both");
  if (!kpa && !mmhg)
    table.fail("value_kpa", "required: the pressure as value_kpa [kPa] or value_mmhg [mmHg]");
  pressure.value_kpa = kpa ? *kpa : *mmhg * kpa_per_mmhg;
  pressure.surface = table.string("surface").value_or(pressure.surface);
  pressure.reverse = table.boolean("reverse").value_or(pressure.reverse);
  pressure.curve = table.string("curve").value_or(pressure.curve);
  return pressure;
}

SpringSpec read_spring(const TomlTableReader& table) {
  SpringSpec spring;
  spring.spring_set = table.string("spring_set").value_or(spring.spring_set);
  spring.law = table.string("law").value_or(spring.law);
  if (spring.law != "tension-only" && spring.law != "linear")
    table.fail("law",
               "unknown spring law \"" + spring.law + "\"; allowed: \"tension-only\", \"linear\"");
  spring.stiffness = table.real_in("stiffness", spring.stiffness, positive, "> 0 [N/mm]");
  if (spring.law == "linear") reject(table, "slack", "by the \"linear\" law (tension-only only)");
  spring.slack = table.real_in("slack", spring.slack, non_negative, ">= 0 [mm]");
  return spring;
}

ContactSpec read_contact(const TomlTableReader& table) {
  ContactSpec contact;
  contact.enabled = table.boolean("enabled").value_or(true);
  contact.surfaces = table.strings("surfaces").value_or(contact.surfaces);
  contact.self_contact = table.boolean("self_contact").value_or(contact.self_contact);
  contact.k_c = table.real_in("k_c", contact.k_c, positive, "> 0 [N]");
  contact.p = table.real_in(
      "p", contact.p, [](double v) { return v > 1.0; }, "> 1 [-]");
  contact.r_in = table.real_in("r_in", contact.r_in, positive, "> 0 [mm]");
  contact.r_out = table.real_in("r_out", contact.r_out, positive, "> 0 [mm]");
  if (contact.r_in >= contact.r_out) {
    std::ostringstream message;
    message << "r_in = " << contact.r_in << " mm must be < r_out = " << contact.r_out << " mm";
    table.fail(table.has("r_in") ? "r_in" : "r_out", message.str());
  }
  contact.w_tol = table.real_in(
      "w_tol", contact.w_tol, [](double v) { return v >= 0.0 && v <= 1.0; }, "in [0, 1]");
  if (const std::optional<long long> order = table.integer("quadrature")) {
    if (*order != 0 && (*order < 2 || *order > 4))
      table.fail("quadrature", "value " + std::to_string(*order) +
                                   " is out of range: 0 (automatic), 2, 3 or 4");
    contact.quadrature = static_cast<int>(*order);
  }
  contact.pairs = table.string("pairs").value_or(contact.pairs);
  if (contact.pairs != "points" && contact.pairs != "elements")
    table.fail("pairs", "\"" + contact.pairs + "\" is not \"points\" or \"elements\"");
  contact.barrier = table.boolean("barrier").value_or(contact.barrier);
  contact.barrier_distance =
      table.real_in("barrier_distance", contact.barrier_distance, positive, "> 0 [mm]");
  contact.barrier_stiffness =
      table.real_in("barrier_stiffness", contact.barrier_stiffness, positive, "> 0 [N/mm]");
  return contact;
}

CurveSpec read_curve(const TomlTableReader& table) {
  CurveSpec curve;
  const std::optional<std::string> name = table.string("name");
  if (!name || name->empty()) table.fail("name", "required: the name steps and loads refer to");
  if (*name == "ramp")
    table.fail("name", "\"ramp\" is built in ((0,0) to (1,1)); choose another name");
  curve.name = *name;
  const toml::array* points = table.array("points");
  if (!points || points->empty())
    table.fail("points", "required: [[t0, v0], [t1, v1], ...] with t increasing");
  for (const toml::node& point : *points) {
    const toml::array* pair = point.as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].is_number() || !(*pair)[1].is_number())
      table.fail("points", "each point must be [time, value], found " + describe_toml_node(point));
    std::array<double, 2> values{};
    for (int k = 0; k < 2; ++k)
      values[k] = (*pair)[k].is_integer() ? static_cast<double>(*(*pair)[k].value<long long>())
                                          : *(*pair)[k].value<double>();
    if (!std::isfinite(values[0]) || !std::isfinite(values[1]))
      table.fail("points", "times and values must be finite");
    if (!curve.points.empty() && values[0] <= curve.points.back()[0]) {
      std::ostringstream message;
      message << "curve times not increasing: time " << values[0] << " follows "
              << curve.points.back()[0];
      table.fail("points", message.str());
    }
    curve.points.push_back(values);
  }
  return curve;
}

StepSpec read_step(const TomlTableReader& table, size_t index, double start_time) {
  StepSpec step;
  step.name = table.string("name").value_or("step" + std::to_string(index + 1));
  if (step.name.empty()) table.fail("name", "must not be empty");
  std::ostringstream after;
  after << "> " << start_time << " (the end of the previous step)";
  step.end_time = table.real_in(
      "end_time", start_time + 1.0, [&](double v) { return v > start_time; }, after.str());
  step.initial_increment =
      table.real_in("initial_increment", step.initial_increment, positive, "> 0");
  step.min_increment = table.real_in("min_increment", step.min_increment, positive, "> 0");
  step.max_increment = table.real_in("max_increment", step.max_increment, positive, "> 0");
  // Names the first of the two keys involved that the table sets.
  auto inconsistent = [&](std::string_view first, std::string_view second,
                          const std::string& rule) {
    std::ostringstream message;
    message << "step increments inconsistent: need " << rule << " (min " << step.min_increment
            << ", initial " << step.initial_increment << ", max " << step.max_increment
            << ", step length " << step.end_time - start_time << ")";
    table.fail(table.has(first) || !table.has(second) ? first : second, message.str());
  };
  if (step.min_increment > step.initial_increment)
    inconsistent("min_increment", "initial_increment", "min_increment <= initial_increment");
  if (step.initial_increment > step.max_increment)
    inconsistent("initial_increment", "max_increment", "initial_increment <= max_increment");
  if (step.min_increment > step.end_time - start_time)
    inconsistent("min_increment", "end_time", "min_increment <= end_time - start of step");
  step.pressure = table.boolean("pressure").value_or(step.pressure);
  step.contact = table.boolean("contact").value_or(step.contact);
  return step;
}

SolverSpec read_solver(const TomlTableReader& table, SolverSpec solver) {
  solver.residual_tolerance = table.real_in(
      "residual_tolerance", solver.residual_tolerance, [](double v) { return v > 0.0 && v < 1.0; },
      "in (0, 1)");
  if (const std::optional<long long> iterations = table.integer("max_iterations")) {
    if (*iterations < 1 || *iterations > 10000)
      table.fail("max_iterations", "value " + std::to_string(*iterations) +
                                       " is out of range: must be in [1, 10000]");
    solver.max_iterations = static_cast<int>(*iterations);
  }
  solver.mass_damping =
      table.real_in("mass_damping", solver.mass_damping, non_negative, ">= 0 [N/mm^3]");
  if (const std::optional<long long> rounds = table.integer("max_damped_steps")) {
    if (*rounds < 1 || *rounds > 10000)
      table.fail("max_damped_steps", "value " + std::to_string(*rounds) +
                                           " is out of range: must be in [1, 10000]");
    solver.max_damped_steps = static_cast<int>(*rounds);
  }
  if (const std::optional<long long> held = table.integer("held_factor_iterations")) {
    if (*held < 0 || *held > 1000)
      table.fail("held_factor_iterations",
                 "value " + std::to_string(*held) + " is out of range: must be in [0, 1000]");
    solver.held_factor_iterations = static_cast<int>(*held);
  }
  if (table.has("step_trust_radius"))
    solver.step_trust_radius = table.real_in("step_trust_radius", 0.0, non_negative, ">= 0 [mm]");
  solver.step_control = table.string("step_control").value_or(solver.step_control);
  if (solver.step_control != "residual" && solver.step_control != "energy")
    table.fail("step_control", "\"" + solver.step_control + "\" is not \"residual\" or \"energy\"");
  return solver;
}

/// The [generator] keys: every MitralValveParameters member under its own name.
struct GeneratorRealKey {
  const char* name;
  double MitralValveParameters::*member;
};
struct GeneratorIntegerKey {
  const char* name;
  int MitralValveParameters::*member;
};
using P = MitralValveParameters;
constexpr GeneratorRealKey generator_reals[] = {
    {"anteroposterior_diameter", &P::anteroposterior_diameter},
    {"intercommissural_diameter", &P::intercommissural_diameter},
    {"saddle_height_ratio", &P::saddle_height_ratio},
    {"anterior_depth_fraction", &P::anterior_depth_fraction},
    {"trigone_fraction", &P::trigone_fraction},
    {"dilation_percent", &P::dilation_percent},
    {"anterior_height", &P::anterior_height},
    {"posterior_height", &P::posterior_height},
    {"posterior_side_scallop_height", &P::posterior_side_scallop_height},
    {"commissural_height", &P::commissural_height},
    {"indentation_height", &P::indentation_height},
    {"posterior_indentation_height", &P::posterior_indentation_height},
    {"commissural_width", &P::commissural_width},
    {"leaflet_scale", &P::leaflet_scale},
    {"p2_width_fraction", &P::p2_width_fraction},
    {"anterior_profile_exponent", &P::anterior_profile_exponent},
    {"scallop_profile_exponent", &P::scallop_profile_exponent},
    {"opening_angle_degrees", &P::opening_angle_degrees},
    {"mesh_size", &P::mesh_size},
    {"commissural_refinement", &P::commissural_refinement},
    {"papillary_depth", &P::papillary_depth},
    {"papillary_inset", &P::papillary_inset},
    {"papillary_posterior_offset", &P::papillary_posterior_offset},
    {"marginal_chord_spacing", &P::marginal_chord_spacing},
    {"strut_height_fraction", &P::strut_height_fraction},
    {"basal_height_fraction", &P::basal_height_fraction},
    {"chord_stiffness", &P::chord_stiffness},
    {"prolapse_chord_stiffness", &P::prolapse_chord_stiffness},
    {"chord_slack", &P::chord_slack},
    {"prolapse_chord_slack", &P::prolapse_chord_slack},
};
constexpr GeneratorIntegerKey generator_integers[] = {
    {"circumferential_divisions", &P::circumferential_divisions},
    {"radial_divisions", &P::radial_divisions},
    {"strut_chords_per_side", &P::strut_chords_per_side},
    {"basal_chords_per_scallop", &P::basal_chords_per_scallop},
};

MitralValveParameters read_generator(const TomlTableReader& table) {
  MitralValveParameters parameters;
  for (const GeneratorRealKey& key : generator_reals)
    if (const std::optional<double> value = table.real(key.name)) parameters.*key.member = *value;
  for (const GeneratorIntegerKey& key : generator_integers)
    if (const std::optional<long long> value = table.integer(key.name)) {
      if (*value < 0 || *value > 100000)
        table.fail(key.name, "value " + std::to_string(*value) + " is out of range");
      parameters.*key.member = static_cast<int>(*value);
    }
  try {
    parameters.validate();
  } catch (const ConfigError& error) {
    // Name the file and line of the offending key when the table sets it.
    const std::string prefix = "generator.";
    const std::string& key = error.key();
    const std::string member = key.rfind(prefix, 0) == 0 ? key.substr(prefix.size()) : key;
    if (table.has(member)) {
      std::string message = error.what();
      const std::string quoted = "'" + key + "': ";
      if (message.rfind(quoted, 0) == 0) message = message.substr(quoted.size());
      table.fail(member, message);
    }
    throw;
  }
  return parameters;
}

std::vector<std::string> generator_keys() {
  std::vector<std::string> keys;
  for (const GeneratorRealKey& key : generator_reals) keys.emplace_back(key.name);
  for (const GeneratorIntegerKey& key : generator_integers) keys.emplace_back(key.name);
  return keys;
}

void read_annulus(const TomlTableReader& table, ValveSpec* valve) {
  const std::string support = table.string("support").value_or("pinned");
  if (support == "pinned") {
    valve->annulus = AnnulusSupport::pinned;
    reject(table, "stiffness", "by support = \"pinned\" (set support = \"compliant\")");
  } else if (support == "compliant") {
    valve->annulus = AnnulusSupport::compliant;
  } else {
    table.fail("support",
               "unknown annulus support \"" + support + "\"; allowed: \"pinned\", \"compliant\"");
  }
  valve->annulus_stiffness =
      table.real_in("stiffness", valve->annulus_stiffness, positive, "> 0 [N/mm]");
}

MetricsSpec read_metrics(const TomlTableReader& table, MetricsSpec metrics) {
  metrics.enabled = table.boolean("enabled").value_or(true);
  metrics.annulus_set = table.string("annulus_set").value_or(metrics.annulus_set);
  if (metrics.annulus_set.empty()) table.fail("annulus_set", "must name the annulus node set");
  metrics.leaflet_set = table.string("leaflet_set").value_or(metrics.leaflet_set);
  metrics.regions = table.strings("regions").value_or(metrics.regions);
  metrics.roa_resolution =
      table.real_in("roa_resolution_mm", metrics.roa_resolution, non_negative, ">= 0 [mm]");
  if (const auto direction = table.reals("atrial_direction")) {
    if (direction->size() != 3 ||
        ((*direction)[0] == 0.0 && (*direction)[1] == 0.0 && (*direction)[2] == 0.0))
      table.fail("atrial_direction", "expected 3 numbers [x, y, z], not all zero");
    for (int d = 0; d < 3; ++d) metrics.atrial_direction[d] = (*direction)[d];
  }
  metrics.contact_pressure_threshold_kpa =
      table.real_in("contact_pressure_threshold_kpa", metrics.contact_pressure_threshold_kpa,
                    non_negative, ">= 0 [kPa]");
  metrics.percentile = table.real_in(
      "percentile", metrics.percentile, [](double v) { return v >= 0.0 && v <= 100.0; },
      "in [0, 100] [%]");
  metrics.area_weighted = table.boolean("area_weighted").value_or(metrics.area_weighted);
  metrics.coaptation_anterior =
      table.strings("coaptation_anterior").value_or(metrics.coaptation_anterior);
  metrics.coaptation_posterior =
      table.strings("coaptation_posterior").value_or(metrics.coaptation_posterior);
  metrics.coaptation_line_set =
      table.string("coaptation_line_set").value_or(metrics.coaptation_line_set);
  metrics.coaptation_spacing =
      table.real_in("coaptation_spacing_mm", metrics.coaptation_spacing, positive, "> 0 [mm]");
  return metrics;
}

AnchorSpec read_anchor(const TomlTableReader& table) {
  AnchorSpec anchor;
  const std::optional<std::string> node_set = table.string("node_set");
  if (!node_set || node_set->empty()) table.fail("node_set", "required: the node set to anchor");
  anchor.node_set = *node_set;
  anchor.stiffness = table.real_in("stiffness", anchor.stiffness, positive, "> 0 [N/mm]");
  return anchor;
}

/// A curve name used by `key` must be "ramp" or one of [[curve]].
void check_curve_reference(const TomlTableReader& table, std::string_view key,
                           const std::string& name, const std::vector<CurveSpec>& curves) {
  if (name.empty() || name == "ramp") return;
  for (const CurveSpec& curve : curves)
    if (curve.name == name) return;
  std::string known = "\"ramp\"";
  for (const CurveSpec& curve : curves) known += ", \"" + curve.name + "\"";
  table.fail(key, "unknown curve \"" + name + "\"; defined: " + known);
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::filesystem::path& file) {
  const std::string file_name = file.string();
  toml::table document;
  try {
    document = toml::parse(text, file_name);
  } catch (const toml::parse_error& error) {
    throw InputError(file_name, static_cast<int>(error.source().begin.line),
                     "invalid TOML: " + std::string(error.description()));
  }
  const TomlTableReader root(document, "", file_name,
                             {"mesh", "valve", "landmarks", "generator", "annulus", "thickness",
                              "material", "boundary", "pressure", "springs", "anchor", "contact",
                              "curve", "step", "solver", "metrics", "output"});
  Scenario scenario;
  scenario.source = file;
  auto resolve = [&](const std::string& path) {
    const std::filesystem::path p(path);
    return p.is_absolute() ? p : (file.parent_path() / p).lexically_normal();
  };
  const std::optional<std::string> mesh = root.string("mesh");
  const std::optional<std::string> valve = root.string("valve");
  if (mesh && valve)
    root.fail("valve", "give either mesh (a bare mesh) or valve (a valve to close), not both");
  if (!valve && (!mesh || mesh->empty()))
    root.fail("mesh",
              "required: path of the mesh file (.inp or .vtk), or valve = \"builtin:normal\"");
  if (mesh) scenario.mesh = resolve(*mesh);
  if (valve) {
    if (valve->empty())
      root.fail("valve", "must name a built-in valve (\"builtin:normal\", \"builtin:prolapse\", "
                         "\"builtin:dilated\") or a valve mesh file");
    ValveSpec spec;
    spec.builtin = valve->rfind("builtin:", 0) == 0;
    spec.source = spec.builtin ? *valve : resolve(*valve).string();
    if (!spec.builtin) scenario.mesh = spec.source;
    if (const std::optional<std::string> landmarks = root.string("landmarks")) {
      if (spec.builtin)
        root.fail("landmarks", "not used by a built-in valve (its generator names every set)");
      spec.landmarks = resolve(*landmarks);
    }
    if (const toml::table* table = root.table("generator")) {
      std::vector<std::string> keys = generator_keys();
      keys.insert(keys.end(), {"annulus_file", "papillary_file"});
      const TomlTableReader reader(*table, "generator", file_name, keys);
      if (!spec.builtin)
        root.fail("generator", "only for built-in valves (valve = \"builtin:...\")");
      spec.generator = read_generator(reader);
      const auto path_key = [&](std::string_view key) -> std::filesystem::path {
        const std::optional<std::string> path = reader.string(key);
        if (!path) return {};
        if (path->empty()) reader.fail(key, "must name a CSV file (x,y,z per line)");
        return resolve(*path);
      };
      spec.annulus_file = path_key("annulus_file");
      spec.papillary_file = path_key("papillary_file");
      if (!spec.papillary_file.empty() && spec.annulus_file.empty())
        reader.fail("papillary_file",
                    "needs annulus_file (the tips of the generated annulus are placed by the "
                    "papillary_* parameters)");
    }
    if (const toml::table* table = root.table("annulus"))
      read_annulus(TomlTableReader(*table, "annulus", file_name, {"support", "stiffness"}), &spec);
    scenario.valve = spec;
    scenario.contact.enabled = true;
    scenario.metrics.enabled = true;
    // Closure from the open, unloaded reference: the leaflets swing shut through states
    // with no tension, which only pseudo-transient steps get through (docs/scenario.md).
    scenario.solver.mass_damping = valve_mass_damping;
  } else {
    for (const char* key : {"landmarks", "generator", "annulus"})
      reject(root, key, "without valve = ... (a bare mesh has no valve to generate or support)");
  }
  scenario.thickness = root.real_in("thickness", scenario.thickness, positive, "> 0 [mm]");

  if (const toml::table* table = root.table("material"))
    scenario.material =
        read_material(TomlTableReader(*table, "material", file_name,
                                      {"type", "c0_kpa", "c1_kpa", "c2", "shear_modulus_kpa",
                                       "incompressible", "bulk_modulus_kpa", "bending"}));

  std::vector<const toml::table*> curve_tables = root.tables("curve");
  for (size_t i = 0; i < curve_tables.size(); ++i) {
    const TomlTableReader table(*curve_tables[i], indexed("curve", i), file_name,
                                {"name", "points"});
    CurveSpec curve = read_curve(table);
    for (const CurveSpec& other : scenario.curves)
      if (other.name == curve.name)
        table.fail("name", "curve \"" + curve.name + "\" defined twice");
    scenario.curves.push_back(std::move(curve));
  }

  std::vector<const toml::table*> boundary_tables = root.tables("boundary");
  for (size_t i = 0; i < boundary_tables.size(); ++i) {
    const TomlTableReader table(*boundary_tables[i], indexed("boundary", i), file_name,
                                {"node_set", "fix", "displacement", "curve"});
    scenario.boundaries.push_back(read_boundary(table));
    check_curve_reference(table, "curve", scenario.boundaries.back().curve, scenario.curves);
  }

  if (const toml::table* table = root.table("pressure")) {
    const TomlTableReader reader(*table, "pressure", file_name,
                                 {"value_kpa", "value_mmhg", "surface", "reverse", "curve"});
    scenario.pressure = read_pressure(reader);
    check_curve_reference(reader, "curve", scenario.pressure->curve, scenario.curves);
  }

  std::vector<const toml::table*> spring_tables = root.tables("springs");
  for (size_t i = 0; i < spring_tables.size(); ++i)
    scenario.springs.push_back(
        read_spring(TomlTableReader(*spring_tables[i], indexed("springs", i), file_name,
                                    {"spring_set", "law", "stiffness", "slack"})));

  if (const toml::table* table = root.table("contact"))
    scenario.contact = read_contact(TomlTableReader(
        *table, "contact", file_name,
        {"enabled", "surfaces", "self_contact", "k_c", "p", "r_in", "r_out", "w_tol", "pairs",
         "quadrature", "barrier", "barrier_distance", "barrier_stiffness"}));

  std::vector<const toml::table*> anchor_tables = root.tables("anchor");
  for (size_t i = 0; i < anchor_tables.size(); ++i)
    scenario.anchors.push_back(read_anchor(
        TomlTableReader(*anchor_tables[i], indexed("anchor", i), file_name, {"node_set", "stiffness"})));

  std::vector<const toml::table*> step_tables = root.tables("step");
  double start_time = 0.0;
  std::set<std::string> step_names;
  for (size_t i = 0; i < step_tables.size(); ++i) {
    const TomlTableReader table(*step_tables[i], indexed("step", i), file_name,
                                {"name", "end_time", "initial_increment", "min_increment",
                                 "max_increment", "pressure", "contact"});
    StepSpec step = read_step(table, i, start_time);
    if (!step_names.insert(step.name).second)
      table.fail("name", "step name \"" + step.name + "\" used twice");
    start_time = step.end_time;
    scenario.steps.push_back(std::move(step));
  }
  if (scenario.steps.empty()) {
    scenario.steps.push_back(StepSpec{});
    if (scenario.valve) scenario.steps.back().initial_increment = valve_initial_increment;
  }

  if (const toml::table* table = root.table("solver"))
    scenario.solver = read_solver(
        TomlTableReader(*table, "solver", file_name,
                        {"residual_tolerance", "max_iterations", "mass_damping", "max_damped_steps",
                         "held_factor_iterations", "step_trust_radius", "step_control"}),
        scenario.solver);

  if (const toml::table* table = root.table("metrics"))
    scenario.metrics = read_metrics(
        TomlTableReader(*table, "metrics", file_name,
                        {"enabled", "annulus_set", "leaflet_set", "regions", "roa_resolution_mm",
                         "atrial_direction", "contact_pressure_threshold_kpa", "percentile",
                         "area_weighted", "coaptation_anterior", "coaptation_posterior",
                         "coaptation_line_set", "coaptation_spacing_mm"}),
        scenario.metrics);

  if (const toml::table* table = root.table("output")) {
    const TomlTableReader reader(*table, "output", file_name, {"node_sets"});
    scenario.report_node_sets = reader.strings("node_sets").value_or(std::vector<std::string>{});
    std::set<std::string> seen;
    for (const std::string& name : scenario.report_node_sets)
      if (!seen.insert(name).second)
        reader.fail("node_sets", "node set \"" + name + "\" listed twice");
  }
  return scenario;
}

std::string read_scenario_text(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw InputError(file.string(), 0, "scenario file does not exist");
  if (std::filesystem::is_directory(file, error))
    throw InputError(file.string(), 0, "scenario path is a directory, not a file");
  std::ifstream input(file, std::ios::binary);
  if (!input) throw InputError(file.string(), 0, "cannot open the scenario file for reading");
  std::ostringstream text;
  text << input.rdbuf();
  if (input.bad()) throw InputError(file.string(), 0, "read error");
  return text.str();
}

Scenario read_scenario(const std::filesystem::path& file) {
  return parse_scenario(read_scenario_text(file), file);
}

}  // namespace valveplan::fem
