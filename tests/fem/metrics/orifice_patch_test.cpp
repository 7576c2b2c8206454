// Shrink-wrap of the ROA patch (fem/metrics/orifice_patch.hpp) on surfaces built in code:
// the patch dropped onto a flat slit disc (and lifted 1 mm) must settle at the wrap
// distance without any node taken for a two-cycle (nothing on a flat disc alternates), and
// the crease of overlapping troughs, where the closest point does alternate, still damps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fem/metrics/leaflet_surface.hpp"
#include "fem/metrics/orifice_patch.hpp"
#include "tests/fem/metrics/orifice_test_meshes.hpp"

namespace valveplan::fem {
namespace {

constexpr double kThickness = 0.396;  // DESIGN.md §2 [mm]

struct Wrapped {
  OrificePatch patch;
  std::vector<char> over_hole;
  ShrinkWrapReport report;
};

/// The patch of `leaflets` (edge length h) dropped along +z from 2 mm above, its free
/// nodes lifted by `lift` [mm], then shrink-wrapped with the default settings.
Wrapped drop_lift_and_wrap(const test::LeafletCase& leaflets, double lift,
                           const TriangleBvh& mid_surface) {
  const VectorXd x = leaflets.mesh.reference_positions();
  std::vector<Vec3> loop;
  for (int node : leaflets.annulus) loop.push_back(node_position(x, node));
  const AnnulusFrame frame = annulus_frame(loop);
  const LeafletSurface surface = leaflet_surface(leaflets.mesh, x, leaflets.shells);
  const TriangleBvh solid(thickened_leaflets(surface, kThickness));
  Wrapped out;
  out.patch = initial_orifice_patch(loop, frame, kThickness);
  out.over_hole = drop_onto_leaflets(&out.patch, frame, solid, Vec3::UnitZ(), 2.0, 10.0);
  for (std::size_t i = 0; i < out.patch.nodes.size(); ++i)
    if (!out.patch.fixed[i]) out.patch.nodes[i].z() += lift;
  ShrinkWrapSettings settings;
  settings.thickness = kThickness;
  settings.wrap_distance = 0.5 * kThickness;
  out.report = shrink_wrap(&out.patch, mid_surface, out.over_hole, settings);
  return out;
}

TriangleBvh mid_surface_of(const test::LeafletCase& leaflets) {
  return TriangleBvh(
      leaflet_surface(leaflets.mesh, leaflets.mesh.reference_positions(), leaflets.shells)
          .triangles);
}

TEST(ShrinkWrap, FlatDiscHasNoTwoCycleAndSettlesAtTheWrapDistance) {
  // Radius 10 mm, slit |x| < 3, |y| < 0.5 in z = 0. Dropped, every landed node lies at
  // d_w = h/2 already; lifted by 1 mm it comes straight back down. Either way the nodes at
  // rest only jitter (moves ~1e-14 mm), reversing about every third iteration, which the
  // two-cycle rule must not take for a cycle: before, 115 of the patch's 2513 free
  // nodes ended under-relaxed, that is frozen for any later move.
  const test::LeafletCase disc = test::slit_disc(10.0, 5.0, 0.5, 10, 3.0, 0.5);
  const TriangleBvh mid_surface = mid_surface_of(disc);
  for (const double lift : {0.0, 1.0}) {
    const Wrapped w = drop_lift_and_wrap(disc, lift, mid_surface);
    std::printf("flat disc lifted %.0f mm: %d iterations, last move %.2e mm, %d under-relaxed\n",
                lift, w.report.iterations, w.report.last_largest_move,
                w.report.under_relaxed_nodes);
    EXPECT_TRUE(w.report.converged) << "lift " << lift;
    EXPECT_EQ(w.report.under_relaxed_nodes, 0) << "lift " << lift;
    double worst = 0.0;
    int landed = 0;
    for (std::size_t i = 0; i < w.patch.nodes.size(); ++i) {
      if (w.patch.fixed[i] || w.over_hole[i]) continue;
      const Vec3& p = w.patch.nodes[i];
      if (std::hypot(p.x(), p.y()) > 8.0 || (std::abs(p.x()) < 4.0 && std::abs(p.y()) < 1.5))
        continue;  // away from the annulus (held at z = 0) and from the slit's rim
      worst = std::max(worst, std::abs(p.z() - 0.5 * kThickness));
      ++landed;
    }
    EXPECT_GT(landed, 1000) << "lift " << lift;
    EXPECT_LT(worst, 0.01 * kThickness) << "lift " << lift;
  }
}

TEST(ShrinkWrap, CreaseOfOverlappingTroughsIsStillDamped) {
  // Free edges overlap by 2 mm, B 0.3 mm below A: in the crease the closest point jumps
  // between the leaflets and some nodes reverse moves longer than the tolerance.
  const test::LeafletCase troughs = test::trough_pair(16.0, 10.0, 4.0, -2.0, 32, 22, 0.3);
  const TriangleBvh mid_surface = mid_surface_of(troughs);
  const Wrapped w = drop_lift_and_wrap(troughs, 0.0, mid_surface);
  std::printf("overlapping troughs: %d iterations, last move %.2e mm, %d under-relaxed\n",
              w.report.iterations, w.report.last_largest_move, w.report.under_relaxed_nodes);
  EXPECT_TRUE(w.report.converged);
  EXPECT_GT(w.report.under_relaxed_nodes, 0);
}

}  // namespace
}  // namespace valveplan::fem
