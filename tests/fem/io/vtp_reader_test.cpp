// Tests of the VTK XML PolyData reader: the same small PolyData written by VTK's own
// writer in every encoding (tests/data/vtp, made by make_fixtures.py with python3-vtk9)
// must read to the same mesh and sets; hand-written files check multi-piece input and that
// malformed input gives InputErrors naming the file and line.
#include "fem/io/vtp_reader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fem/core/check.hpp"
#include "fem/io/mesh_reader.hpp"

namespace valveplan::fem {
namespace {

std::string fixture(const std::string& name) {
  return std::string(VALVEPLAN_SOURCE_DIR) + "/tests/data/vtp/" + name;
}

InputError parse_error(const std::string& text) {
  try {
    parse_vtp(text, "model.vtp");
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, "");
}

class VtpFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(VtpFixture, ReadsTheReferencePolyData) {
  const MeshSource source = read_vtp(fixture(GetParam()));
  const Mesh& mesh = source.mesh;
  ASSERT_EQ(mesh.node_count(), 5);
  EXPECT_DOUBLE_EQ(mesh.nodes[3].z(), 0.25);
  EXPECT_DOUBLE_EQ(mesh.nodes[4].x(), 2.0);
  EXPECT_DOUBLE_EQ(mesh.nodes[4].z(), -0.5);
  ASSERT_EQ(mesh.shells.size(), 2u);
  EXPECT_EQ(mesh.shells[0].nodes, (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(mesh.shells[1].nodes, (std::array<int, 4>{1, 4, 2, -1}));
  ASSERT_EQ(mesh.springs.size(), 3u);  // a line and a 3-point polyline
  EXPECT_EQ(mesh.springs[0], (std::array<int, 2>{2, 3}));
  EXPECT_EQ(mesh.springs[1], (std::array<int, 2>{0, 3}));
  EXPECT_EQ(mesh.springs[2], (std::array<int, 2>{3, 2}));
  // Cells in VTK order: lines 1-2, polygons 3-4.
  EXPECT_EQ(source.shells[0].id, 3);
  EXPECT_EQ(source.springs[2].id, 2);
  // "annulus" = 0 0 2 1 0: points 3 (value 1) then 2 (value 2).
  EXPECT_EQ(mesh.node_sets.at("annulus"), (std::vector<int>{3, 2}));
  EXPECT_EQ(mesh.node_sets.at("papillary"), (std::vector<int>{4}));
  EXPECT_EQ(mesh.node_sets.count("Normals"), 0u);  // three components: skipped
  EXPECT_EQ(mesh.shell_sets.at("leaflet=1"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.shell_sets.at("leaflet=2"), (std::vector<int>{1}));
  EXPECT_EQ(mesh.spring_sets.at("leaflet=7"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(source.element_word, "cell");
}

INSTANTIATE_TEST_SUITE_P(Encodings, VtpFixture,
                         ::testing::Values("ascii.vtp", "binary.vtp", "binary_zlib.vtp",
                                           "appended_raw.vtp", "appended_raw_zlib_uint64.vtp",
                                           "appended_raw_big_endian.vtp", "appended_base64.vtp",
                                           "appended_base64_zlib.vtp"),
                         [](const auto& parameter) {
                           std::string name = parameter.param;
                           return name.substr(0, name.size() - 4);
                         });

TEST(VtpReader, AsciiLinesAreThoseOfTheNumbers) {
  const MeshSource source = read_vtp(fixture("ascii.vtp"));
  // Points "0 0 0 1 0 0" on line 33, "1 1 0 0 1 0.25" on line 34, "2 0 -0.5" on 35.
  EXPECT_EQ(source.nodes[0].line, 33);
  EXPECT_EQ(source.nodes[3].line, 34);
  EXPECT_EQ(source.nodes[4].line, 35);
  EXPECT_EQ(source.shells[1].line, 68);  // connectivity "0 1 2 3 1 4" on line 68
}

TEST(VtpReader, DispatchByExtensionRunsTheElementChecks) {
  const MeshSource source = read_mesh_source(fixture("appended_raw.vtp"));
  EXPECT_EQ(source.mesh.shells.size(), 2u);
}

const char* const two_pieces = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="3" NumberOfPolys="1">
      <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">
        0 0 0  1 0 0  0 1 0
      </DataArray></Points>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 1 2</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3</DataArray>
      </Polys>
      <CellData><DataArray type="Float64" Name="leaflet" format="ascii">1</DataArray></CellData>
    </Piece>
    <Piece NumberOfPoints="3" NumberOfPolys="1">
      <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">
        0 0 1  1 0 1  0 1 1
      </DataArray></Points>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 2 1</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3</DataArray>
      </Polys>
      <CellData><DataArray type="Float64" Name="leaflet" format="ascii">2</DataArray></CellData>
    </Piece>
  </PolyData>
</VTKFile>
)";

TEST(VtpReader, PiecesFollowOneAnother) {
  const MeshSource source = parse_vtp(two_pieces, "two.vtp");
  ASSERT_EQ(source.mesh.node_count(), 6);
  ASSERT_EQ(source.mesh.shells.size(), 2u);
  EXPECT_EQ(source.mesh.shells[1].nodes, (std::array<int, 4>{3, 5, 4, -1}));
  EXPECT_EQ(source.shells[1].id, 2);
  EXPECT_EQ(source.mesh.shell_sets.at("leaflet=2"), (std::vector<int>{1}));
  EXPECT_EQ(source.nodes[5].id, 6);
}

std::string with(const std::string& from, const std::string& to) {
  std::string text = two_pieces;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(VtpReader, MalformedInputNamesFileAndLine) {
  InputError error = parse_error(with("0 1 2</DataArray>", "0 1 7</DataArray>"));
  EXPECT_EQ(error.file(), "model.vtp");
  EXPECT_EQ(error.line(), 9);
  EXPECT_NE(std::string(error.what()).find("references point 7"), std::string::npos)
      << error.what();

  error = parse_error(with("1 0 0  0 1 0", "1 0 x  0 1 0"));
  EXPECT_EQ(error.line(), 6);
  EXPECT_NE(std::string(error.what()).find("malformed"), std::string::npos) << error.what();

  error = parse_error(with("</Polys>\n      <CellData>", "</Polyx>\n      <CellData>"));
  EXPECT_NE(std::string(error.what()).find("malformed XML"), std::string::npos) << error.what();
  EXPECT_GT(error.line(), 0);

  error = parse_error(with(R"(format="ascii">3</DataArray>)", R"(format="ascii">4</DataArray>)"));
  EXPECT_EQ(error.line(), 10);  // offset past the connectivity array

  error = parse_error(
      with(R"(NumberOfPoints="3" NumberOfPolys="1">)", R"(NumberOfPoints="4" NumberOfPolys="1">)"));
  EXPECT_NE(std::string(error.what()).find("Points has 9 values, expected 12"), std::string::npos)
      << error.what();

  error = parse_error(
      with(R"(type="Float32" NumberOfComponents="3")", R"(type="Float16" NumberOfComponents="3")"));
  EXPECT_NE(std::string(error.what()).find("unsupported type 'Float16'"), std::string::npos);

  error = parse_error(with(R"(type="PolyData")", R"(type="UnstructuredGrid")"));
  EXPECT_EQ(error.line(), 2);

  error = parse_error(with(R"(byte_order="LittleEndian")",
                           R"(byte_order="LittleEndian" compressor="vtkLZ4DataCompressor")"));
  EXPECT_NE(std::string(error.what()).find("vtkLZ4DataCompressor"), std::string::npos);

  error = parse_error(with(R"(NumberOfPolys="1">)", R"(NumberOfPolys="1" NumberOfStrips="2">)"));
  EXPECT_NE(std::string(error.what()).find("strips"), std::string::npos);
}

TEST(VtpReader, CorruptBinaryDataIsAnInputError) {
  const std::string inline_binary = R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" header_type="UInt32">
  <PolyData>
    <Piece NumberOfPoints="1" NumberOfPolys="0">
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="binary">
          DAAAAAAAAAAAAAAAAAAAAA=*
        </DataArray>
      </Points>
    </Piece>
  </PolyData>
</VTKFile>
)";
  InputError error = parse_error(inline_binary);
  EXPECT_EQ(error.line(), 6);
  EXPECT_NE(std::string(error.what()).find("invalid base64 character"), std::string::npos)
      << error.what();
  std::string truncated = inline_binary;
  truncated.replace(truncated.find("DAAAAAAAAAAAAAAAAAAAAA=*"), 24, "DAAAAAAAAAAA");
  error = parse_error(truncated);
  EXPECT_NE(std::string(error.what()).find("ends early"), std::string::npos) << error.what();
}

}  // namespace
}  // namespace valveplan::fem
