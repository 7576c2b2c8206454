// Error reporting of the info and export commands (see the header).
#include "app/command_errors.hpp"

#include <iostream>
#include <stdexcept>

#include "app/exit_codes.hpp"
#include "fem/core/check.hpp"
#include "fem/io/atomic_file.hpp"

namespace valveplan::app {

int run_reporting_errors(const std::function<int()>& command) {
  try {
    return command();
  } catch (const fem::InputError& error) {
    std::cerr << "valveplan: error: " << error.what() << "\n";
    return exit_bad_input;
  } catch (const fem::ConfigError& error) {
    std::cerr << "valveplan: error: " << error.what() << "\n";
    return exit_bad_input;
  } catch (const fem::OutputError& error) {
    std::cerr << "valveplan: error: " << error.what() << "\n";
    return exit_output_error;
  } catch (const std::exception& error) {
    std::cerr << "valveplan: error: internal error: " << error.what() << "\n";
    return exit_internal_error;
  }
}

}  // namespace valveplan::app
