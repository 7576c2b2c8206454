
// Round trips of valves through the files ValvePlan writes: builtin:normal and
// builtin:prolapse written as .feb, .inp and .vtk (with and without the side file) and
// read back by read_valve must give the same mesh (nodes to 1e-9 relative, shells,
// springs, every set in order), the same annulus loop and landmarks, and the same chord
// groups; the three-leaflet test valve round-trips too. The FEBio file is also checked for
// the model around the mesh (material, springs, pressure sign, contact, pins).
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/io/atomic_file.hpp"
#include "fem/io/febio_reader.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/valve/annulus_csv.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "fem/valve/valve_export.hpp"
#include "fem/valve/valve_import.hpp"
#include "fem/valve/valve_scenario.hpp"
#include "tests/fem/valve/valve_comparison.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/text_files.hpp"
#include "tests/support/tricuspid_test_mesh.hpp"

namespace valveplan::fem {
namespace {

const ValveModel& normal_valve() {
  static const ValveModel valve = builtin_valve("builtin:normal", {});
  return valve;
}

const ValveModel& prolapse_valve() {
  static const ValveModel valve = builtin_valve("builtin:prolapse", {});
  return valve;
}

void write(const ValveModel& valve, const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".feb")
    write_valve_feb(valve, ValveFebioOptions{}, file);
  else if (extension == ".inp")
    write_valve_inp(valve, file);
  else
    write_valve_vtk(valve, file);
}

class ValveRoundTrip : public ::testing::TestWithParam<std::string> {
 protected:
  test::TemporaryFolder folder_{"valve-round-trip"};
  std::filesystem::path file(const std::string& stem) const {
    return folder_.path() / (stem + GetParam());
  }
};

TEST_P(ValveRoundTrip, GeneratedValveWithSideFileIsTheSame) {
  for (const ValveModel* valve : {&normal_valve(), &prolapse_valve()}) {
    const std::filesystem::path mesh = file("valve");
    const std::filesystem::path side = folder_.path() / "valve.toml";
    write(*valve, mesh);
    write_valve_side_file(*valve, side);
    const ValveModel read = read_valve(mesh, side);
    EXPECT_EQ(read.name, valve->name);
    test::expect_same_valve(read, *valve, 1e-9);
  }
}

// The export's pair (write_valve_and_side_file): the mesh in the format its extension names
// and its side file read back as the valve; when the side file cannot be written, an
// earlier mesh is not replaced.
TEST_P(ValveRoundTrip, TheMeshAndItsSideFileAreWrittenAsAPair) {
  const std::filesystem::path mesh = file("pair");
  const std::filesystem::path side = mesh.string() + ".toml";
  const std::optional<ValveMeshFormat> format = valve_mesh_format(mesh);
  ASSERT_TRUE(format);
  write_valve_and_side_file(prolapse_valve(), *format, ValveFebioOptions{}, mesh, side);
  test::expect_same_valve(read_valve(mesh, side), prolapse_valve(), 1e-9);

  // The dilated valve has other node positions, so a replaced mesh would differ.
  const std::string written = test::read_text_file(mesh);
  const std::filesystem::path nowhere = folder_.path() / "missing" / "pair.toml";
  EXPECT_THROW(write_valve_and_side_file(builtin_valve("builtin:dilated", {}), *format,
                                         ValveFebioOptions{}, mesh, nowhere),
               OutputError);
  EXPECT_TRUE(test::read_text_file(mesh) == written) << "the earlier mesh was replaced";
  test::expect_same_valve(read_valve(mesh, side), prolapse_valve(), 1e-9);
}

// A valve on the measured CT skeleton: scanner coordinates and a valve frame that is not
// the identity, through each format and its side file.
TEST_P(ValveRoundTrip, ValveOnTheMeasuredAnnulusIsTheSame) {
  const std::string folder = std::string(VALVEPLAN_SHARED_DATA_DIR) + "/mitral_skeleton_ct/";
  const ValveModel valve =
      builtin_valve("builtin:prolapse", {},
                    read_valve_skeleton(folder + "annulus_mm.csv", folder + "papillary_mm.csv"));
  ASSERT_GT((valve.landmarks.frame.axes - Mat3::Identity()).norm(), 0.1);
  const std::filesystem::path mesh = file("measured");
  const std::filesystem::path side = folder_.path() / "measured.toml";
  write(valve, mesh);
  write_valve_side_file(valve, side);
  const ValveModel read = read_valve(mesh, side);
  EXPECT_EQ(read.name, valve.name);
  test::expect_same_valve(read, valve, 1e-9);
  EXPECT_LT((read.landmarks.frame.axes - valve.landmarks.frame.axes).norm(), 1e-9);
  EXPECT_LT((read.landmarks.frame.origin - valve.landmarks.frame.origin).norm(), 1e-9);
}

TEST_P(ValveRoundTrip, GeneratedValveWithoutSideFileKeepsMeshAndAnnulus) {
  const std::filesystem::path mesh = file("valve");
  write(normal_valve(), mesh);
  const ValveModel read = read_valve(mesh, std::nullopt);
  // Only the frame is the mesh's own, and the chords: without a law in the file they get
  // DESIGN §2's 5 mm slack (valve_import.hpp), not the generator's default.
  const ValveModel expected =  // .feb carries the laws
      GetParam() == ".feb" ? normal_valve() : test::with_design_chord_slack(normal_valve());
  test::expect_same_valve(read, expected, 1e-9, 0.05);
  EXPECT_EQ(read.landmarks.annulus_loop, normal_valve().landmarks.annulus_loop);
}

TEST_P(ValveRoundTrip, TricuspidTestValveRoundTrips) {
  const ValveModel valve =
      valve_from_mesh(test::source_of(test::tricuspid_test_mesh(36, 4)), ValveSideFile{});
  const std::filesystem::path mesh = file("tricuspid");
  write(valve, mesh);
  const ValveModel read = read_valve(mesh, std::nullopt);
  EXPECT_EQ(read.kind, ValveKind::tricuspid);
  test::expect_same_valve(read, valve, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Formats, ValveRoundTrip, ::testing::Values(".feb", ".inp", ".vtk"),
                         [](const auto& parameter) { return parameter.param.substr(1); });

TEST(ValveFebioExport, TheProlapseChordLawsSurviveWithoutASideFile) {
  test::TemporaryFolder folder("valve-febio-laws");
  const std::filesystem::path mesh = folder.path() / "prolapse.feb";
  write_valve_feb(prolapse_valve(), ValveFebioOptions{}, mesh);
  const ValveModel read = read_valve(mesh, std::nullopt);
  EXPECT_EQ(read.chord_stiffness, prolapse_valve().chord_stiffness);
  EXPECT_EQ(read.chord_slack, prolapse_valve().chord_slack);
  EXPECT_DOUBLE_EQ(read.chord_stiffness.at("marginal_P2"), 0.03);
}

TEST(ValveFebioExport, WritesARunnableClosingModel) {
  std::ostringstream out;
  write_valve_feb(normal_valve(), ValveFebioOptions{}, out);
  const std::string text = out.str();
  auto has = [&](const std::string& piece) {
    EXPECT_NE(text.find(piece), std::string::npos) << "missing: " << piece;
  };
  has("<febio_spec version=\"4.0\">");
  has("ValvePlan valve 'builtin:normal' (mitral)");  // a comment: not entity-escaped
  has("type=\"uncoupled isotropic Lee-Sacks\"");
  has("<c0>0.2</c0>");
  has("<c1>2.9684</c1>");
  has("<k>5</k>");
  has("<shell_thickness>0.396</shell_thickness>");
  has("<Elements type=\"quad4\" name=\"leaflets\">");
  has("<ShellDomain name=\"leaflets\" mat=\"leaflet\">");
  has("<bc name=\"fixed_annulus\" node_set=\"annulus\" type=\"zero displacement\">");
  has("<bc name=\"fixed_papillary_tips\" node_set=\"papillary_tips\" type=\"zero displacement\">");
  // ValvePlan's closing pressure pushes along the normals; FEBio's against them.
  has("<surface_load name=\"pressure\" type=\"pressure\" surface=\"leaflets\">");
  has("<pressure lc=\"1\">-0.013332</pressure>");
  has("<contact name=\"leaflet_contact\" type=\"contact potential\" surface_pair=\"contact\">");
  has("<kc>0.00013</kc>");
  has("<R_in>0.2</R_in>");
  has("<primary>leaflets</primary>");
  has("<secondary>leaflets</secondary>");
  has("<discrete_material id=\"1\" name=\"basal_P1\" type=\"nonlinear spring\">");
  has("<pt>0,0</pt>");  // the slack (0 mm by default), then f_s = 0.06 N/mm
  has("<pt>1,0.06</pt>");
  has("<discrete dmat=\"1\" discrete_set=\"basal_P1\"/>");
  has("<load_controller id=\"1\" name=\"ramp\" type=\"loadcurve\">");
  has("<DiscreteSet name=\"chordae\">");
  // The chordae set lists every spring in order and comes first.
  EXPECT_LT(text.find("<DiscreteSet name=\"chordae\">"),
            text.find("<DiscreteSet name=\"basal_P1\">"));

  // Scenario options: no pins (the scenario's own conditions), neo-Hookean, no contact.
  Scenario scenario;
  scenario.material.type = "neo-hookean";
  scenario.material.shear_modulus_kpa = 300.0;
  scenario.pressure = PressureSpec{10.0, "anterior", true, "ramp"};
  scenario.boundaries.push_back({"commissures", {false, false, true}, {0.0, 0.0, 1.5}, "ramp"});
  std::ostringstream custom;
  write_valve_feb(normal_valve(), febio_options_from_scenario(scenario), custom);
  const std::string other = custom.str();
  EXPECT_NE(other.find("type=\"Mooney-Rivlin\""), std::string::npos);
  EXPECT_NE(other.find("<c1>0.15</c1>"), std::string::npos);
  EXPECT_NE(other.find("<pressure lc=\"1\">0.01</pressure>"), std::string::npos);
  EXPECT_NE(other.find("surface=\"anterior\""), std::string::npos);
  EXPECT_NE(other.find("type=\"prescribed displacement\">\n      <dof>z</dof>"), std::string::npos);
  EXPECT_EQ(other.find("fixed_annulus"), std::string::npos);
  EXPECT_EQ(other.find("<Contact>"), std::string::npos);
  scenario.steps.resize(2);
  EXPECT_THROW(febio_options_from_scenario(scenario), ConfigError);
  scenario.steps.clear();
  // A compliant annulus (anchor springs): linear springs to fixed ground nodes, 3 per
  // annulus node, after the valve's own nodes (febio_anchors.hpp).
  scenario.anchors.push_back(AnchorSpec{"annulus", 0.3});
  std::ostringstream compliant;
  write_valve_feb(normal_valve(), febio_options_from_scenario(scenario), compliant);
  const std::string anchored = compliant.str();
  EXPECT_NE(anchored.find("name=\"anchor_annulus\" type=\"linear spring\">\n      <E>0.3</E>"),
            std::string::npos);
  EXPECT_NE(anchored.find("<NodeSet name=\"anchor_annulus_ground\">"), std::string::npos);
  EXPECT_NE(anchored.find("<bc name=\"fixed_anchor_annulus_ground\" "
                          "node_set=\"anchor_annulus_ground\" type=\"zero displacement\">"),
            std::string::npos);
  {
    const FebioMesh febio = parse_febio(anchored, "compliant.feb");
    const Mesh& read = febio.source.mesh;
    const std::size_t annulus = normal_valve().mesh.node_sets.at("annulus").size();
    EXPECT_EQ(read.nodes.size(), normal_valve().mesh.nodes.size() + 3 * annulus);
    EXPECT_EQ(read.springs.size(), normal_valve().mesh.springs.size() + 3 * annulus);
    EXPECT_EQ(read.spring_sets.at("anchor_annulus").size(), 3 * annulus);
  }
  scenario.anchors.clear();
  scenario.steps.resize(1);
  scenario.pressure->surface = "no_such_set";
  EXPECT_EQ(test::config_error_key([&] {
              std::ostringstream ignored;
              write_valve_feb(normal_valve(), febio_options_from_scenario(scenario), ignored);
            }),
            "pressure.surface");
}

// The scenario's springs, with a chord group's law overridden by the file, are what the
// FEBio file gets (not the valve's own chord laws).
TEST(ValveFebioExport, TheScenarioSpringsAreWritten) {
  Scenario scenario = parse_scenario(
      "valve = \"builtin:normal\"\n[[springs]]\n"
      "spring_set = \"marginal_P2\"\nstiffness = 0.045\n"
      "slack = 1.5\n",
      "case.toml");
  scenario = complete_valve_scenario(scenario, normal_valve());
  std::ostringstream out;
  write_valve_feb(normal_valve(), febio_options_from_scenario(scenario), out);
  const std::string text = out.str();
  const std::size_t at = text.find("name=\"marginal_P2\" type=\"nonlinear spring\"");
  ASSERT_NE(at, std::string::npos);
  const std::string material = text.substr(at, text.find("</discrete_material>", at) - at);
  EXPECT_NE(material.find("<pt>1.5,0</pt>"), std::string::npos) << material;
  EXPECT_NE(material.find("<pt>2.5,0.045</pt>"), std::string::npos) << material;
  // The other groups keep the valve's law.
  EXPECT_NE(text.find("name=\"marginal_P1\" type=\"nonlinear spring\""), std::string::npos);
}

TEST(ValveFebioExport, ChordToAMissingNodeIsAnInputErrorWithItsLine) {
  std::ostringstream out;
  write_valve_feb(normal_valve(), ValveFebioOptions{}, out);
  std::string text = out.str();
  const std::string first = "<delem>" + std::to_string(normal_valve().mesh.springs[0][0] + 1) + ",";
  const std::size_t at = text.find(first);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, first.size(), "<delem>999999,");
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n' ? 1 : 0;
  try {
    parse_febio(text, "broken.feb");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "broken.feb");
    EXPECT_EQ(error.line(), line);
    EXPECT_NE(std::string(error.what()).find("references node 999999"), std::string::npos);
  }
}

}  // namespace
}  // namespace valveplan::fem
