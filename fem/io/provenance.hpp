// What produced a result: program version, git revision, time, the input files with their
// SHA-256 and the scenario text. Written into result.h5 (/provenance) and summary.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fem/io/scenario.hpp"

namespace valveplan::fem {

/// Program version (CMake project version).
std::string program_version();

/// Git revision the program was built from, or "unknown" when the build did not record
/// it (define VALVEPLAN_GIT_HASH at compile time to record it).
std::string program_git_hash();

/// Current UTC time as ISO 8601 ("2024-05-01T12:00:00Z").
std::string utc_timestamp();

/// One file a run read, and its fingerprint.
struct InputFile {
  std::string role;  ///< "scenario", "mesh", "landmarks", "annulus", "papillary" or "start"
  std::filesystem::path path;
  std::string sha256;  ///< 64 hex digits; "unreadable" when the file cannot be read now
};

/// The files a scenario reads, in the order above: the scenario file (when it is one), the
/// mesh or valve mesh file, the valve's side file, the measured annulus and papillary CSVs
/// (those the scenario names), each hashed now (the results are written after the run, so
/// a file changed in between shows a digest that differs from what was read).
std::vector<InputFile> input_files(const Scenario& scenario);

/// One input file with its digest now ("unreadable" when it cannot be read).
InputFile hashed_input_file(const std::string& role, const std::filesystem::path& path);

}  // namespace valveplan::fem
