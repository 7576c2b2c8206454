// Benchmark command-line checks (see the header).
#include "app/benchmark_arguments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "app/process_settings.hpp"

namespace valveplan::app {

std::optional<int> check_benchmark_arguments(int argc, const char* const* argv,
                                             const std::vector<std::string>& known,
                                             const std::string& program, const std::string& usage) {
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--help" || argument == "-h") {
      std::printf("%s", usage.c_str());
      return 0;
    }
    const bool listed = std::find(known.begin(), known.end(), argument) != known.end();
    if (!listed || i + 1 >= argc) {
      std::fprintf(stderr, "%s: %s '%s'\n%s", program.c_str(),
                   listed ? "missing value for" : "unknown option", argument.c_str(),
                   usage.c_str());
      return 2;
    }
    ++i;  // its value
  }
  return std::nullopt;
}

double benchmark_number(const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double number = 0.0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;  // not a number, or out of range
  }
  if (used == 0 || used != value.size())
    throw std::runtime_error(key + " takes a number, not \"" + value + "\"");
  return number;
}

int benchmark_integer(const std::string& key, const std::string& value) {
  const double number = benchmark_number(key, value);
  if (number != std::floor(number) || std::abs(number) > 1e9)
    throw std::runtime_error(key + " takes an integer, not \"" + value + "\"");
  return static_cast<int>(number);
}

int benchmark_main(const std::string& program, int argc, char** argv,
                   int (*body)(int argc, char** argv)) {
  apply_process_settings();
  try {
    return body(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), error.what());
    return 2;
  }
}

}  // namespace valveplan::app
