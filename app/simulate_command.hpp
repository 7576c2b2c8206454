// `valveplan simulate SCENARIO.toml --out DIR`: reads and checks every input before
// touching DIR, runs the simulation with a progress display, and writes the results.
#pragma once

#include <filesystem>

#include "app/log.hpp"

namespace valveplan::app {

struct SimulateOptions {
  std::filesystem::path scenario;  ///< the scenario TOML file
  std::filesystem::path output;    ///< output folder (created when missing)
  /// A warm start: a result.h5, or a folder holding one, of an earlier run of a scenario on
  /// the same mesh (fem/io/restart_reader.hpp); empty = from the reference.
  std::filesystem::path start;
  LogMode log_mode = LogMode::normal;
};

/// Runs the command; returns an ExitCode. Order: read scenario -> read mesh ->
/// fem::validate_scenario -> read the start (if any) -> create the output folder ->
/// fem::simulate (from the start's last state, time and contact filter) -> write
/// result.h5, result.xdmf, summary.json (each atomically). A bad input (exit 2) is
/// reported before the output folder is created, so nothing is written; if the folder
/// existed, nothing in it changes. A non-converged run writes its outputs with status
/// "failed" and returns 1.
int run_simulate(const SimulateOptions& options);

}  // namespace valveplan::app
