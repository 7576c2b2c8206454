// Kirchhoff-Love bending of thin shells without rotation DOFs: a discrete-shell hinge
// across every interior edge shared by two shell elements (quad4 and/or tri3), with the
// small-strain flexural rigidity of the membrane law (DESIGN.md §3 "Leaflets").
//
// Energy. For each hinge with shared edge e, bending angle theta and twist angle tau
// (hinge_bending_kernel.hpp) and their reference values theta0, tau0 (curved references
// allowed; the reference shape is stress-free),
//     E_hinge = k [(theta - theta0)^2 + (tau - tau0)^2],
//     k = D |e0|^2 / (2 (A_A/m_A + A_B/m_B)),   D = E h^3 / (12 (1 - nu^2))  [N mm],
// with |e0|, A_A, A_B the reference edge length and element areas and m the strip factor
// of each element type. Equal types give k = D m |e0|^2 / (2 (A_A + A_B)). The twist part
// is used on hinges with a quad only (it vanishes identically between two triangles).
//
// Derivation. A plate bent to curvature kappa across the edge stores D/2 kappa^2 per unit
// area. The hinge lumps the curvature of a strip of length |e| and width
// w = (A_A/m_A + A_B/m_B)/|e| over which the normal turns by theta, so kappa = theta/w and
//     E_hinge = D/2 (theta/w)^2 |e| w = D |e|^2 theta^2 / (2 (A_A/m_A + A_B/m_B)).
// The strips of one family of (roughly parallel) edges must tile the surface once, so m is
// the number of edges of that family per element:
//  - quads, m = 2 (two opposite edges per family). On a grid of a x b cells bent about the
//    b edges: theta = kappa a, w = (ab + ab)/(2b) = a, exact. With the twist part the quad
//    grid stores D/2 |K|^2 (K the curvature change, 2 x 2) for every orientation of K;
//  - triangles, m = 1 (one edge per family): the edge strip is the whole rhombus A_A + A_B.
//    This matches the lattice result of Seung & Nelson (1988, Phys. Rev. A 38, 1005) for
//    equilateral meshes. The m = 3 of Grinspun et al. (2003) discretizes the Willmore
//    energy with the curvature shared by all three edges; for the hinge energy it is 3x
//    too stiff on every mesh we measured (bending_term_test.cpp).
// Poisson coupling: the hinges store D/2 |K|^2, i.e. the plate energy
// D/2 [(1 - nu) |K|^2 + nu tr(K)^2] minus nu D det K. The latter is a null Lagrangian
// (its integral depends on boundary values only), so nu changes the equilibrium only
// through free-edge conditions; nu still enters through D.
// Triangle and mixed meshes: the result depends on the mesh (criss-cross patterns bent at
// 45 degrees and strongly jittered meshes are stiffer, checkerboard tri/quad meshes bent
// off-axis softer, see the test); uniform quad grids do not.
//
// The term is conservative, symmetric, and invariant under rigid motions.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"
#include "fem/terms/hinge_bending_kernel.hpp"

namespace valveplan::fem {

/// Material and model parameters of BendingTerm.
struct BendingParameters {
  double thickness = 0.396;            ///< shell thickness h [mm] (DESIGN.md §2)
  double youngs_modulus = 0.6;         ///< small-strain E [MPa]; Lee-Sacks incompressible: 3 c0
  double poisson_ratio = 0.5;          ///< small-strain nu [-], in [0, 0.5]
  double triangle_strip_factor = 1.0;  ///< m for tri3 elements [-] (see file comment)
  double quad_strip_factor = 2.0;      ///< m for quad4 elements [-]

  /// D = E h^3 / (12 (1 - nu^2)) [N mm].
  double flexural_rigidity() const;
  /// Throws ConfigError unless h > 0, E > 0, 0 <= nu <= 0.5 and both strip factors > 0.
  void validate() const;
};

/// Hinge bending over the interior edges of a set of shell elements.
class BendingTerm final : public EnergyTerm {
 public:
  /// Hinges across every edge shared by exactly two of the listed elements (indices into
  /// mesh.shells); reference angles and weights come from mesh.nodes. Edges of one
  /// element only are free edges (no hinge). Throws ConfigError on bad parameters, an
  /// index out of range, an element with repeated nodes or zero reference area, or an
  /// edge shared by more than two listed elements. The mesh is not referenced later.
  BendingTerm(const Mesh& mesh, const std::vector<int>& shell_indices,
              const BendingParameters& parameters);
  /// Same, with the default strip factors: thickness h [mm], Young's modulus E [MPa],
  /// Poisson ratio nu [-].
  BendingTerm(const Mesh& mesh, const std::vector<int>& shell_indices, double thickness,
              double youngs_modulus, double poisson_ratio);

  std::string_view name() const override { return "bending"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;
  bool has_fixed_hessian_pattern() const override { return true; }
  void hessian_blocks(HessianBlocks* blocks) const override;
  double evaluate_scatter(const VectorXd& x, VectorXd* grad,
                          const HessianScatter& hess) const override;

  /// Number of hinges (interior edges).
  int hinge_count() const;
  /// theta - theta0 per hinge at x [rad], unwrapped about the last accepted state (order:
  /// triangle pairs, mixed, quad pairs).
  std::vector<double> hinge_angle_changes(const VectorXd& x) const;
  /// Records each hinge's unwrapped angle change at the accepted state x, so that a hinge
  /// folded past pi keeps its sign on the way (see hinge_bending_kernel.hpp). Folds within
  /// one increment beyond pi from the accepted state are still wrapped.
  void update_state(const VectorXd& x) override;
  /// reals = each hinge's unwrapped angle change at the last accepted state [rad] (the
  /// order of hinge_angle_changes); no integers.
  TermHistory history() const override;
  /// Takes those changes; throws ConfigError ("start.history") unless there is one per hinge.
  void restore_history(const TermHistory& history) override;
  /// k per hinge [N mm], same order.
  std::vector<double> hinge_stiffnesses() const;
  /// D [N mm].
  double flexural_rigidity() const { return flexural_rigidity_; }

  /// One hinge stencil of N nodes (public for the implementation helpers; callers need not
  /// use it).
  template <int N>
  struct Hinge {
    std::array<int, N> nodes{};  ///< global node indices; nodes[0] -> nodes[1] is the edge
    HingeStencil<N> stencil;
    HingeRest rest;  ///< k = D |e0|^2 / (2 (A_A/m_A + A_B/m_B)) [N mm], theta0, tau0
  };

 private:
  double flexural_rigidity_ = 0.0;
  int largest_node_ = -1;  ///< largest node index used (x must hold its DOFs)
  std::vector<Hinge<4>> triangle_pairs_;
  std::vector<Hinge<5>> mixed_pairs_;
  std::vector<Hinge<6>> quad_pairs_;
};

}  // namespace valveplan::fem
