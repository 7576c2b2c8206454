// Protocols end to end through simulate(): prescribed displacements by load curve (a
// uniaxial Lee-Sacks strip against its closed-form stress), a two-step load/unload
// protocol, and adaptive cutback of an increment that fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "fem/core/shape_meshes.hpp"
#include "fem/solver/model_builder.hpp"
#include "fem/solver/simulation.hpp"
#include "tests/support/verification_cases.hpp"

namespace valveplan::fem {
namespace {

// Incompressible uniaxial Lee-Sacks Cauchy stress [MPa] at stretch lambda (DESIGN §2):
// sigma = 2 (lambda^2 - 1/lambda) psi'(I1), psi' = c0/2 + c1 c2 (I1-3) exp(c2 (I1-3)^2).
double uniaxial_stress(double lambda) {
  const double c0 = 0.2, c1 = 2.9684, c2 = 0.2661;
  const double i1 = lambda * lambda + 2.0 / lambda;
  const double derivative =
      0.5 * c0 + c1 * c2 * (i1 - 3.0) * std::exp(c2 * (i1 - 3.0) * (i1 - 3.0));
  return 2.0 * (lambda * lambda - 1.0 / lambda) * derivative;
}

TEST(Protocol, PrescribedStretchGivesTheUniaxialStress) {
  for (ElementShape shape : {ElementShape::quad, ElementShape::triangle}) {
    const double length = 10.0, stretch = 1.4;
    const Mesh mesh = rectangle_mesh(length, 4.0, 10, 4, 0.0, shape);
    Scenario s;
    s.material.bending = false;  // a flat strip in its plane: membrane only
    BoundarySpec left;
    left.node_set = "left";
    left.components = {true, false, false};
    BoundarySpec right;
    right.node_set = "right";
    right.components = {true, false, false};
    right.displacement = {(stretch - 1.0) * length, 0.0, 0.0};
    right.curve = "ramp";
    BoundarySpec plane;  // stay in the plane z = 0
    plane.node_set = "all";
    plane.components = {false, false, true};
    BoundarySpec corner;  // no rigid motion along y
    corner.node_set = "bottom";
    corner.components = {false, true, false};
    s.boundaries = {left, right, plane, corner};
    Mesh pinned = mesh;
    pinned.node_sets["bottom"] = {0};  // one node only: free lateral contraction
    s.boundaries.back().node_set = "bottom";
    StepSpec step;
    step.initial_increment = 0.25;
    s.steps = {step};
    validate_scenario(s, pinned);
    const SimulationResult r = simulate(s, pinned);
    ASSERT_TRUE(r.converged) << r.message;
    const double expected_kpa = 1e3 * uniaxial_stress(stretch);
    for (double s1 : r.fields.back().first_principal_stress_kpa)
      EXPECT_NEAR(s1, expected_kpa, 0.005 * expected_kpa);
    // The right edge moved by the prescribed amount.
    const VectorXd& x = r.positions.back();
    for (int node : pinned.node_sets.at("right")) EXPECT_NEAR(x[3 * node], stretch * length, 1e-12);
  }
}

// The disc inflated to the pressure and back: steps "load" (time 0 -> 1) and "unload"
// (1 -> 2) on one up-down curve.
Scenario load_unload_scenario() {
  Scenario s = test::inflation_scenario();
  s.curves.push_back({"up-down", {{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}}});
  s.pressure->curve = "up-down";
  StepSpec load = s.steps.front();
  load.name = "load";
  StepSpec unload = load;
  unload.name = "unload";
  unload.end_time = 2.0;
  s.steps = {load, unload};
  return s;
}

TEST(Protocol, LoadThenUnloadReturnsToTheFlatState) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const Scenario s = load_unload_scenario();
  validate_scenario(s, mesh);
  const SimulationResult r = simulate(s, mesh);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_EQ(r.steps.size(), 2u);
  const int center = mesh.node_sets.at("center").front();
  EXPECT_GT(r.positions[0][3 * center + 2], 4.0);
  EXPECT_NEAR(r.positions[1][3 * center + 2], 0.0, 1e-6);
}

// A start state (SimulationStart): from an equilibrium at a step's end, perturbed, the run
// re-equilibrates there and goes on; steps that end before the start time are not run.
TEST(Protocol, AStartStateIsSolvedFromWhereItIs) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const Scenario s = load_unload_scenario();
  validate_scenario(s, mesh);
  const SimulationResult full = simulate(s, mesh);
  ASSERT_TRUE(full.converged) << full.message;
  const int center = mesh.node_sets.at("center").front();

  // The loaded equilibrium, every free node moved by up to 0.02 mm: the load step's end
  // is solved again from there (a zero-length step), then the unload runs.
  SimulationStart start;
  start.positions = full.positions[0];
  const std::vector<int>& rim = mesh.node_sets.at("rim");
  for (int k = 0; k < start.positions.size(); ++k)
    if (std::find(rim.begin(), rim.end(), k / 3) == rim.end())
      start.positions[k] += 0.02 * std::sin(1.7 * k);
  start.time = 1.0;
  const SimulationResult warm = simulate(s, mesh, {}, &start);
  ASSERT_TRUE(warm.converged) << warm.message;
  ASSERT_EQ(warm.steps.size(), 2u);
  EXPECT_EQ(warm.steps[0].name, "load");
  EXPECT_EQ(warm.steps[0].increments, 1);
  EXPECT_LT(warm.steps[0].newton_iterations, full.steps[0].newton_iterations);
  EXPECT_LT((warm.positions[0] - full.positions[0]).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_NEAR(warm.positions[1][3 * center + 2], 0.0, 1e-6);
  // With the rim moved too, its support transition is the load step's solve.
  SimulationStart moved_rim = start;
  for (int node : rim) moved_rim.positions[3 * node] += 0.02;
  const SimulationResult transition = simulate(s, mesh, {}, &moved_rim);
  ASSERT_TRUE(transition.converged) << transition.message;
  EXPECT_EQ(transition.steps[0].increments, 1);
  EXPECT_LT((transition.positions[0] - full.positions[0]).lpNorm<Eigen::Infinity>(), 1e-6);

  // A start far from balance, the dome three times as high: its membrane forces are
  // orders of magnitude beyond the solution's, and a tolerance taken from them alone would
  // pass a state far from equilibrium (SteppingOptions::confirm_at_solution).
  start.positions = full.positions[0];
  for (int node = 0; node < mesh.node_count(); ++node) start.positions[3 * node + 2] *= 3.0;
  const SimulationResult stretched = simulate(s, mesh, {}, &start);
  ASSERT_TRUE(stretched.converged) << stretched.message;
  EXPECT_LT((stretched.positions[0] - full.positions[0]).lpNorm<Eigen::Infinity>(), 1e-6);

  // Started within the unload step: the load step is skipped, not reported.
  start.positions = full.positions[0];
  start.time = 1.0 + 1e-3;
  const SimulationResult later = simulate(s, mesh, {}, &start);
  ASSERT_TRUE(later.converged) << later.message;
  ASSERT_EQ(later.steps.size(), 1u);
  EXPECT_EQ(later.steps[0].name, "unload");
  EXPECT_NEAR(later.positions[0][3 * center + 2], 0.0, 1e-6);
  // ... with the rim moved too: the transition, then the step's own increments to its end.
  SimulationStart later_moved = start;
  for (int node : rim) later_moved.positions[3 * node + 1] -= 0.05;
  const SimulationResult moved_later = simulate(s, mesh, {}, &later_moved);
  ASSERT_TRUE(moved_later.converged) << moved_later.message;
  ASSERT_EQ(moved_later.steps.size(), 1u);
  EXPECT_EQ(moved_later.steps[0].increments, later.steps[0].increments + 1);
  EXPECT_EQ(moved_later.steps[0].end_time, 2.0);
  EXPECT_NEAR(moved_later.positions[0][3 * center + 2], 0.0, 1e-6);
  for (int node : rim) EXPECT_EQ(moved_later.positions[0][3 * node + 1], mesh.nodes[node][1]);
}

TEST(Protocol, FailedIncrementsAreCutBackAndTheStepStillConverges) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  Scenario s = test::inflation_scenario();
  s.solver.max_iterations = 4;  // too few for the whole load at once
  const SimulationResult r = simulate(s, mesh);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GT(r.steps.front().failed_increments, 0);
  EXPECT_GT(r.steps.front().increments, 1);
  const int center = mesh.node_sets.at("center").front();
  EXPECT_NEAR(r.positions.back()[3 * center + 2], 4.624, 0.01);

  s.solver.max_iterations = 1;  // hopeless: reported as failed, never as a result
  s.steps.front().min_increment = 0.05;
  const SimulationResult failed = simulate(s, mesh);
  EXPECT_FALSE(failed.converged);
  EXPECT_TRUE(failed.positions.empty());
  EXPECT_FALSE(failed.message.empty());
}

}  // namespace
}  // namespace valveplan::fem

namespace valveplan::fem {
namespace {

TEST(Protocol, PseudoInertiaLeavesTheEquilibriumUnchanged) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const Scenario plain = test::inflation_scenario();
  Scenario damped = plain;
  damped.solver.mass_damping = 1e-3;  // N/mm^3, per unit area of the lumped nodes
  damped.steps.front().initial_increment = 0.25;
  const SimulationResult a = simulate(plain, mesh);
  const SimulationResult b = simulate(damped, mesh);
  ASSERT_TRUE(a.converged && b.converged) << a.message << b.message;
  // The damped run takes more iterations but reports the same static equilibrium.
  EXPECT_GT(b.newton_iterations, a.newton_iterations);
  EXPECT_LT((a.positions.back() - b.positions.back()).lpNorm<Eigen::Infinity>(), 1e-6);
}

// Pseudo-transient continuation: the whole inflation in one increment with no cut-backs
// allowed must reach the equilibrium plain Newton reaches through small increments (judged
// on the static residual alone). Plain Newton also manages this disc in one increment (8
// iterations); the valve closures are where it does not (slow tests).
TEST(Protocol, PseudoTransientStepsReachTheEquilibriumInOneIncrement) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  const Scenario reference = test::inflation_scenario();
  Scenario one_shot = reference;
  one_shot.steps.front().initial_increment = 1.0;
  one_shot.steps.front().max_increment = 1.0;
  one_shot.steps.front().min_increment = 1.0;  // no cut-back
  Scenario damped = one_shot;
  damped.solver.mass_damping = 1e-3;
  const SimulationResult a = simulate(reference, mesh);
  const SimulationResult b = simulate(damped, mesh);
  ASSERT_TRUE(a.converged) << a.message;
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_EQ(b.steps.front().increments, 1);
  EXPECT_LT((a.positions.back() - b.positions.back()).lpNorm<Eigen::Infinity>(), 1e-6);
}

// Solving with the held factorization (an earlier step's) where GMRES converges with it
// within held_factor_iterations, and factorizing only where it does not: the same
// equilibrium, with fewer factorizations than steps.
TEST(Protocol, HeldFactorizationStepsReachTheSameEquilibrium) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  Scenario every = test::inflation_scenario();
  every.steps.front().initial_increment = 0.25;
  every.solver.mass_damping = 1e-3;
  every.solver.held_factor_iterations = 0;
  Scenario held = every;
  held.solver.held_factor_iterations = 40;
  Timings every_timings, held_timings;
  SimulationHooks every_hooks, held_hooks;
  every_hooks.timings = &every_timings;
  held_hooks.timings = &held_timings;
  const SimulationResult a = simulate(every, mesh, every_hooks);
  const SimulationResult b = simulate(held, mesh, held_hooks);
  ASSERT_TRUE(a.converged && b.converged) << a.message << b.message;
  EXPECT_EQ(every_timings.factorizations, a.newton_iterations);
  EXPECT_LT(held_timings.factorizations, b.newton_iterations / 2);
  EXPECT_LT((a.positions.back() - b.positions.back()).lpNorm<Eigen::Infinity>(), 1e-6);
}

// A term with no energy that records the largest DOF move of the steps it is asked to
// limit (ModelProblem::max_step asks every term about every proposed step).
class StepSpy final : public EnergyTerm {
 public:
  explicit StepSpy(double* largest) : largest_(largest) {}
  std::string_view name() const override { return "step_spy"; }
  double evaluate(const VectorXd&, VectorXd*, Triplets*) const override { return 0.0; }
  double max_step(const VectorXd& x0, const VectorXd& x1) const override {
    *largest_ = std::max(*largest_, (x1 - x0).lpNorm<Eigen::Infinity>());
    return 1.0;
  }

 private:
  double* largest_;
};

struct TrustRun {
  bool converged = false;
  int iterations = 0;
  double largest_move = 0.0;  ///< over every proposed pseudo-transient step [mm]
  VectorXd y;
  std::vector<int> free_index;  ///< of the model's full DOFs (Model::free_index)
};

// The one-increment damped inflation of the disc with trust radius `radius`, and `extra`
// among its terms when given.
TrustRun inflate_in_one_increment(
    double radius, const std::shared_ptr<EnergyTerm>& extra = nullptr,
    const std::function<void(const PseudoTransientStep&)>& on_step = {},
    const std::string& step_control = "residual") {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  Scenario scenario = test::inflation_scenario();
  scenario.steps.front().initial_increment = 1.0;
  scenario.steps.front().max_increment = 1.0;
  scenario.steps.front().min_increment = 1.0;  // no cut-back
  scenario.solver.mass_damping = 1e-3;
  scenario.solver.step_trust_radius = radius;
  scenario.solver.step_control = step_control;
  ModelBuild build = build_model(scenario, mesh);
  TrustRun run;
  build.model->add_term(std::make_shared<StepSpy>(&run.largest_move), 1.0, -1, "spy");
  if (extra) build.model->add_term(extra, 1.0, -1, "extra");
  build.stepping.on_step = on_step;
  SolverWorkspace workspace;
  double time = 0.0;
  run.y = build.model->free_part(build.model->reference());
  const StepOutcome outcome =
      run_step(*build.model, build.steps.front(), build.stepping, &workspace, &time, &run.y);
  run.converged = outcome.converged;
  run.iterations = outcome.newton_iterations;
  run.free_index = build.model->free_index();
  return run;
}

// The trust radius bounds every proposed step's largest DOF move, and leaves the
// equilibrium where it was. Without it the same increment proposes a step four times as
// long, so the bound is not met by accident. (Here both take 10 steps: the disc is stiff
// everywhere; the valves' soft free edges are where the radius pays,
// docs/closure_history.md, "Closure benchmark".)
TEST(Protocol, TrustRadiusBoundsEveryPseudoTransientStep) {
  const TrustRun free = inflate_in_one_increment(0.0);
  const double radius = 0.25 * free.largest_move;
  const TrustRun bounded = inflate_in_one_increment(radius);
  ASSERT_TRUE(free.converged && bounded.converged);
  EXPECT_GT(free.largest_move, 1.0);  // mm: the dome rises by millimetres in one step
  EXPECT_LE(bounded.largest_move, radius * (1.0 + 1e-12));
  EXPECT_LT((free.y - bounded.y).lpNorm<Eigen::Infinity>(), 1e-6);
}

// A term that admits once, as contact admits pairs at an iterate: at the first iterate it is
// shown it takes on a load of `kick` [N] on every DOF (energy -kick * sum(x)), which it drops
// when that step is reverted; later iterates admit nothing.
class OneAdmission final : public EnergyTerm {
 public:
  explicit OneAdmission(double kick) : kick_(kick) {}
  std::string_view name() const override { return "one_admission"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets*) const override {
    if (!active_) return 0.0;
    if (grad) grad->array() -= kick_;
    return -kick_ * x.sum();
  }
  bool update_iterate(const VectorXd&) override {
    if (offered_) return false;
    offered_ = active_ = true;
    return true;
  }
  void revert_iterate() override {
    reverted_ = reverted_ || active_;
    active_ = false;
  }
  bool active() const { return active_; }
  bool reverted() const { return reverted_; }

 private:
  double kick_;
  bool offered_ = false, active_ = false, reverted_ = false;
};

// A step that admits is kept although its residual grows past the 4x that rejects other
// steps (the admitted pairs' forces were not in the old residual), but not without bound:
// one that multiplies it by more than 1e3 is a torn mesh, and is retried with more damping
// without its admissions. A kick of 0.1 N a DOF multiplies the first step's residual by
// ~9 (0.29 -> 2.5 N; the disc carries 4.2 N of pressure): kept, and it moves the
// equilibrium; one of 1e6 N (x8e7) is refused, and the equilibrium is the plain
// inflation's. (Without the trust radius the first step itself tears the disc, |r| ~1e138,
// and a step that admitted there was kept before the bound.)
TEST(Protocol, AnAdmittingStepIsKeptUnlessItsResidualExplodes) {
  const double radius = 0.5;  // mm: sane first steps (unbounded, the first tears the disc)
  const TrustRun plain = inflate_in_one_increment(radius);
  const auto small = std::make_shared<OneAdmission>(0.1);
  const TrustRun kept = inflate_in_one_increment(radius, small);
  const auto huge = std::make_shared<OneAdmission>(1e6);
  const TrustRun refused = inflate_in_one_increment(radius, huge);
  ASSERT_TRUE(plain.converged && kept.converged && refused.converged);
  EXPECT_TRUE(small->active());
  EXPECT_FALSE(small->reverted());
  EXPECT_GT((kept.y - plain.y).lpNorm<Eigen::Infinity>(), 1e-4);
  EXPECT_FALSE(huge->active());
  EXPECT_TRUE(huge->reverted());
  EXPECT_LT((refused.y - plain.y).lpNorm<Eigen::Infinity>(), 1e-6);
}

// The step trace (SteppingOptions::on_step, `valveplan-bench-closure --trace-steps`) reports
// every pseudo-transient step as it was taken: one record per Newton iteration, each
// accepted step's trial residual the next step's residual, a rejected step's the same
// iterate again, the trust radius's scale bounding the move, the admission seen; and
// watching leaves the path bit for bit as it was.
TEST(Protocol, TheStepTraceReportsEveryPseudoTransientStepAsTaken) {
  const double radius = 0.5;  // mm
  const TrustRun unwatched = inflate_in_one_increment(radius, std::make_shared<OneAdmission>(0.1));
  std::vector<PseudoTransientStep> steps;
  const TrustRun watched =
      inflate_in_one_increment(radius, std::make_shared<OneAdmission>(0.1),
                               [&](const PseudoTransientStep& step) { steps.push_back(step); });
  ASSERT_TRUE(unwatched.converged && watched.converged);
  EXPECT_EQ(watched.iterations, unwatched.iterations);
  EXPECT_EQ((watched.y - unwatched.y).lpNorm<Eigen::Infinity>(), 0.0);
  ASSERT_EQ(static_cast<int>(steps.size()), watched.iterations);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_TRUE(steps.front().admitted);
  EXPECT_TRUE(steps.front().factorized);  // nothing held yet
  EXPECT_TRUE(steps.back().accepted);
  bool trust_cut = false;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PseudoTransientStep& s = steps[k];
    SCOPED_TRACE(k);
    EXPECT_EQ(s.step, static_cast<int>(k));
    EXPECT_EQ(s.time, 1.0);
    ASSERT_TRUE(s.solved);
    EXPECT_GT(s.damping_factor, 0.0);
    EXPECT_LE(s.trust_scale, 1.0);
    EXPECT_LE(s.step_limit, 1.0);
    EXPECT_LE(s.largest_move * s.trust_scale, radius * (1.0 + 1e-12));
    ASSERT_GE(s.largest_move_dof, 0);
    ASSERT_LT(s.largest_move_dof, static_cast<int>(watched.free_index.size()));
    EXPECT_GE(watched.free_index[s.largest_move_dof], 0);  // a free DOF
    trust_cut = trust_cut || s.trust_scale < 1.0;
    if (k > 0) {
      EXPECT_FALSE(s.admitted);  // OneAdmission admits once
    }
    if (k + 1 == steps.size()) continue;
    const PseudoTransientStep& next = steps[k + 1];
    EXPECT_EQ(next.residual, s.accepted ? s.trial_residual : s.residual);
    EXPECT_NE(next.damping_factor, s.damping_factor);  // the damping follows every step
  }
  EXPECT_TRUE(trust_cut);  // the radius acts on this inflation (see the test above)
}

// The energy step control (StepControl::energy) reaches the equilibrium the residual
// control reaches, and its records are what it judged: every evaluated step descends in the
// quadratic model, every accepted one lowers the energy or the residual, and near the
// equilibrium the energy's change (the membrane's exactly, the follower pressure's by the
// trapezoid rule of its work) is the model's to within 1 %: with the pressure's work of the
// wrong sign or left out, rho is far from 1 there (the pressure does most of the work).
TEST(Protocol, TheEnergyStepControlReachesTheSameEquilibriumAndJudgesByTheEnergy) {
  const double radius = 0.5;  // mm
  const TrustRun by_residual = inflate_in_one_increment(radius);
  std::vector<PseudoTransientStep> steps;
  const TrustRun by_energy = inflate_in_one_increment(
      radius, nullptr, [&](const PseudoTransientStep& step) { steps.push_back(step); }, "energy");
  ASSERT_TRUE(by_residual.converged && by_energy.converged);
  EXPECT_LT((by_energy.y - by_residual.y).lpNorm<Eigen::Infinity>(), 1e-6);
  ASSERT_EQ(static_cast<int>(steps.size()), by_energy.iterations);
  int close_steps = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PseudoTransientStep& s = steps[k];
    SCOPED_TRACE(k);
    ASSERT_TRUE(s.solved);
    EXPECT_GT(s.trust_radius, 0.0);
    ASSERT_TRUE(std::isfinite(s.predicted_change));
    if (!std::isfinite(s.energy_change)) {  // not evaluated: an ascent direction
      EXPECT_FALSE(s.accepted);
      EXPECT_GE(s.predicted_change, 0.0);
      continue;
    }
    EXPECT_LT(s.predicted_change, 0.0);
    if (s.accepted) {
      EXPECT_TRUE(s.energy_change < 0.0 || s.trial_residual <= s.residual);
    }
    if (s.accepted && s.residual < 1e-3 * steps.front().residual &&
        std::abs(s.predicted_change) > 1e-12) {
      ++close_steps;
      EXPECT_NEAR(s.energy_change / s.predicted_change, 1.0, 1e-2);
    }
  }
  EXPECT_GE(close_steps, 1);
}

// A term whose filter, when it admits, adds a constant 1e3 N mm to the energy and no force:
// the iterate and the candidate are then compared under the same filter
// (EnergyTerm::has_iterate_filter), so the first step's energy change is the one without the
// term, not 1e3 higher, and the equilibrium is the same.
class ConstantAdmission final : public EnergyTerm {
 public:
  std::string_view name() const override { return "constant_admission"; }
  double evaluate(const VectorXd&, VectorXd*, Triplets*) const override {
    return active_ ? 1e3 : 0.0;
  }
  bool update_iterate(const VectorXd&) override {
    if (active_) return false;
    return active_ = true;
  }
  void revert_iterate() override { active_ = false; }
  bool has_iterate_filter() const override { return true; }

 private:
  bool active_ = false;
};

TEST(Protocol, TheEnergyStepControlComparesStatesUnderTheSameFilter) {
  const double radius = 0.5;  // mm
  std::vector<PseudoTransientStep> plain_steps, steps;
  const TrustRun plain = inflate_in_one_increment(
      radius, nullptr, [&](const PseudoTransientStep& s) { plain_steps.push_back(s); }, "energy");
  const TrustRun admitting = inflate_in_one_increment(
      radius, std::make_shared<ConstantAdmission>(),
      [&](const PseudoTransientStep& s) { steps.push_back(s); }, "energy");
  ASSERT_TRUE(plain.converged && admitting.converged);
  ASSERT_FALSE(plain_steps.empty() || steps.empty());
  EXPECT_TRUE(steps.front().admitted);
  ASSERT_TRUE(std::isfinite(plain_steps.front().energy_change));
  EXPECT_NEAR(steps.front().energy_change, plain_steps.front().energy_change, 1e-9);
  EXPECT_LT((admitting.y - plain.y).lpNorm<Eigen::Infinity>(), 1e-6);
}

// A negative spring on every out-of-plane DOF, -c/2 (z - Z)^2: on the flat disc nothing
// else resists out of plane but the pseudo-inertia, so the tangent is indefinite there and
// the first directions can ascend; the inflated dome's membrane tension outweighs it, so
// the equilibrium is still unique.
class OutOfPlaneAntiSpring final : public EnergyTerm {
 public:
  OutOfPlaneAntiSpring(double c, VectorXd reference) : c_(c), reference_(std::move(reference)) {}
  std::string_view name() const override { return "out_of_plane_anti_spring"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override {
    double energy = 0.0;
    for (int i = 2; i < static_cast<int>(x.size()); i += 3) {
      const double u = x[i] - reference_[i];
      energy -= 0.5 * c_ * u * u;
      if (grad) (*grad)[i] -= c_ * u;
      if (hess) hess->emplace_back(i, i, -c_);
    }
    return energy;
  }

 private:
  double c_;
  VectorXd reference_;
};

// The energy control rejects a direction that ascends in its quadratic model before
// evaluating it, raises the damping at least 4x, and still reaches the residual control's
// equilibrium. With c = 0.01 N/mm it meets one such direction (the residual control takes
// 23 steps, the energy control 11); without the check that direction would be evaluated and
// carry an energy change.
TEST(Protocol, TheEnergyStepControlRejectsAscentDirectionsUnevaluated) {
  const Mesh mesh = disc_mesh(10.0, 4, ElementShape::quad);
  VectorXd reference(3 * mesh.nodes.size());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) reference.segment<3>(3 * n) = mesh.nodes[n];
  const auto anti_spring = std::make_shared<OutOfPlaneAntiSpring>(0.01, reference);
  const double radius = 0.5;  // mm
  const TrustRun by_residual = inflate_in_one_increment(radius, anti_spring);
  std::vector<PseudoTransientStep> steps;
  const TrustRun by_energy = inflate_in_one_increment(
      radius, anti_spring, [&](const PseudoTransientStep& s) { steps.push_back(s); }, "energy");
  ASSERT_TRUE(by_residual.converged && by_energy.converged);
  EXPECT_LT((by_energy.y - by_residual.y).lpNorm<Eigen::Infinity>(), 1e-6);
  int ascents = 0;
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    const PseudoTransientStep& s = steps[k];
    if (!s.solved || std::isfinite(s.energy_change)) continue;
    SCOPED_TRACE(k);
    ++ascents;
    EXPECT_GE(s.predicted_change, 0.0);
    EXPECT_FALSE(s.accepted);
    EXPECT_EQ(steps[k + 1].residual, s.residual);  // the same iterate again
    EXPECT_GE(steps[k + 1].damping_factor, 4.0 * s.damping_factor);
  }
  EXPECT_GE(ascents, 1);
}

}  // namespace
}  // namespace valveplan::fem
