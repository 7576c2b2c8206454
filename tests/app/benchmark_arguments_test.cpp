// The benchmarks' argument check: known "--option value" pairs pass; --help is exit 0; an
// unknown option (a typo) or a missing value is exit 2, so no benchmark runs its defaults
// by mistake. A numeric option's value is read whole or refused naming the option.
#include "app/benchmark_arguments.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace valveplan::app {
namespace {

std::optional<int> check(std::vector<const char*> arguments) {
  arguments.insert(arguments.begin(), "bench");
  return check_benchmark_arguments(static_cast<int>(arguments.size()), arguments.data(),
                                   {"--valve", "--samples"}, "bench", "usage\n");
}

TEST(BenchmarkArguments, KnownPairsPassAndTyposAreRefused) {
  EXPECT_FALSE(check({}).has_value());
  EXPECT_FALSE(check({"--valve", "builtin:normal", "--samples", "3"}).has_value());
  EXPECT_EQ(check({"--help"}), 0);
  EXPECT_EQ(check({"--valve", "builtin:normal", "-h"}), 0);
  EXPECT_EQ(check({"--vlave", "builtin:normal"}), 2);
  EXPECT_EQ(check({"--valve"}), 2);                  // missing value
  EXPECT_EQ(check({"--samples", "3", "extra"}), 2);  // a stray word
}

TEST(BenchmarkArguments, NumbersAreReadWholeOrRefusedNamingTheOption) {
  EXPECT_DOUBLE_EQ(benchmark_number("--mesh-size", "1.25"), 1.25);
  EXPECT_DOUBLE_EQ(benchmark_number("--damping", "1e-3"), 1e-3);
  EXPECT_EQ(benchmark_integer("--samples", "5"), 5);
  for (const char* bad : {"abc", "", "1.0mm", "1e", "1e999"}) {
    try {
      benchmark_number("--mesh-size", bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find("--mesh-size"), std::string::npos);
      EXPECT_NE(std::string(error.what()).find(std::string("\"") + bad + "\""), std::string::npos);
    }
  }
  EXPECT_THROW(benchmark_integer("--samples", "2.5"), std::runtime_error);
  EXPECT_THROW(benchmark_integer("--samples", "1e12"), std::runtime_error);
}

}  // namespace
}  // namespace valveplan::app
