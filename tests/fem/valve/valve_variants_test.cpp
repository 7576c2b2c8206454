// Tests of the built-in valve variants (prolapse: only the P2 chord stiffness differs;
// dilated: annulus larger by the percentage, leaflet heights and topology unchanged),
// unknown names, and the Abaqus round trip of the default valve with its sets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fem/io/abaqus_writer.hpp"
#include "fem/io/mesh_reader.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "tests/fem/valve/valve_mesh_checks.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

// Length of each grid column's generator line [mm].
std::vector<double> column_heights(const ValveModel& valve) {
  std::vector<double> heights;
  for (int i = 0; i < valve.circumferential_divisions; ++i) {
    double length = 0.0;
    for (int j = 0; j < valve.radial_divisions; ++j)
      length += (valve.mesh.nodes[valve.leaflet_node(i, j + 1)] -
                 valve.mesh.nodes[valve.leaflet_node(i, j)])
                    .norm();
    heights.push_back(length);
  }
  return heights;
}

double annulus_perimeter(const ValveModel& valve) {
  const auto& loop = valve.landmarks.annulus_loop;
  double length = 0.0;
  for (size_t k = 0; k < loop.size(); ++k)
    length += (valve.mesh.nodes[loop[(k + 1) % loop.size()]] - valve.mesh.nodes[loop[k]]).norm();
  return length;
}

TEST(ValveVariants, ProlapseDiffersOnlyInItsWeakenedAndElongatedP2Chords) {
  const ValveModel normal = builtin_valve("builtin:normal", {});
  const ValveModel prolapse = builtin_valve("builtin:prolapse", {});
  EXPECT_EQ(prolapse.name, "builtin:prolapse");
  EXPECT_EQ(prolapse.mesh.nodes, normal.mesh.nodes);
  EXPECT_EQ(prolapse.mesh.springs, normal.mesh.springs);
  EXPECT_EQ(prolapse.mesh.node_sets, normal.mesh.node_sets);
  EXPECT_EQ(prolapse.mesh.shell_sets, normal.mesh.shell_sets);
  EXPECT_EQ(prolapse.mesh.spring_sets, normal.mesh.spring_sets);
  ASSERT_EQ(prolapse.mesh.shells.size(), normal.mesh.shells.size());
  for (size_t e = 0; e < normal.mesh.shells.size(); ++e)
    EXPECT_EQ(prolapse.mesh.shells[e].nodes, normal.mesh.shells[e].nodes);
  ASSERT_EQ(prolapse.chord_slack.size(), normal.chord_slack.size());
  for (const auto& [group, slack] : normal.chord_slack) {
    const bool p2 = group == "marginal_P2" || group == "basal_P2";
    EXPECT_EQ(prolapse.chord_slack.at(group), p2 ? MitralValveParameters{}.prolapse_chord_slack
                                                 : slack)
        << group;
  }
  ASSERT_EQ(prolapse.chord_stiffness.size(), normal.chord_stiffness.size());
  int weakened = 0;
  for (const auto& [group, stiffness] : normal.chord_stiffness) {
    if (group == "marginal_P2" || group == "basal_P2") {
      EXPECT_EQ(prolapse.chord_stiffness.at(group), 0.03) << group;
      ++weakened;
    } else {
      EXPECT_EQ(prolapse.chord_stiffness.at(group), stiffness) << group;
    }
  }
  EXPECT_EQ(weakened, 2);
}

TEST(ValveVariants, DilatedAnnulusIsLargerWithUnchangedLeaflets) {
  const MitralValveParameters parameters;  // dilation_percent = 20
  const ValveModel normal = builtin_valve("builtin:normal", parameters);
  const ValveModel dilated = builtin_valve("builtin:dilated", parameters);
  const double factor = 1.0 + parameters.dilation_percent / 100.0;
  auto between = [](const ValveModel& valve, int a, int b) {
    return (valve.mesh.nodes[a] - valve.mesh.nodes[b]).head<2>().norm();
  };
  const ValveLandmarks& landmarks = normal.landmarks;
  EXPECT_NEAR(
      between(dilated, landmarks.commissure_anterolateral, landmarks.commissure_posteromedial),
      factor * 34.0, 1e-6);
  EXPECT_NEAR(between(dilated, landmarks.anterior_midpoint, landmarks.posterior_midpoint),
              factor * 28.0, 1e-6);
  // Every annulus node moved radially outward by the factor, in the annular plane.
  for (const int a : landmarks.annulus_loop) {
    const Vec3 before = normal.mesh.nodes[a], after = dilated.mesh.nodes[a];
    EXPECT_NEAR(after.x(), factor * before.x(), 1e-9);
    EXPECT_NEAR(after.y(), factor * before.y(), 1e-9);
    EXPECT_NEAR(after.z(), before.z(), 1e-9);
  }
  EXPECT_GT(annulus_perimeter(dilated), 1.15 * annulus_perimeter(normal));
  // Same leaflets: equal heights in every column, same topology, sets and chords.
  const std::vector<double> heights = column_heights(normal),
                            dilated_heights = column_heights(dilated);
  ASSERT_EQ(heights.size(), dilated_heights.size());
  for (size_t i = 0; i < heights.size(); ++i) EXPECT_NEAR(dilated_heights[i], heights[i], 1e-9);
  EXPECT_EQ(dilated.mesh.node_count(), normal.mesh.node_count());
  EXPECT_EQ(dilated.mesh.springs, normal.mesh.springs);
  EXPECT_EQ(dilated.mesh.shell_sets, normal.mesh.shell_sets);
  EXPECT_EQ(dilated.mesh.node_sets, normal.mesh.node_sets);
  EXPECT_EQ(dilated.chord_stiffness, normal.chord_stiffness);
  // The orifice opens: the free edge moves outward with the annulus.
  const test::SurfaceTopology topology = test::surface_topology(dilated.mesh);
  EXPECT_EQ(topology.inconsistent_edges, 0);
  EXPECT_EQ(topology.boundary_loops.size(), 2u);
  const int a2_free_edge =
      dilated.leaflet_node(landmarks.anterior_midpoint, dilated.radial_divisions);
  EXPECT_GT(dilated.mesh.nodes[a2_free_edge].y(), normal.mesh.nodes[a2_free_edge].y() + 2.0);
  // Another percentage.
  MitralValveParameters ten;
  ten.dilation_percent = 10.0;
  const ValveModel dilated_ten = builtin_valve("builtin:dilated", ten);
  EXPECT_NEAR(
      between(dilated_ten, landmarks.commissure_anterolateral, landmarks.commissure_posteromedial),
      1.1 * 34.0, 1e-6);
}

TEST(ValveVariants, UnknownNameListsTheKnownOnes) {
  const auto error = test::config_error([] { builtin_valve("builtin:bicuspid", {}); });
  ASSERT_TRUE(error) << "no ConfigError";
  EXPECT_EQ(error->key(), "valve");
  const std::string message = error->what();
  EXPECT_NE(message.find("builtin:bicuspid"), std::string::npos);
  for (const std::string& name : builtin_valve_names())
    EXPECT_NE(message.find(name), std::string::npos) << name;
  EXPECT_EQ(builtin_valve_names().size(), 3u);
}

TEST(ValveVariants, DefaultValveSurvivesAnAbaqusRoundTrip) {
  const ValveModel valve = builtin_valve("builtin:normal", {});
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("valveplan-valve-abaqus-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / "mitral_normal.inp";
  write_abaqus(valve.mesh, file);
  const Mesh read = read_mesh(file);  // also runs the degenerate-element checks
  std::filesystem::remove_all(folder);

  ASSERT_EQ(read.node_count(), valve.mesh.node_count());
  for (int i = 0; i < read.node_count(); ++i)
    EXPECT_LT((read.nodes[i] - valve.mesh.nodes[i]).norm(), 1e-12);
  ASSERT_EQ(read.shells.size(), valve.mesh.shells.size());
  for (size_t e = 0; e < read.shells.size(); ++e)
    EXPECT_EQ(read.shells[e].nodes, valve.mesh.shells[e].nodes);
  EXPECT_EQ(read.springs, valve.mesh.springs);
  // Sets come back sorted (Abaqus sets are unordered); the loop order lives in the landmarks.
  auto sorted = [](std::vector<int> ids) {
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  for (const auto& [name, nodes] : valve.mesh.node_sets) {
    ASSERT_TRUE(read.node_sets.count(name)) << name;
    EXPECT_EQ(read.node_sets.at(name), sorted(nodes)) << name;
  }
  for (const auto& [name, shells] : valve.mesh.shell_sets) {
    ASSERT_TRUE(read.shell_sets.count(name)) << name;
    EXPECT_EQ(read.shell_sets.at(name), sorted(shells)) << name;
  }
  for (const auto& [name, springs] : valve.mesh.spring_sets) {
    ASSERT_TRUE(read.spring_sets.count(name)) << name;
    EXPECT_EQ(read.spring_sets.at(name), sorted(springs)) << name;
  }
}

}  // namespace
}  // namespace valveplan::fem
