// Tests of carrying a state between two generated grids of one valve
// (fem/valve/state_transfer.hpp): the same grid gives the state back, the transfer commutes
// with rigid motions, carried nodes lie on the source's surface, and meshes without a
// generator grid are refused.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/metrics/surface_intersections.hpp"
#include "fem/metrics/triangle_bvh.hpp"
#include "fem/valve/mitral_valve_generator.hpp"
#include "fem/valve/state_transfer.hpp"

namespace valveplan::fem {
namespace {

ValveModel valve_at(double mesh_size) {
  MitralValveParameters parameters;
  parameters.mesh_size = mesh_size;
  return parametric_mitral_valve(parameters);
}

// A smooth, large deformation of the reference: the leaflets bent toward the axis and
// lifted, more toward the free edge (not a state of equilibrium, only a test field).
VectorXd bent_state(const ValveModel& valve) {
  VectorXd x = valve.mesh.reference_positions();
  for (int node = 0; node < valve.mesh.node_count(); ++node) {
    Vec3 p = x.segment<3>(3 * node);
    const double depth = -p.z();
    p.x() *= 1.0 - 0.02 * depth;
    p.y() *= 1.0 - 0.03 * depth;
    p.z() += 0.4 * depth + 0.3 * std::sin(0.2 * p.x());
    x.segment<3>(3 * node) = p;
  }
  return x;
}

TEST(StateTransfer, TheSameGridGivesTheStateBack) {
  const ValveModel valve = valve_at(2.5);
  const VectorXd state = bent_state(valve);
  const VectorXd carried = transfer_grid_state(valve, state, valve);
  ASSERT_EQ(carried.size(), state.size());
  EXPECT_LT((carried - state).lpNorm<Eigen::Infinity>(), 1e-9);
}

TEST(StateTransfer, CommutesWithRigidMotions) {
  const ValveModel coarse = valve_at(3.0), fine = valve_at(2.0);
  ASSERT_GT(fine.mesh.node_count(), coarse.mesh.node_count());
  const VectorXd state = bent_state(coarse);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Vec3 shift(4.0, -2.0, 7.5);
  VectorXd moved = state;
  for (int node = 0; node < coarse.mesh.node_count(); ++node)
    moved.segment<3>(3 * node) = rotation * state.segment<3>(3 * node) + shift;
  const VectorXd carried = transfer_grid_state(coarse, state, fine);
  const VectorXd carried_moved = transfer_grid_state(coarse, moved, fine);
  // The tips carry displacements (not positions), so only the leaflet nodes commute.
  const int leaflet_nodes = fine.circumferential_divisions * (fine.radial_divisions + 1);
  for (int node = 0; node < leaflet_nodes; ++node) {
    const Vec3 expected = rotation * carried.segment<3>(3 * node) + shift;
    EXPECT_LT((carried_moved.segment<3>(3 * node) - expected).norm(), 1e-9) << "node " << node;
  }
}

TEST(StateTransfer, CarriedNodesLieOnTheSourceSurfaceWithoutCrossings) {
  const ValveModel coarse = valve_at(3.0), fine = valve_at(1.5);
  const VectorXd state = bent_state(coarse);
  const VectorXd carried = transfer_grid_state(coarse, state, fine);
  // The source's deformed surface, its quads split along the diagonal from node 0 to 2.
  std::vector<TriangleCorners> triangles;
  auto at = [&](int node) -> Vec3 { return state.segment<3>(3 * node); };
  for (const ShellElement& shell : coarse.mesh.shells) {
    const auto& n = shell.nodes;
    triangles.push_back({at(n[0]), at(n[1]), at(n[2])});
    triangles.push_back({at(n[0]), at(n[2]), at(n[3])});
  }
  const TriangleBvh surface(triangles);
  const int leaflet_nodes = fine.circumferential_divisions * (fine.radial_divisions + 1);
  for (int node = 0; node < leaflet_nodes; ++node) {
    const Vec3 p = carried.segment<3>(3 * node);
    EXPECT_LT(surface.closest_point(p, std::numeric_limits<double>::infinity()).distance, 1e-9)
        << "node " << node;
    // Within the two grids' difference of the leaflet heights of their own reference.
    EXPECT_LT((p - bent_state(fine).segment<3>(3 * node)).norm(), 2.0) << "node " << node;
  }
  EXPECT_TRUE(shell_intersections(fine.mesh, carried).empty());
  // The tips moved as the source's did.
  const int source_tip = coarse.circumferential_divisions * (coarse.radial_divisions + 1);
  const Vec3 tip_move = at(source_tip) - coarse.mesh.nodes[source_tip];
  EXPECT_LT(
      (carried.segment<3>(3 * leaflet_nodes) - fine.mesh.nodes[leaflet_nodes] - tip_move).norm(),
      1e-12);
}

TEST(StateTransfer, RefusesMeshesWithoutAGridAndStatesOfTheWrongSize) {
  const ValveModel valve = valve_at(3.0);
  ValveModel imported = valve;
  imported.circumferential_divisions = 0;
  imported.radial_divisions = 0;
  const VectorXd state = valve.mesh.reference_positions();
  EXPECT_THROW(transfer_grid_state(imported, state, valve), ConfigError);
  EXPECT_THROW(transfer_grid_state(valve, state, imported), ConfigError);
  EXPECT_THROW(transfer_grid_state(valve, state.head(state.size() - 3), valve), ConfigError);
}

}  // namespace
}  // namespace valveplan::fem
