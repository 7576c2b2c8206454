// Tests of the measured-skeleton path: the CSV readers on the shared CT skeleton
// (shared/data/mitral_skeleton_ct, path from VALVEPLAN_SHARED_DATA_DIR) and on malformed
// files, the valve frame found from the loop and the papillary points, and a valid valve
// generated on the measured annulus.
#include "fem/valve/annulus_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "fem/valve/saddle_annulus.hpp"
#include "tests/fem/valve/valve_mesh_checks.hpp"

namespace valveplan::fem {
namespace {

const std::filesystem::path data_folder =
    std::filesystem::path(VALVEPLAN_SHARED_DATA_DIR) / "mitral_skeleton_ct";
const std::filesystem::path annulus_file = data_folder / "annulus_mm.csv";
const std::filesystem::path papillary_file = data_folder / "papillary_mm.csv";

// Length of the leaflet along the anterior midpoint's column [mm].
double anterior_midpoint_height(const ValveModel& valve) {
  const int column = valve.landmarks.anterior_midpoint;
  double height = 0.0;
  for (int j = 0; j < valve.radial_divisions; ++j)
    height += (valve.mesh.nodes[valve.leaflet_node(column, j + 1)] -
               valve.mesh.nodes[valve.leaflet_node(column, j)])
                  .norm();
  return height;
}

TEST(AnnulusCsv, ReadsTheSharedCtSkeleton) {
  const std::vector<Vec3> loop = read_annulus_csv(annulus_file);
  ASSERT_EQ(loop.size(), 450u);
  EXPECT_NEAR(loop[0].x(), 322.0880, 1e-12);
  EXPECT_NEAR(loop[0].z(), 199.0740, 1e-12);
  EXPECT_NEAR(closed_loop_perimeter(loop), 120.477, 0.005);
  const std::vector<Vec3> papillary = read_papillary_csv(papillary_file);
  ASSERT_EQ(papillary.size(), 8u);
  EXPECT_NEAR(papillary[7].y(), 451.7660, 1e-12);
}

class MeasuredValveTest : public ::testing::Test {
 protected:
  // The automatic leaflet scale on the CT loop: its perimeter over the default parametric
  // annulus's.
  static double leaflet_scale() {
    return closed_loop_perimeter(skeleton().annulus) /
           closed_loop_perimeter(saddle_annulus_polyline(MitralValveParameters{}, 4096));
  }
  static const MeasuredValveSkeleton& skeleton() {
    static const MeasuredValveSkeleton shared = read_valve_skeleton(annulus_file, papillary_file);
    return shared;
  }
  static const ValveModel& valve() {
    static const ValveModel shared = mitral_valve_from_skeleton(skeleton(), {});
    return shared;
  }
};

TEST_F(MeasuredValveTest, FrameFromTheLoopAndThePapillaryPoints) {
  const ValveFrame& frame = valve().landmarks.frame;
  EXPECT_LT((frame.axes.transpose() * frame.axes - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);  // right-handed
  // z is the best-fit normal, pointing away from the papillary points.
  const AnnularPlane plane = fit_plane(skeleton().annulus);
  EXPECT_NEAR(std::abs(plane.normal.dot(frame.z_axis())), 1.0, 1e-12);
  EXPECT_LT((frame.origin - plane.centroid).norm(), 1e-12);
  for (const Vec3& point : skeleton().papillary_points) EXPECT_LT(frame.to_local(point).z(), -20.0);
  // The commissures are the loop's extremes along its major axis, which is within a
  // fraction of a degree of x (the commissural line).
  double low = 0.0, high = 0.0;
  for (const Vec3& point : skeleton().annulus) {
    low = std::min(low, frame.to_local(point).x());
    high = std::max(high, frame.to_local(point).x());
  }
  const Vec3 anterolateral =
      frame.to_local(valve().mesh.nodes[valve().landmarks.commissure_anterolateral]);
  const Vec3 posteromedial =
      frame.to_local(valve().mesh.nodes[valve().landmarks.commissure_posteromedial]);
  EXPECT_NEAR(anterolateral.x(), low, 0.05);
  EXPECT_NEAR(posteromedial.x(), high, 0.05);
  EXPECT_GT(std::abs(principal_axes(skeleton().annulus).col(0).dot(frame.x_axis())), 0.999);
  EXPECT_NEAR(high - low, 43.6, 0.1);
  // The anterior arc is the flatter (and here the shorter) one, on the +y side.
  const Vec3 anterior = frame.to_local(valve().mesh.nodes[valve().landmarks.anterior_midpoint]);
  const Vec3 posterior = frame.to_local(valve().mesh.nodes[valve().landmarks.posterior_midpoint]);
  EXPECT_GT(anterior.y(), 5.0);
  EXPECT_LT(posterior.y(), -10.0);
  const int k = static_cast<int>(std::find(valve().landmarks.annulus_loop.begin(),
                                           valve().landmarks.annulus_loop.end(),
                                           valve().landmarks.commissure_anterolateral) -
                                 valve().landmarks.annulus_loop.begin());
  EXPECT_LT(k, valve().circumferential_divisions / 2);
}

TEST_F(MeasuredValveTest, AnnulusNodesLieOnTheMeasuredLoop) {
  const auto& loop = valve().landmarks.annulus_loop;
  double perimeter = 0.0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const Vec3 p = valve().mesh.nodes[loop[k]];
    EXPECT_LT(test::distance_to_loop(p, skeleton().annulus), 1e-9);
    perimeter += (valve().mesh.nodes[loop[(k + 1) % loop.size()]] - p).norm();
  }
  EXPECT_NEAR(perimeter, 120.5, 0.3);
}

// A measured annulus is refined at its commissures as the parametric one is, and its nodes
// still lie on the measured loop.
TEST_F(MeasuredValveTest, CommissuralRefinementAddsColumnsOnTheMeasuredLoop) {
  MitralValveParameters parameters;
  parameters.commissural_refinement = 1.0;
  const ValveModel uniform = mitral_valve_from_skeleton(skeleton(), parameters);
  EXPECT_EQ(uniform.circumferential_divisions, 120);  // round(120.5 mm / 1 mm)
  const ValveModel& refined = valve();                // the default refinement, 3
  // Two arcs, each with two 5.5 mm zones at a third of the 1 mm spacing.
  EXPECT_NEAR(refined.circumferential_divisions, uniform.circumferential_divisions + 44, 1);
  for (const int node : refined.landmarks.annulus_loop)
    EXPECT_LT(test::distance_to_loop(refined.mesh.nodes[node], skeleton().annulus), 1e-9);
  for (const ShellElement& e : refined.mesh.shells) {
    EXPECT_GT(test::shell_area(refined.mesh, e), 0.03);
    EXPECT_TRUE(test::quad_unfolded(refined.mesh, e));
  }
}

TEST_F(MeasuredValveTest, ProducesAValidValve) {
  const Mesh& mesh = valve().mesh;
  const test::SurfaceTopology topology = test::surface_topology(mesh);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.inconsistent_edges, 0);
  ASSERT_EQ(topology.boundary_loops.size(), 2u);
  const ValveFrame& frame = valve().landmarks.frame;
  for (const ShellElement& e : mesh.shells) {
    EXPECT_GT(test::shell_area(mesh, e), 0.1);
    EXPECT_TRUE(test::quad_unfolded(mesh, e));
    EXPECT_GT(test::shell_normal(mesh, e).dot(frame.z_axis()), 0.0);  // atrial side
  }
  std::vector<std::vector<int>> segments;
  for (const char* name : {"A1", "A2", "A3", "P1", "P2", "P3", "commissural_anterolateral",
                           "commissural_posteromedial"})
    segments.push_back(mesh.shell_sets.at(name));
  EXPECT_TRUE(test::partitions(segments, mesh.shell_sets.at("leaflets")));
  // Heights as parametrized: A2 (default 21 mm) at the anterior midpoint's column.
  EXPECT_NEAR(anterior_midpoint_height(valve()), MitralValveParameters{}.anterior_height, 0.05);
}

// By default the leaflets keep their lengths (21 mm A2 above); leaflet_scale = 0 scales
// them by the perimeter ratio (120.5 mm against the default annulus's 99.9 mm), and an
// explicit factor by itself.
TEST_F(MeasuredValveTest, LeafletsScaleWithTheMeasuredAnnulusOnRequest) {
  EXPECT_NEAR(closed_loop_perimeter(saddle_annulus_polyline(MitralValveParameters{}, 4096)), 99.85,
              0.05);
  EXPECT_NEAR(leaflet_scale(), 1.2066, 1e-3);
  MitralValveParameters automatic;
  automatic.leaflet_scale = 0.0;
  const ValveModel scaled = mitral_valve_from_skeleton(skeleton(), automatic);
  EXPECT_NEAR(anterior_midpoint_height(scaled), 21.0 * leaflet_scale(), 0.05);
  EXPECT_NEAR(scaled.parameters.anterior_height, 21.0 * leaflet_scale(), 1e-9);
  EXPECT_NEAR(scaled.parameters.commissural_width, 8.0 * leaflet_scale(), 1e-9);
  EXPECT_DOUBLE_EQ(scaled.parameters.leaflet_scale, 1.0);  // applied
  // The default valve's chord count (40 marginal + 10): the marginal spacing scales with the
  // loop (unscaled, 2.5 mm on the longer loop gives 48 marginal chords).
  EXPECT_EQ(scaled.mesh.springs.size(), builtin_valve("builtin:normal", {}).mesh.springs.size());
  EXPECT_EQ(valve().mesh.springs.size(), 58u);
  // Two extra columns per mm in each of the four zones of half the scaled commissural
  // width + 1.5 mm.
  const double zone = 0.5 * 8.0 * leaflet_scale() + 1.5;
  EXPECT_NEAR(scaled.circumferential_divisions, 120 + 4.0 * zone * 2.0, 1.5);
  MeasuredValveSkeleton annulus_only = skeleton();
  annulus_only.papillary_points.clear();
  const ValveModel placed = mitral_valve_from_skeleton(annulus_only, automatic);
  EXPECT_NEAR(
      placed.landmarks.frame.to_local(placed.landmarks.papillary_posteromedial_position).z(),
      -22.0 * leaflet_scale(), 1e-9);
  MitralValveParameters larger;
  larger.leaflet_scale = 1.1;
  EXPECT_NEAR(anterior_midpoint_height(mitral_valve_from_skeleton(skeleton(), larger)), 23.1, 0.05);
  // On the parametric annulus the automatic factor is 1.
  EXPECT_DOUBLE_EQ(builtin_valve("builtin:normal", automatic).parameters.anterior_height, 21.0);
}

// The built-in variants on the measured loop: the normal one is the measured valve, the
// prolapse one has its P2 chords weakened and elongated, the dilated one has the loop
// dilated in its plane with the leaflets, chords and measured tips kept.
TEST_F(MeasuredValveTest, BuiltinVariantsOnTheMeasuredLoop) {
  const MitralValveParameters defaults;
  const ValveModel normal = builtin_valve("builtin:normal", defaults, skeleton());
  const ValveModel prolapse = builtin_valve("builtin:prolapse", defaults, skeleton());
  const ValveModel dilated = builtin_valve("builtin:dilated", defaults, skeleton());
  EXPECT_NE(normal.name.find("annulus_mm.csv"), std::string::npos);
  ASSERT_EQ(normal.mesh.node_count(), valve().mesh.node_count());
  for (int i = 0; i < normal.mesh.node_count(); ++i)
    EXPECT_EQ(normal.mesh.nodes[i], valve().mesh.nodes[i]);
  int weakened = 0;
  for (const auto& [group, stiffness] : prolapse.chord_stiffness) {
    const bool p2 = group.ends_with("_P2");
    weakened += p2;
    EXPECT_DOUBLE_EQ(stiffness, p2 ? defaults.prolapse_chord_stiffness : defaults.chord_stiffness);
    EXPECT_DOUBLE_EQ(prolapse.chord_slack.at(group),
                     p2 ? defaults.prolapse_chord_slack : defaults.chord_slack);
  }
  EXPECT_EQ(weakened, 2);  // marginal_P2, basal_P2
  ASSERT_EQ(dilated.mesh.node_count(), normal.mesh.node_count());
  ASSERT_EQ(dilated.mesh.springs.size(), normal.mesh.springs.size());
  const ValveFrame& frame = normal.landmarks.frame;
  const double factor = 1.0 + defaults.dilation_percent / 100.0;
  for (size_t k = 0; k < normal.landmarks.annulus_loop.size(); ++k) {
    const Vec3 base = frame.to_local(normal.mesh.nodes[normal.landmarks.annulus_loop[k]]);
    const Vec3 wide = frame.to_local(dilated.mesh.nodes[dilated.landmarks.annulus_loop[k]]);
    EXPECT_NEAR(wide.x(), factor * base.x(), 1e-9);
    EXPECT_NEAR(wide.y(), factor * base.y(), 1e-9);
    EXPECT_NEAR(wide.z(), base.z(), 1e-9);
  }
  EXPECT_NEAR(anterior_midpoint_height(dilated), anterior_midpoint_height(normal), 1e-9);
  EXPECT_LT((dilated.landmarks.papillary_anterolateral_position -
             normal.landmarks.papillary_anterolateral_position)
                .norm(),
            1e-9);
}

TEST_F(MeasuredValveTest, PapillaryTipsAreTheClusterMeans) {
  const auto& points = skeleton().papillary_points;
  const ValveFrame& frame = valve().landmarks.frame;
  Vec3 lateral = Vec3::Zero(), medial = Vec3::Zero();
  int lateral_count = 0, medial_count = 0;
  for (const Vec3& point : points) {  // the two clusters are ~40 mm apart along x
    if (frame.to_local(point).x() < 0.0) {
      lateral += point;
      ++lateral_count;
    } else {
      medial += point;
      ++medial_count;
    }
  }
  EXPECT_EQ(lateral_count, 4);
  EXPECT_EQ(medial_count, 4);
  EXPECT_LT((valve().landmarks.papillary_anterolateral_position - lateral / 4.0).norm(), 1e-9);
  EXPECT_LT((valve().landmarks.papillary_posteromedial_position - medial / 4.0).norm(), 1e-9);
  for (const auto& chord : valve().mesh.springs)
    EXPECT_TRUE(chord[0] == valve().landmarks.papillary_anterolateral ||
                chord[0] == valve().landmarks.papillary_posteromedial);
}

TEST_F(MeasuredValveTest, ReversedLoopGivesTheSameValve) {
  MeasuredValveSkeleton reversed = skeleton();
  std::reverse(reversed.annulus.begin(), reversed.annulus.end());
  const ValveModel other = mitral_valve_from_skeleton(reversed, {});
  ASSERT_EQ(other.mesh.node_count(), valve().mesh.node_count());
  for (int i = 0; i < other.mesh.node_count(); ++i)
    EXPECT_LT((other.mesh.nodes[i] - valve().mesh.nodes[i]).norm(), 1e-6);
}

TEST_F(MeasuredValveTest, AnteriorHintAndMissingPapillaryPoints) {
  // Without papillary points the loop order decides the axis; the tips are placed by the
  // parameters below the annular plane.
  MeasuredValveSkeleton annulus_only = skeleton();
  annulus_only.papillary_points.clear();
  const ValveModel placed = mitral_valve_from_skeleton(annulus_only, {});
  const ValveFrame& frame = placed.landmarks.frame;
  EXPECT_NEAR(frame.to_local(placed.landmarks.papillary_anterolateral_position).z(), -22.0, 1e-9);
  // A hint on the (real) posterior side makes that side the anterior one.
  MeasuredValveSkeleton hinted = skeleton();
  hinted.anterior_hint = valve().mesh.nodes[valve().landmarks.posterior_midpoint];
  const ValveModel flipped = mitral_valve_from_skeleton(hinted, {});
  EXPECT_LT(flipped.landmarks.frame.y_axis().dot(valve().landmarks.frame.y_axis()), -0.99);
}

class AnnulusCsvErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("valveplan-annulus-csv-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path write(const std::string& text) {
    const std::filesystem::path file = folder_ / "points.csv";
    std::ofstream(file) << text;
    return file;
  }
  /// A valid loop of `count` points on a circle, with the header.
  static std::string circle(int count) {
    std::ostringstream text;
    text << "# a circle\nx,y,z\n";
    for (int k = 0; k < count; ++k)
      text << 10.0 * std::cos(0.1 * k) << "," << 10.0 * std::sin(0.1 * k) << ",0\n";
    return text.str();
  }
  static InputError annulus_error(const std::filesystem::path& file) {
    try {
      read_annulus_csv(file);
    } catch (const InputError& error) {
      return error;
    }
    ADD_FAILURE() << "no InputError for " << file;
    return InputError("", 0, "");
  }

  std::filesystem::path folder_;
};

TEST_F(AnnulusCsvErrors, MalformedNumberNamesTheLine) {
  const std::filesystem::path file = write("# comment\nx,y,z\n1,2,3\n4,5,6\n7,eight,9\n");
  const InputError error = annulus_error(file);
  EXPECT_EQ(error.line(), 5);
  EXPECT_EQ(error.file(), file.string());
  EXPECT_NE(std::string(error.what()).find(file.string() + ":5:"), std::string::npos);
  EXPECT_NE(std::string(error.what()).find("eight"), std::string::npos);
}

TEST_F(AnnulusCsvErrors, WrongFieldCountNamesTheLine) {
  const InputError error = annulus_error(write("x,y,z\n1,2,3\n\n1,2\n"));
  EXPECT_EQ(error.line(), 4);
  EXPECT_NE(std::string(error.what()).find("got 2"), std::string::npos);
}

TEST_F(AnnulusCsvErrors, TooFewPointsAndMissingFile) {
  EXPECT_NE(std::string(annulus_error(write(circle(5))).what()).find("at least 8"),
            std::string::npos);
  const InputError missing = annulus_error(folder_ / "absent.csv");
  EXPECT_NE(std::string(missing.what()).find("absent.csv"), std::string::npos);
  EXPECT_THROW(read_papillary_csv(write("x,y,z\n1,2,3\n")), InputError);
}

TEST_F(AnnulusCsvErrors, HeaderIsOptionalAndAClosingRepeatIsDropped) {
  std::string text = circle(20);
  text += "10,0,0\n";  // repeats the first point
  EXPECT_EQ(read_annulus_csv(write(text)).size(), 20u);
  EXPECT_EQ(read_annulus_csv(write("1,0,0\n0,1,0\n-1,0,0\n0,-1,0\n2,0,0\n0,2,0\n-2,0,0\n0,-2,0\n"))
                .size(),
            8u);
}

TEST_F(AnnulusCsvErrors, DegenerateLoopAndClustersAreInputErrors) {
  MeasuredValveSkeleton line;
  line.annulus_source = "line.csv";
  for (int k = 0; k < 10; ++k) line.annulus.emplace_back(k, 0.0, 0.0);
  try {
    mitral_valve_from_skeleton(line, {});
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "line.csv");
  }
  EXPECT_THROW(cluster_papillary_tips({Vec3(1, 2, 3), Vec3(1, 5, 3)}, "tips.csv"), InputError);
  const auto [lateral, medial] =
      cluster_papillary_tips({Vec3(-10, 0, 0), Vec3(-12, 1, 0), Vec3(9, 0, 0), Vec3(11, 0, 2)}, "");
  EXPECT_LT((lateral - Vec3(-11, 0.5, 0)).norm(), 1e-12);
  EXPECT_LT((medial - Vec3(10, 0, 1)).norm(), 1e-12);
}

}  // namespace
}  // namespace valveplan::fem
