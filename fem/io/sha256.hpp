// SHA-256 (FIPS 180-4) of a byte string or a file, as 64 lowercase hex digits: the
// fingerprint provenance records for every input file of a run, so a result can be traced
// to the exact mesh, side file and measured skeleton it came from.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace valveplan::fem {

/// SHA-256 of `data` in lowercase hex.
std::string sha256_hex(std::string_view data);

/// SHA-256 of the file's bytes in lowercase hex. Throws InputError naming the file when it
/// cannot be read.
std::string file_sha256(const std::filesystem::path& file);

}  // namespace valveplan::fem
