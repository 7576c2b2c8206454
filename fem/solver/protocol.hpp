// Stepping through one step of a protocol: pseudo-time increments from the current time to
// the step's end, each solved by Newton; an increment that fails is cut back (halved) and
// retried from the last converged state, one that converges easily lets the next grow.
// Optional pseudo-inertia (mass damping, implicit Euler with zero velocity) regularizes
// each increment by pseudo-transient continuation: Newton steps on the tangent plus a
// foundation stiffness anchored at the current iterate, fading as the residual falls, so
// the residual each step is judged on is the static one and every accepted state is a
// static equilibrium (residual with inertia removed below tolerance). History-dependent
// terms (the contact pair filter) are updated to each accepted state, for the next one;
// within an increment the pseudo-transient loop lets them follow its iterates
// (EnergyTerm::update_iterate: the contact admits pairs that come to face each other), and
// plain Newton its solution, from which it is solved again while they admit (up to 10
// times).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fem/solver/linear_solver.hpp"
#include "fem/solver/model.hpp"
#include "fem/solver/newton_solver.hpp"
#include "fem/solver/tangent_assembler.hpp"
#include "fem/solver/timings.hpp"

namespace valveplan::fem {

struct StepDefinition {
  std::string name = "step";
  double end_time = 1.0;
  double initial_increment = 0.1;
  double min_increment = 1e-5;
  double max_increment = 0.5;
  std::vector<std::pair<std::string, bool>> group_activation;  ///< set before the step
};

struct IncrementRecord;

/// One pseudo-transient step, accepted or rejected (SteppingOptions::on_step): what shaped
/// it, for diagnostics (`valveplan-bench-closure --trace-steps`).
struct PseudoTransientStep {
  double time = 0.0;            ///< the increment's target time
  int step = 0;                 ///< index within the increment's solve, from 0
  double residual = 0.0;        ///< |r| at the iterate [N]
  double trial_residual = 0.0;  ///< |r| at the candidate (inf when inadmissible) [N]
  double damping_factor = 0.0;  ///< the factor of the pseudo-inertia the step was solved with
  double largest_move = 0.0;    ///< largest free-DOF move of the direction [mm]
  int largest_move_dof = -1;    ///< that DOF's full index (-1 when no direction)
  double trust_scale = 1.0;     ///< kappa: the direction's scale to the trust radius, <= 1
  double step_limit = 1.0;      ///< alpha: the step limits' (safety-scaled) fraction, <= 1
  bool admitted = false;        ///< the terms admitted pairs at the candidate
  bool factorized = false;      ///< the tangent was factorized (the held factor failed)
  int gmres_iterations = 0;     ///< of the solve that gave the direction
  bool solved = false;          ///< a direction was found (else: more damping, no candidate)
  bool accepted = false;
  /// The energy step control's (StepControl::energy; NaN under the residual one):
  double trust_radius = std::numeric_limits<double>::quiet_NaN();  ///< the radius used [mm]
  /// The quadratic model's change of the energy over the step taken, g.s + s.K s / 2 with
  /// K the undamped tangent; >= 0 (an ascent direction) rejects it unevaluated [N mm].
  double predicted_change = std::numeric_limits<double>::quiet_NaN();
  /// The energy's change over the step: the conservative terms' exactly, the follower
  /// pressure's work by the trapezoid rule [N mm].
  double energy_change = std::numeric_limits<double>::quiet_NaN();
};

/// How a pseudo-transient step is judged and the damping and trust radius follow
/// (protocol.cpp): by the residual's norm (switched evolution relaxation), or by the
/// energy's change against its quadratic model (a trust region).
enum class StepControl { residual, energy };

struct SteppingOptions {
  NewtonOptions newton;
  double relative_tolerance = 1e-8;   ///< ||r|| <= this * force scale (see ModelProblem)
  double absolute_tolerance = 1e-12;  ///< floor on the residual tolerance [N]
  VectorXd dof_masses;                ///< lumped mass per full DOF for pseudo-inertia; empty = off
  double inertia_time_step = 1.0;     ///< dt of the pseudo-inertia [s]
  int max_damped_steps = 300;         ///< pseudo-transient steps per increment before a cut-back
  /// Trust radius [mm] of a pseudo-transient step: a step that would move a free DOF
  /// farther is shortened to it, and the damping grows (see protocol.cpp); 0 = none.
  double step_trust_radius = 0.0;
  /// Judging of the pseudo-transient steps (see StepControl); residual by default.
  StepControl step_control = StepControl::residual;
  /// GMRES iterations a pseudo-transient step may spend on its tangent preconditioned by
  /// the factorization the linear solver holds (an earlier step's) before it factorizes
  /// its own; 0 factorizes at every step (scenarios default to 40, SolverSpec). See
  /// protocol.cpp.
  int held_factor_iterations = 0;
  /// Confirm each increment's convergence against the force scale at its solution too
  /// (the residual tolerance is relative to the forces in balance at the increment's start,
  /// see ModelProblem::force_scale): for a run started from a state that is not in balance
  /// (SimulationStart), whose forces can be orders of magnitude beyond the solution's, so
  /// that a tolerance taken there alone would pass states far from equilibrium. Off by
  /// default (an increment started at an equilibrium is judged by it).
  bool confirm_at_solution = false;
  int easy_iterations = 5;            ///< increments converging within this grow
  double growth = 1.5;
  double cutback = 0.5;
  Timings* timings = nullptr;  ///< accumulates evaluation times when non-null
  /// Called after every increment attempt, accepted or cut back (logs, diagnostics).
  std::function<void(const IncrementRecord&)> on_attempt;
  /// Called after every pseudo-transient step (diagnostics; empty = off).
  std::function<void(const PseudoTransientStep&)> on_step;
};

struct IncrementRecord {
  double time = 0.0;
  double increment = 0.0;  ///< of time, or in a support transition of the move's share
  /// In a support transition (run_support_transition): the share of the move the attempt
  /// aimed at, in (0, 1] (reached only if it was accepted); empty otherwise.
  std::optional<double> support_share;
  bool accepted = false;
  int iterations = 0;   ///< linear solves of the attempt (Newton or pseudo-transient steps)
  int rounds = 0;       ///< pseudo-transient steps of the final solve (0 without pseudo-inertia)
  NewtonReport newton;  ///< the final (static) Newton solve of the increment
};

struct StepOutcome {
  std::string name;
  bool converged = false;
  double end_time = 0.0;
  int accepted_increments = 0;
  int failed_increments = 0;
  int newton_iterations = 0;
  double residual = 0.0;
  std::string message;
  std::vector<IncrementRecord> increments;
};

/// The reusable state of the solves of one run: the linear solver (which keeps its last
/// factorization, for sensitivities: after pseudo-transient steps with
/// held_factor_iterations > 0 it may be an earlier step's, a preconditioner for
/// LinearSolver::solve_with_held_factor on the final tangent) and the tangent assemblers.
/// One per concurrent run. The assemblers' plans refer to one model's terms by address, so
/// a workspace serves one model; the linear solver may be the caller's, handed in to be
/// read after the run (its last factorization) or carried to a run of another model of the
/// same mesh (its ordering and shift rung).
class SolverWorkspace {
 public:
  /// Factorizes with `linear_solver` (the caller's, which must outlive the workspace), or
  /// with one of its own when null.
  explicit SolverWorkspace(LinearSolver* linear_solver = nullptr)
      : own_(linear_solver ? nullptr : std::make_unique<LinearSolver>()),
        linear_solver_(linear_solver ? linear_solver : own_.get()) {}
  SolverWorkspace(const SolverWorkspace&) = delete;
  SolverWorkspace& operator=(const SolverWorkspace&) = delete;

  LinearSolver& linear_solver() { return *linear_solver_; }
  TangentAssembler assembler;         ///< for the static problem
  TangentAssembler damped_assembler;  ///< for the pseudo-inertia problem (other pattern)

 private:
  std::unique_ptr<LinearSolver> own_;
  LinearSolver* linear_solver_;
};

/// Two pseudo-times closer than this are one (times are sums of increments): 1e-12 of the
/// larger of 1 and |t|.
inline double time_tolerance(double t) { return 1e-12 * std::max(1.0, std::abs(t)); }

/// Called after each accepted increment with the time reached.
using IncrementCallback = std::function<void(double time)>;

/// Advances *time and the free DOFs *y (converged at *time on entry) to step.end_time.
/// On failure, *time and *y hold the last converged state.
StepOutcome run_step(Model& model, const StepDefinition& step, const SteppingOptions& options,
                     SolverWorkspace* workspace, double* time, VectorXd* y,
                     const IncrementCallback& on_increment = {});

/// Brings the constrained DOFs from their curves' values at `time` plus `offsets` (a full DOF
/// vector; the free DOFs' entries are not used: where a start state has its supports) to
/// their curves' values, the free DOFs *y following: the model's constraint offsets are
/// (1 - s) `offsets` over a share s from 0 to 1, in increments as run_step takes them in
/// time (the whole move first, cut back while it fails, grown when it converges easily),
/// each solved at `time` as an increment of run_step is, the terms' state updated after
/// each. A share whose first iterate has a residual beyond 1e20 times the forces in
/// balance at the start (a move that crushes the elements at the supports) is cut back
/// without a solve (NewtonStatus::start_far_from_balance; protocol.cpp says why the bound;
/// an unloaded start's forces count as the absolute tolerance).
/// On entry *y is the start's free part and the terms' state that of the start (updated with
/// the supports where it has them); the model's offsets are set to `offsets` here. On success
/// they are cleared and *y is the equilibrium at `time`; on failure they stay at the last
/// converged share (the outcome's end_time, also when a solve or a hook throws) and *y
/// holds that state.
StepOutcome run_support_transition(Model& model, const VectorXd& offsets,
                                   const SteppingOptions& options, SolverWorkspace* workspace,
                                   double time, VectorXd* y);

}  // namespace valveplan::fem
