// Benchmark command-line checks (see the header).
#include "app/benchmark_arguments.hpp"

#include <algorithm>
#include <cstdio>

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

}  // namespace valveplan::app
