// The `valveplan` command line (CLI11): subcommands and their exit codes.
#pragma once

namespace valveplan::app {

/// Parses the command line and runs the subcommand:
///   valveplan simulate SCENARIO.toml --out DIR [--quiet | --verbose | --json-log]
///   valveplan info MESH [--json]
///   valveplan export SCENARIO.toml --out FILE.feb|.inp|.vtk
/// Returns an ExitCode (app/exit_codes.hpp): 0 success, 1 numerical failure (results
/// written with status "failed"), 2 bad input incl. a bad command line (nothing
/// written), 3 results could not be written, 4 internal error. --help and --version
/// return 0.
int run_cli(int argc, char** argv);

}  // namespace valveplan::app
