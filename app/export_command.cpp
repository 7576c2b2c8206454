// The export subcommand (see the header).
#include "app/export_command.hpp"

#include <iostream>
#include <optional>
#include <string>

#include "app/command_errors.hpp"
#include "app/exit_codes.hpp"
#include "fem/core/check.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/valve_export.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace valveplan::app {
namespace {

int run(const ExportOptions& options) {
  const std::optional<fem::ValveMeshFormat> format = fem::valve_mesh_format(options.output);
  if (!format)
    throw fem::InputError(options.output.string(), 0,
                          "unknown export format '" + options.output.extension().string() +
                              "' (supported: .feb FEBio 4, .inp Abaqus, .vtk legacy VTK)");
  fem::Scenario scenario = fem::read_scenario(options.scenario);
  if (!scenario.valve)
    throw fem::ConfigError("valve",
                           "export writes a valve: the scenario needs valve = "
                           "\"builtin:...\" or a valve mesh file (it has mesh = ...)");
  const fem::ValveModel valve = fem::load_valve(scenario);
  scenario = fem::complete_valve_scenario(std::move(scenario), valve);
  fem::validate_scenario(scenario, valve.mesh);
  // The FEBio options are checked before any file is written.
  const fem::ValveFebioOptions febio = *format == fem::ValveMeshFormat::febio
                                           ? fem::febio_options_from_scenario(scenario)
                                           : fem::ValveFebioOptions{};
  // The mesh and its side file replace earlier ones together or not at all.
  const std::filesystem::path side = options.output.string() + ".toml";
  fem::write_valve_and_side_file(valve, *format, febio, options.output, side);
  std::cout << options.output.string() << "\n" << side.string() << "\n";
  return exit_success;
}

}  // namespace

int run_export(const ExportOptions& options) {
  return run_reporting_errors([&] { return run(options); });
}

}  // namespace valveplan::app
