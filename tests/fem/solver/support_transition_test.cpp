// A warm start whose supports the scenario puts elsewhere (SimulationStart, a support
// transition): the inflated disc of the verification case, started again with its rim
// translated by several element sizes, cannot take the move in one jump (the rim's
// elements are crushed; such a share is cut back without a solve) and is brought there in
// cut-back shares of it, to the start translated
// rigidly (pressure follows the surface, so the equilibrium moves with its supports); a
// small move is taken whole; a start in place moves nothing.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "fem/core/shape_meshes.hpp"
#include "fem/solver/simulation.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

struct WarmRun {
  SimulationResult result;
  std::vector<IncrementRecord> attempts;
};

WarmRun start_with_rim_moved(const Mesh& mesh, const VectorXd& inflated,
                             const std::array<double, 3>& move) {
  Scenario scenario = test::inflation_scenario();
  scenario.boundaries.front().displacement = move;
  WarmRun run;
  SimulationHooks hooks;
  hooks.on_attempt = [&](const IncrementRecord& record) { run.attempts.push_back(record); };
  SimulationStart start{inflated, 1.0, {}};
  run.result = simulate(scenario, mesh, hooks, &start);
  return run;
}

// The start translated by `move` at every node.
VectorXd translated(const VectorXd& x, const std::array<double, 3>& move) {
  VectorXd result = x;
  for (int d = 0; d < x.size(); ++d) result[d] += move[d % 3];
  return result;
}

TEST(SupportTransition, AMoveTooLargeForOneJumpIsCutBackToTheTranslatedEquilibrium) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);  // elements ~1.25 mm
  const SimulationResult cold = simulate(test::inflation_scenario(), mesh);
  ASSERT_TRUE(cold.converged) << cold.message;
  const VectorXd& inflated = cold.positions.back();

  const std::array<double, 3> move{4.0, 0.0, 1.5};
  const WarmRun warm = start_with_rim_moved(mesh, inflated, move);
  ASSERT_TRUE(warm.result.converged) << warm.result.message;
  ASSERT_FALSE(warm.attempts.empty());
  // The whole move was tried first and failed: a plain jump would have ended the run.
  ASSERT_TRUE(warm.attempts.front().support_share.has_value());
  EXPECT_EQ(*warm.attempts.front().support_share, 1.0);
  EXPECT_FALSE(warm.attempts.front().accepted);
  // Its first iterate crushes the rim's elements (|r| ~1e136 N against ~1 N in balance):
  // cut back untried, where a solve spent 209 Newton iterations failing.
  EXPECT_EQ(warm.attempts.front().iterations, 0);
  EXPECT_EQ(warm.attempts.front().newton.status, NewtonStatus::start_far_from_balance);
  EXPECT_GT(warm.attempts.front().newton.residual, 1e20);
  EXPECT_GT(warm.result.steps.front().failed_increments, 0);
  // Shares rise to the whole move, which ends the step (a start at its end).
  double share = 0.0;
  int transition_attempts = 0;
  for (const IncrementRecord& record : warm.attempts) {
    if (!record.support_share) continue;
    ++transition_attempts;
    EXPECT_EQ(record.time, 1.0);
    if (record.accepted) {
      EXPECT_GT(*record.support_share, share);
      share = *record.support_share;
    }
  }
  EXPECT_EQ(share, 1.0);
  EXPECT_GT(transition_attempts, 2);
  EXPECT_TRUE(warm.attempts.back().support_share.has_value());
  EXPECT_EQ(warm.result.steps.front().increments, 3);

  const VectorXd expected = translated(inflated, move);
  EXPECT_LT((warm.result.positions.back() - expected).lpNorm<Eigen::Infinity>(), 1e-5);
  for (int node : mesh.node_sets.at("rim"))
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(warm.result.positions.back()[3 * node + d], mesh.nodes[node][d] + move[d]);
}

TEST(SupportTransition, ASmallMoveIsTakenWholeAndAStartInPlaceMovesNothing) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const SimulationResult cold = simulate(test::inflation_scenario(), mesh);
  ASSERT_TRUE(cold.converged) << cold.message;
  const VectorXd& inflated = cold.positions.back();

  const std::array<double, 3> small{0.02, -0.01, 0.0};
  const WarmRun nudged = start_with_rim_moved(mesh, inflated, small);
  ASSERT_TRUE(nudged.result.converged) << nudged.result.message;
  ASSERT_EQ(nudged.attempts.size(), 1u);
  ASSERT_TRUE(nudged.attempts.front().support_share.has_value());
  EXPECT_EQ(*nudged.attempts.front().support_share, 1.0);
  EXPECT_TRUE(nudged.attempts.front().accepted);
  EXPECT_EQ(nudged.result.steps.front().failed_increments, 0);
  EXPECT_LT(
      (nudged.result.positions.back() - translated(inflated, small)).lpNorm<Eigen::Infinity>(),
      1e-6);

  const WarmRun in_place = start_with_rim_moved(mesh, inflated, {0.0, 0.0, 0.0});
  ASSERT_TRUE(in_place.result.converged) << in_place.result.message;
  ASSERT_FALSE(in_place.attempts.empty());  // the step's own solve at its end
  for (const IncrementRecord& record : in_place.attempts)
    EXPECT_FALSE(record.support_share.has_value());
  EXPECT_EQ(in_place.result.positions.back(), inflated);
}

}  // namespace
}  // namespace valveplan::fem
