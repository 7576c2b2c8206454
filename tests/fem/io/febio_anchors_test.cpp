// Anchor springs as FEBio ground springs (fem/io/febio_anchors.hpp): the mesh and model
// additions, and that the three linear springs of each node reproduce the anchor's force
// k (x - X) within the relative error sqrt(3) |u| / L the header states, falling as 1 / L.
#include "fem/io/febio_anchors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fem/core/check.hpp"
#include "fem/terms/anchor_spring_term.hpp"
#include "fem/terms/spring_term.hpp"
#include "tests/support/config_errors.hpp"

namespace valveplan::fem {
namespace {

// A unit quad (nodes 0-3) on a spring from node 4; node set "edge" = {1, 0}.
Mesh quad_with_spring() {
  Mesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, -3}};
  mesh.shells.push_back(ShellElement{{0, 1, 2, 3}});
  mesh.springs = {{4, 2}};
  mesh.spring_sets["chords"] = {0};
  mesh.node_sets["edge"] = {1, 0};
  return mesh;
}

TEST(FebioGroundSprings, EachAnchoredNodeGetsThreeSpringsToFixedGroundNodes) {
  Mesh mesh = quad_with_spring();
  mesh.spring_sets["anchor_edge"] = {0};  // taken: the new set is suffixed
  FebioExport model;
  model.springs = {SpringSpec{"", "tension-only", 0.06, 0.0}};
  add_ground_springs({AnchorSpec{"edge", 0.3}}, 100.0, &mesh, &model);

  ASSERT_EQ(mesh.node_count(), 5 + 6);
  ASSERT_EQ(mesh.springs.size(), 1u + 6u);
  const std::vector<int> anchored = {1, 1, 1, 0, 0, 0};
  for (int k = 0; k < 6; ++k) {
    const int ground = 5 + k;
    EXPECT_EQ(mesh.springs[1 + k][0], anchored[k]);
    EXPECT_EQ(mesh.springs[1 + k][1], ground);
    Vec3 expected = mesh.nodes[anchored[k]];
    expected[k % 3] += 100.0;
    EXPECT_LT((mesh.nodes[ground] - expected).norm(), 1e-12) << k;
  }
  EXPECT_EQ(mesh.spring_sets.at("anchor_edge_2"), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(mesh.node_sets.at("anchor_edge_ground"), (std::vector<int>{5, 6, 7, 8, 9, 10}));
  // The all-springs entry keeps to the springs there were.
  ASSERT_EQ(model.springs.size(), 2u);
  EXPECT_EQ(model.springs[0].spring_set, "valve_springs");
  EXPECT_EQ(mesh.spring_sets.at("valve_springs"), (std::vector<int>{0}));
  EXPECT_EQ(model.springs[1].spring_set, "anchor_edge_2");
  EXPECT_EQ(model.springs[1].law, "linear");
  EXPECT_DOUBLE_EQ(model.springs[1].stiffness, 0.3);
  ASSERT_EQ(model.boundaries.size(), 1u);
  EXPECT_EQ(model.boundaries[0].node_set, "anchor_edge_ground");
  EXPECT_EQ(model.boundaries[0].components, (std::array<bool, 3>{true, true, true}));
  EXPECT_TRUE(model.boundaries[0].curve.empty());
}

TEST(FebioGroundSprings, BadAnchorsAreRefusedByKey) {
  Mesh mesh = quad_with_spring();
  FebioExport model;
  EXPECT_EQ(test::config_error_key([&] {
              add_ground_springs({AnchorSpec{"rim", 0.3}}, 100.0, &mesh, &model);
            }),
            "anchor.node_set");
  EXPECT_THROW(add_ground_springs({AnchorSpec{"edge", 0.3}}, 0.0, &mesh, &model), ConfigError);
  EXPECT_EQ(mesh.node_count(), 5);  // nothing added by a refused call
  add_ground_springs({}, 100.0, &mesh, &model);
  EXPECT_EQ(mesh.node_count(), 5);
  EXPECT_TRUE(model.springs.empty());
}

// Largest |f_springs - f_anchor| / |f_anchor| over the anchored nodes for displacements of
// size `size` [mm], with the ground nodes at distance `length`.
double worst_force_error(double length, double size) {
  Mesh mesh = quad_with_spring();
  mesh.node_sets["edge"] = {0, 1, 2, 3};
  const double k = 0.3;
  FebioExport model;
  add_ground_springs({AnchorSpec{"edge", k}}, length, &mesh, &model);
  SpringParameters linear;
  linear.law = SpringLaw::linear;
  linear.stiffness = k;
  const SpringTerm springs(mesh, mesh.spring_sets.at("anchor_edge"), linear);
  std::vector<Anchor> anchors;
  for (int node = 0; node < 4; ++node) anchors.push_back({node, mesh.nodes[node], k});
  const AnchorSpringTerm anchor_term(anchors);

  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    VectorXd x = mesh.reference_positions();  // ground nodes stay at their reference
    for (int node = 0; node < 4; ++node) {
      const Vec3 u = size * Vec3(unit(random), unit(random), unit(random)).normalized();
      x.segment<3>(3 * node) += u;
    }
    VectorXd spring_force = VectorXd::Zero(x.size()), anchor_force = VectorXd::Zero(x.size());
    springs.evaluate(x, &spring_force, nullptr);
    anchor_term.evaluate(x, &anchor_force, nullptr);
    for (int node = 0; node < 4; ++node) {
      const Vec3 expected = anchor_force.segment<3>(3 * node);
      EXPECT_NEAR(expected.norm(), k * size, 1e-12);
      worst =
          std::max(worst, (spring_force.segment<3>(3 * node) - expected).norm() / expected.norm());
    }
  }
  return worst;
}

TEST(FebioGroundSprings, TheThreeSpringsGiveTheAnchorForceToOrderUOverL) {
  const double size = 2.0;  // mm: more than the compliant annulus moves
  const double at_default = worst_force_error(default_ground_spring_length, size);
  EXPECT_LT(at_default, std::sqrt(3.0) * size / default_ground_spring_length);  // the header
  EXPECT_GT(at_default, 1e-2 * size / default_ground_spring_length);            // not exact: O(u/L)
  // First order in 1 / L: ten times nearer, ten times the error.
  const double nearer = worst_force_error(default_ground_spring_length / 10.0, size);
  EXPECT_NEAR(nearer / at_default, 10.0, 1.0);
}

}  // namespace
}  // namespace valveplan::fem
