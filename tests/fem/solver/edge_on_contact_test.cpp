// A free edge driven edge-on into a sheet, through the whole solver: a vertical strip whose
// top edge is pushed 1 mm down (its other nodes guided vertically) while its free lower
// edge starts 0.3 mm above a pinned horizontal sheet. Its contact pairs there point along
// the strip's own plane, so the Gauss-point contact's normal test drops them: without the
// surface barrier the edge passes through the sheet (the crossing check reports it); with
// it (the default) the closure converges and no shell crosses another. The failure mode of
// the valves' free edges and folds (docs/closure_history.md, "Leaflets through each other").
#include <gtest/gtest.h>

#include <cstdio>

#include "fem/metrics/surface_intersections.hpp"
#include "fem/solver/simulation.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::fem {
namespace {

Mesh sheet_and_strip() {
  Mesh mesh;
  const double h = 0.25;
  // A 4 x 4 mm sheet at z = 0, 16 x 16 quads.
  mesh.shell_sets["sheet"] =
      test::append_sheet(&mesh, Vec3::Zero(), Vec3(h, 0.0, 0.0), Vec3(0.0, h, 0.0), 16, 16);
  for (int k = 0; k < mesh.node_count(); ++k) mesh.node_sets["sheet_nodes"].push_back(k);
  // The strip: x in [1, 3], z in [0.3, 1.8], in the plane y = 2.1 (between node rows).
  const int first = mesh.node_count(), columns = 8, rows = 6;
  mesh.shell_sets["strip"] = test::append_sheet(&mesh, Vec3(1.0, 2.1, 0.3), Vec3(h, 0.0, 0.0),
                                                Vec3(0.0, 0.0, h), columns, rows);
  for (int c = 0; c <= columns; ++c)
    mesh.node_sets["strip_top"].push_back(first + rows * (columns + 1) + c);
  for (int k = first; k < mesh.node_count() - (columns + 1); ++k)
    mesh.node_sets["strip_below_top"].push_back(k);
  return mesh;
}

Scenario pushed_down(bool barrier) {
  Scenario s;
  s.thickness = 0.396;
  s.material.bending = true;
  BoundarySpec sheet;
  sheet.node_set = "sheet_nodes";
  s.boundaries.push_back(sheet);
  BoundarySpec top;
  top.node_set = "strip_top";
  top.displacement = {0.0, 0.0, -1.0};
  top.curve = "ramp";
  s.boundaries.push_back(top);
  // The rest of the strip moves only vertically: it cannot tilt or fold out of the way.
  BoundarySpec guided;
  guided.node_set = "strip_below_top";
  guided.components = {true, true, false};
  s.boundaries.push_back(guided);
  s.contact.enabled = true;
  s.contact.surfaces = {"sheet", "strip"};
  s.contact.self_contact = false;
  s.contact.barrier = barrier;
  s.solver.mass_damping = 1e-3;
  StepSpec step;
  step.name = "push";
  step.initial_increment = 0.25;
  s.steps.push_back(step);
  return s;
}

TEST(EdgeOnContact, TheBarrierStopsAFreeEdgeThatTheGaussPointContactLetsThrough) {
  const Mesh mesh = sheet_and_strip();
  const SimulationResult with = simulate(pushed_down(true), mesh);
  ASSERT_TRUE(with.converged) << with.message;
  const VectorXd& x = with.positions.back();
  EXPECT_TRUE(shell_intersections(mesh, x).empty());
  double lowest = 1e30;
  for (int k = 17 * 17; k < mesh.node_count(); ++k) lowest = std::min(lowest, x[3 * k + 2]);
  EXPECT_GT(lowest, 0.0);  // the free edge stays above the sheet
  EXPECT_LT(lowest, 0.3);  // and was pushed towards it

  const SimulationResult without = simulate(pushed_down(false), mesh);
  // Without the barrier the edge goes through: at the end, or wherever the solve stopped.
  ASSERT_FALSE(without.positions.empty()) << without.message;
  const std::size_t crossings = shell_intersections(mesh, without.positions.back()).size();
  EXPECT_GT(crossings, 0u);
  std::printf("edge on: with the barrier the edge ends at z = %.4f mm (%d Newton); without it "
              "%zu crossing shell pairs (%s)\n",
              lowest, with.newton_iterations, crossings,
              without.converged ? "converged" : without.message.c_str());
}

}  // namespace
}  // namespace valveplan::fem
