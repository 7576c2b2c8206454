// The benchmarks' argument check: known "--option value" pairs pass; --help is exit 0; an
// unknown option (a typo) or a missing value is exit 2, so no benchmark runs its defaults
// by mistake.
#include "app/benchmark_arguments.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace valveplan::app
