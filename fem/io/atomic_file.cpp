// Atomic output files (see the header).
#include "fem/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace valveplan::fem {

std::filesystem::path temporary_path_for(const std::filesystem::path& target) {
  static std::atomic<int> counter{0};
  std::string name(1, '.');
  name += target.filename().string();
  name += ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" + std::to_string(counter++);
  return target.parent_path() / name;
}

void commit_temporary(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw OutputError("cannot move " + temporary.string() + " to " + target.string() + ": " +
                      error.message());
  }
}

namespace {

// Writes `text` to a fresh temporary file beside `target` and flushes it to disk; returns
// its path. Throws OutputError naming the target (and leaves no temporary) on failure.
std::filesystem::path write_temporary(const std::filesystem::path& target, std::string_view text) {
  const std::filesystem::path temporary = temporary_path_for(target);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw OutputError("cannot create " + temporary.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size() &&
                       std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError("cannot write " + target.string() + ": " + std::strerror(saved_errno));
  }
  return temporary;
}

}  // namespace

void write_text_atomically(const std::filesystem::path& target, std::string_view text) {
  commit_temporary(write_temporary(target, text), target);
}

void write_texts_atomically(const std::vector<TextFile>& files) {
  // A target that is a folder would fail its rename after the earlier ones had replaced
  // theirs: refused before anything is written.
  for (const TextFile& file : files) {
    std::error_code ignored;
    if (std::filesystem::is_directory(file.target, ignored))
      throw OutputError("cannot write " + file.target.string() + ": it is a folder");
  }
  std::vector<std::filesystem::path> temporaries;
  temporaries.reserve(files.size());
  auto remove_from = [&](std::size_t first) {
    std::error_code ignored;
    for (std::size_t k = first; k < temporaries.size(); ++k)
      std::filesystem::remove(temporaries[k], ignored);
  };
  try {
    for (const TextFile& file : files)
      temporaries.push_back(write_temporary(file.target, file.text));
  } catch (...) {
    remove_from(0);
    throw;
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    try {
      commit_temporary(temporaries[k], files[k].target);
    } catch (...) {
      remove_from(k + 1);
      throw;
    }
  }
}

}  // namespace valveplan::fem
