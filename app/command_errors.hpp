// How the commands that print only their result (info, export) report a failure: one line
// "valveplan: error: ..." on stderr and the exit code of its kind (app/exit_codes.hpp).
// `simulate` reports through its Log instead, and removes an output folder it created.
#pragma once

#include <functional>

namespace valveplan::app {

/// Runs `command` and returns its exit code; what it throws becomes a message and a code:
/// InputError or ConfigError -> exit_bad_input, OutputError -> exit_output_error, anything
/// else -> exit_internal_error ("internal error: ...").
int run_reporting_errors(const std::function<int()>& command);

}  // namespace valveplan::app
