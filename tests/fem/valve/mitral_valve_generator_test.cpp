// Tests of the parametric mitral valve (builtin:normal and its mesh): annulus dimensions
// against the parameters and an independent perimeter integral, leaflet heights, element
// areas and orientation, surface topology (one annulus and one free-edge boundary loop),
// absence of self-intersection, region partitions, landmarks, chordae and the
// slack-consistency estimate, resolution, and parameter errors.
#include "fem/valve/mitral_valve_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "fem/valve/leaflet_layout.hpp"
#include "tests/fem/valve/valve_mesh_checks.hpp"
#include "tests/support/config_errors.hpp"
#include "tests/support/sine_arch_valve.hpp"

namespace valveplan::fem {
namespace {

using test::partitions;

constexpr double infinity = std::numeric_limits<double>::infinity();

using test::sine_arch_parameters;

class NormalValveTest : public ::testing::Test {
 protected:
  /// The sine-arch valve (tests/support/sine_arch_valve.hpp), generated once for the suite.
  static const ValveModel& valve() {
    static const ValveModel shared = builtin_valve("builtin:normal", sine_arch_parameters());
    return shared;
  }
  const Mesh& mesh() const { return valve().mesh; }
  Vec3 node(int index) const { return valve().mesh.nodes[index]; }
  /// Height of grid column i: length of its generator line, annulus to free edge [mm].
  double column_height(int i) const {
    double length = 0.0;
    for (int j = 0; j < valve().radial_divisions; ++j)
      length += (node(valve().leaflet_node(i, j + 1)) - node(valve().leaflet_node(i, j))).norm();
    return length;
  }
  int column_of(int annulus_node) const { return annulus_node % valve().circumferential_divisions; }
};

TEST_F(NormalValveTest, AnnulusDimensionsMatchTheParameters) {
  const ValveLandmarks& landmarks = valve().landmarks;
  double low_z = infinity, high_z = -infinity, perimeter = 0.0;
  const int n = static_cast<int>(landmarks.annulus_loop.size());
  for (int k = 0; k < n; ++k) {
    const Vec3 p = node(landmarks.annulus_loop[k]);
    low_z = std::min(low_z, p.z());
    high_z = std::max(high_z, p.z());
    perimeter += (node(landmarks.annulus_loop[(k + 1) % n]) - p).norm();
  }
  const Vec3 commissure_difference =
      node(landmarks.commissure_posteromedial) - node(landmarks.commissure_anterolateral);
  EXPECT_NEAR(commissure_difference.head<2>().norm(), 34.0, 1e-9);
  EXPECT_NEAR(commissure_difference.x(), 34.0, 1e-9);  // x runs anterolateral -> posteromedial
  const Vec3 anteroposterior =
      node(landmarks.anterior_midpoint) - node(landmarks.posterior_midpoint);
  EXPECT_NEAR(anteroposterior.y(), 28.0, 1e-6);  // y points to the anterior side
  EXPECT_NEAR(anteroposterior.x(), 0.0, 1e-9);
  EXPECT_NEAR(high_z - low_z, 0.12 * 34.0, 0.01);
  // The anterior side is the flatter one: it lies closer to the commissural line.
  const double commissural_line_y = node(landmarks.commissure_anterolateral).y();
  EXPECT_NEAR(node(landmarks.anterior_midpoint).y() - commissural_line_y, 0.35 * 28.0, 1e-6);
  EXPECT_NEAR(commissural_line_y - node(landmarks.posterior_midpoint).y(), 0.65 * 28.0, 1e-6);

  // Perimeter against an independent integral of the curve (two half-ellipses + saddle).
  double exact = 0.0;
  const int steps = 200000;
  auto point = [&](double t) {
    const double b = std::sin(t) >= 0.0 ? 0.35 * 28.0 : 0.65 * 28.0;
    return Vec3(17.0 * std::cos(t), b * std::sin(t), -0.5 * 0.12 * 34.0 * std::cos(2.0 * t));
  };
  for (int s = 0; s < steps; ++s)
    exact += (point(2.0 * std::numbers::pi * (s + 1) / steps) -
              point(2.0 * std::numbers::pi * s / steps))
                 .norm();
  EXPECT_NEAR(perimeter, exact, 2e-3 * exact);
  // Ramanujan's ellipse perimeters (planar): the saddle adds a little.
  auto ellipse = [](double a, double b) {
    return std::numbers::pi * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
  };
  const double planar = 0.5 * (ellipse(17.0, 9.8) + ellipse(17.0, 18.2));
  EXPECT_GT(perimeter, planar);
  EXPECT_LT(perimeter, 1.02 * planar);
  EXPECT_NEAR(perimeter, 99.83, 0.05);
}

TEST_F(NormalValveTest, AnnularPlaneAndFrame) {
  const AnnularPlane& plane = valve().landmarks.annular_plane;
  EXPECT_LT(plane.centroid.norm(), 1e-3);  // origin = the dense curve's arc-length centroid
  EXPECT_GT(plane.normal.z(), 0.999);      // toward the atrium
  EXPECT_TRUE(valve().landmarks.frame.axes.isIdentity());
}

TEST_F(NormalValveTest, LeafletHeights) {
  EXPECT_NEAR(column_height(column_of(valve().landmarks.anterior_midpoint)), 19.0, 1e-9);
  EXPECT_NEAR(column_height(column_of(valve().landmarks.posterior_midpoint)), 11.5, 1e-9);
  EXPECT_NEAR(column_height(column_of(valve().landmarks.commissure_anterolateral)), 7.5, 1e-9);
  EXPECT_NEAR(column_height(column_of(valve().landmarks.commissure_posteromedial)), 7.5, 1e-9);
  double lowest = infinity, tallest_posterior = 0.0, tallest_anterior = 0.0;
  for (int i = 0; i < valve().circumferential_divisions; ++i) {
    const double height = column_height(i);
    lowest = std::min(lowest, height);
    double& tallest =
        node(valve().leaflet_node(i, 0)).y() > 4.0 ? tallest_anterior : tallest_posterior;
    tallest = std::max(tallest, height);
  }
  EXPECT_GE(lowest, 6.0 - 1e-9);  // the indentation height: continuous skirt
  EXPECT_LT(lowest, 6.3);         // the indentations are resolved
  EXPECT_NEAR(tallest_anterior, 19.0, 1e-9);
  EXPECT_NEAR(tallest_posterior, 11.5, 1e-9);
  // Scallops: P1 and P3 peak near 10 mm, with indentations around P2.
  int indentations = 0;
  const int n = valve().circumferential_divisions;
  for (int i = 0; i < n; ++i) {
    const double h = column_height(i);
    if (h < column_height(i - 1 + n) && h < column_height(i + 1)) ++indentations;
  }
  // commissural/A, A/commissural, commissural/P1, P1/P2, P2/P3, P3/commissural:
  EXPECT_EQ(indentations, 6);
  // Coaptation reserve along the anteroposterior line.
  EXPECT_GT((19.0 + 11.5) / 28.0, 1.08);
}

TEST_F(NormalValveTest, ElementsHavePositiveAreaAndAtrialNormals) {
  double smallest = infinity, total = 0.0;
  for (const ShellElement& e : mesh().shells) {
    ASSERT_TRUE(e.is_quad());
    const double area = test::shell_area(mesh(), e);
    smallest = std::min(smallest, area);
    total += area;
    EXPECT_TRUE(test::quad_unfolded(mesh(), e));
    Vec3 center = Vec3::Zero();
    for (int k = 0; k < 4; ++k) center += 0.25 * node(e.nodes[k]);
    const Vec3 normal = test::shell_normal(mesh(), e);
    EXPECT_GT(normal.z(), 0.0);                                       // toward the atrium ...
    EXPECT_GT(normal.dot(Vec3(-center.x(), -center.y(), 0.0)), 0.0);  // ... and into the funnel
  }
  // The smallest at the refined commissures: columns 1/3 mm, rows 7/21 mm at the
  // indentations (0.11 mm², less where the quads lean).
  EXPECT_GT(smallest, 0.08);
  EXPECT_NEAR(total, 906.0, 5.0);  // leaflet area [mm^2], 1.2 x the annulus' projected area
}

TEST_F(NormalValveTest, ElementsAreWellShapedAtAboutOneMillimetre) {
  double longest = 0.0, smallest_angle = 180.0;
  for (const ShellElement& e : mesh().shells)
    for (int k = 0; k < 4; ++k) {
      const Vec3 corner = node(e.nodes[k]);
      const Vec3 next = node(e.nodes[(k + 1) % 4]) - corner;
      const Vec3 previous = node(e.nodes[(k + 3) % 4]) - corner;
      longest = std::max(longest, next.norm());
      smallest_angle =
          std::min(smallest_angle, std::acos(next.normalized().dot(previous.normalized())) * 180.0 /
                                       std::numbers::pi);
    }
  EXPECT_LT(longest, 1.4);
  EXPECT_GT(smallest_angle, 38.0);
}

TEST_F(NormalValveTest, SurfaceIsAnOrientedAnnulusBetweenAnnulusAndFreeEdge) {
  const test::SurfaceTopology topology = test::surface_topology(mesh());
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.inconsistent_edges, 0);  // neighbours agree on the orientation
  EXPECT_TRUE(topology.boundary_chains_closed);
  ASSERT_EQ(topology.boundary_loops.size(), 2u);
  const auto& annulus = valve().landmarks.annulus_loop;
  const auto& free_edge = valve().landmarks.free_edge_loop;
  const bool first_is_annulus = test::same_cycle(topology.boundary_loops[0], annulus);
  EXPECT_TRUE(first_is_annulus || test::same_cycle(topology.boundary_loops[1], annulus));
  EXPECT_TRUE(test::same_cycle(topology.boundary_loops[first_is_annulus ? 1 : 0], free_edge));
  // Euler characteristic of an annulus (cylinder): V - E + F = 0 on the leaflet nodes.
  const int leaflet_nodes = valve().circumferential_divisions * (valve().radial_divisions + 1);
  EXPECT_EQ(leaflet_nodes - topology.edge_count + static_cast<int>(mesh().shells.size()), 0);
  EXPECT_EQ(mesh().node_sets.at("annulus"), annulus);
  EXPECT_EQ(mesh().node_sets.at("free_edge"), free_edge);
}

TEST_F(NormalValveTest, ReferenceShapeDoesNotIntersectItself) {
  // Every generator line stays in one half-plane through the axis, and the half-planes
  // advance strictly around the axis: the surface is a graph over (polar angle, row).
  const int n = valve().circumferential_divisions;
  for (int i = 0; i < n; ++i) {
    const Vec3 annulus = node(valve().leaflet_node(i, 0));
    const double angle = std::atan2(annulus.y(), annulus.x());
    for (int j = 1; j <= valve().radial_divisions; ++j) {
      const Vec3 p = node(valve().leaflet_node(i, j));
      EXPECT_NEAR(std::remainder(std::atan2(p.y(), p.x()) - angle, 2.0 * std::numbers::pi), 0.0,
                  1e-9);
      EXPECT_LT(p.head<2>().norm(), annulus.head<2>().norm());  // inside the annulus
      EXPECT_LT(p.z(), annulus.z());                            // below it
    }
  }
  double winding = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3 a = node(valve().leaflet_node(i, 0)), b = node(valve().leaflet_node(i + 1, 0));
    const double step = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    EXPECT_GT(step, 0.0);
    winding += step;
  }
  EXPECT_NEAR(winding, 2.0 * std::numbers::pi, 1e-9);
}

TEST_F(NormalValveTest, RegionsPartitionTheLeaflets) {
  const auto& sets = mesh().shell_sets;
  const std::vector<int>& leaflets = sets.at("leaflets");
  EXPECT_EQ(leaflets.size(), mesh().shells.size());
  std::vector<std::vector<int>> segments;
  for (const char* name : {"A1", "A2", "A3", "P1", "P2", "P3", "commissural_anterolateral",
                           "commissural_posteromedial"}) {
    ASSERT_TRUE(sets.count(name)) << name;
    EXPECT_FALSE(sets.at(name).empty()) << name;
    segments.push_back(sets.at(name));
  }
  EXPECT_TRUE(partitions(segments, leaflets));
  EXPECT_TRUE(
      partitions({sets.at("anterior"), sets.at("posterior"), sets.at("commissural")}, leaflets));
  EXPECT_TRUE(partitions({sets.at("A1"), sets.at("A2"), sets.at("A3")}, sets.at("anterior")));
  EXPECT_TRUE(partitions({sets.at("P1"), sets.at("P2"), sets.at("P3")}, sets.at("posterior")));
  // Segments sit where Carpentier's nomenclature puts them in this frame.
  auto mean_of = [&](const char* name) {
    Vec3 mean = Vec3::Zero();
    for (const int e : sets.at(name))
      for (int k = 0; k < 4; ++k) mean += node(mesh().shells[e].nodes[k]);
    return Vec3(mean / (4.0 * sets.at(name).size()));
  };
  EXPECT_LT(mean_of("A1").x(), -5.0);
  EXPECT_NEAR(mean_of("A2").x(), 0.0, 1e-9);
  EXPECT_GT(mean_of("A3").x(), 5.0);
  EXPECT_GT(mean_of("A2").y(), 5.0);
  EXPECT_LT(mean_of("P1").x(), -5.0);
  EXPECT_NEAR(mean_of("P2").x(), 0.0, 1e-9);
  EXPECT_LT(mean_of("P2").y(), -5.0);
  EXPECT_GT(mean_of("P3").x(), 5.0);
  EXPECT_LT(mean_of("commissural_anterolateral").x(), -12.0);
  EXPECT_GT(mean_of("commissural_posteromedial").x(), 12.0);
}

TEST_F(NormalValveTest, Landmarks) {
  const ValveLandmarks& landmarks = valve().landmarks;
  const std::set<int> annulus(landmarks.annulus_loop.begin(), landmarks.annulus_loop.end());
  for (const int landmark : {landmarks.commissure_anterolateral, landmarks.commissure_posteromedial,
                             landmarks.trigone_anterolateral, landmarks.trigone_posteromedial,
                             landmarks.anterior_midpoint, landmarks.posterior_midpoint})
    EXPECT_TRUE(annulus.count(landmark));
  EXPECT_EQ(landmarks.annulus_loop.front(), landmarks.commissure_posteromedial);
  // Trigones on the anterior annulus, one near each commissure.
  const double commissural_line_y = node(landmarks.commissure_anterolateral).y();
  EXPECT_GT(node(landmarks.trigone_anterolateral).y(), commissural_line_y + 2.0);
  EXPECT_GT(node(landmarks.trigone_posteromedial).y(), commissural_line_y + 2.0);
  EXPECT_LT(node(landmarks.trigone_anterolateral).x(), -10.0);
  EXPECT_GT(node(landmarks.trigone_posteromedial).x(), 10.0);
  // Papillary tips: 22 mm below the annular plane, under the commissures, inward.
  const Vec3 anterolateral = landmarks.papillary_anterolateral_position;
  const Vec3 posteromedial = landmarks.papillary_posteromedial_position;
  EXPECT_NEAR(anterolateral.z(), -22.0, 1e-9);
  EXPECT_NEAR(posteromedial.z(), -22.0, 1e-9);
  EXPECT_NEAR(anterolateral.x(), -0.85 * 17.0, 1e-9);
  EXPECT_NEAR(posteromedial.x(), 0.85 * 17.0, 1e-9);
  EXPECT_NEAR(anterolateral.y(), 0.85 * commissural_line_y - 6.0, 1e-9);
  EXPECT_EQ(node(landmarks.papillary_anterolateral), anterolateral);
  EXPECT_EQ(mesh().node_sets.at("papillary_anterolateral"),
            std::vector<int>{landmarks.papillary_anterolateral});
  EXPECT_EQ(mesh().node_sets.at("papillary_posteromedial"),
            std::vector<int>{landmarks.papillary_posteromedial});
  EXPECT_EQ(mesh().node_sets.at("papillary_tips").size(), 2u);
  EXPECT_EQ(mesh().node_sets.at("commissures").size(), 2u);
  EXPECT_EQ(mesh().node_sets.at("trigones").size(), 2u);
}

TEST_F(NormalValveTest, ChordsRunFromTheirTipsToLeafletNodes) {
  const ValveLandmarks& landmarks = valve().landmarks;
  const int leaflet_nodes = valve().circumferential_divisions * (valve().radial_divisions + 1);
  const std::set<int> free_edge(landmarks.free_edge_loop.begin(), landmarks.free_edge_loop.end());
  ASSERT_FALSE(mesh().springs.empty());
  for (const auto& chord : mesh().springs) {
    EXPECT_TRUE(chord[0] == landmarks.papillary_anterolateral ||
                chord[0] == landmarks.papillary_posteromedial);
    EXPECT_GE(chord[1], 0);
    EXPECT_LT(chord[1], leaflet_nodes);
    // Each muscle serves its own half of the valve.
    const double x = node(chord[1]).x();
    if (chord[0] == landmarks.papillary_anterolateral) {
      EXPECT_LE(x, 1e-9);
    } else {
      EXPECT_GE(x, -1e-9);
    }
    EXPECT_GT((node(chord[1]) - node(chord[0])).norm(), 5.0);
  }
  // Groups partition the chordae and have the default stiffness and slack.
  std::vector<std::vector<int>> groups;
  for (const auto& [name, stiffness] : valve().chord_stiffness) {
    ASSERT_TRUE(mesh().spring_sets.count(name)) << name;
    groups.push_back(mesh().spring_sets.at(name));
    EXPECT_EQ(stiffness, 0.06);
    EXPECT_EQ(valve().chord_slack.at(name), 5.0);
  }
  EXPECT_TRUE(partitions(groups, mesh().spring_sets.at("chordae")));
  EXPECT_EQ(mesh().spring_sets.at("chordae").size(), mesh().springs.size());
  const std::vector<std::string> expected{
      "basal_P1",    "basal_P2",    "basal_P3",    "marginal_A1", "marginal_A2",
      "marginal_A3", "marginal_P1", "marginal_P2", "marginal_P3", "marginal_commissural",
      "strut"};
  std::vector<std::string> names;
  for (const auto& entry : valve().chord_stiffness) names.push_back(entry.first);
  EXPECT_EQ(names, expected);
  // Marginal chords end on the free edge, strut chords in the anterior belly, basal chords
  // near the posterior annulus.
  auto shell_set_nodes = [&](const char* name) {
    std::set<int> nodes;
    for (const int e : mesh().shell_sets.at(name))
      for (int k = 0; k < 4; ++k) nodes.insert(mesh().shells[e].nodes[k]);
    return nodes;
  };
  const std::set<int> anterior = shell_set_nodes("anterior");
  const std::set<int> p2 = shell_set_nodes("P2");
  const int n = valve().circumferential_divisions, m = valve().radial_divisions;
  for (const auto& [name, chords] : mesh().spring_sets) {
    for (const int c : chords) {
      const int leaflet_node = mesh().springs[c][1];
      const int row = leaflet_node / n;
      if (name.starts_with("marginal_")) {
        EXPECT_TRUE(free_edge.count(leaflet_node)) << name;
      }
      if (name == "strut") {
        EXPECT_TRUE(anterior.count(leaflet_node));
        EXPECT_NEAR(static_cast<double>(row) / m, 0.4, 0.5 / m);
      }
      if (name.starts_with("basal_")) {
        EXPECT_NEAR(static_cast<double>(row) / m, 0.2, 0.5 / m);
        EXPECT_LT(node(leaflet_node).y(), 0.0);
      }
      if (name == "basal_P2" || name == "marginal_P2") {
        EXPECT_TRUE(p2.count(leaflet_node)) << name;
      }
    }
  }
  EXPECT_EQ(mesh().spring_sets.at("strut").size(), 4u);
  EXPECT_EQ(mesh().spring_sets.at("basal_P2").size(), 2u);
  EXPECT_EQ(chord_spring_specs(valve()).size(), valve().chord_stiffness.size());
}

TEST_F(NormalValveTest, ClosingLengthensTheMarginalChords) {
  // Crude closed state: every free-edge node moved onto a coaptation line a third of the
  // anteroposterior diameter from the posterior annulus, 4 mm below the annular plane.
  const double anterior_y = node(valve().landmarks.anterior_midpoint).y();
  const double posterior_y = node(valve().landmarks.posterior_midpoint).y();
  const double coaptation_y = posterior_y + (anterior_y - posterior_y) / 3.0;
  double anterior = 0.0, posterior = 0.0;
  int anterior_count = 0, posterior_count = 0;
  for (const auto& [name, chords] : mesh().spring_sets) {
    if (!name.starts_with("marginal_") || name == "marginal_commissural") continue;
    for (const int c : chords) {
      const Vec3 tip = node(mesh().springs[c][0]), open = node(mesh().springs[c][1]);
      const Vec3 closed(open.x(), coaptation_y, -4.0);
      const double lengthening = (closed - tip).norm() - (open - tip).norm();
      (name[9] == 'A' ? anterior : posterior) += lengthening;
      ++(name[9] == 'A' ? anterior_count : posterior_count);
    }
  }
  EXPECT_NEAR(anterior / anterior_count, 3.4, 0.2);
  EXPECT_NEAR(posterior / posterior_count, 3.1, 0.2);
}

TEST(MitralValveGenerator, DefaultResolutionIsAboutOneMillimetre) {
  // The uniform grid (commissural_refinement 1); the refined one is tested below.
  MitralValveParameters uniform;
  uniform.commissural_refinement = 1.0;
  const ValveModel valve = builtin_valve("builtin:normal", uniform);
  EXPECT_EQ(valve.circumferential_divisions, 100);  // round(99.8 mm / 1 mm)
  EXPECT_EQ(valve.radial_divisions, 21);            // ceil(21 mm / 1 mm)
  EXPECT_EQ(valve.mesh.shells.size(), 2100u);
  EXPECT_EQ(valve.mesh.node_count(), 100 * 22 + 2);
  EXPECT_EQ(valve.mesh.springs.size(), 50u);  // 40 marginal (99.8 mm / 2.5 mm), 4 strut, 6 basal
  EXPECT_EQ(valve.leaflet_node(-1, 3), 3 * 100 + 99);
  EXPECT_EQ(valve.leaflet_shell(100, 2), 200);
  MitralValveParameters coarse = sine_arch_parameters();
  coarse.mesh_size = 2.0;
  coarse.commissural_refinement = 1.0;
  const ValveModel coarse_valve = builtin_valve("builtin:normal", coarse);
  EXPECT_EQ(coarse_valve.circumferential_divisions, 50);
  EXPECT_EQ(coarse_valve.radial_divisions, 10);
  MitralValveParameters fixed;
  fixed.commissural_refinement = 1.0;
  fixed.circumferential_divisions = 64;
  fixed.radial_divisions = 8;
  const ValveModel fixed_valve = builtin_valve("builtin:normal", fixed);
  EXPECT_EQ(fixed_valve.mesh.shells.size(), 64u * 8u);
  EXPECT_EQ(test::surface_topology(fixed_valve.mesh).boundary_loops.size(), 2u);
}

// The marginal chords are a property of the valve, not of the mesh: the same count at
// every resolution, inserted at nearly the same places along the free edge.
TEST(MitralValveGenerator, MarginalChordsDoNotChangeWithTheMesh) {
  auto marginal_insertions = [](double mesh_size) {
    MitralValveParameters parameters = sine_arch_parameters();
    parameters.mesh_size = mesh_size;
    const ValveModel valve = builtin_valve("builtin:normal", parameters);
    std::vector<Vec3> points;
    for (const auto& [name, chords] : valve.mesh.spring_sets)
      if (name.starts_with("marginal_"))
        for (const int c : chords) points.push_back(valve.mesh.nodes[valve.mesh.springs[c][1]]);
    return points;
  };
  const std::vector<Vec3> coarse = marginal_insertions(1.0), fine = marginal_insertions(0.6);
  ASSERT_EQ(coarse.size(), 40u);
  ASSERT_EQ(fine.size(), coarse.size());
  // Each coarse insertion has a fine one within a coarse element (snapping to columns).
  for (const Vec3& point : coarse) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& other : fine) nearest = std::min(nearest, (other - point).norm());
    EXPECT_LT(nearest, 1.0);
  }
}

// commissural_refinement: columns f times closer within the zone around each commissure,
// the mesh size elsewhere, and the valve as valid as the uniform one.
TEST(MitralValveGenerator, CommissuralRefinementTightensTheColumnsAroundTheCommissures) {
  MitralValveParameters uniform_parameters;
  uniform_parameters.commissural_refinement = 1.0;
  const ValveModel uniform = builtin_valve("builtin:normal", uniform_parameters);
  const MitralValveParameters parameters;  // the default: 3
  ASSERT_EQ(parameters.commissural_refinement, 3.0);
  const ValveModel refined = builtin_valve("builtin:normal", parameters);
  const double zone = parameters.commissural_refinement_zone();  // 4 + 1.5 mm
  EXPECT_DOUBLE_EQ(zone, 5.5);
  // Each arc (anterior, posterior) gains (3 - 1) x 2 zones of 5.5 mm at 1 mm spacing.
  EXPECT_NEAR(refined.circumferential_divisions, uniform.circumferential_divisions + 44, 1);
  EXPECT_EQ(refined.radial_divisions, uniform.radial_divisions);
  const std::vector<int>& loop = refined.landmarks.annulus_loop;
  const int n = static_cast<int>(loop.size());
  ASSERT_EQ(n, refined.circumferential_divisions);
  // Spacing along the annulus by distance (along the loop) from the nearer commissure.
  std::vector<double> arc(n + 1, 0.0);
  for (int i = 0; i < n; ++i)
    arc[i + 1] =
        arc[i] + (refined.mesh.nodes[loop[(i + 1) % n]] - refined.mesh.nodes[loop[i]]).norm();
  std::vector<double> commissures;
  for (int i = 0; i < n; ++i)
    if (loop[i] == refined.landmarks.commissure_anterolateral ||
        loop[i] == refined.landmarks.commissure_posteromedial)
      commissures.push_back(arc[i]);
  ASSERT_EQ(commissures.size(), 2u);
  int inside = 0, outside = 0;
  for (int i = 0; i < n; ++i) {
    const double middle = 0.5 * (arc[i] + arc[i + 1]), spacing = arc[i + 1] - arc[i];
    double from_commissure = std::numeric_limits<double>::infinity();
    for (const double c : commissures)
      for (const double shift : {-arc[n], 0.0, arc[n]})
        from_commissure = std::min(from_commissure, std::abs(middle - c - shift));
    if (from_commissure < zone - 0.5) {
      EXPECT_NEAR(spacing, 1.0 / 3.0, 0.05) << i;
      ++inside;
    } else if (from_commissure > zone + 0.5) {
      EXPECT_NEAR(spacing, 1.0, 0.05) << i;
      ++outside;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 60);
  // Still one oriented sheet of unfolded quads, every region present, the same chords.
  const test::SurfaceTopology topology = test::surface_topology(refined.mesh);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.inconsistent_edges, 0);
  EXPECT_EQ(topology.boundary_loops.size(), 2u);
  for (const ShellElement& e : refined.mesh.shells) {
    EXPECT_GT(test::shell_area(refined.mesh, e), 0.03);
    EXPECT_TRUE(test::quad_unfolded(refined.mesh, e));
  }
  for (const LeafletRegion region : all_leaflet_regions())
    EXPECT_FALSE(refined.mesh.shell_sets.at(std::string(region_name(region))).empty());
  EXPECT_EQ(refined.mesh.springs.size(), uniform.mesh.springs.size());
}

TEST(MitralValveGenerator, ParameterErrorsNameTheKey) {
  auto key_of = [](const MitralValveParameters& parameters) {
    return test::config_error_key([&] { builtin_valve("builtin:normal", parameters); });
  };
  MitralValveParameters parameters;
  parameters.anterior_height = -1.0;
  EXPECT_EQ(key_of(parameters), "generator.anterior_height");
  parameters = {};
  parameters.indentation_height = parameters.commissural_height + 0.5;
  EXPECT_EQ(key_of(parameters), "generator.commissural_height");
  parameters = {};
  parameters.posterior_indentation_height = parameters.posterior_side_scallop_height + 0.5;
  EXPECT_EQ(key_of(parameters), "generator.posterior_side_scallop_height");
  parameters = {};
  parameters.posterior_indentation_height = 0.0;
  EXPECT_EQ(key_of(parameters), "generator.posterior_indentation_height");
  parameters = {};
  parameters.circumferential_divisions = 10;
  EXPECT_EQ(key_of(parameters), "generator.circumferential_divisions");
  parameters = {};
  parameters.commissural_refinement = 0.5;
  EXPECT_EQ(key_of(parameters), "generator.commissural_refinement");
  parameters = {};
  parameters.commissural_width = 30.0;
  EXPECT_EQ(key_of(parameters), "generator.commissural_width");
  parameters = {};
  parameters.opening_angle_degrees = 70.0;  // the anterior leaflet would cross the axis
  EXPECT_EQ(key_of(parameters), "generator.opening_angle_degrees");
  parameters = {};
  parameters.mesh_size = 0.0;
  EXPECT_EQ(key_of(parameters), "generator.mesh_size");
}

}  // namespace
}  // namespace valveplan::fem
