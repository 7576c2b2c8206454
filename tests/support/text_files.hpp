// A file's whole text, for tests that check what a writer wrote.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace valveplan::test {

/// The bytes of `file` as a string ("" when it cannot be opened: the comparison fails).
inline std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace valveplan::test
