// Benchmark (not a test): inflation of the clamped Lee-Sacks disc to 100 mmHg at three
// resolutions up to ~20,000 quads. Prints wall and process CPU time, Newton iterations and
// the time shares (and seconds) of the energy terms, sparse assembly and the linear solver.
// Never fails on time.
//   valveplan-bench-inflation [--shape quad|triangle] [--divisions 10,20,41]
//                             [--damping C] [--increment DT] [--contact on|off]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/benchmark_arguments.hpp"
#include "app/timing_report.hpp"
#include "fem/core/shape_meshes.hpp"
#include "fem/solver/model_builder.hpp"

namespace {

using namespace valveplan::fem;
using valveplan::app::print_time_shares;

Scenario inflation_scenario(double damping, double increment, bool contact) {
  Scenario s;
  BoundarySpec rim;
  rim.node_set = "rim";
  s.boundaries.push_back(rim);
  PressureSpec p;
  p.value_kpa = 13.332;
  s.pressure = p;
  StepSpec step;
  step.name = "inflate";
  step.initial_increment = increment;
  step.max_increment = std::max(0.5, increment);
  s.steps.push_back(step);
  s.solver.mass_damping = damping;
  // Self-contact of the membrane: no pair is admissible on a convex cap (in-plane pairs
  // fail the normal test), so this measures the cost of the contact search itself.
  s.contact.enabled = contact;
  return s;
}

void run(int divisions, ElementShape shape, double damping, double increment, bool contact) {
  const Mesh mesh = disc_mesh(10.0, divisions, shape);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  ModelBuild build = build_model(inflation_scenario(damping, increment, contact), mesh);
  Timings timings;
  build.stepping.timings = &timings;
  SolverWorkspace workspace;
  workspace.linear_solver().set_timings(&timings);
  double time = 0.0;
  VectorXd y = build.model->free_part(build.model->reference());
  int iterations = 0, increments = 0;
  bool converged = true;
  for (const auto& step : build.steps) {
    const StepOutcome outcome = run_step(*build.model, step, build.stepping, &workspace, &time, &y);
    iterations += outcome.newton_iterations;
    increments += outcome.accepted_increments;
    converged = converged && outcome.converged;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const VectorXd x = build.model->full_state(y, time);
  const double apex = x[3 * mesh.node_sets.at("center").front() + 2];
  std::printf(
      "%-8s %6d elements %7d DOFs  %s  wall %7.2f s (cpu %.2f s)  increments %2d  Newton %3d  "
      "apex %.5f mm\n",
      shape == ElementShape::quad ? "quad" : "triangle", static_cast<int>(mesh.shells.size()),
      build.model->free_count(), converged ? "converged" : "FAILED   ", wall, cpu, increments,
      iterations, apex);
  print_time_shares(timings, wall, "         ");
}

std::vector<int> parse_list(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    values.push_back(valveplan::app::benchmark_integer("--divisions", item));
  return values;
}

}  // namespace

int run_benchmark(int argc, char** argv) {
  std::vector<int> divisions{10, 20, 41};  // 1,200 / 4,800 / 20,172 quads
  std::vector<ElementShape> shapes{ElementShape::quad};
  double damping = 0.0, increment = 1.0;
  bool contact = false;
  if (const std::optional<int> code = valveplan::app::check_benchmark_arguments(
          argc, argv, {"--divisions", "--damping", "--contact", "--increment", "--shape"},
          "valveplan-bench-inflation",
          "usage: valveplan-bench-inflation [--shape quad|triangle] [--divisions 10,20,41]\n"
          "  [--damping C] [--increment DT] [--contact on|off]\n"))
    return *code;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--divisions") divisions = parse_list(value);
    if (key == "--damping") damping = valveplan::app::benchmark_number(key, value);
    if (key == "--contact") contact = value == "on";
    if (key == "--increment") increment = valveplan::app::benchmark_number(key, value);
    if (key == "--shape")
      shapes = {value == "triangle" ? ElementShape::triangle : ElementShape::quad};
  }
  std::printf(
      "inflation of a clamped Lee-Sacks disc (R = 10 mm, h = 0.396 mm) to 100 mmHg%s, %d "
      "thread(s)\n",
      contact ? ", with self-contact" : "", omp_get_max_threads());
  for (ElementShape shape : shapes)
    for (int d : divisions) run(d, shape, damping, increment, contact);
  return 0;
}

// As the valveplan program (app/process_settings.hpp); a value that is not a number ends
// the benchmark with its reason (exit 2).
int main(int argc, char** argv) {
  return valveplan::app::benchmark_main("valveplan-bench-inflation", argc, argv, run_benchmark);
}
