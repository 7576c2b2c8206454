// Follower pressure on a shell surface (DESIGN.md §3 "Pressure"): a load of magnitude p
// that stays normal to the deforming surface. Load-curve scaling and the sign (systole
// closes, diastole opens) are applied outside the term; the term takes p at scale 1.
//
// Nodal forces. f_a = p ∫ N_a (x_xi x x_eta) dxi deta, pushing along the element normal
// (x1 - x0) x (x2 - x0) direction:
//  - tri3: exact in closed form, f_a = p/6 (x1 - x0) x (x2 - x0) for each of the 3 nodes;
//  - quad4 (bilinear on [-1, 1]^2): 2 x 2 Gauss, exact (the integrand is biquadratic).
// Jacobian. With d(x_xi x x_eta) = -[x_eta]x dx_xi + [x_xi]x dx_eta,
//     df_a/dx_b = p ∫ N_a (N_b,eta [x_xi]x - N_b,xi [x_eta]x),
// triangles: df_a/dx_0 = p/6 [x2 - x1]x, df_a/dx_1 = -p/6 [x2 - x0]x, df_a/dx_2 = p/6 [x1 - x0]x.
//
// Not conservative. On a surface with a free boundary (the leaflet free edge) f is not the
// gradient of any potential, so is_conservative() is false: evaluate() adds the residual
// contribution -f into *grad and the exact, non-symmetric Jacobian -df/dx into *hess, and
// returns the surrogate -p V(x) with
//     V = 1/3 ∫ x . n da = sum over elements of 1/3 ∫ x . (x_xi x x_eta) dxi deta
// (tri: x0 . (x1 x x2)/6; quad: 2 x 2 Gauss, exact). Integrating by parts,
//     dV = ∫ dx . n da + 1/3 ∮ (boundary terms in dx),
// so dV/dx_a = f_a / p exactly for every node a off the free boundary of the surface: the
// surrogate's gradient equals -f wherever the surface is closed or its boundary is fixed
// (fixed DOFs are eliminated), and then the reduced Jacobian is symmetric. For a closed,
// outward-oriented surface V is the enclosed volume [mm^3].
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"

namespace valveplan::fem {

/// Kernel for one tri3: returns V_e [mm^3]; overwrites *force (f, 9) [N] and *jacobian
/// (df/dx, 9 x 9, row = force DOF, column = position DOF) [N/mm] when non-null.
double triangle_pressure(const Eigen::Matrix<double, 3, 3>& positions, double pressure,
                         Eigen::Matrix<double, 9, 1>* force, Eigen::Matrix<double, 9, 9>* jacobian);

/// Kernel for one quad4 (2 x 2 Gauss): as triangle_pressure, 12 DOFs.
double quad_pressure(const Eigen::Matrix<double, 3, 4>& positions, double pressure,
                     Eigen::Matrix<double, 12, 1>* force, Eigen::Matrix<double, 12, 12>* jacobian);

/// Follower pressure p [MPa] on a set of shell elements.
class PressureTerm final : public EnergyTerm {
 public:
  /// The listed elements (indices into mesh.shells). Throws ConfigError for an index out of
  /// range or a non-finite p. The mesh is not referenced later.
  PressureTerm(const Mesh& mesh, const std::vector<int>& shell_indices, double pressure);

  std::string_view name() const override { return "pressure"; }
  bool is_conservative() const override { return false; }
  /// Returns -p V(x); adds -f into *grad and -df/dx into *hess (see the file comment).
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;
  bool has_fixed_hessian_pattern() const override { return true; }
  void hessian_blocks(HessianBlocks* blocks) const override;
  double evaluate_scatter(const VectorXd& x, VectorXd* grad,
                          const HessianScatter& hess) const override;

  /// Nodal forces f at x [N], same size as x (zero on DOFs off the surface).
  VectorXd nodal_forces(const VectorXd& x) const;
  /// V(x) [mm^3] (the enclosed volume for a closed, outward-oriented surface).
  double volume(const VectorXd& x) const;
  double pressure() const { return pressure_; }

 private:
  double pressure_ = 0.0;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::array<int, 4>> quads_;
  int largest_node_ = -1;
};

}  // namespace valveplan::fem
