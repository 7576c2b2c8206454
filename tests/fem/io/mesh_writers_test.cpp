// Tests of the mesh writers on a small mixed mesh (quads, triangles, springs, overlapping
// sets, a node set out of index order): write_vtk and write_febio read back by their
// readers give the same mesh and sets; write_abaqus quotes names with blanks; names the
// formats cannot hold are OutputErrors.
#include <gtest/gtest.h>

#include <sstream>

#include "fem/io/abaqus_reader.hpp"
#include "fem/io/abaqus_writer.hpp"
#include "fem/io/atomic_file.hpp"
#include "fem/io/febio_reader.hpp"
#include "fem/io/febio_writer.hpp"
#include "fem/io/vtk_reader.hpp"
#include "fem/io/vtk_writer.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

// Nodes 0..5 on a 3 x 2 grid plus a tip 6; quad 0-1-4-3, triangles 1-2-5 and 1-5-4;
// springs 6-3 and 6-5.
Mesh mixed_mesh() {
  Mesh mesh;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) mesh.nodes.emplace_back(i * 1.1, j * 0.7, 0.01 * i * j);
  mesh.nodes.emplace_back(1.0 / 3.0, 0.5, -4.0);
  mesh.shells.push_back({{0, 1, 4, 3}});
  mesh.shells.push_back({{1, 2, 5, -1}});
  mesh.shells.push_back({{1, 5, 4, -1}});
  mesh.springs = {{6, 3}, {6, 5}};
  mesh.node_sets["edge"] = {5, 3, 4};  // not in index order
  mesh.node_sets["tip"] = {6};
  mesh.shell_sets["left"] = {0};
  mesh.shell_sets["right"] = {1, 2};
  mesh.shell_sets["all"] = {0, 1, 2};
  mesh.spring_sets["chords"] = {0, 1};
  mesh.spring_sets["second"] = {1};
  mesh.spring_sets["right"] = {0};  // a spring set sharing a shell set's name
  return mesh;
}

void expect_same(const Mesh& actual, const Mesh& expected) {
  ASSERT_EQ(actual.node_count(), expected.node_count());
  for (int i = 0; i < expected.node_count(); ++i)
    EXPECT_EQ(actual.nodes[i], expected.nodes[i]) << "node " << i;  // exact: 17 digits
  ASSERT_EQ(actual.shells.size(), expected.shells.size());
  for (std::size_t e = 0; e < expected.shells.size(); ++e)
    EXPECT_EQ(actual.shells[e].nodes, expected.shells[e].nodes);
  EXPECT_EQ(actual.springs, expected.springs);
  EXPECT_EQ(actual.node_sets, expected.node_sets);
}

TEST(VtkWriter, ReadsBackToTheSameMeshAndSets) {
  const Mesh mesh = mixed_mesh();
  std::ostringstream out;
  write_vtk(mesh, out);
  std::istringstream in(out.str());
  const Mesh read = parse_vtk(in, "mixed.vtk").mesh;
  expect_same(read, mesh);
  EXPECT_EQ(read.shell_sets, mesh.shell_sets);
  EXPECT_EQ(read.spring_sets, mesh.spring_sets);
  EXPECT_NE(out.str().find("SCALARS set:right int 1"), std::string::npos);
}

TEST(VtkWriter, RefusesNamesWithBlanks) {
  Mesh mesh = mixed_mesh();
  mesh.node_sets["two words"] = {1};
  std::ostringstream out;
  EXPECT_THROW(write_vtk(mesh, out), OutputError);
}

TEST(FebioWriter, ReadsBackToTheSameMeshAndSets) {
  const Mesh mesh = mixed_mesh();
  FebioExport model;
  model.springs.push_back({"chords", "tension-only", 0.05, 2.0});
  model.boundaries.push_back({"tip", {true, true, true}, {0.0, 0.0, 0.0}, ""});
  model.pressure = PressureSpec{5.0, "right", false, "ramp"};
  std::ostringstream out;
  write_febio(mesh, model, out);
  const FebioMesh read = parse_febio(out.str(), "mixed.feb");
  expect_same(read.source.mesh, mesh);
  // The quad block is named after "left" (exactly its elements); the triangles after
  // "right"; the pressure surface is "right" too: no set is added.
  EXPECT_EQ(read.source.mesh.shell_sets, mesh.shell_sets);
  EXPECT_EQ(read.source.mesh.spring_sets, mesh.spring_sets);
  EXPECT_NE(out.str().find("<Elements type=\"quad4\" name=\"left\">"), std::string::npos);
  EXPECT_NE(out.str().find("<Elements type=\"tri3\" name=\"right\">"), std::string::npos);
  EXPECT_NE(out.str().find("<pressure lc=\"1\">-0.005</pressure>"), std::string::npos);
  const FebioSpringLaw& law = read.spring_laws.at("chords");
  EXPECT_TRUE(law.representable) << law.reason;
  EXPECT_DOUBLE_EQ(law.stiffness, 0.05);
  EXPECT_DOUBLE_EQ(law.slack, 2.0);
}

// Set names go into attributes escaped (xml_escape: & < > " '), and read back unchanged.
TEST(FebioWriter, NamesWithXmlSpecialCharactersReadBack) {
  Mesh mesh = mixed_mesh();
  const std::string name = "P2 'a' <&> \"b\"";
  mesh.node_sets[name] = {0, 2};
  std::ostringstream out;
  write_febio(mesh, FebioExport{}, out);
  EXPECT_NE(out.str().find("<NodeSet name=\"P2 &apos;a&apos; &lt;&amp;&gt; &quot;b&quot;\">"),
            std::string::npos);
  const FebioMesh read = parse_febio(out.str(), "names.feb");
  EXPECT_EQ(read.source.mesh.node_sets.at(name), (std::vector<int>{0, 2}));
}

TEST(FebioWriter, BlocksWithoutAMatchingSetAddSets) {
  Mesh mesh = mixed_mesh();
  mesh.shell_sets.erase("left");
  mesh.spring_sets.erase("chords");
  std::ostringstream out;
  write_febio(mesh, FebioExport{}, out);
  const Mesh read = parse_febio(out.str(), "mixed.feb").source.mesh;
  EXPECT_EQ(read.shell_sets.at("shells_quad4"), (std::vector<int>{0}));
  EXPECT_EQ(read.spring_sets.at("springs"), (std::vector<int>{0, 1}));
}

TEST(FebioWriter, UnknownSetsAndCurvesAreConfigErrors) {
  FebioExport model;
  model.boundaries.push_back({"nowhere", {true, true, true}, {0.0, 0.0, 0.0}, ""});
  std::ostringstream out;
  EXPECT_EQ(test::config_error_key([&] { write_febio(mixed_mesh(), model, out); }),
            "boundary[0].node_set");
  model.boundaries = {{"tip", {false, false, true}, {0.0, 0.0, 1.0}, "lift"}};
  EXPECT_EQ(test::config_error_key([&] { write_febio(mixed_mesh(), model, out); }),
            "boundary[0].curve");
}

TEST(AbaqusWriter, QuotesNamesWithBlanksAndRefusesCommas) {
  Mesh mesh = mixed_mesh();
  mesh.node_sets["annulus loop"] = {0, 1, 2};
  std::ostringstream out;
  write_abaqus(mesh, out);
  EXPECT_NE(out.str().find("*NSET, NSET=\"annulus loop\""), std::string::npos);
  std::istringstream in(out.str());
  const Mesh read = parse_abaqus(in, "mixed.inp").mesh;
  EXPECT_EQ(read.node_sets.at("annulus loop"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(read.spring_sets, mesh.spring_sets);
  EXPECT_EQ(read.shell_sets, mesh.shell_sets);
  mesh.node_sets["a,b"] = {0};
  std::ostringstream refused;
  EXPECT_THROW(write_abaqus(mesh, refused), OutputError);
}

}  // namespace
}  // namespace valveplan::fem
