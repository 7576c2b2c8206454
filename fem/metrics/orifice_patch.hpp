// The shrink-wrap patch of the regurgitant-orifice-area metric (DESIGN.md §5): a
// triangulated disc whose boundary is the annulus loop, laid onto the atrial side of the
// thickened leaflets and shrunk onto them along the distance field, with smoothing, so
// that it lies h/2 from the mid-surface on the leaflets and stays stretched across holes.
//
// Patch. The annulus polyline (closed, through the annulus node positions) is resampled at
// spacing ~ `resolution` (each segment cut into ceil(length / resolution) pieces, so the
// patch boundary IS the polyline). With the arc-length fraction t in [0, 1) along it, the
// polyline point A(t) and the length-weighted centroid c of the loop, ring
// k = 1 .. K - 1 (rho = k / K, K = ceil(mean in-plane radius / resolution)) holds
// max(6, ceil(rho M)) points (M = boundary points) at c + rho (A(t) - c), and the centre
// node is c: scaled copies of the annulus. Consecutive rings are zipped into triangles by
// advancing along t; triangles are oriented with normals along the Newell normal n.
//
// Drop (start of the wrap). Every free node is lifted along the atrial direction u to a
// lid above the valve and dropped along -u onto the thickened leaflets (the first hit of a
// ray against the solid): the patch starts as the atrial envelope of the valve with its
// cells spread evenly as seen along u. Nodes whose ray passes through a hole are flagged
// "over a hole" and get their height along u by a harmonic fill (uniform weights) from the
// landed and boundary nodes. Without this start, the shrink alone stalls in V-shaped
// coaptation zones: there the distance gradient points sideways at the walls and the patch
// stays spanned across the V instead of reaching the free edges.
//
// Shrink-wrap. Each iteration, for every free node p (boundary nodes stay on the annulus):
// q = the closest point of the leaflet mid-surface, d = |p - q|, g = (p - q) / d = grad d.
//  - a landed node: weight w = 1 and target t = p - beta (d - d_w) g when d > d_w (a
//    fraction beta of the remaining gap to the wrap distance d_w = h/2), or
//    t = q + d_w g when 0 < d <= d_w (back out to d_w on the node's own side), plus the
//    tangential part (I - g g^T)(a - p) of the way back to the node's anchor a, its
//    position when the wrap started. The step t - p of a node is halved (for good) each
//    time g turns by more than 60 deg from one iteration to the next: in the crease where
//    the layers of two leaflets meet the closest point jumps between them, and the node
//    would otherwise cycle;
//  - a node over a hole (or d = 0): w = 0, no attraction.
// The classification is the drop's and stays fixed: re-deciding it from the closest
// feature (a face, or a free edge seen from beside) at every iteration makes the nodes at
// an orifice's rim flip between attracted and free and the iteration cycle.
//
// The new positions minimize, all free nodes at once (one sparse Cholesky solve, the same
// matrix for x, y and z),
//   sum_i w_i |p_i - t_i|^2 + mu sum_edges |p_i - p_j|^2 + eps sum_i |p_i - p_i_old|^2,
// so attracted nodes go to their targets and unattracted ones take the harmonic (membrane)
// position between them: the patch spans holes flat instead of being pulled into them;
// mu = smoothing weight, eps = 1e-4 (damping). The anchors keep the even spacing of the
// drop: without them the uniform Laplacian slides the attracted nodes along the leaflets
// towards the graph's harmonic embedding, which drains nodes from V-shaped zones and from
// the centre of the patch, where orifices are. A node whose new move points back against
// its last one (cosine below -1/2) is in a two-cycle (its closest point alternating
// between two leaflet surfaces less than 60 deg apart, which the test on g does not see):
// its moves are halved from then on, each time again. Unlike the halving of the step above
// this under-relaxation leaves the fixed point, the wrapped shape, where it was. Without
// it one node of each closed valve cycled for good (the prolapse's node 954 between 2.34
// and 2.44 mm from the leaflets, the largest move stuck at 0.122 mm at 60, 120 and 240
// iterations) and the wrap never converged; ROA at convergence (then measured along the
// seeds' direction; orifice_regions.hpp now searches it), built-in valves: normal 0
// (was 0), prolapse 0.375 cm^2 (0.377), dilated 0.633 (0.632). Only a reversal of moves
// longer than tolerance x h (the new one and the last) counts: a node at rest jitters
// (1e-14 mm on a flat disc) and reverses about every third iteration, and halving on that
// compounded. On the closed prolapse at 0.75 mm 29566 of the 29676 halvings had a
// sub-tolerance move; the nodes round P2's free edge were left at 1/4 to 1/8 of their
// step, so when the membrane across the orifice later pulled them through P2 (129 nodes
// crossed the mid-surface, each once; every node above tolerance from iteration 44 on was
// one of them) they crept back out at 4.7-8e-3 mm an iteration (tolerance 3.96e-3) and
// the wrap hit its cap of 60 (it converged at 63, ROA 0.4525 cm^2, 0.4521 after 1000).
// Built-in valves, iterations and ROA before -> after, 1.0 mm: normal 23, 0 -> 23, 0;
// prolapse 48, 0.4871 -> 23, 0.4875; dilated 27, 0.7098 -> 25, 0.7131; 0.75 mm: normal
// 20, 0 -> 20, 0; prolapse 60 (not converged), 0.4525 -> 31, 0.4521; dilated 37, 0.6681
// -> 26, 0.6677. The dilated 1.0 mm ROA is 0.709-0.714 wherever the wrap stops (old rule
// run on to 1e-5 x h: 0.7136 at 119; new rule at 200 iterations: 0.7093), its direction
// D moving between two nearby optima. A node moves at most max(0.9 (d - d_w), h/4): never
// through the leaflet from outside the thickened layer (a move shorter than d - d_w keeps it
// outside; from inside, h/4 can carry a node through the mid-surface, as on the prolapse
// above). Iterations stop when the largest move along the patch's vertex normal falls below
// tolerance x h (sliding within the patch, as the smoothing evens out the cells, leaves the
// wrapped shape unchanged), counted over the nodes at d >= d_w (nodes squeezed into a gap
// thinner than h never settle, and never matter), or after max_iterations.
#pragma once

#include <array>
#include <vector>

#include "fem/core/types.hpp"
#include "fem/metrics/triangle_bvh.hpp"

namespace valveplan::fem {

/// Best-fit frame of a closed annulus loop.
struct AnnulusFrame {
  Vec3 centroid = Vec3::Zero();  ///< length-weighted centroid of the polyline [mm]
  Vec3 normal = Vec3::UnitZ();   ///< unit Newell normal (right-handed with the loop order)
  double perimeter = 0.0;        ///< polyline length [mm]
  double mean_radius = 0.0;      ///< mean in-plane distance of the loop from the centroid [mm]
};

/// Frame of the closed polyline through `loop` (>= 3 distinct points; ConfigError
/// "roa.annulus" otherwise, or when the loop encloses no area).
AnnulusFrame annulus_frame(const std::vector<Vec3>& loop);

/// A triangulated patch spanning the annulus.
struct OrificePatch {
  std::vector<Vec3> nodes;                    ///< current positions [mm]
  std::vector<std::array<int, 3>> triangles;  ///< node indices, normals along +frame normal
  std::vector<char> fixed;                    ///< 1 for boundary nodes (on the annulus)
};

/// The initial ring patch (see the file comment) over the closed polyline `loop` with
/// patch edge length ~ `resolution` [mm] (> 0).
OrificePatch initial_orifice_patch(const std::vector<Vec3>& loop, const AnnulusFrame& frame,
                                   double resolution);

/// Drops the free nodes of `patch` from the lid at height `lid_height` [mm] along the unit
/// atrial direction u (heights measured from frame.centroid) onto `solid` (BVH of the
/// thickened leaflets), rays of length `drop_length` [mm], and fills the heights of the
/// nodes whose ray misses harmonically (see the file comment). Returns per patch node 1 for
/// those nodes ("over a hole"), 0 otherwise.
std::vector<char> drop_onto_leaflets(OrificePatch* patch, const AnnulusFrame& frame,
                                     const TriangleBvh& solid, const Vec3& u, double lid_height,
                                     double drop_length);

/// Parameters of shrink_wrap (see the file comment). Lengths in mm.
struct ShrinkWrapSettings {
  double thickness = 0.396;       ///< leaflet thickness h [mm]
  double wrap_distance = 0.198;   ///< d_w: distance from the mid-surface the patch settles at
  double step_fraction = 0.5;     ///< beta in (0, 1]
  double smoothing_weight = 0.2;  ///< mu > 0
  int max_iterations = 60;
  double tolerance = 1e-2;  ///< stop when the largest normal move < tolerance x h
};

struct ShrinkWrapReport {
  int iterations = 0;
  double last_largest_move = 0.0;  ///< last iteration's largest move along the patch normal [mm]
  bool converged = false;
  int attracted_nodes = 0;  ///< free nodes with w = 1 at the last iteration
  /// Free nodes whose moves ended under-relaxed (a two-cycle seen; see the file comment).
  int under_relaxed_nodes = 0;
};

/// Shrinks `patch` onto the leaflet mid-surface (`leaflets`: its BVH), the nodes flagged in
/// `over_hole` (one flag per patch node, from drop_onto_leaflets) left free.
ShrinkWrapReport shrink_wrap(OrificePatch* patch, const TriangleBvh& leaflets,
                             const std::vector<char>& over_hole,
                             const ShrinkWrapSettings& settings);

}  // namespace valveplan::fem
