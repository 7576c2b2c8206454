// Runs a Scenario on a Mesh: builds the energy terms, boundary conditions and load curves,
// steps through the protocol with adaptive increments and Newton, and returns the
// converged state after each step with its per-element fields. No I/O, no printing.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/io/scenario.hpp"
#include "fem/metrics/clinical_metrics.hpp"
#include "fem/solver/linear_solver.hpp"
#include "fem/solver/protocol.hpp"
#include "fem/solver/timings.hpp"

namespace valveplan::fem {

/// Outcome of one protocol step.
struct StepReport {
  std::string name;
  bool converged = false;     ///< reached end_time with every increment converged
  double end_time = 0.0;      ///< pseudo-time reached [-]
  int increments = 0;         ///< accepted increments
  int failed_increments = 0;  ///< increments cut back
  int newton_iterations = 0;  ///< over accepted and failed increments
  double residual = 0.0;      ///< final static residual norm [N]
  std::string message;
};

/// Per-element output fields at one converged state.
struct ElementFields {
  std::vector<double> first_principal_stress_kpa;  ///< S1 per shell element [kPa]
  std::vector<double> first_principal_strain;      ///< E1 (Green-Lagrange) per shell [-]
  /// Share of each shell's Gauss-point area in leaflet contact, in [0, 1] (all 0 without
  /// contact; contact_area_map.hpp).
  std::vector<double> contact_fraction;
  /// Area-weighted mean normal contact pressure per shell [kPa].
  std::vector<double> contact_pressure_kpa;
};

struct SimulationResult {
  bool converged = false;  ///< every step converged
  std::string message;     ///< why not, when not
  std::vector<StepReport> steps;
  int newton_iterations = 0;  ///< total
  double wall_seconds = 0.0;
  std::vector<VectorXd> positions;    ///< converged positions at the end of each step [mm]
  std::vector<ElementFields> fields;  ///< fields at the end of each step
  /// Clinical metrics at the end of each step (scenario.metrics.enabled; else empty).
  std::vector<ClinicalMetrics> metrics;
  /// The terms' history at the last converged state (Model::history: the filter it was
  /// solved under), for a later run to start from positions.back() (SimulationStart).
  std::vector<TermHistory> history;
};

/// fraction in [0, 1] of the whole protocol, and a short message.
using ProgressCallback = std::function<void(double fraction, const std::string& message)>;

/// Checks every name the scenario uses (node/shell/spring sets, curves) exists in the mesh
/// and the scenario, and the mesh is usable (no degenerate element). Throws ConfigError
/// naming the key, or InputError naming the mesh file and entity.
void validate_scenario(const Scenario& scenario, const Mesh& mesh);

/// Called after every increment attempt (see SteppingOptions::on_attempt).
using AttemptCallback = std::function<void(const IncrementRecord&)>;

/// Optional hooks of a run: progress, per-attempt log, time accounting (benchmarks).
struct SimulationHooks {
  ProgressCallback progress;
  AttemptCallback on_attempt;
  /// Called after every pseudo-transient step (see SteppingOptions::on_step).
  std::function<void(const PseudoTransientStep&)> on_step;
  Timings* timings = nullptr;
};

/// The metrics' options for `scenario` on `mesh` (annulus loop, leaflets, regions,
/// thickness, ROA / CA / statistics settings). Assumes validate_scenario passed.
ClinicalMetricsOptions metrics_options(const Scenario& scenario, const Mesh& mesh);

/// A state to start the protocol from instead of the reference at time 0: `positions`
/// (full DOF vector of the mesh's size), taken as converged at `time`. Where its
/// constrained DOFs are not where the scenario's curves put them at `time` (a state solved
/// with the papillary tips elsewhere, or before a ring's displacement), the first step run
/// brings them there first by a support transition (run_support_transition: the whole
/// move, cut back while it fails), counted in that step's report; a start at that step's
/// end is solved by the transition alone (not re-equilibrated after it under a filter
/// formed anew, which crawls: see below). Steps that end before `time` are
/// not run (nor reported; their term activations are applied); the first step that ends at or after
/// it runs from there, so a start at the last step's end time solves only the final equilibrium
/// from `positions` (a warm start). The terms' history (the contact pair filter, unwrapped hinge
/// angles) is formed anew at `positions` when `history` is empty. A closed state is an equilibrium
/// under the filter of its last increment, which that forms anew without the pairs admitted at the
/// increment's iterates that no longer face at the end: the prolapse's closed state is then out of
/// balance by 0.018 N and takes 147 steps to settle again. With `history` (a
/// SimulationResult::history of the same scenario and mesh, or one whose terms are built
/// alike), that filter is restored instead (Model::restore_history; ConfigError
/// "start.history" when it does not fit): the state is the equilibrium it was solved as.
struct SimulationStart {
  VectorXd positions;
  double time = 0.0;
  std::vector<TermHistory> history;  ///< per model term (Model::history); empty = anew
};

/// Runs the scenario, from the reference at time 0 or from `start`. Never throws on
/// numerical failure: reports it in the result.
///
/// `linear_solver` (null: the run's own) is the solver the run factorizes with, handed in
/// by a caller that wants what it holds afterwards: the run's last factorization, which
/// EquilibriumSensitivity then uses instead of factorizing the final tangent again. Carried
/// on to another run on the same mesh it also gives that run its fill-reducing ordering and
/// its place on the shift ladder; the run's solves are then preconditioned differently
/// from a run with a solver of its own, so its path (and, through the contact filter, its
/// state) may differ within the spread of "How much the closed state depends on the path"
/// (README). Not shared between concurrent runs.
SimulationResult simulate(const Scenario& scenario, const Mesh& mesh,
                          const SimulationHooks& hooks = {}, const SimulationStart* start = nullptr,
                          LinearSolver* linear_solver = nullptr);

}  // namespace valveplan::fem
