// Files written as one output (write_texts_atomically): every file replaces its target, or,
// when one of them cannot be written, none does and no temporary is left behind.
#include <gtest/gtest.h>

#include <string>

#include "fem/io/atomic_file.hpp"
#include "tests/fem/valve/valve_comparison.hpp"
#include "tests/support/text_files.hpp"

namespace valveplan::fem {
namespace {

int entries(const std::filesystem::path& folder) {
  int count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++count;
  return count;
}

TEST(AtomicFiles, FilesWrittenAsOneOutputReplaceTheirTargetsTogetherOrNotAtAll) {
  const test::TemporaryFolder folder{"atomic-files"};
  const std::filesystem::path mesh = folder.path() / "valve.vtk";
  const std::filesystem::path side = folder.path() / "valve.vtk.toml";
  write_texts_atomically({{mesh, "mesh 1"}, {side, "side 1"}});
  EXPECT_EQ(test::read_text_file(mesh), "mesh 1");
  EXPECT_EQ(test::read_text_file(side), "side 1");

  // The second file's folder is missing: the first target keeps its old text.
  const std::filesystem::path nowhere = folder.path() / "missing" / "valve.vtk.toml";
  EXPECT_THROW(write_texts_atomically({{mesh, "mesh 2"}, {nowhere, "side 2"}}), OutputError);
  EXPECT_EQ(test::read_text_file(mesh), "mesh 1");
  EXPECT_EQ(entries(folder.path()), 2);  // no temporary left

  // The second target is a folder: its rename would fail after the first had replaced
  // its target, so nothing is written at all.
  const std::filesystem::path folder_target = folder.path() / "taken.vtk.toml";
  std::filesystem::create_directory(folder_target);
  EXPECT_THROW(write_texts_atomically({{mesh, "mesh 2"}, {folder_target, "side 2"}}), OutputError);
  EXPECT_EQ(test::read_text_file(mesh), "mesh 1");
  EXPECT_TRUE(std::filesystem::is_empty(folder_target));
  EXPECT_EQ(entries(folder.path()), 3);  // mesh, side and the folder: no temporary left
  std::filesystem::remove(folder_target);

  write_texts_atomically({{mesh, "mesh 3"}, {side, "side 3"}});
  EXPECT_EQ(test::read_text_file(mesh), "mesh 3");
  EXPECT_EQ(test::read_text_file(side), "side 3");
  EXPECT_EQ(entries(folder.path()), 2);
}

}  // namespace
}  // namespace valveplan::fem
