// Tests of the valve loader on meshes built in code: the generated valve comes back as the
// same ValveModel; a three-leaflet valve loads as tricuspid, also with an unordered annulus
// set and leaflet normals pointing to the ventricle; side files (TOML and JSON) map other
// names; and the loader refuses, naming the element or node, a mesh without annulus, with
// a non-manifold edge, an inverted element, a chord on a node that is neither leaflet nor
// papillary, or an annulus that is not a loop.
#include "fem/valve/valve_import.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fem/core/check.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "tests/fem/valve/valve_comparison.hpp"
#include "tests/fem/valve/valve_mesh_checks.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/tricuspid_test_mesh.hpp"

namespace valveplan::fem {
namespace {

using test::source_of;

const ValveModel& builtin() {
  static const ValveModel valve = builtin_valve("builtin:normal", {});
  return valve;
}

ValveSideFile toml_side(const std::string& text) {
  return parse_valve_side_file(text, false, "valve.toml");
}

InputError import_error(const Mesh& mesh, const ValveSideFile& side = {}) {
  try {
    valve_from_mesh(source_of(mesh), side);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "");
}

std::string message(const std::exception& error) { return error.what(); }

/// Counter-clockwise winding of a loop about `axis` through its centroid: +1 or -1.
double winding(const Mesh& mesh, const std::vector<int>& loop, const Vec3& axis) {
  Vec3 area = Vec3::Zero();
  Vec3 centre = Vec3::Zero();
  for (int node : loop) centre += mesh.nodes[node] / static_cast<double>(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k)
    area += (mesh.nodes[loop[k]] - centre).cross(mesh.nodes[loop[(k + 1) % loop.size()]] - centre);
  return area.dot(axis) > 0.0 ? 1.0 : -1.0;
}

TEST(ValveImport, TheGeneratedValveComesBackUnchanged) {
  // With its side file (which carries the chord laws and the construction frame): exact.
  const ValveSideFile side =
      parse_valve_side_file(valve_side_file_text(builtin()), false, "valve.toml");
  const ValveModel valve = valve_from_mesh(source_of(builtin().mesh), side);
  EXPECT_EQ(valve.name, "builtin:normal");
  test::expect_same_valve(valve, builtin(), 1e-15);
}

TEST(ValveImport, WithoutSideFileTheFrameComesFromTheAnnulus) {
  const ValveModel valve = valve_from_mesh(source_of(builtin().mesh), {});
  EXPECT_EQ(valve.name, "valve.inp");
  // Chords without a law in the file get DESIGN §2's 5 mm slack (valve_import.hpp).
  test::expect_same_valve(valve, test::with_design_chord_slack(builtin()), 1e-15, 0.05);
  const ValveFrame& frame = valve.landmarks.frame;
  EXPECT_LE((frame.origin - builtin().landmarks.annular_plane.centroid).norm(), 1e-12);
  EXPECT_LE((frame.z_axis() - builtin().landmarks.annular_plane.normal).norm(), 1e-12);
  // x along the commissural line, in the annular plane.
  const Vec3 commissural = valve.mesh.nodes[valve.landmarks.commissure_posteromedial] -
                           valve.mesh.nodes[valve.landmarks.commissure_anterolateral];
  EXPECT_NEAR(frame.x_axis().dot(frame.z_axis()), 0.0, 1e-12);
  EXPECT_NEAR(frame.x_axis().cross(commissural).dot(frame.z_axis()), 0.0, 1e-9);
  EXPECT_GT(frame.x_axis().dot(commissural), 0.0);
  EXPECT_GT(frame.y_axis().dot(valve.mesh.nodes[valve.landmarks.anterior_midpoint] - frame.origin),
            0.0);
}

TEST(ValveImport, UnorderedAnnulusAndNoLandmarkSetsAreRecovered) {
  Mesh mesh = builtin().mesh;
  std::vector<int>& annulus = mesh.node_sets.at("annulus");
  std::mt19937 random(7);
  std::shuffle(annulus.begin(), annulus.end(), random);
  mesh.node_sets.erase("free_edge");
  mesh.node_sets.erase("commissures");
  const ValveModel valve = valve_from_mesh(source_of(mesh), toml_side(R"(
[annulus]
start_node = 1
)"));
  // Walked along the boundary from node 0, counter-clockwise about the atrial axis.
  EXPECT_EQ(valve.landmarks.annulus_loop, builtin().landmarks.annulus_loop);
  EXPECT_TRUE(test::same_cycle(valve.landmarks.free_edge_loop, builtin().landmarks.free_edge_loop));
  EXPECT_GT(winding(valve.mesh, valve.landmarks.free_edge_loop, Vec3::UnitZ()), 0.0);
  // Commissures detected as the extremes of the major in-plane axis.
  EXPECT_EQ(valve.landmarks.commissure_posteromedial, builtin().landmarks.commissure_posteromedial);
  EXPECT_EQ(valve.landmarks.commissure_anterolateral, builtin().landmarks.commissure_anterolateral);
  EXPECT_LE((valve.landmarks.frame.axes - Mat3::Identity()).norm(), 0.05);
}

TEST(ValveImport, ThreeLeafletsLoadAsTricuspid) {
  const Mesh mesh = test::tricuspid_test_mesh(36, 4);
  const ValveModel valve = valve_from_mesh(source_of(mesh, "tricuspid.vtk"), {});
  EXPECT_EQ(valve.kind, ValveKind::tricuspid);
  EXPECT_EQ(valve.landmarks.annulus_loop, mesh.node_sets.at("annulus"));
  EXPECT_EQ(valve.landmarks.free_edge_loop.size(), 36u);  // detected: the other boundary loop
  EXPECT_GT(winding(mesh, valve.landmarks.free_edge_loop, Vec3::UnitZ()), 0.0);
  EXPECT_LE((valve.landmarks.frame.z_axis() - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_LE(valve.landmarks.annular_plane.centroid.norm(), 1e-12);
  EXPECT_EQ(valve.landmarks.commissure_anterolateral, -1);
  EXPECT_EQ(valve.mesh.node_sets.at("papillary_tips").size(), 3u);
  EXPECT_EQ(valve.chord_stiffness.size(), 1u);
  EXPECT_DOUBLE_EQ(valve.chord_stiffness.at("chordae"), 0.06);
  EXPECT_DOUBLE_EQ(valve.chord_slack.at("chordae"), 5.0);
  EXPECT_EQ(valve.circumferential_divisions, 36);  // laid out as the generator's grid
  EXPECT_EQ(valve.radial_divisions, 4);
  for (const auto& spring : valve.mesh.springs) EXPECT_GE(spring[0], 36 * 5);  // tip first
}

TEST(ValveImport, LeafletsFacingTheVentricleAreFlippedAndChordEndsSwapped) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  for (ShellElement& shell : mesh.shells) std::swap(shell.nodes[1], shell.nodes[3]);
  for (auto& spring : mesh.springs) std::swap(spring[0], spring[1]);
  std::vector<int>& annulus = mesh.node_sets.at("annulus");
  std::reverse(annulus.begin() + 1, annulus.end());  // clockwise as listed
  mesh.node_sets.erase("papillary_tips");            // tips found from the chordae
  const ValveModel valve = valve_from_mesh(source_of(mesh), {});
  const Mesh original = test::tricuspid_test_mesh(36, 4);
  for (std::size_t e = 0; e < original.shells.size(); ++e)
    ASSERT_EQ(valve.mesh.shells[e].nodes, original.shells[e].nodes) << "shell " << e;
  EXPECT_EQ(valve.mesh.springs, test::tricuspid_test_mesh(36, 4).springs);
  EXPECT_EQ(valve.landmarks.annulus_loop, test::tricuspid_test_mesh(36, 4).node_sets.at("annulus"));
  EXPECT_EQ(valve.mesh.node_sets.at("papillary_tips"),
            test::tricuspid_test_mesh(36, 4).node_sets.at("papillary_tips"));
  for (const ShellElement& shell : valve.mesh.shells)
    EXPECT_GT(test::shell_normal(valve.mesh, shell).z(), 0.0);
}

TEST(ValveImport, SideFileMapsOtherNames) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  auto rename = [](std::map<std::string, std::vector<int>>* sets, const std::string& from,
                   const std::string& to) {
    (*sets)[to] = sets->at(from);
    sets->erase(from);
  };
  rename(&mesh.shell_sets, "anterior", "leaflet=1");
  rename(&mesh.shell_sets, "posterior", "leaflet=2");
  rename(&mesh.shell_sets, "septal", "leaflet=3");
  rename(&mesh.shell_sets, "leaflets", "surface");
  rename(&mesh.node_sets, "papillary_tips", "muscles");
  mesh.spring_sets["marginal"] = {0, 1, 2, 3, 4, 5};
  mesh.spring_sets["other"] = {6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17};
  rename(&mesh.spring_sets, "chordae", "chords");
  mesh.node_sets.erase("annulus");
  const std::string toml = R"(
[valve]
name = "three leaflets"
kind = "tricuspid"
[annulus]
nodes = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23,
         24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36]
start_node = 10
[papillary]
node_sets = ["muscles"]
[leaflets]
shell_set = "surface"
anterior = "leaflet=1"
posterior = "leaflet=2"
septal = "leaflet=3"
[chordae]
spring_sets = ["chords"]
stiffness = 0.05
slack = 4.0
[[chordae.group]]
spring_set = "marginal"
stiffness = 0.03
)";
  const std::string json = R"({
  "valve": {"name": "three leaflets", "kind": "tricuspid"},
  "annulus": {"nodes": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20,
                        21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36],
              "start_node": 10},
  "papillary": {"node_sets": ["muscles"]},
  "leaflets": {"shell_set": "surface", "anterior": "leaflet=1", "posterior": "leaflet=2",
               "septal": "leaflet=3"},
  "chordae": {"spring_sets": ["chords"], "stiffness": 0.05, "slack": 4.0,
              "group": [{"spring_set": "marginal", "stiffness": 0.03}]}
})";
  for (const ValveSideFile& side :
       {toml_side(toml), parse_valve_side_file(json, true, "valve.json")}) {
    const ValveModel valve = valve_from_mesh(source_of(mesh), side);
    EXPECT_EQ(valve.name, "three leaflets");
    EXPECT_EQ(valve.kind, ValveKind::tricuspid);
    EXPECT_EQ(valve.landmarks.annulus_loop.front(), 9);
    EXPECT_EQ(valve.landmarks.annulus_loop.size(), 36u);
    EXPECT_EQ(valve.mesh.shell_sets.at("septal"), mesh.shell_sets.at("leaflet=3"));
    EXPECT_EQ(valve.mesh.shell_sets.at("leaflets"), mesh.shell_sets.at("surface"));
    EXPECT_EQ(valve.mesh.spring_sets.at("chordae"), mesh.spring_sets.at("chords"));
    // The named group, and the other chords in "chordae_ungrouped" with the side defaults.
    EXPECT_DOUBLE_EQ(valve.chord_stiffness.at("marginal"), 0.03);
    EXPECT_DOUBLE_EQ(valve.chord_slack.at("marginal"), 4.0);
    EXPECT_DOUBLE_EQ(valve.chord_stiffness.at("chordae_ungrouped"), 0.05);
    EXPECT_EQ(valve.mesh.spring_sets.at("chordae_ungrouped"), mesh.spring_sets.at("other"));
    EXPECT_EQ(valve.chord_stiffness.count("other"), 0u);
  }
}

TEST(ValveImport, SideFileErrorsNameTheKey) {
  const Mesh mesh = test::tricuspid_test_mesh(36, 4);
  if (const auto error =
          test::config_error([] { toml_side("[annulus]\nnode_sett = \"annulus\"\n"); })) {
    EXPECT_EQ(error->key(), "annulus.node_sett");
    EXPECT_NE(message(*error).find("valve.toml:2"), std::string::npos) << error->what();
  } else {
    ADD_FAILURE() << "no ConfigError";
  }
  if (const auto error = test::config_error([&] {
        valve_from_mesh(source_of(mesh), toml_side("[leaflets]\nanterior = \"leaflet=1\"\n"));
      })) {
    EXPECT_EQ(error->key(), "leaflets.anterior");
    EXPECT_NE(message(*error).find("shell set 'leaflet=1'"), std::string::npos) << error->what();
  } else {
    ADD_FAILURE() << "no ConfigError";
  }
  EXPECT_EQ(test::config_error_key([&] {
              valve_from_mesh(source_of(mesh), toml_side("[annulus]\nstart_node = 99\n"));
            }),
            "annulus.start_node");
  EXPECT_EQ(test::config_error_key([] { toml_side("[chordae]\nstiffness = -1\n"); }),
            "chordae.stiffness");
  EXPECT_EQ(test::config_error_key([] {
              parse_valve_side_file("{\"valve\": {\"kind\": \"aortic\"}}", true, "valve.json");
            }),
            "valve.kind");
  try {
    parse_valve_side_file("{\"valve\": ", true, "valve.json");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "valve.json");
  }
}

TEST(ValveImport, AnnulusOrderKeysAndSegments) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  std::vector<int>& annulus = mesh.node_sets.at("annulus");
  std::swap(annulus[3], annulus[4]);  // no longer an edge loop as listed
  // "auto" and "boundary" walk the boundary; "listed" keeps the order as given.
  const ValveModel walked =
      valve_from_mesh(source_of(mesh), toml_side("[annulus]\norder = 'boundary'\n"));
  EXPECT_EQ(walked.landmarks.annulus_loop,
            test::tricuspid_test_mesh(36, 4).node_sets.at("annulus"));
  EXPECT_EQ(valve_from_mesh(source_of(mesh), {}).landmarks.annulus_loop,
            walked.landmarks.annulus_loop);
  const ValveModel listed = valve_from_mesh(source_of(mesh), toml_side(R"(
[annulus]
order = "listed"
[leaflets.segments]
S1 = "septal"
)"));
  EXPECT_EQ(listed.landmarks.annulus_loop, annulus);
  EXPECT_EQ(listed.mesh.shell_sets.at("S1"), mesh.shell_sets.at("septal"));
}

TEST(ValveImport, RefusesCommissureSetsThatAreNotTwoAnnulusNodes) {
  Mesh mesh = builtin().mesh;
  mesh.node_sets.at("commissures").push_back(5);
  InputError error = import_error(mesh);
  EXPECT_NE(
      message(error).find("node set 'commissures' must hold exactly 2 annulus nodes (it has 3"),
      std::string::npos)
      << error.what();
  mesh = builtin().mesh;
  mesh.node_sets.at("commissures").back() = mesh.node_sets.at("free_edge").front();
  error = import_error(mesh);
  EXPECT_NE(message(error).find("not all on the annulus"), std::string::npos) << error.what();
}

TEST(ValveImport, RefusesAMeshWithoutAnnulus) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  mesh.node_sets.erase("annulus");
  const InputError error = import_error(mesh);
  EXPECT_EQ(error.file(), "valve.inp");
  EXPECT_NE(message(error).find("no annulus"), std::string::npos) << error.what();
  EXPECT_NE(message(error).find("papillary_tips"), std::string::npos) << error.what();
}

TEST(ValveImport, RefusesANonManifoldEdge) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  // A fin on the interior edge between nodes (5, 1) and (5, 2): a third shell on it.
  const int fin = mesh.node_count();
  mesh.nodes.emplace_back(30.0, 30.0, -5.0);
  mesh.shells.push_back({{1 * 36 + 5, 2 * 36 + 5, fin, -1}});
  mesh.shell_sets["leaflets"].push_back(static_cast<int>(mesh.shells.size()) - 1);
  MeshSource source = source_of(mesh);
  source.shells.back().line = 77;
  try {
    valve_from_mesh(source, {});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 77);
    EXPECT_NE(message(error).find("non-manifold leaflet surface: the edge between nodes 42 and 78 "
                                  "is shared by 3 shells"),
              std::string::npos)
        << error.what();
  }
}

TEST(ValveImport, RefusesAnInvertedElement) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  std::swap(mesh.shells[40].nodes[1], mesh.shells[40].nodes[3]);
  MeshSource source = source_of(mesh);
  source.shells[40].line = 123;
  try {
    valve_from_mesh(source, {});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 123);
    EXPECT_NE(message(error).find("element 41 is inverted"), std::string::npos) << error.what();
    EXPECT_NE(message(error).find("1 of 144 shells"), std::string::npos) << error.what();
  }
}

TEST(ValveImport, RefusesChordsOffTheLeafletsAndPapillarySets) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  const int loose = mesh.node_count();
  mesh.nodes.emplace_back(0.0, 0.0, -30.0);
  mesh.springs[3][0] = loose;  // a chord hanging from a node in no papillary set
  InputError error = import_error(mesh);
  EXPECT_NE(
      message(error).find("chord (element 148) is attached to node " + std::to_string(loose + 1) +
                          ", which is neither on a leaflet shell nor in a papillary node set"),
      std::string::npos)
      << error.what();
  mesh = test::tricuspid_test_mesh(36, 4);
  mesh.springs[0] = {mesh.node_count() - 1, mesh.node_count() - 2};  // tip to tip
  mesh.node_sets.erase("papillary_tips");
  error = import_error(mesh);
  EXPECT_NE(message(error).find("neither of which is on a leaflet shell"), std::string::npos)
      << error.what();
}

TEST(ValveImport, RefusesAnAnnulusThatIsNotALoop) {
  Mesh mesh = test::tricuspid_test_mesh(36, 4);
  mesh.node_sets.at("annulus").erase(mesh.node_sets.at("annulus").begin() + 5);
  InputError error = import_error(mesh);
  EXPECT_NE(message(error).find("annulus node set 'annulus': node 5 has no boundary edge"),
            std::string::npos)
      << error.what();
  mesh = test::tricuspid_test_mesh(36, 4);
  mesh.node_sets.at("annulus").push_back(36 + 3);  // an interior node
  error = import_error(mesh);
  EXPECT_NE(message(error).find("node 40 has no boundary edge"), std::string::npos) << error.what();
}

}  // namespace
}  // namespace valveplan::fem
