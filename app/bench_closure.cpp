// Benchmark (not a test): closure of a built-in valve (default builtin:prolapse, default
// mesh) to 100 mmHg with leaflet contact, through the same scenario completion and model
// builder as `valveplan simulate`. Prints wall time, increments, Newton iterations, the
// time shares of the energy terms, contact search, sparse assembly and factorization, and
// the time of each clinical metric. Never fails on time.
//   valveplan-bench-closure [--valve builtin:prolapse] [--mesh-size 1.0] [--damping C]
//                           [--increment DT] [--rounds N] [--log on]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fem/solver/model_builder.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace {

using namespace valveplan::fem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(1);
  std::string valve_name = "builtin:prolapse";
  double mesh_size = 1.0, damping = -1.0, increment = -1.0;
  int rounds = -1;
  bool log = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--valve") valve_name = value;
    if (key == "--mesh-size") mesh_size = std::stod(value);
    if (key == "--damping") damping = std::stod(value);
    if (key == "--increment") increment = std::stod(value);
    if (key == "--rounds") rounds = std::stoi(value);
    if (key == "--log") log = value == "on";
  }
  Scenario scenario;
  ValveSpec spec;
  spec.source = valve_name;
  spec.builtin = true;
  spec.generator.mesh_size = mesh_size;
  scenario.valve = spec;
  scenario.contact.enabled = true;
  scenario.metrics.enabled = true;
  scenario.steps.emplace_back();
  if (damping >= 0.0) scenario.solver.mass_damping = damping;
  if (increment > 0.0) scenario.steps.back().initial_increment = increment;

  const auto start = std::chrono::steady_clock::now();
  const ValveModel valve = load_valve(scenario);
  scenario = complete_valve_scenario(scenario, valve);
  validate_scenario(scenario, valve.mesh);
  ModelBuild build = build_model(scenario, valve.mesh);
  if (rounds > 0) build.stepping.max_inertia_rounds = rounds;
  const double setup = seconds_since(start);
  Timings timings;
  build.stepping.timings = &timings;
  if (log)
    build.stepping.on_attempt = [&](const IncrementRecord& r) {
      double shortest = 1.0;
      for (double a : r.newton.step_lengths) shortest = std::min(shortest, a);
      std::printf("  t %.5f dt %.2e %s: %d Newton (%d rounds), |r| %.2e, shortest step %.2e, "
                  "%s [%.1f s]\n",
                  r.time, r.increment, r.accepted ? "accepted" : "CUT", r.iterations, r.rounds,
                  r.newton.residual, shortest, r.newton.message.c_str(), seconds_since(start));
      std::fflush(stdout);
    };
  SolverWorkspace workspace;
  workspace.linear_solver.set_timings(&timings);
  double time = 0.0;
  VectorXd y = build.model->free_part(build.model->reference());
  int iterations = 0, increments = 0, failed = 0;
  bool converged = true;
  for (const StepDefinition& step : build.steps) {
    const StepOutcome outcome =
        run_step(*build.model, step, build.stepping, &workspace, &time, &y);
    iterations += outcome.newton_iterations;
    increments += outcome.accepted_increments;
    failed += outcome.failed_increments;
    converged = converged && outcome.converged;
    if (!outcome.converged) std::printf("  step failed: %s\n", outcome.message.c_str());
  }
  const double wall = seconds_since(start);
  std::printf(
      "closure of %s (mesh size %.2f mm): %d nodes, %d shells, %d chords, %d free DOFs, "
      "%d thread(s)\n",
      valve_name.c_str(), mesh_size, valve.mesh.node_count(),
      static_cast<int>(valve.mesh.shells.size()), static_cast<int>(valve.mesh.springs.size()),
      build.model->free_count(), omp_get_max_threads());
  std::printf("  %s  wall %.2f s (setup %.2f s)  increments %d (+%d cut back)  Newton %d\n",
              converged ? "converged" : "FAILED", wall, setup, increments, failed, iterations);
  std::printf("  shares:");
  for (const auto& [name, seconds] : timings.term_seconds)
    std::printf(" %s %.0f%%", name.c_str(), 100.0 * seconds / wall);
  std::printf(
      " | step limit (contact search) %.0f%% | sparse assembly %.0f%% | factorization %.0f%% "
      "(%d) | solves %.0f%% | %d evaluations\n",
      100.0 * timings.step_limit_seconds / wall, 100.0 * timings.sparse_assembly_seconds / wall,
      100.0 * timings.factorization_seconds / wall, timings.factorizations,
      100.0 * timings.solve_seconds / wall, timings.evaluations);
  return converged ? 0 : 1;
}
