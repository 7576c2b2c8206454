// Provenance strings (see the header).
#include "fem/io/provenance.hpp"

#include <ctime>
#include <system_error>

#include "fem/core/check.hpp"
#include "fem/io/sha256.hpp"

namespace valveplan::fem {

std::string program_version() {
#ifdef VALVEPLAN_VERSION
  return VALVEPLAN_VERSION;
#else
  return "unknown";
#endif
}

std::string program_git_hash() {
#ifdef VALVEPLAN_GIT_HASH
  return VALVEPLAN_GIT_HASH;
#else
  return "unknown";
#endif
}

std::string utc_timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

InputFile hashed_input_file(const std::string& role, const std::filesystem::path& path) {
  InputFile file{role, path, "unreadable"};
  try {
    file.sha256 = file_sha256(path);
  } catch (const InputError&) {
  }
  return file;
}

std::vector<InputFile> input_files(const Scenario& scenario) {
  std::vector<InputFile> files;
  const auto add = [&](const char* role, const std::filesystem::path& path) {
    if (!path.empty()) files.push_back(hashed_input_file(role, path));
  };
  std::error_code error;
  if (std::filesystem::is_regular_file(scenario.source, error)) add("scenario", scenario.source);
  add("mesh", scenario.mesh);
  if (scenario.valve) {
    add("landmarks", scenario.valve->landmarks);
    add("annulus", scenario.valve->annulus_file);
    add("papillary", scenario.valve->papillary_file);
  }
  return files;
}

}  // namespace valveplan::fem
