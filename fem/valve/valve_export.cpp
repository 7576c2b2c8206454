// Valve export (see the header).
#include "fem/valve/valve_export.hpp"

#include <sstream>
#include <string>
#include <utility>

#include "fem/core/check.hpp"
#include "fem/io/abaqus_writer.hpp"
#include "fem/io/atomic_file.hpp"
#include "fem/io/febio_anchors.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/io/vtk_writer.hpp"
#include "fem/valve/valve_side_file.hpp"

namespace valveplan::fem {

ValveFebioOptions::ValveFebioOptions() {
  pressure = PressureSpec{13.332, "", false, "ramp"};
  contact.enabled = true;
}

ValveFebioOptions febio_options_from_scenario(const Scenario& scenario) {
  if (scenario.steps.size() > 1)
    throw ConfigError("steps", "the FEBio export writes one step; the scenario has " +
                                   std::to_string(scenario.steps.size()));
  ValveFebioOptions options;
  options.thickness = scenario.thickness;
  options.material = scenario.material;
  options.pressure = scenario.pressure;
  options.contact = scenario.contact;
  options.pin_annulus = false;
  options.pin_papillary = false;
  options.boundaries = scenario.boundaries;
  options.springs = scenario.springs;
  options.curves = scenario.curves;
  if (!scenario.steps.empty()) options.step = scenario.steps.front();
  options.solver = scenario.solver;
  options.anchors = scenario.anchors;
  return options;
}

FebioExport valve_febio_export(const ValveModel& valve, const ValveFebioOptions& options) {
  const Mesh& mesh = valve.mesh;
  FebioExport model;
  model.title =
      "ValvePlan valve '" + valve.name + "' (" + std::string(valve_kind_name(valve.kind)) + ")";
  model.thickness = options.thickness;
  model.material = options.material;
  const std::string leaflets = mesh.shell_sets.count("leaflets") ? "leaflets" : "";
  if (options.pin_annulus && mesh.node_sets.count("annulus"))
    model.boundaries.push_back(BoundarySpec{"annulus", {true, true, true}, {0.0, 0.0, 0.0}, ""});
  if (options.pin_papillary && mesh.node_sets.count("papillary_tips"))
    model.boundaries.push_back(
        BoundarySpec{"papillary_tips", {true, true, true}, {0.0, 0.0, 0.0}, ""});
  for (const BoundarySpec& boundary : options.boundaries) model.boundaries.push_back(boundary);
  model.pressure = options.pressure;
  if (model.pressure && model.pressure->surface.empty()) model.pressure->surface = leaflets;
  model.contact = options.contact;
  if (model.contact.enabled && model.contact.surfaces.empty() && !leaflets.empty())
    model.contact.surfaces = {leaflets};
  model.springs = options.springs.empty() ? chord_spring_specs(valve) : options.springs;
  model.curves = options.curves;
  model.step = options.step;
  model.solver = options.solver;
  return model;
}

namespace {
// The valve's mesh with the options' anchors as ground springs (febio_anchors.hpp), and the
// export around it.
std::pair<Mesh, FebioExport> febio_mesh_and_model(const ValveModel& valve,
                                                  const ValveFebioOptions& options) {
  std::pair<Mesh, FebioExport> result{valve.mesh, valve_febio_export(valve, options)};
  add_ground_springs(options.anchors, options.ground_spring_length, &result.first, &result.second);
  return result;
}
}  // namespace

void write_valve_feb(const ValveModel& valve, const ValveFebioOptions& options,
                     const std::filesystem::path& file) {
  const auto [mesh, model] = febio_mesh_and_model(valve, options);
  write_febio(mesh, model, file);
}

void write_valve_feb(const ValveModel& valve, const ValveFebioOptions& options, std::ostream& out) {
  const auto [mesh, model] = febio_mesh_and_model(valve, options);
  write_febio(mesh, model, out);
}

void write_valve_vtk(const ValveModel& valve, const std::filesystem::path& file) {
  write_vtk(valve.mesh, file);
}

void write_valve_inp(const ValveModel& valve, const std::filesystem::path& file) {
  write_abaqus(valve.mesh, file);
}

void write_valve_side_file(const ValveModel& valve, const std::filesystem::path& file) {
  write_text_atomically(file, valve_side_file_text(valve));
}

std::optional<ValveMeshFormat> valve_mesh_format(const std::filesystem::path& file) {
  const std::string extension = to_lower(file.extension().string());
  if (extension == ".feb") return ValveMeshFormat::febio;
  if (extension == ".inp") return ValveMeshFormat::abaqus;
  if (extension == ".vtk") return ValveMeshFormat::vtk;
  return std::nullopt;
}

void write_valve_and_side_file(const ValveModel& valve, ValveMeshFormat format,
                               const ValveFebioOptions& options, const std::filesystem::path& file,
                               const std::filesystem::path& side) {
  std::ostringstream mesh;
  switch (format) {  // no default: -Wswitch names a format added without its writer
    case ValveMeshFormat::febio:
      write_valve_feb(valve, options, mesh);
      break;
    case ValveMeshFormat::abaqus:
      write_abaqus(valve.mesh, mesh);
      break;
    case ValveMeshFormat::vtk:
      write_vtk(valve.mesh, mesh);
      break;
  }
  const std::string mesh_text = mesh.str();
  const std::string side_text = valve_side_file_text(valve);
  write_texts_atomically({{file, mesh_text}, {side, side_text}});
}

}  // namespace valveplan::fem
