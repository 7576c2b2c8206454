// The membrane energy of the leaflets: hyperelastic plane-stress response of quad4 and tri3
// shell elements (DESIGN.md §3), the element-integrator layer between MembraneLaw (one
// material point) and the solver (sum of terms).
//
// Reference geometry. At each Gauss point the reference element's tangent plane carries an
// orthonormal frame (e1, e2): with X_ξ = Σ_a X_a ∂N_a/∂ξ and X_η likewise,
//   e1 = X_ξ / |X_ξ|,  n = X_ξ × X_η / |X_ξ × X_η|,  e2 = n × e1,
// so non-planar quads get a frame per point. With J = [[e1·X_ξ, e1·X_η], [e2·X_ξ, e2·X_η]]
// the shape gradients are [∂N_a/∂X1, ∂N_a/∂X2] = [∂N_a/∂ξ, ∂N_a/∂η] J^(-1) and the
// point weight is w = w_gauss det J [mm^2]. Quad4: 2x2 Gauss (w_gauss = 1 each on
// [−1, 1]^2); tri3: one centroid point (w_gauss = 1/2 on the unit triangle).
//
// Kinematics and energy. With current positions x_a [mm] and DN the NodeCount x 2 matrix
// of shape gradients, the tangent vectors are g_i = Σ_a x_a ∂N_a/∂X_i (F = [g1 g2] = x DN),
// c = (C11, C22, C12) = (g1·g1, g2·g2, g1·g2), and
//   E = Σ_elements Σ_points h w ψ̂(c),   h the thickness [mm], ψ̂ [MPa]  ->  E [N mm].
// Derivatives (exact; B is the 3 x 3n matrix ∂c/∂x, linear in x; ∂²c/∂x² is constant):
//   ∂C11/∂x_a = 2 N_a,1 g1,  ∂C22/∂x_a = 2 N_a,2 g2,  ∂C12/∂x_a = N_a,1 g2 + N_a,2 g1,
//   ∂E/∂x = h w Bᵀ ∂ψ̂/∂c,
//   ∂²E/∂x_a∂x_b = h w [ (Bᵀ ∂²ψ̂/∂c² B)_ab + (DN_a · S2 DN_b) I3 ],
// where S2 = [[2 ψ̂_1, ψ̂_3], [ψ̂_3, 2 ψ̂_2]] is the in-plane second Piola–Kirchhoff stress
// (the geometric stiffness). The energy is +inf when any point is inadmissible (collapsed
// element, det C2 <= 0, or a failed thickness solve).
#pragma once

#include <array>
#include <string_view>
#include <variant>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"
#include "fem/material/membrane_law.hpp"

namespace valveplan::fem {

/// Reference data of one Gauss point of a NodeCount-node membrane element.
template <int NodeCount>
struct MembraneGaussPoint {
  /// Row a = [∂N_a/∂X1, ∂N_a/∂X2] in the point's local reference frame [1/mm].
  Eigen::Matrix<double, NodeCount, 2> shape_gradients = Eigen::Matrix<double, NodeCount, 2>::Zero();
  double weight = 0.0;  ///< Gauss weight x reference area Jacobian [mm^2]
};

/// Reference data of one element: 1 point for tri3 (NodeCount = 3), 2x2 for quad4 (4).
template <int NodeCount>
struct MembraneElementGeometry {
  static_assert(NodeCount == 3 || NodeCount == 4, "tri3 or quad4");
  static constexpr int node_count = NodeCount;
  static constexpr int point_count = NodeCount == 4 ? 4 : 1;
  std::array<MembraneGaussPoint<NodeCount>, point_count> points{};
};

using TriangleGeometry = MembraneElementGeometry<3>;
using QuadGeometry = MembraneElementGeometry<4>;

/// Node positions of one element, one column per node [mm].
template <int NodeCount>
using ElementPositions = Eigen::Matrix<double, 3, NodeCount>;
template <int NodeCount>
using ElementGradient = Eigen::Matrix<double, 3 * NodeCount, 1>;
template <int NodeCount>
using ElementHessian = Eigen::Matrix<double, 3 * NodeCount, 3 * NodeCount>;

/// Gauss-point frames, shape gradients and weights of an element from its reference node
/// positions (see the file comment). A collapsed element gets a zero weight at the point
/// where its tangents are parallel; callers reject it.
template <int NodeCount>
MembraneElementGeometry<NodeCount> membrane_reference_geometry(
    const ElementPositions<NodeCount>& reference);

/// c = (C11, C22, C12) = (g1·g1, g2·g2, g1·g2) with [g1 g2] = positions · shape_gradients.
template <int NodeCount>
Vec3 membrane_in_plane_strain(const ElementPositions<NodeCount>& positions,
                              const MembraneGaussPoint<NodeCount>& point);

/// Membrane energy Σ_points h w ψ̂(c) [N mm] of one element at `positions`, thickness h
/// [mm]. When non-null, *gradient and *hessian are overwritten with its exact derivatives
/// (DOF order: x, y, z of node 0, then node 1, ...). Returns +inf (derivatives then
/// unspecified) if a point is inadmissible.
template <int NodeCount>
double membrane_element_energy(const ElementPositions<NodeCount>& positions,
                               const MembraneElementGeometry<NodeCount>& geometry,
                               const MembraneLaw& law, double thickness,
                               ElementGradient<NodeCount>* gradient,
                               ElementHessian<NodeCount>* hessian);

/// One covered shell element: mesh index, nodes and reference geometry.
struct MembraneElement {
  int shell_index = -1;                      ///< index into Mesh::shells
  std::array<int, 4> nodes{-1, -1, -1, -1};  ///< nodes[3] = -1 for tri3
  std::variant<TriangleGeometry, QuadGeometry> geometry;
};

/// The membrane energy term over a list of shell elements with one thickness and law.
/// Immutable after construction; evaluate() is thread-safe and parallel (OpenMP) inside.
class MembraneTerm final : public EnergyTerm {
 public:
  /// Precomputes the reference geometry of mesh.shells[i] for i in shell_indices.
  /// Throws ConfigError if thickness <= 0 [mm], InputError ("mesh") naming the shell
  /// index of a degenerate (zero-area) element; VP_CHECK on out-of-range indices.
  MembraneTerm(const Mesh& mesh, const std::vector<int>& shell_indices, double thickness,
               MembraneLaw law);

  std::string_view name() const override { return "membrane"; }
  /// E(x) [N mm]; x = [x0 y0 z0 x1 ...] may be longer than 3 x node count (extra DOFs).
  /// Adds ∂E/∂x into *grad (sized like x) and ∂²E/∂x² triplets into *hess. Returns +inf
  /// without touching *grad / *hess when any Gauss point is inadmissible.
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;
  bool has_fixed_hessian_pattern() const override { return true; }
  void hessian_blocks(HessianBlocks* blocks) const override;
  /// As evaluate(), the Hessian values sent to `hess` (single-threaded: without triplets).
  double evaluate_scatter(const VectorXd& x, VectorXd* grad,
                          const HessianScatter& hess) const override;

  /// Covered elements, in the order of the constructor's shell_indices.
  const std::vector<MembraneElement>& elements() const { return elements_; }
  const MembraneLaw& law() const { return law_; }
  double thickness() const { return thickness_; }  ///< h [mm]
  /// 3 x (largest covered node index + 1): the shortest DOF vector evaluate() accepts.
  int minimum_dof_count() const { return minimum_dof_count_; }

 private:
  std::vector<MembraneElement> elements_;
  double thickness_;
  MembraneLaw law_;
  int minimum_dof_count_ = 0;  ///< 3 x (largest node index + 1)
};

/// Gathers the positions of an element's NodeCount nodes from a DOF vector [mm].
template <int NodeCount>
ElementPositions<NodeCount> gather_positions(const VectorXd& x, const std::array<int, 4>& nodes) {
  ElementPositions<NodeCount> positions;
  for (int a = 0; a < NodeCount; ++a) positions.col(a) = x.segment<3>(3 * nodes[a]);
  return positions;
}

}  // namespace valveplan::fem
