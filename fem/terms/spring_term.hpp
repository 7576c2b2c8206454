// Two-node springs: chordae tendineae (tension-only with slack, DESIGN.md §2), compliant
// annulus springs and trusses (linear). Each spring has its own law, stiffness, rest
// length and slack, so chord groups (marginal / strut / basal, per scallop) can be
// calibrated separately.
//
// Laws, with l = |x_b - x_a| the current length [mm]:
//   linear:        F = k (l - l0),                 E = k/2 (l - l0)^2;
//   tension-only:  F = k max(0, l - l0 - delta),   E = k/2 max(0, l - l0 - delta)^2.
// F is the tension [N] (negative = compression, linear law only). With d^ = (x_b - x_a)/l
// the gradient is dE/dx_b = -dE/dx_a = F d^ and the exact Hessian is
//   d2E/dx_b2 = K = F' d^ d^T + (F/l) (I - d^ d^T),   blocks [[K, -K], [-K, K]],
// with F' = dF/dl = k (0 in the slack range of the tension-only law). The geometric part
// (F/l) (I - d^ d^T) is included, so a compressed linear spring has an indefinite Hessian.
// At the tension-only kink l = l0 + delta the one-sided derivative F' = 0 is used.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "fem/core/energy_term.hpp"
#include "fem/core/mesh.hpp"

namespace valveplan::fem {

enum class SpringLaw {
  linear,        ///< F = k (l - l0), pushes back in compression
  tension_only,  ///< F = k max(0, l - l0 - delta): chordae with slack delta
};

/// Law and constants of a spring as a user gives them.
struct SpringParameters {
  SpringLaw law = SpringLaw::tension_only;
  double stiffness = 0.06;            ///< k [N/mm] (chordae f_s = 60 mN/mm, DESIGN.md §2)
  double slack = 0.0;                 ///< delta [mm] >= 0; tension-only law only
  std::optional<double> rest_length;  ///< l0 [mm] >= 0; unset = the reference length
  /// Throws ConfigError unless k >= 0, delta >= 0 (and 0 for the linear law), l0 >= 0.
  void validate() const;
};

/// One spring with everything resolved (nodes, rest length).
struct Spring {
  std::array<int, 2> nodes{0, 0};  ///< node indices a, b
  SpringLaw law = SpringLaw::linear;
  double stiffness = 0.0;    ///< k [N/mm]
  double rest_length = 0.0;  ///< l0 [mm]
  double slack = 0.0;        ///< delta [mm]
};

/// Tension F [N] and dF/dl [N/mm] of a spring at length l [mm].
struct SpringForce {
  double tension = 0.0;
  double stiffness = 0.0;
};

/// The law alone: F(l), F'(l) and E(l) (returned) [N mm].
double spring_law(const Spring& spring, double length, SpringForce* force);

/// Kernel: E of one spring at positions x_a, x_b [mm]; overwrites *gradient (6) and
/// *hessian (6 x 6, order a then b) when non-null. At l = 0 the direction is undefined:
/// the gradient is 0 and the Hessian keeps only F' I (exact for the linear law with l0 = 0).
double spring_energy(const Vec3& position_a, const Vec3& position_b, const Spring& spring,
                     Eigen::Matrix<double, 6, 1>* gradient, Eigen::Matrix<double, 6, 6>* hessian);

/// Sum of two-node spring energies.
class SpringTerm final : public EnergyTerm {
 public:
  /// The listed springs of the mesh (indices into mesh.springs), all with `parameters`;
  /// unset rest lengths are the reference lengths |X_b - X_a|. Throws ConfigError on bad
  /// parameters or an index out of range.
  SpringTerm(const Mesh& mesh, const std::vector<int>& spring_indices,
             const SpringParameters& parameters);
  /// Same with one parameter set per listed spring (sizes must match).
  SpringTerm(const Mesh& mesh, const std::vector<int>& spring_indices,
             const std::vector<SpringParameters>& parameters);
  /// Springs given directly (e.g. annulus springs to anchor nodes built by repairs/).
  explicit SpringTerm(std::vector<Spring> springs);

  std::string_view name() const override { return "springs"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;
  bool has_fixed_hessian_pattern() const override { return true; }
  void hessian_blocks(HessianBlocks* blocks) const override;
  double evaluate_scatter(const VectorXd& x, VectorXd* grad,
                          const HessianScatter& hess) const override;

  /// Tension F [N] of every spring at x (same order as springs()).
  std::vector<double> tensions(const VectorXd& x) const;
  /// Current lengths l [mm].
  std::vector<double> lengths(const VectorXd& x) const;
  const std::vector<Spring>& springs() const { return springs_; }
  /// Sets k [N/mm] of spring `index` (chordal calibration); not during evaluate().
  void set_stiffness(int index, double stiffness);

 private:
  std::vector<Spring> springs_;
  int largest_node_ = -1;
};

}  // namespace valveplan::fem
