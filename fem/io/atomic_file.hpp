// Atomic replacement of output files: every result file is written under a temporary name
// in its destination folder and renamed over the target only once complete, so a reader
// (or a crash) never sees a half-written file and an earlier result is never corrupted.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace valveplan::fem {

/// An output file could not be written (disk full, permissions). what() names the path.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

/// A fresh temporary path beside `target`: "<folder>/.<name>.tmp-<pid>-<n>".
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

/// Renames `temporary` over `target` (atomic within one file system); removes
/// `temporary` and throws OutputError on failure.
void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target);

/// Writes `text` to a temporary file beside `target`, flushes it to disk, then renames it
/// over `target`. Throws OutputError (and leaves `target` untouched) on failure.
void write_text_atomically(const std::filesystem::path& target, std::string_view text);

/// A file of write_texts_atomically: its target and its whole text.
struct TextFile {
  std::filesystem::path target;
  std::string_view text;
};

/// Writes several files as one output (a mesh and its side file): each text to a temporary
/// file beside its target, flushed to disk, and only once every one is written, renames
/// them over their targets in order. A target that is a folder is refused before anything
/// is written. A failure while writing (a folder missing, the disk full) removes the
/// temporaries and leaves every target untouched. A rename can then fail only if something
/// else changes the folder or a target meanwhile (another process); that leaves the earlier
/// targets replaced and the later ones untouched, so the files are a pair only if no one
/// else writes there at the same time. Throws OutputError naming the file.
void write_texts_atomically(const std::vector<TextFile>& files);

}  // namespace valveplan::fem
