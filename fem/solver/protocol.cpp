// Adaptive pseudo-time stepping of one protocol step (see the header).
#include "fem/solver/protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/solver/model_problem.hpp"
#include "fem/terms/inertia_term.hpp"

namespace valveplan::fem {
namespace {

// The residual tolerance [N] relative to a force scale (ModelProblem::force_scale), never
// below the absolute floor.
double residual_tolerance(const SteppingOptions& options, double force_scale) {
  return std::max(options.absolute_tolerance, options.relative_tolerance * force_scale);
}

// Newton on the static problem at time t from *y, with the tolerance relative to the
// forces in balance at the start.
NewtonReport solve_static(const ModelProblem& problem, const SteppingOptions& options,
                          LinearSolver* linear_solver, VectorXd* y) {
  NewtonOptions newton = options.newton;
  newton.residual_tolerance = residual_tolerance(options, problem.force_scale(*y));
  return solve_newton(problem, y, linear_solver, newton);
}

// A step solved with the held (earlier) factorization meets this fraction of the forcing
// term (`valveplan-bench-closure --samples 3`, 2026-12-22, two closures at a time;
// docs/closure_history.md, "Closure benchmark, 2026-12-14 to 2026-12-22"):
// - at the forcing term itself the directions' errors gather in the modes the stale factor
//   misjudges, the soft ones (sheets sliding on each other), and the closures lost their
//   robustness: with 40 iterations, prolapse 298 / 265 / 999 steps (two cut-backs in the
//   last), normal 607 (a cut-back) / 388 / 1,159 (two);
// - at 1e-3 of it the extra GMRES iterations ate the gain: 60 iterations, 161 against
//   168 ms a step alone;
// - at 1e-2 with 40 iterations (SolverSpec's default): prolapse 317 / 314 / 337, normal
//   434 / 411 / 352, dilated 297 / 273 / 265, no cut-back, against prolapse 304 / 343 / 539
//   and normal 488 / 357 / 385 factorizing every step; alone, the prolapse's default path
//   took 41.7 s for 317 steps (131 ms a step: 61 factorizations, 26.4 GMRES iterations per
//   solve) against 49.8-51.8 s for 304 (168 ms).
constexpr double held_factor_tightening = 1e-2;

// An admitting step may multiply the residual by up to this much. Admissions raise it 2-45x
// (pairs that come in deep, docs/closure_history.md, "Closure benchmark, 2026-12-14 to
// 2026-12-22"; 650x seen once); judging them by
// the 4x of other steps took more steps (435 against 304 on the prolapse, 2026-12-22). But
// with no bound at all, a step that tore the mesh was kept because it also admitted: on
// one prolapse path (damping 1.02e-3) |r| went 0.18 -> 2.4e24 at step 7, 25 steps of
// damping crept back to 3e13 and the increment failed (641 steps with the cut-back). With
// the bound (2026-12-23, `valveplan-bench-closure --samples 3`, and --damping 0.98e-3 and
// 1.02e-3): prolapse 237 / 368 / 351 / 347 / 411 steps, no cut-back, against 237 / 348 /
// 351 / 422 / 641; the normal valve's four paths and the dilated valve's three were step
// for step the same (the bound never acted on them).
constexpr double max_admitting_growth = 1e3;

// The energy step control (StepControl::energy), measured on the valve closures
// (`valveplan-bench-closure`, 2026-12-24; docs/closure_history.md, "Closure benchmark,
// 2026-12-24"). A step's quadratic model, m(s) = g.s + s.K s / 2 with K the undamped tangent,
// predicted the energy's change within 1 % on most steps of the prolapse closure, where the
// residual's norm rose and fell in a 2-cycle: the norm, dominated by the stiff membrane, is a poor
// judge of progress along the soft free edges. So the control judges a step by rho = (energy
// change) / m(s), as a trust region does (Conn, Gould & Toint 2000, "Trust-Region Methods", SIAM,
// ch. 6):
//  - the change: the conservative terms' energies exactly, at the iterate re-evaluated
//    under the candidate's filter when pairs were admitted there (has_iterate_filter); the
//    follower pressure, which has no energy, by its work over the step by the trapezoid
//    rule, -(f0 + f1).s / 2;
//  - accepted when the energy falls, or the residual's norm does (near equilibrium the
//    energy's change is at the rounding of its sum);
//  - the damping factor halves when rho > 3/4, stays when rho > 1/4, doubles below, and
//    follows the residual's ratio when that falls below 1/2;
//  - the trust radius doubles (up to max_radius_scale times the option's) when a step it
//    cut had rho > 3/4 and was not cut by the step limits, and halves to the step taken
//    (down to min_radius_scale) on a rejection or rho < 1/4;
//  - a direction the model says ascends (m >= 0: the tangent is indefinite along it) is
//    rejected before any evaluation; a rejected step along negative curvature raises the
//    damping factor to at least ascent_damping_factor times the Rayleigh quotient
//    -d.K d / d.M d (in units of the damping), so the next direction has positive
//    curvature there.
constexpr double min_radius_scale = 0.05, max_radius_scale = 16.0;
constexpr double ascent_damping_factor = 2.0;

struct DampedCurvature {
  double undamped = 0.0;  ///< d.K d with the damping's diagonal taken out of the tangent
  double mass = 0.0;      ///< d.M d, M the pseudo-inertia's masses
};

// d.K d and d.M d of a tangent K + s M, s = `damping` (per unit mass) on the free DOFs.
DampedCurvature damped_curvature(const SparseMatrix& tangent, const VectorXd& d,
                                 const std::vector<int>& free_dofs, const VectorXd& dof_masses,
                                 double damping) {
  DampedCurvature result;
  const VectorXd product = tangent * d;
  for (int i = 0; i < static_cast<int>(free_dofs.size()); ++i)
    result.mass += dof_masses[free_dofs[i]] * d[i] * d[i];
  result.undamped = d.dot(product) - damping * result.mass;
  return result;
}

// Pseudo-transient continuation (Kelley & Keyes 1998, "Convergence analysis of
// pseudo-transient continuation", SIAM J. Numer. Anal. 35): each iteration is one Newton
// step of the mass-damped problem anchored at the current iterate,
//     (K + s M) d = -r,   s = c * factor,
// so r is the static residual (the inertia gradient vanishes at its anchor) and only the
// tangent is regularized. The damping follows the residual (switched evolution
// relaxation, made eager): factor *= |r_new| / |r_old| when the residual grows and at
// least halves when it falls, so it fades to plain Newton near equilibrium. (Plain SER,
// factor *= |r_new| / |r_old| throughout, crawled: on the normal valve the residual fell
// ~1e-3 per step at a factor of ~150 for hundreds of steps.)
// A step that is inadmissible or multiplies the residual by more than 4 is retried from
// the same iterate with 4x the damping, unless the terms admitted pairs at it (contact
// pairs that came to face each other): the new pairs' forces are not in the old residual,
// and such a step is kept up to max_admitting_growth (see the constant). Every accepted
// state is judged on the static residual alone.
// Trust radius: where only the damping resists (a free edge in compression between its
// chords), a direction can move a node by tens of mm at a factor of ~10. Taken whole,
// such a step stretches an element by orders of magnitude (residual x 1e20: rejected,
// its factorization wasted); cut by the step limits (barrier, contact), it shrinks to 1-20 %
// after a search whose cost grows with the move. So a direction whose largest free-DOF
// move exceeds the radius Delta is scaled by kappa = Delta / max|d_i| before the step
// limits, as in a displacement-based trust region (Conn, Gould & Toint 2000,
// "Trust-Region Methods", SIAM, ch. 6-7), and the damping, which acts as the
// Levenberg-Marquardt parameter of that region, grows by at least 1 / sqrt(kappa), so the
// next direction is shorter where the model is soft. The exponent 1/2 is measured on
// the prolapse closure at a 0.5 mm radius: 192-218 steps in 6 runs at 1/2 (243-305 in 3
// without the radius), 218 in one run at 0, 551 with a cut-back in one run at 1.
NewtonReport solve_pseudo_transient(Model& model, double t, const SteppingOptions& options,
                                    SolverWorkspace* workspace, VectorXd* y, int* iterations,
                                    int* rounds) {
  LinearSolver* linear_solver = &workspace->linear_solver();
  VectorXd trial = *y;
  model.restart_increment();
  InertiaTerm inertia(options.dof_masses, options.inertia_time_step, model.full_state(trial, t));
  const ModelProblem damped(model, t, {&inertia}, &workspace->damped_assembler, options.timings);
  const double scale = damped.force_scale(trial);
  double tolerance = residual_tolerance(options, scale);
  constexpr double min_factor = 1e-12, max_factor = 4096.0, max_growth = 4.0;
  const bool by_energy = options.step_control == StepControl::energy;
  double factor = 1.0;
  auto set_damping = [&](double f) {
    inertia.set_time_step(options.inertia_time_step / std::sqrt(f));
  };
  set_damping(factor);
  NewtonReport report;
  VectorXd residual(damped.size()), trial_residual(damped.size());
  SparseMatrix tangent, trial_tangent;
  ModelProblem::EnergyParts parts, trial_parts;
  ModelProblem::EnergyParts* parts_out = by_energy ? &trial_parts : nullptr;
  // The inertia Hessian is diag(m) factor / dt^2 on the free DOFs: a change of the damping
  // is a change of the tangent's diagonal.
  const std::vector<int>& free_dofs = model.free_dofs();
  const double base = 1.0 / (options.inertia_time_step * options.inertia_time_step);
  auto add_damping = [&](SparseMatrix* matrix, double change) {
    for (int i = 0; i < static_cast<int>(free_dofs.size()); ++i)
      matrix->coeffRef(i, i) += change * base * options.dof_masses[free_dofs[i]];
  };
  double merit = damped.evaluate(trial, &residual, &tangent, parts_out);
  if (!std::isfinite(merit) || !residual.allFinite()) {
    report.status = NewtonStatus::inadmissible_start;
    report.message = "the starting state is inadmissible";
    return report;
  }
  parts = trial_parts;
  double norm = residual.norm();
  report.residual_history.push_back(norm);
  double radius = options.step_trust_radius;  // adapted by the energy control
  const int max_steps = std::max(1, options.max_damped_steps);
  for (int step = 0;; ++step) {
    report.residual = norm;
    report.iterations = step;
    *rounds = step;
    if (norm <= tolerance && options.confirm_at_solution)  // SteppingOptions: at the solution too
      tolerance = std::min(tolerance, residual_tolerance(options, damped.force_scale(trial)));
    if (norm <= tolerance && std::isfinite(norm)) {  // an overflowing norm: no convergence
      report.status = NewtonStatus::converged;
      *y = trial;
      return report;
    }
    if (step >= max_steps) {
      report.status = NewtonStatus::max_iterations;
      report.message = "no static equilibrium in " + std::to_string(step) +
                       " pseudo-transient steps";
      return report;
    }
    ++*iterations;
    // Inexact steps far from equilibrium (forcing term ~ |r| / force scale, Eisenstat &
    // Walker 1996), exact ones near it: only non-symmetric tangents iterate (GMRES).
    const double forcing = std::min(1e-3, norm / std::max(scale, 1e-300));
    VectorXd direction;
    LinearSolveReport factor_report, solve;
    // The held factorization first (held_factor_iterations > 0), to a tolerance
    // held_factor_tightening times the forcing term, and a factorization only when that
    // fails (see the constant). The factor held after an increment may then be an earlier
    // step's: a sensitivity solve at the solution takes solve_with_held_factor on the
    // final tangent, or factorizes it.
    if (options.held_factor_iterations > 0 && linear_solver->has_factorization()) {
      solve = linear_solver->solve_with_held_factor(tangent, -residual, &direction,
                                                    held_factor_tightening * forcing,
                                                    options.held_factor_iterations);
      factor_report.ok = solve.ok;
      factor_report.shift = solve.shift;
    }
    PseudoTransientStep record;
    record.time = t;
    record.step = step;
    record.residual = norm;
    record.damping_factor = factor;
    record.trial_residual = std::numeric_limits<double>::infinity();
    if (!solve.ok) {
      record.factorized = true;
      factor_report =
          linear_solver->factorize(tangent, damped.is_symmetric(), options.newton.allow_shift);
      solve = factor_report;
      if (factor_report.ok) solve = linear_solver->solve(-residual, &direction, forcing);
    }
    record.gmres_iterations = solve.gmres_iterations;
    bool accepted = false;
    double raise_to = 0.0;  // a rejection's damping factor at least (energy control)
    if (factor_report.ok && solve.ok && direction.allFinite()) {
      record.solved = true;
      if (factor_report.shift > 0.0) ++report.shifted_iterations;
      const double trust = by_energy ? radius : options.step_trust_radius;
      const double largest = trust > 0.0 ? direction.lpNorm<Eigen::Infinity>() : 0.0;
      const double kappa = trust > 0.0 && largest > trust ? trust / largest : 1.0;
      if (kappa < 1.0) direction *= kappa;
      if (options.on_step && direction.size() > 0) {
        Eigen::Index index = 0;
        const double scaled = direction.cwiseAbs().maxCoeff(&index);
        record.largest_move = trust > 0.0 ? largest : scaled;  // of the unscaled direction
        record.largest_move_dof = free_dofs[index];
      }
      record.trust_scale = kappa;
      // The energy control's quadratic model along the direction: slope g.d and curvature
      // d.K d of the undamped tangent.
      double slope = 0.0, curvature = 0.0;
      bool descends = true;
      if (by_energy) {
        record.trust_radius = radius;
        const DampedCurvature along =
            damped_curvature(tangent, direction, free_dofs, options.dof_masses, factor * base);
        slope = residual.dot(direction);
        curvature = along.undamped;
        record.predicted_change = slope + 0.5 * curvature;
        descends = record.predicted_change < 0.0;
        if (curvature < 0.0) raise_to = ascent_damping_factor * -curvature / (base * along.mass);
      }
      if (descends) {
        const double limit = damped.max_step(trial, trial + direction);
        const double alpha = limit < 1.0 ? options.newton.step_safety * limit : 1.0;
        const VectorXd candidate = trial + alpha * direction;
        // Anchored at the candidate, the damped residual is the static one there.
        inertia.set_anchor(model.full_state(candidate, t));
        const bool new_pairs = model.update_iterate(model.full_state(candidate, t));
        // The energy at the iterate under the candidate's filter (pairs admitted there).
        double energy_before = parts.conservative;
        if (by_energy && new_pairs) energy_before += damped.filtered_energy(trial) - parts.filtered;
        const double trial_merit =
            damped.evaluate(candidate, &trial_residual, &trial_tangent, parts_out);
        const double trial_norm = trial_residual.norm();
        const bool admissible = std::isfinite(trial_merit) && std::isfinite(trial_norm);
        const double growth_bound = new_pairs ? max_admitting_growth : max_growth;
        record.step_limit = alpha;
        record.admitted = new_pairs;
        if (admissible) record.trial_residual = trial_norm;
        const double ratio = trial_norm / norm;
        double change = 1.0;  // of the damping factor, on acceptance
        if (by_energy) {
          double rho = 0.0;
          if (admissible) {
            const double work =
                0.5 * alpha * (parts.nonconservative + trial_parts.nonconservative).dot(direction);
            record.energy_change = trial_parts.conservative - energy_before + work;
            record.predicted_change = alpha * slope + 0.5 * alpha * alpha * curvature;
            rho = record.energy_change / record.predicted_change;
          }
          accepted = admissible && (record.energy_change < 0.0 || ratio <= 1.0);
          // The step's largest move: the direction was scaled by kappa after `largest`.
          const double moved =
              alpha * (trust > 0.0 ? kappa * largest : direction.lpNorm<Eigen::Infinity>());
          if (!accepted || rho < 0.25)
            radius = std::max(min_radius_scale * options.step_trust_radius,
                              0.5 * std::min(radius, moved));
          else if (rho > 0.75 && kappa < 1.0 && alpha == 1.0)
            radius = std::min(max_radius_scale * options.step_trust_radius, 2.0 * radius);
          change = rho > 0.75 ? 0.5 : rho > 0.25 ? 1.0 : 2.0;
          if (ratio < 0.5) change = std::min(change, std::max(ratio, 0.1));
        } else {
          accepted = admissible && trial_norm <= growth_bound * norm;
          change = ratio < 1.0 ? std::min(ratio, 0.5) : ratio;
          if (kappa < 1.0) change = std::max(change, 1.0 / std::sqrt(kappa));
        }
        if (accepted) {
          const double next = std::clamp(factor * change, min_factor, max_factor);
          add_damping(&trial_tangent, next - factor);
          factor = next;
          tangent.swap(trial_tangent);
          trial = candidate;
          residual.swap(trial_residual);
          norm = trial_norm;
          if (by_energy) std::swap(parts, trial_parts);
          report.step_lengths.push_back(kappa * alpha);  // of the whole direction
          report.residual_history.push_back(norm);
        } else {
          inertia.set_anchor(model.full_state(trial, t));
          model.revert_iterate();
        }
      }
    }
    record.accepted = accepted;
    if (options.on_step) options.on_step(record);
    if (accepted) {
      set_damping(factor);
      continue;
    }
    if (factor >= max_factor) {
      report.status = NewtonStatus::line_search_failed;
      report.iterations = step + 1;
      report.message = "pseudo-transient step rejected at the largest damping";
      return report;
    }
    // The tangent at the iterate is kept; only its damping diagonal grows.
    const double next = std::min(max_factor, std::max(4.0 * factor, raise_to));
    add_damping(&tangent, next - factor);
    factor = next;
    set_damping(factor);
  }
}

// The increments of a support transition, in shares of the move: the whole move first (a
// warm start's jump, as before transitions were cut back), halved down to 1/1024 while it
// fails.
const StepDefinition support_transition{"support move", 1.0, 1.0, 1.0 / 1024.0, 1.0, {}};

// A share of a support move whose first iterate (the start's free DOFs, the supports moved
// by that share) has a residual this many times the forces in balance at the start
// (ModelProblem::force_scale) is cut back untried: the Lee-Sacks exponential makes such
// residuals astronomical where the move crushes the elements next to the supports, and no
// pseudo-transient solve recovered from one. Measured 2026-12-24:
// - the dilated valve warm-started from 20 % to 10 % dilation (`valveplan-bench-closure
//   --valve builtin:dilated --set "dilation_percent = 10" --start-state ...
//   --start-history off`; the annulus and the reference both move): shares 1, 1/2 and 1/4
//   began at |r| 2e118, 6e9 and 7e131 N against 15 N in balance at the start, and cost 300,
//   12 and 300 pseudo-transient steps before failing; 1/8 began at 5.6 N and converged in
//   32. Untried, the 1e118 and 1e131 shares cost nothing: 378 steps in all, 55 s, against
//   901, 86 s (cold: 219, 29 s);
// - the disc of SupportTransition.*: shares 1 and 1/2 at 1e136 and 6e84 N against 1.3 N
//   (209 and 211 Newton iterations to fail), while 5/8 began at 5e12 N and converged: so
//   the bound is far above what a solve can recover from, not at the first sign of trouble;
// - a legitimate jump starts within the start's forces: the papillary tips 10 mm deeper,
//   0.74 N against 2.0 N.
constexpr double max_transition_force_ratio = 1e20;

// Newton solves of one static increment, each from the last one's solution, while the
// terms admit pairs at it (see solve_increment).
constexpr int max_admission_rounds = 10;

// One increment to time t from the converged *y; on success *y is the new equilibrium.
NewtonReport solve_increment(Model& model, double t, const SteppingOptions& options,
                             SolverWorkspace* workspace, VectorXd* y, int* iterations,
                             int* rounds) {
  if (options.dof_masses.size() == model.dof_count())
    return solve_pseudo_transient(model, t, options, workspace, y, iterations, rounds);
  LinearSolver* linear_solver = &workspace->linear_solver();
  const ModelProblem static_problem(model, t, {}, &workspace->assembler, options.timings);
  VectorXd trial = *y;
  model.restart_increment();
  // Plain Newton has no trial iterates at which the terms' filters (contact pairs) could
  // admit: they do so at its solution, and while they admit, it is solved again from there.
  NewtonReport report;
  for (int round = 0;; ++round) {
    report = solve_static(static_problem, options, linear_solver, &trial);
    *iterations += report.iterations;
    if (!report.converged()) break;
    // Judged by the forces at the solution as well (SteppingOptions::confirm_at_solution):
    // solved again from there, with the tolerance taken there, while the residual is above.
    if (options.confirm_at_solution &&
        report.residual > residual_tolerance(options, static_problem.force_scale(trial))) {
      if (round < max_admission_rounds) continue;
      report.status = NewtonStatus::max_iterations;
      report.message = "the residual is above the tolerance of the forces at the solution";
      break;
    }
    if (round >= max_admission_rounds || !model.update_iterate(model.full_state(trial, t))) break;
  }
  if (report.converged()) *y = trial;
  return report;
}

// The adaptive increment loop of run_step and run_support_transition, over a parameter s
// (pseudo-time, or the share of a support move) from *s to step.end_time: `solve(target,
// &trial, &record)` solves the increment to s = target from the converged *y into trial
// (filling the record's Newton report and counts), `accept(target)` takes the converged
// state *y at s = target. An increment that fails is cut back from the last converged
// state, one converging within easy_iterations lets the next grow; a span of zero is one
// attempt at *s (re-equilibrate). On failure *s and *y hold the last converged state.
template <class Solve, class Accept>
StepOutcome advance(const StepDefinition& step, const SteppingOptions& options,
                    const char* parameter, double* s, VectorXd* y, Solve&& solve, Accept&& accept) {
  StepOutcome outcome;
  outcome.name = step.name;
  const double span = step.end_time - *s;
  double increment = std::min(step.initial_increment, std::max(span, 0.0));
  const double epsilon = time_tolerance(step.end_time);
  if (span <= epsilon) {
    // Zero-length step (e.g. a change of active terms only): re-equilibrate at *s.
    increment = 0.0;
  }
  bool first = true;
  while (first || *s < step.end_time - epsilon) {
    first = false;
    const double target = increment > 0.0 ? std::min(*s + increment, step.end_time) : *s;
    VectorXd trial = *y;
    IncrementRecord record;
    record.time = target;
    record.increment = target - *s;
    solve(target, &trial, &record);
    outcome.newton_iterations += record.iterations;
    record.accepted = record.newton.converged();
    outcome.increments.push_back(record);
    if (options.on_attempt) options.on_attempt(record);
    if (record.accepted) {
      *s = target;
      *y = trial;
      outcome.residual = record.newton.residual;
      ++outcome.accepted_increments;
      accept(target);
      if (record.newton.iterations <= options.easy_iterations)
        increment = std::min(step.max_increment, increment * options.growth);
      continue;
    }
    ++outcome.failed_increments;
    increment *= options.cutback;
    if (increment < step.min_increment) {
      outcome.message = "increment below the minimum at " + std::string(parameter) + " = " +
                        std::to_string(*s) + " (last Newton: " + to_string(record.newton.status) +
                        ": " + record.newton.message + ")";
      outcome.end_time = *s;
      return outcome;
    }
  }
  outcome.converged = true;
  outcome.end_time = *s;
  return outcome;
}

}  // namespace

StepOutcome run_step(Model& model, const StepDefinition& step, const SteppingOptions& options,
                     SolverWorkspace* workspace, double* time, VectorXd* y,
                     const IncrementCallback& on_increment) {
  for (const auto& [group, active] : step.group_activation) model.set_group_active(group, active);
  return advance(
      step, options, "t", time, y,
      [&](double target, VectorXd* trial, IncrementRecord* record) {
        record->newton = solve_increment(model, target, options, workspace, trial,
                                         &record->iterations, &record->rounds);
      },
      [&](double target) {
        model.update_state(model.full_state(*y, target));
        if (on_increment) on_increment(target);
      });
}

StepOutcome run_support_transition(Model& model, const VectorXd& offsets,
                                   const SteppingOptions& options, SolverWorkspace* workspace,
                                   double time, VectorXd* y) {
  VP_CHECK(offsets.size() == model.dof_count(), "support offsets of the wrong size");
  model.set_constraint_offsets(offsets);
  // An unloaded start balances no forces: then the bound is on the tolerance's floor.
  const double start_forces =
      std::max(ModelProblem(model, time).force_scale(*y), options.absolute_tolerance);
  double share = 0.0;
  // Whatever ends the transition (a throw from a solve or a hook included), the model's
  // offsets are left at the last converged share: none once the move is complete (the
  // share at its end, as advance() ends a converged step).
  struct OffsetsAtLastShare {
    Model& model;
    const VectorXd& offsets;
    const double& share;
    ~OffsetsAtLastShare() {
      const bool complete =
          share >= support_transition.end_time - time_tolerance(support_transition.end_time);
      model.set_constraint_offsets(complete ? VectorXd() : VectorXd((1.0 - share) * offsets));
    }
  } restore{model, offsets, share};
  const StepOutcome outcome = advance(
      support_transition, options, "the support move's share", &share, y,
      [&](double target, VectorXd* trial, IncrementRecord* record) {
        model.set_constraint_offsets((1.0 - target) * offsets);
        record->time = time;
        record->support_share = target;
        // A share whose first iterate is out of all proportion to the start's forces is cut
        // back untried (see max_transition_force_ratio).
        VectorXd residual;
        ModelProblem(model, time).evaluate(*trial, &residual, nullptr);
        const double first = residual.norm();
        if (!(first <= max_transition_force_ratio * start_forces)) {
          record->newton.status = NewtonStatus::start_far_from_balance;
          record->newton.residual = first;
          record->newton.message = "the move's first iterate has |r| = " + std::to_string(first) +
                                   " N, over " + std::to_string(max_transition_force_ratio) +
                                   " times the forces in balance at the start (" +
                                   std::to_string(start_forces) + " N): cut back untried";
          return;
        }
        record->newton = solve_increment(model, time, options, workspace, trial,
                                         &record->iterations, &record->rounds);
      },
      [&](double) { model.update_state(model.full_state(*y, time)); });
  return outcome;
}

}  // namespace valveplan::fem
