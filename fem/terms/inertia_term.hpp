// Pseudo-inertia (mass damping) that regularizes quasi-static load paths (DESIGN.md §3
// "Stepping"):
//     E(x) = 1/(2 dt^2) sum_i m_i (x_i - x~_i)^2,   dE/dx_i = m_i (x_i - x~_i)/dt^2,
//     d2E/dx_i2 = m_i/dt^2 (diagonal),
// over DOFs i with lumped masses m_i [tonne] (mm-N-s units: N = tonne mm/s^2) and anchor x~
// [mm]. Implicit Euler takes x~ = x_n + dt v_n; full damping (no carried velocity) takes
// x~ = x_n, the last converged state. The stepper calls set_anchor() between increments;
// "residual with inertia removed" is the gradient of the other terms.
#pragma once

#include <string_view>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"

namespace valveplan::fem {

/// Lumped nodal masses m_a = rho h ∫ N_a dA [tonne] of the listed shells at the reference
/// positions (tri3: A/3 per node; quad4: 2 x 2 Gauss of N_a |x_xi x x_eta|), one entry per
/// mesh node (0 off the shells). `thickness` h [mm] > 0, `density` rho [tonne/mm^3] > 0
/// (1.0e-9 t/mm^3 = 1000 kg/m^3). Throws ConfigError on bad values or indices.
VectorXd lumped_nodal_masses(const Mesh& mesh, const std::vector<int>& shell_indices,
                             double thickness, double density);

/// Per-DOF masses from per-node masses (each repeated for x, y, z).
VectorXd dof_masses_from_nodal(const VectorXd& nodal_masses);

/// The implicit-Euler anchor x~ = x_n + dt v_n [mm] (v_n [mm/s], dt [s]).
VectorXd implicit_euler_anchor(const VectorXd& previous_positions,
                               const VectorXd& previous_velocities, double time_step);

/// E = 1/(2 dt^2) sum_i m_i (x_i - x~_i)^2 over the first dof_masses.size() DOFs of x.
class InertiaTerm final : public EnergyTerm {
 public:
  /// `dof_masses` [tonne] >= 0 (one per DOF; may be shorter than x: the remaining DOFs,
  /// e.g. rigid bodies, carry none), `time_step` dt [s] > 0, `anchor` x~ [mm] of the same
  /// size as dof_masses. Throws ConfigError on bad values.
  InertiaTerm(VectorXd dof_masses, double time_step, VectorXd anchor);

  std::string_view name() const override { return "inertia"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;
  bool has_fixed_hessian_pattern() const override { return true; }
  void hessian_blocks(HessianBlocks* blocks) const override;
  double evaluate_scatter(const VectorXd& x, VectorXd* grad,
                          const HessianScatter& hess) const override;

  /// Sets x~ (size of dof_masses, or longer: extra entries are ignored). Not during evaluate().
  void set_anchor(const VectorXd& anchor);
  /// Sets dt [s] > 0 (adaptive stepping). Not during evaluate().
  void set_time_step(double time_step);

  const VectorXd& anchor() const { return anchor_; }
  const VectorXd& dof_masses() const { return dof_masses_; }
  double time_step() const { return time_step_; }

 private:
  VectorXd dof_masses_;
  double time_step_ = 1.0;
  VectorXd anchor_;
};

}  // namespace valveplan::fem
