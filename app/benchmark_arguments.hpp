// The benchmarks' command lines (app/bench_*.cpp): options that each take one value.
// A typo must not run the default benchmark instead, so an unknown option or a missing
// value is refused with the usage.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace valveplan::app {

/// Checks argv[1..] as "--option value" pairs against `known`. Returns nothing when the
/// arguments are fine; otherwise the exit code, after printing: 0 for --help / -h (the
/// usage on stdout), 2 for an unknown option or a missing value (a message naming it and
/// the usage on stderr). `program` names the benchmark in messages.
std::optional<int> check_benchmark_arguments(int argc, const char* const* argv,
                                             const std::vector<std::string>& known,
                                             const std::string& program, const std::string& usage);

/// The value of option `key` as a number (the whole of `value`, as std::stod reads it).
/// Throws std::runtime_error naming the option and the value otherwise.
double benchmark_number(const std::string& key, const std::string& value);
/// The same for an integer option (a whole number within +-1e9).
int benchmark_integer(const std::string& key, const std::string& value);

/// A benchmark's main(): applies the valveplan program's process settings
/// (process_settings.hpp) and returns body(argc, argv); an exception out of it (an
/// unreadable or foreign file, a value that is not a number) is printed on stderr after
/// `program` and ends the benchmark with exit 2.
int benchmark_main(const std::string& program, int argc, char** argv,
                   int (*body)(int argc, char** argv));

}  // namespace valveplan::app
