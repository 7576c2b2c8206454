// Sensitivities of a converged equilibrium to the parameters of its scenario (DESIGN §7:
// chordal calibration, gradient-based repair search). At a static equilibrium the free
// DOFs' residual vanishes, r(y(p), p) = 0, so
//     K dy/dp = -dr/dp,   K = dr/dy the static tangent at the state,
// one linear solve per parameter with K factorized once. dr/dp is taken by central
// differences of the residual at the fixed state between the models of the scenario at
// p - h and p + h (each built anew, under the contact pair filter the state was solved
// under): exact to rounding for a parameter the energy is linear in (a chord group's
// stiffness), O(h^2) otherwise, and it costs two residual evaluations, not two solves.
// A parameter that moves constrained DOFs (a prescribed displacement) contributes their
// own derivative, by the same differences of where the models put them. For one scalar
// of the state and many parameters, the adjoint K^T lambda = dJ/dy gives every dJ/dp from
// one solve.
#pragma once

#include <functional>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/io/scenario.hpp"
#include "fem/solver/linear_solver.hpp"
#include "fem/solver/simulation.hpp"

namespace valveplan::fem {

/// The scenario at parameter value p (the mesh stays the same).
using ScenarioOfParameter = std::function<Scenario(double p)>;

/// The tangent of one converged state, factorized at most once, and the state's
/// derivatives. Holds the state, its tangent and the tangent's factorization, not a model:
/// each residual difference builds the scenario's model at p - h and at p + h anew (two
/// model builds per parameter, the contact term's set-up included). Not shared between
/// threads.
class EquilibriumSensitivity {
 public:
  /// The last state of `result` (a converged run of `scenario` on `mesh`) at its last
  /// step's end, under the terms' history it was solved under (result.history). Throws
  /// ConfigError ("result") for a run that did not converge, of another mesh, or whose
  /// state does not balance the scenario's forces (to 1e-6 of them), and
  /// std::runtime_error when the tangent cannot be factorized. `mesh` must outlive the
  /// object.
  ///
  /// `run_solver`: the linear solver the run factorized with (simulate's `linear_solver`),
  /// whose last factorization (of the symmetric part of a tangent near the state: the last
  /// Newton step's, or with held factors an earlier step's) preconditions the solves with
  /// this state's tangent instead of a factorization of its own. The
  /// tangent is factorized after all when a solve with the run's factor does not converge
  /// within run_solver_iterations. It must outlive the object and not be used elsewhere
  /// meanwhile; null: factorize here.
  EquilibriumSensitivity(const Scenario& scenario, const Mesh& mesh, const SimulationResult& result,
                         const LinearSolver* run_solver = nullptr);
  static constexpr int run_solver_iterations = 150;
  ~EquilibriumSensitivity();
  EquilibriumSensitivity(const EquilibriumSensitivity&) = delete;
  EquilibriumSensitivity& operator=(const EquilibriumSensitivity&) = delete;

  /// dx/dp at the state [mm per unit of p], a full DOF vector, for the parameter
  /// `scenario_at` sets, at its value `value`, with the residual's differences over
  /// `value` -/+ `step`. `scenario_at(value)` must be the scenario the state was solved
  /// for: the mean of the two residuals (the residual at `value` to O(step^2)) must be
  /// within 1e-6 of the forces plus a tenth of the residuals' difference. Throws
  /// ConfigError ("parameter") when it is not, or the state is inadmissible at value -/+
  /// step, and std::runtime_error when the solve with the tangent fails.
  VectorXd state_derivative(const ScenarioOfParameter& scenario_at, double value,
                            double step) const;

  /// The residual's derivative dr/dp on the free DOFs [N per unit of p] (see above; the
  /// same check of `value`).
  VectorXd residual_derivative(const ScenarioOfParameter& scenario_at, double value,
                               double step) const;

  /// The adjoint of a scalar J(x) (a chord's tension, a node's height): lambda with
  /// K^T lambda = dJ/dy (its gradient on the free DOFs), so that for every parameter
  ///     dJ/dp = (the explicit dJ/dp) - lambda . dr/dp
  /// from this one solve, where state_derivative would take one per parameter (many chord
  /// groups, one objective). Throws std::runtime_error when the solve fails.
  VectorXd adjoint(const VectorXd& free_gradient) const;

  /// The factorization of the tangent: for further solves with it (a parameter's
  /// derivative of another quantity by an adjoint solve). Factorizes it first when the
  /// run's solver was used so far. Throws std::runtime_error when it cannot be factorized.
  const LinearSolver& linear_solver() const;
  const LinearSolveReport& factorization() const;
  /// Whether the tangent was factorized here (false while the run's factorization served).
  bool factorized() const { return factorized_; }
  const SparseMatrix& tangent() const { return tangent_; }
  /// The state's free DOFs and full DOF vector; the full index of each free DOF.
  const VectorXd& free_state() const { return free_state_; }
  const std::vector<int>& free_dofs() const { return free_dofs_; }
  const VectorXd& state() const { return state_; }

 private:
  struct Evaluation;
  Evaluation evaluate_at(const Scenario& scenario) const;
  /// The central differences of an evaluation over value -/+ step.
  Evaluation difference(const ScenarioOfParameter& scenario_at, double value, double step) const;

  const Mesh& mesh_;
  double time_ = 0.0;
  double force_scale_ = 0.0;  ///< the forces at the state [N] (ModelProblem::force_scale)
  std::vector<TermHistory> history_;
  VectorXd state_;
  VectorXd free_state_;
  std::vector<int> free_dofs_;
  SparseMatrix tangent_;
  bool symmetric_ = true;
  /// Solves `matrix` z = rhs (the tangent or its transpose): with the run's factor while it
  /// serves, else with the tangent's own factorization.
  VectorXd solve_with(const SparseMatrix& matrix, const VectorXd& rhs, bool transposed) const;
  /// Factorizes the tangent into linear_solver_ unless done.
  void factorize() const;
  const LinearSolver* run_solver_ = nullptr;
  // Factorized on first need (solves are const; the object is not shared between threads).
  mutable LinearSolver linear_solver_;
  mutable LinearSolveReport factorization_;
  mutable bool factorized_ = false;
};

}  // namespace valveplan::fem
