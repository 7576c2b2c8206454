// The `valveplan` command line: declares the subcommands and their options with CLI11 and
// hands each to its command function (app/*_command.hpp).
#include "app/cli.hpp"

#include <CLI/CLI.hpp>

#include "app/exit_codes.hpp"
#include "app/export_command.hpp"
#include "app/info_command.hpp"
#include "app/simulate_command.hpp"
#include "fem/io/provenance.hpp"

namespace valveplan::app {

int run_cli(int argc, char** argv) {
  CLI::App app{"ValvePlan: plan transcatheter mitral valve repair by finite element simulation"};
  app.set_version_flag("--version", fem::program_version());
  app.require_subcommand(1);

  SimulateOptions simulate;
  CLI::App* simulate_command = app.add_subcommand(
      "simulate",
      "Run a scenario (docs/scenario.md) and write result.h5, result.xdmf, summary.json");
  simulate_command->add_option("scenario", simulate.scenario, "Scenario file (TOML)")->required();
  simulate_command->add_option("-o,--out", simulate.output, "Output folder (created when missing)")
      ->required();
  simulate_command->add_option("--start", simulate.start,
                               "Warm start: an earlier run's result.h5 (or its folder) on the "
                               "same mesh; the run goes on from its last state and contact pairs");
  bool quiet_flag = false, verbose_flag = false, json_flag = false;
  CLI::Option* quiet = simulate_command->add_flag("-q,--quiet", quiet_flag, "Print errors only");
  CLI::Option* verbose =
      simulate_command->add_flag("-v,--verbose", verbose_flag, "Print details of each stage");
  CLI::Option* json_log = simulate_command->add_flag("--json-log", json_flag,
                                                     "Log as one JSON object per line on stderr");
  quiet->excludes(verbose)->excludes(json_log);
  verbose->excludes(json_log);
  simulate_command->footer(
      "Exit codes: 0 converged, 1 not converged (results written with status \"failed\"),\n"
      "2 bad input (nothing written), 3 results could not be written, 4 internal error.");

  InfoOptions info;
  CLI::App* info_command =
      app.add_subcommand("info",
                         "Read a mesh file (.inp, .vtk, .vtp, .feb) or a scenario's "
                         "valve or mesh (.toml) and print its contents");
  info_command->add_option("file", info.mesh, "Mesh file or scenario")->required();
  info_command->add_flag("--json", info.json, "Print a JSON object");

  ExportOptions exported;
  CLI::App* export_command = app.add_subcommand(
      "export", "Write a valve scenario's valve as FEBio 4 (.feb), Abaqus (.inp) or VTK (.vtk)");
  export_command->add_option("scenario", exported.scenario, "Scenario file (TOML)")->required();
  export_command
      ->add_option("-o,--out", exported.output,
                   "File to write (.feb, .inp or .vtk); its side file FILE.toml goes beside it")
      ->required();
  export_command->footer("Exit codes: 0 written, 2 bad input (nothing written), 3 not written.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? exit_success : exit_bad_input;
  }

  if (simulate_command->parsed()) {
    simulate.log_mode = quiet_flag     ? LogMode::quiet
                        : verbose_flag ? LogMode::verbose
                        : json_flag    ? LogMode::json
                                       : LogMode::normal;
    return run_simulate(simulate);
  }
  if (info_command->parsed()) return run_info(info);
  if (export_command->parsed()) return run_export(exported);
  return exit_bad_input;
}

}  // namespace valveplan::app
