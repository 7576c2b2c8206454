// Checking that a call refuses a configuration with a fem::ConfigError naming a given key,
// without a hand-written try/ADD_FAILURE/catch at each check:
//   EXPECT_EQ(test::config_error_key([&] { validate_scenario(s, mesh); }), "metrics.regions[10]");
// or, when the message matters too,
//   const auto error = test::config_error([&] { load_valve(given); });
//   ASSERT_TRUE(error) << "no ConfigError";
//   EXPECT_EQ(error->key(), "valve");
//   EXPECT_NE(std::string(error->what()).find("builtin:normal"), std::string::npos);
// Anything else the call throws propagates, so gtest reports it as an unexpected exception.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "fem/core/check.hpp"

namespace valveplan::test {

/// What config_error_key gives when the call returns: no configuration key reads so.
inline constexpr const char* no_config_error = "<no ConfigError>";

/// The ConfigError `call` throws, or nothing when it returns (anything else it throws propagates).
template <class Call>
std::optional<fem::ConfigError> config_error(Call&& call) {
  try {
    std::forward<Call>(call)();
  } catch (const fem::ConfigError& error) {
    return error;
  }
  return std::nullopt;
}

/// The key of the ConfigError `call` throws, or no_config_error when it returns (anything else
/// it throws propagates).
template <class Call>
std::string config_error_key(Call&& call) {
  const std::optional<fem::ConfigError> error = config_error(std::forward<Call>(call));
  return error ? error->key() : std::string(no_config_error);
}

}  // namespace valveplan::test
