// Tests of the legacy VTK reader: POLYDATA and UNSTRUCTURED_GRID in the old "n size" and
// the 5.x OFFSETS/CONNECTIVITY layouts, node sets from point data (SCALARS and FIELD),
// shell/spring sets from cell labels, and InputErrors naming file and line.
#include "fem/io/vtk_reader.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

MeshSource parse(const std::string& text) {
  std::istringstream input(text);
  return parse_vtk(input, "valve.vtk");
}

InputError parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, "");
}

// Five points: a quad 0-1-2-3, a triangle 1-4-2, a line 2-3 and a polyline 0-3-2.
const char* const polydata = R"(# vtk DataFile Version 3.0
leaflets exported by a test
ASCII
DATASET POLYDATA
POINTS 5 float
0 0 0  1 0 0  1 1 0
0 1 0
2 0 0
LINES 2 7
2 2 3
3 0 3 2
POLYGONS 2 9
4 0 1 2 3
3 1 4 2
POINT_DATA 5
SCALARS annulus int 1
LOOKUP_TABLE default
1 0 0 1 0
FIELD FieldData 2
papillary 1 5 double
0 0 0.5 0 0
normals 3 5 float
0 0 1 0 0 1 0 0 1 0 0 1 0 0 1
CELL_DATA 4
SCALARS leaflet int
LOOKUP_TABLE default
0 3 1 2
SCALARS thickness float 1
LOOKUP_TABLE default
0.4 0.4 0.38 0.41
SCALARS group float 1
LOOKUP_TABLE default
1 1 2 2
)";

TEST(VtkReader, ReadsPolydataPolygonsAndLines) {
  const MeshSource source = parse(polydata);
  ASSERT_EQ(source.mesh.node_count(), 5);
  EXPECT_DOUBLE_EQ(source.mesh.nodes[4].x(), 2.0);
  EXPECT_EQ(source.nodes[3].line, 7);
  ASSERT_EQ(source.mesh.shells.size(), 2u);
  EXPECT_EQ(source.mesh.shells[0].nodes, (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(source.mesh.shells[1].nodes, (std::array<int, 4>{1, 4, 2, -1}));
  // Cells in VTK order: the 2 lines are cells 1-2, the polygons cells 3-4.
  EXPECT_EQ(source.shells[0].id, 3);
  EXPECT_EQ(source.shells[1].line, 14);
  ASSERT_EQ(source.mesh.springs.size(), 3u);  // one line + a polyline of 2 segments
  EXPECT_EQ(source.mesh.springs[0], (std::array<int, 2>{2, 3}));
  EXPECT_EQ(source.mesh.springs[1], (std::array<int, 2>{0, 3}));
  EXPECT_EQ(source.mesh.springs[2], (std::array<int, 2>{3, 2}));
  EXPECT_EQ(source.springs[2].id, 2);
}

TEST(VtkReader, PointDataArraysDefineNodeSetsOfNonZeroPoints) {
  const MeshSource source = parse(polydata);
  const auto& sets = source.mesh.node_sets;
  ASSERT_EQ(sets.size(), 2u);  // the 3-component "normals" is skipped
  EXPECT_EQ(sets.at("annulus"), (std::vector<int>{0, 3}));
  EXPECT_EQ(sets.at("papillary"), (std::vector<int>{2}));
}

TEST(VtkReader, CellLabelsDefineShellAndSpringSetsPerValue) {
  const MeshSource source = parse(polydata);
  // leaflet: line 1 -> 0 (no set), polyline -> 3, quad -> 1, triangle -> 2.
  EXPECT_EQ(source.mesh.shell_sets.at("leaflet=1"), (std::vector<int>{0}));
  EXPECT_EQ(source.mesh.shell_sets.at("leaflet=2"), (std::vector<int>{1}));
  EXPECT_EQ(source.mesh.spring_sets.at("leaflet=3"), (std::vector<int>{1, 2}));
  // Whole-valued float labels count; the fractional "thickness" does not.
  EXPECT_EQ(source.mesh.spring_sets.at("group=1"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(source.mesh.shell_sets.at("group=2"), (std::vector<int>{0, 1}));
  for (const auto& [name, members] : source.mesh.shell_sets)
    EXPECT_EQ(name.rfind("thickness", 0), std::string::npos) << name;
  EXPECT_EQ(source.mesh.shell_sets.size(), 3u);
}

const char* const grid = R"(# vtk DataFile Version 2.0
grid
ASCII

DATASET UNSTRUCTURED_GRID
POINTS 5 double
0 0 0 1 0 0 1 1 0 0 1 0 2 0 0
CELLS 4 14
1 4
4 0 1 2 3
3 1 4 2
2 2 3
CELL_TYPES 4
1
9
5
3
CELL_DATA 4
FIELD labels 1
region 1 4 int
7 1 2 1
)";

TEST(VtkReader, ReadsUnstructuredGridAndIgnoresVertexCells) {
  const MeshSource source = parse(grid);
  ASSERT_EQ(source.mesh.shells.size(), 2u);
  EXPECT_TRUE(source.mesh.shells[0].is_quad());
  EXPECT_EQ(source.shells[0].id, 2);  // the vertex is cell 1
  EXPECT_EQ(source.mesh.shells[1].nodes, (std::array<int, 4>{1, 4, 2, -1}));
  ASSERT_EQ(source.mesh.springs.size(), 1u);
  EXPECT_EQ(source.mesh.springs[0], (std::array<int, 2>{2, 3}));
  EXPECT_EQ(source.mesh.shell_sets.at("region=1"), (std::vector<int>{0}));
  EXPECT_EQ(source.mesh.shell_sets.at("region=2"), (std::vector<int>{1}));
  EXPECT_EQ(source.mesh.spring_sets.at("region=1"), (std::vector<int>{0}));
  EXPECT_EQ(source.mesh.shell_sets.count("region=7"), 0u);  // only the ignored vertex
}

TEST(VtkReader, ReadsTheOffsetsConnectivityLayoutOfVersion5) {
  const MeshSource source = parse(R"(# vtk DataFile Version 5.1
vtk output
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 4 float
0 0 0 1 0 0 1 1 0 0 1 0
METADATA
INFORMATION 0

CELLS 3 6
OFFSETS vtktypeint64
0 3 6
CONNECTIVITY vtktypeint64
0 1 2 0 2 3
CELL_TYPES 2
5
5
POINT_DATA 4
SCALARS fixed vtktypeint64 1
LOOKUP_TABLE default
1 1 0 0
)");
  ASSERT_EQ(source.mesh.shells.size(), 2u);
  EXPECT_EQ(source.mesh.shells[1].nodes, (std::array<int, 4>{0, 2, 3, -1}));
  EXPECT_EQ(source.shells[1].line, 14);
  EXPECT_EQ(source.mesh.node_sets.at("fixed"), (std::vector<int>{0, 1}));
}

TEST(VtkReader, UnknownCellTypeNamesTheCellTypesLine) {
  const InputError error = parse_error(
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
      "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n");
  EXPECT_EQ(error.line(), 10);
  EXPECT_NE(
      std::string(error.what()).find("cell 1: unknown element type (VTK cell type 10, tetra)"),
      std::string::npos);
}

TEST(VtkReader, CellReferencingMissingPoint) {
  const InputError error = parse_error(
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
      "POLYGONS 2 8\n3 0 1 2\n3 0 1 3\n");
  EXPECT_EQ(error.file(), "valve.vtk");
  EXPECT_EQ(error.line(), 9);
  EXPECT_NE(std::string(error.what()).find("cell 2 references point 3"), std::string::npos);
}

TEST(VtkReader, MalformedNumberAndTruncatedData) {
  const InputError malformed = parse_error(
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n0 0 0\n1 0.x 0\n");
  EXPECT_EQ(malformed.line(), 7);
  EXPECT_NE(std::string(malformed.what()).find("'0.x'"), std::string::npos);
  const InputError truncated = parse_error(
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0\n");
  EXPECT_NE(std::string(truncated.what()).find("unexpected end of file"), std::string::npos);
}

TEST(VtkReader, RejectsBinaryUnsupportedDatasetsAndMismatchedCounts) {
  EXPECT_EQ(parse_error("# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\n").line(), 3);
  EXPECT_EQ(parse_error("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n").line(),
            4);
  EXPECT_EQ(parse_error("not vtk\n").line(), 1);
  const InputError counts = parse_error(
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
      "POLYGONS 1 4\n3 0 1 2\nCELL_DATA 2\nSCALARS a int 1\nLOOKUP_TABLE default\n1 2\n");
  EXPECT_EQ(counts.line(), 9);
  EXPECT_NE(std::string(counts.what()).find("CELL_DATA 2 differs from the 1 cells"),
            std::string::npos);
}

TEST(VtkReader, PolygonWithFivePointsIsRejected) {
  const InputError error = parse_error(
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 5 float\n"
      "0 0 0 1 0 0 1 1 0 0 1 0 0.5 2 0\nPOLYGONS 1 6\n5 0 1 2 4 3\n");
  EXPECT_EQ(error.line(), 8);
  EXPECT_NE(std::string(error.what()).find("5 points"), std::string::npos);
}

}  // namespace
}  // namespace valveplan::fem
