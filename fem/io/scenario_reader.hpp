// Reader of scenario files (TOML) into a Scenario: the schema is documented key by key,
// with units and defaults, in docs/scenario.md. Every key is checked: unknown keys, wrong
// types and out-of-range values throw a ConfigError naming the full dotted key
// ("material.c0_kpa", "boundary[2].fix"), the value, the allowed range and the file:line.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "fem/io/scenario.hpp"

namespace valveplan::fem {

/// Reads and checks a scenario file. The mesh path is resolved relative to the scenario
/// file's folder. Throws InputError(file, line, ...) when the file cannot be read or is
/// not valid TOML, ConfigError for a bad key or value. Checks made here are the ones the
/// scenario alone allows (ranges, curve names, step times); names of mesh sets are
/// checked later against the mesh by validate_scenario().
Scenario read_scenario(const std::filesystem::path& file);

/// The text of a scenario file, as read_scenario reads it (for a caller that keeps the text
/// too: the results' provenance). Throws InputError(file, 0, ...) when it does not exist, is
/// a folder, or cannot be read.
std::string read_scenario_text(const std::filesystem::path& file);

/// Same as read_scenario on the text of a scenario; `file` is where it came from (used for
/// messages and to resolve the mesh path).
Scenario parse_scenario(std::string_view text, const std::filesystem::path& file);

}  // namespace valveplan::fem
