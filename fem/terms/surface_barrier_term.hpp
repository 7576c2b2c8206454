// The surface barrier term: keeps the triangulated mid-surfaces of the leaflets from passing
// through each other or themselves (the law and why it is there: fem/terms/
// surface_barrier.hpp). The surface is the shells' triangulation (quads split along their
// 0-2 diagonal, as the crossing check fem/metrics/surface_intersections.hpp), and
//   E(x) = sum_{point-triangle pairs} psi(d_PT) + sum_{edge-edge pairs} psi(d_EE),
// over every mesh node of the shells against every triangle and every edge (diagonals
// included) against every edge, d from fem/terms/primitive_distance.hpp, except pairs
// whose shells share a node (some shell holding the node or edge shares a node with the
// triangle's or edge's shell): the contact's exclusion rule 1, and exactly the pairs of
// shells the crossing check (fem/metrics/surface_intersections.hpp) leaves out. So a
// sliver quad's corner never pushes on its own diagonal, and the barrier keeps apart what
// the check would report. Two sheets that touch first touch in one of these two
// ways, so a step along which every pair keeps d > 0 cannot make two shells that share no
// node cross (shells that do share one are the membrane and bending terms' business).
//
// max_step is the continuous collision test: along x0 -> x1 every point moves linearly, and
// the step is cut so that no pair's distance falls below eta min(d_0, d^) (eta = 1/2, d_0 the
// pair's distance at x0), found by conservative advancement (Li, Kaufman, Jiang 2021,
// "Codimensional IPC", additive CCD): with the pair's displacements made relative to their
// mean, l = (largest of one primitive) + (largest of the other) bounds |d'(t)|, so the
// distance stays above the target for a further advance of (d(t) - target) / l; this is
// repeated from the new distance until the pair is within 10 % of the target (the step is
// cut there) or t = 1. Candidates for both evaluate and max_step come from boxes
// (fem/terms/box_overlaps.hpp): each primitive's box grown by d^ / 2 for evaluate, and its
// box swept over the step grown by eta d^ / 2 for max_step (boxes apart => the primitives
// farther apart than the target all along). A pair whose advancement has not settled after
// 128 rounds cuts the step where it got to (conservative).
//
// Pairs near each other in the reference (neighbours across a small element of one sheet)
// get d^ = min(d^, D / 2), D the pair's reference distance, so the barrier never acts on a
// sheet at rest, on any mesh: it acts when a pair has closed to half its reference
// distance, or to d^.
//
// No pair filters and no state: E is one C^1 function of x (Hessian jumps where a pair's
// closest features change; edge-edge distances are only C^0 where two edges are parallel,
// see primitive_distance.hpp), and the term is re-entrant. Duplicates are kept (a point near
// a triangle edge counts against both triangles, and the edges count too): the barrier is
// a little stiffer at edges and corners, not weaker anywhere.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"
#include "fem/terms/surface_barrier.hpp"

namespace valveplan::fem {

/// A primitive pair within the barrier distance at a state.
struct BarrierPair {
  bool edge_edge = false;          ///< else point (nodes[0]) against triangle (nodes[1..3])
  std::array<int, 4> nodes{};      ///< mesh nodes of the stencil
  double distance = 0.0;           ///< d [mm]
  double barrier_distance = 0.0;   ///< the pair's d^ [mm] (see the file comment)
};

class SurfaceBarrierTerm final : public EnergyTerm {
 public:
  /// Fraction eta of max_step's distance rule.
  static constexpr double step_distance_fraction = 0.5;
  /// A pair's d^ is at most this fraction of its reference distance (file comment).
  static constexpr double reference_distance_fraction = 0.5;

  /// `shells`: indices into mesh.shells (all of one triangulated surface, self contact
  /// included). Throws ConfigError on bad parameters, VP_CHECK on unknown shells.
  SurfaceBarrierTerm(const Mesh& mesh, const std::vector<int>& shells,
                     const SurfaceBarrierParameters& parameters);

  std::string_view name() const override { return "surface_barrier"; }
  /// E(x) [N mm]; +inf when two primitives of a pair touch. x.size() >= 3 x mesh nodes.
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;
  /// Largest alpha in (0, 1] keeping every pair's distance >= eta min(d_0, d^) along
  /// x0 -> x0 + alpha (x1 - x0) (see the file comment); 0 if a pair touches at x0.
  double max_step(const VectorXd& x0, const VectorXd& x1) const override;

  /// Pairs closer than their d^ at x: point-triangle pairs, then edge-edge pairs.
  std::vector<BarrierPair> active_pairs(const VectorXd& x) const;
  const SurfaceBarrierParameters& parameters() const { return parameters_; }
  int triangle_count() const { return static_cast<int>(triangles_.size()); }
  int edge_count() const { return static_cast<int>(edges_.size()); }
  int vertex_count() const { return static_cast<int>(vertices_.size()); }

 private:
  struct Candidates {
    std::vector<std::array<int, 2>> point_triangle;  ///< (vertex index, triangle index)
    std::vector<std::array<int, 2>> edge_edge;       ///< (edge index, edge index)
  };
  /// Pairs (not excluded) whose boxes, around the positions of each node in `frames`
  /// (one or two states), grown by `margin`, overlap.
  Candidates candidates(const std::vector<const VectorXd*>& frames, double margin) const;
  /// The parameters of one pair: d^ = min(d^, reference_distance_fraction x D).
  SurfaceBarrierParameters pair_parameters(const std::array<int, 4>& nodes, bool edge_edge) const;
  std::array<int, 4> point_triangle_nodes(const std::array<int, 2>& pair) const;
  std::array<int, 4> edge_edge_nodes(const std::array<int, 2>& pair) const;
  void check_size(const VectorXd& x) const;

  SurfaceBarrierParameters parameters_;
  int mesh_node_count_ = 0;
  VectorXd reference_;                         ///< reference positions [mm]
  /// Whether two local shells (indices into the constructor's list) share a node.
  bool adjacent(int first_shell, int second_shell) const;
  bool excluded_point_triangle(const std::array<int, 2>& pair) const;
  bool excluded_edge_edge(const std::array<int, 2>& pair) const;

  std::vector<int> vertices_;                  ///< mesh nodes of the shells, ascending
  std::vector<std::vector<int>> vertex_shells_;  ///< per vertex, the local shells holding it
  std::vector<std::array<int, 3>> triangles_;  ///< mesh nodes
  std::vector<int> triangle_shell_;            ///< per triangle, its local shell
  std::vector<std::array<int, 2>> edges_;      ///< mesh nodes, first < second, sorted
  std::vector<std::array<int, 2>> edge_shells_;  ///< per edge, its 1 or 2 local shells (-1)
  std::vector<std::vector<int>> neighbours_;   ///< per local shell, those sharing a node
};

}  // namespace valveplan::fem
