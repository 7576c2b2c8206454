// Tests of read_mesh: dispatch by extension on files written into a temporary folder,
// errors for missing/unknown files, and the degenerate-element checks naming the element
// by its id in the file and its line.
#include "fem/io/mesh_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

class MeshReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("valveplan-mesh-reader-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path file = folder_ / name;
    std::ofstream(file) << text;
    return file;
  }

  /// read_mesh(file) expecting an InputError.
  InputError read_error(const std::filesystem::path& file) {
    try {
      read_mesh(file);
    } catch (const InputError& error) {
      return error;
    }
    ADD_FAILURE() << "no InputError reading " << file;
    return InputError("", 0, "");
  }

  std::filesystem::path folder_;
};

const char* const square_nodes =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 2, 0, 0\n";

TEST_F(MeshReaderTest, DispatchesOnTheExtensionCaseInsensitively) {
  const Mesh abaqus = read_mesh(
      write("plate.INP", std::string(square_nodes) + "*ELEMENT, TYPE=S4\n1, 1, 2, 3, 4\n"));
  EXPECT_EQ(abaqus.node_count(), 5);
  EXPECT_EQ(abaqus.shells.size(), 1u);
  const Mesh vtk = read_mesh(write("plate.vtk",
                                   "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
                                   "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n"));
  EXPECT_EQ(vtk.node_count(), 3);
  EXPECT_EQ(vtk.shells.size(), 1u);
  EXPECT_FALSE(vtk.shells[0].is_quad());
}

TEST_F(MeshReaderTest, MissingUnknownAndEmptyFilesAreNamed) {
  const InputError missing = read_error(folder_ / "absent.inp");
  EXPECT_EQ(missing.file(), (folder_ / "absent.inp").string());
  EXPECT_NE(std::string(missing.what()).find("does not exist"), std::string::npos);
  const InputError unknown = read_error(write("valve.stl", "solid\n"));
  EXPECT_NE(std::string(unknown.what()).find("unknown mesh format '.stl'"), std::string::npos);
  const InputError empty = read_error(write("nodes.inp", square_nodes));
  EXPECT_NE(std::string(empty.what()).find("no shell or spring elements"), std::string::npos);
  const InputError folder = read_error(folder_);
  EXPECT_NE(std::string(folder.what()).find("directory"), std::string::npos);
}

TEST_F(MeshReaderTest, ZeroAreaTriangleIsNamedByItsFileId) {
  const InputError error = read_error(write(
      "flat.inp", std::string(square_nodes) + "*ELEMENT, TYPE=S3\n11, 1, 2, 3\n17, 1, 2, 5\n"));
  EXPECT_EQ(error.line(), 9);
  EXPECT_NE(std::string(error.what()).find("element 17 is degenerate: zero area"),
            std::string::npos);
}

TEST_F(MeshReaderTest, RepeatedAndCoincidentNodes) {
  const InputError repeated = read_error(
      write("repeated.inp", std::string(square_nodes) + "*ELEMENT, TYPE=S4R\n3, 1, 2, 2, 4\n"));
  EXPECT_NE(std::string(repeated.what()).find("element 3 is degenerate: repeated node 2"),
            std::string::npos);
  const InputError coincident = read_error(write(
      "coincident.inp", std::string(square_nodes) + "6, 1, 1, 0\n*ELEMENT, TYPE=S3\n4, 1, 3, 6\n"));
  EXPECT_NE(std::string(coincident.what()).find("nodes 3 and 6 coincide"), std::string::npos);
}

TEST_F(MeshReaderTest, NonConvexAndSelfCrossingQuadsAreDegenerate) {
  // Node 6 at (0.2, 0.2) makes 1-2-6-4 a dart: non-zero area, reflex corner at node 6.
  const InputError dart =
      read_error(write("dart.inp", std::string(square_nodes) +
                                       "6, 0.2, 0.2, 0\n*ELEMENT, TYPE=S4\n8, 1, 2, 6, 4\n"));
  EXPECT_EQ(dart.line(), 9);
  EXPECT_NE(std::string(dart.what()).find("element 8 is degenerate: not convex at node 6"),
            std::string::npos);
  // 1-2-4-3 is a bow tie: its vector area vanishes.
  const InputError bow_tie = read_error(
      write("bowtie.inp", std::string(square_nodes) + "*ELEMENT, TYPE=S4\n5, 1, 2, 4, 3\n"));
  EXPECT_NE(std::string(bow_tie.what()).find("element 5 is degenerate: zero area"),
            std::string::npos);
}

TEST_F(MeshReaderTest, ZeroLengthSpring) {
  const InputError error =
      read_error(write("chord.inp", std::string(square_nodes) +
                                        "9, 2, 0, 0\n*ELEMENT, TYPE=T3D2\n21, 1, 2\n22, 5, 9\n"));
  EXPECT_EQ(error.line(), 10);
  EXPECT_NE(std::string(error.what()).find("element 22 is degenerate: zero length"),
            std::string::npos);
}

TEST_F(MeshReaderTest, DegenerateVtkCellIsNamedAsCell) {
  const InputError error =
      read_error(write("line.vtk",
                       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"
                       "POINTS 3 float\n0 0 0 1 0 0 2 0 0\nPOLYGONS 1 4\n3 0 1 2\n"));
  EXPECT_EQ(error.line(), 8);
  EXPECT_NE(std::string(error.what()).find("cell 1 is degenerate: zero area"), std::string::npos);
}

}  // namespace
}  // namespace valveplan::fem
