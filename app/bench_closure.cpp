// Benchmark (not a test): closure of a built-in valve (default builtin:prolapse, default
// mesh) to 100 mmHg with leaflet contact, through the same scenario completion and model
// builder as `valveplan simulate`. Prints wall time, increments, Newton iterations, the
// time shares of the energy terms, contact search, sparse assembly and factorization, and
// the time of each clinical metric. Never fails on time.
//   valveplan-bench-closure [--valve builtin:prolapse] [--mesh-size 1.0] [--damping C]
//                           [--increment DT] [--rounds N] [--log on] [--log-every N] [--out DIR]
//                           [--samples N] [--set "generator_key = value"]...
//                           [--save-state FILE] [--load-state FILE] [--roa-variants on]
//                           [--pairs points|elements] [--held-factor N]
//                           [--scenario FILE] [--trace-steps FILE] [--coarse H]...
//                           [--start-state FILE] [--start-history on|off] [--repeat N]
// --samples N (N > 1) closes the valve N - 1 more times with the pseudo-inertia scale moved
// by -1 %, +1 %, -2 %, +2 %, ...: a parameter of the path only (every reported state is a
// static equilibrium), so the spread of the closed state and of the step count over the
// samples is the run-to-run scatter a change must beat (README, "How much the closed state
// depends on the path").
// Every run prints the coaptation gap on cuts, an orifice estimate independent of the ROA
// (fem/metrics/coaptation_gap.hpp). --roa-variants on also prints the ROA with the metric's
// own parameters moved (patch h/2 and 2h, shrink step 0.3 and 0.8, 17 rays per cone).
// --save-state FILE writes the closed run, when it converged, as a result file (result.h5's format,
// fem/io/result_writer.hpp: the closed state and the terms' history in /restart, so
// `valveplan simulate --start FILE` reads it too; --out DIR writes the same as DIR/result.h5
// with the summary); --load-state FILE (a result file, or a folder holding result.h5, of the
// same valve and mesh) skips the closure and prints those two for its last state (or, with
// FILE = reference, for the open reference).
// --scenario FILE closes that scenario (a valve scenario, docs/scenario.md) instead of the
// one --valve, --mesh-size and --set write. Every run prints how its pseudo-transient steps
// went (how many the step limits and the trust radius cut, how many ran at a damping factor
// above 3, were rejected, admitted contact pairs, factorized); --trace-steps FILE writes
// every step as a CSV row (fem/solver/protocol.hpp, PseudoTransientStep).
// --pairs sets the contact pair selection ([contact] pairs, docs/scenario.md);
// --held-factor N the GMRES iterations a step may spend with the held factorization
// ([solver] held_factor_iterations).
// --coarse H (repeatable, coarsest first) is mesh sequencing, a probe: the same scenario
// is closed at mesh size H, its closed state carried to the next level's mesh
// (fem/valve/state_transfer.hpp) and solved there from it at full load (SimulationStart at
// the last step's end), down to the benchmarked mesh. The wall counts every level; the
// time shares and the step summary are the last level's. It reaches the ramp's
// equilibrium, in no fewer steps (docs/closure_history.md, "Closure benchmark, 2026-12-24").
// --start-state FILE solves the closure at full load from the last state of a result file
// (--save-state, --out, or `valveplan simulate`) of the same valve and mesh instead
// (SimulationStart, fem/io/restart_reader.hpp), with the terms' history written with it
// (/restart: the contact pair filter the state was solved under), or, with --start-history
// off, with that history formed anew at the state: from the closed state itself this
// measures what a warm start costs with and without the filter carried.
// --repeat N (N > 1) runs the same closure N - 1 more times (from the same start, if any),
// each with the linear solver the run before left (simulate's `linear_solver`: its ordering,
// its place on the shift ladder, its last factor): what each evaluation of an optimizer that
// keeps one solver per thread costs, e.g. `--start-state closed.h5 --set "..." --repeat 3`.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/benchmark_arguments.hpp"
#include "app/timing_report.hpp"
#include "fem/io/provenance.hpp"
#include "fem/io/restart_reader.hpp"
#include "fem/io/result_writer.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/io/vtk_writer.hpp"
#include "fem/metrics/coaptation_gap.hpp"
#include "fem/metrics/contact_area_map.hpp"
#include "fem/metrics/surface_intersections.hpp"
#include "fem/solver/linear_solver.hpp"
#include "fem/solver/model_builder.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/state_transfer.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace {

using namespace valveplan::fem;
using valveplan::app::benchmark_integer;
using valveplan::app::benchmark_number;
using valveplan::app::print_linear_algebra;
using valveplan::app::print_time_shares;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Where a step's largest move is: the node's metrics region (the first, in name order, of
// the regions whose shells hold it: the segment or commissure) and its grid row (0 at the
// annulus, M at the free edge; -1 for an imported valve not laid out as the grid).
struct NodePlaces {
  std::vector<std::string> region;
  std::vector<int> row;
  int rows = 0;  ///< M
};

NodePlaces node_places(const ValveModel& valve, const ClinicalMetricsOptions& options) {
  const Mesh& mesh = valve.mesh;
  NodePlaces places;
  places.region.assign(mesh.node_count(), "");
  places.row.assign(mesh.node_count(), -1);
  for (const auto& [name, shells] : options.regions)
    for (const int shell : shells)
      for (const int node : mesh.shells[shell].nodes)
        if (places.region[node].empty()) places.region[node] = name;
  places.rows = valve.radial_divisions;
  if (valve.circumferential_divisions > 0)
    for (int i = 0; i < valve.circumferential_divisions; ++i)
      for (int j = 0; j <= valve.radial_divisions; ++j) places.row[valve.leaflet_node(i, j)] = j;
  return places;
}

int node_of(const PseudoTransientStep& step, const NodePlaces& places) {
  const int node = step.largest_move_dof / 3;
  return step.largest_move_dof >= 0 && node < static_cast<int>(places.row.size()) ? node : -1;
}

// How the pseudo-transient steps went: what cut them and at what damping, and where the
// largest moves of the directions the trust radius cut are.
void print_step_summary(const std::vector<PseudoTransientStep>& steps, const NodePlaces& places) {
  int accepted = 0, limited = 0, trusted = 0, damped = 0, admitted = 0, factorized = 0;
  int free_edge = 0, near_edge = 0;
  std::map<std::string, int> trusted_by_region;
  for (const PseudoTransientStep& s : steps) {
    accepted += s.accepted;
    limited += s.solved && s.step_limit < 1.0;
    trusted += s.solved && s.trust_scale < 1.0;
    damped += s.damping_factor > 3.0;
    admitted += s.accepted && s.admitted;
    factorized += s.factorized;
    const int node = node_of(s, places);
    if (!s.solved || s.trust_scale >= 1.0 || node < 0) continue;
    ++trusted_by_region[places.region[node].empty() ? "other" : places.region[node]];
    if (places.row[node] >= 0) {
      free_edge += places.row[node] == places.rows;
      near_edge += places.row[node] >= places.rows - 2;
    }
  }
  std::printf(
      "  pseudo-transient steps: %zu (%d accepted, %zu rejected) | cut by the step limits %d, "
      "by the trust radius %d | damping factor > 3 on %d | accepted admitting pairs %d | "
      "factorized %d\n",
      steps.size(), accepted, steps.size() - static_cast<std::size_t>(accepted), limited, trusted,
      damped, admitted, factorized);
  std::printf(
      "    trust-radius cuts, the largest move's node: on the free edge %d, within 2 rows "
      "of it %d | by region:",
      free_edge, near_edge);
  for (const auto& [region, count] : trusted_by_region)
    std::printf(" %s %d", region.c_str(), count);
  std::printf("\n");
}

// --trace-steps: one CSV row per pseudo-transient step, with where its largest move is.
bool write_step_trace(const std::vector<PseudoTransientStep>& steps, const NodePlaces& places,
                      const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) return false;
  std::fprintf(file,
               "time,step,residual,trial_residual,damping_factor,largest_move_mm,"
               "largest_move_node,region,row,trust_scale,step_limit,admitted,factorized,"
               "gmres_iterations,solved,accepted,trust_radius_mm,predicted_change_nmm,"
               "energy_change_nmm\n");
  for (const PseudoTransientStep& s : steps) {
    const int node = node_of(s, places);
    std::fprintf(
        file, "%.6g,%d,%.6e,%.6e,%.6g,%.6g,%d,%s,%d,%.6g,%.6g,%d,%d,%d,%d,%d,%.6g,%.6e,%.6e\n",
        s.time, s.step, s.residual, s.trial_residual, s.damping_factor, s.largest_move, node,
        node >= 0 ? places.region[node].c_str() : "", node >= 0 ? places.row[node] : -1,
        s.trust_scale, s.step_limit, s.admitted, s.factorized, s.gmres_iterations, s.solved,
        s.accepted, s.trust_radius, s.predicted_change, s.energy_change);
  }
  return std::fclose(file) == 0;
}

// One closure's outcome, for --samples.
struct Sample {
  double damping = 0.0;
  bool converged = false;
  double wall = 0.0;
  int newton = 0;
  int increments = 0;  ///< accepted
  int cutbacks = 0;
  double roa = 0.0, ca = 0.0, s1 = 0.0;
};

Sample sample_of(const SimulationResult& result, double damping) {
  Sample s;
  s.damping = damping;
  s.converged = result.converged;
  s.wall = result.wall_seconds;
  s.newton = result.newton_iterations;
  for (const StepReport& step : result.steps) {
    s.increments += step.increments;
    s.cutbacks += step.failed_increments;
  }
  if (!result.metrics.empty()) {
    const ClinicalMetrics& m = result.metrics.back();
    s.roa = m.roa.area_cm2;
    s.ca = m.contact.area_cm2;
    s.s1 = m.s1_p95_kpa;
  }
  return s;
}

void print_sample(const Sample& s) {
  std::printf("    damping %.6g: %s, %d Newton (%d cut back), %.1f s, ROA %.4f, CA %.4f, S1 %.1f\n",
              s.damping, s.converged ? "converged" : "FAILED", s.newton, s.cutbacks, s.wall, s.roa,
              s.ca, s.s1);
}

// "name: min / median / max" of `values`, each printed with `format`.
void print_spread(const char* name, std::vector<double> values, const char* format) {
  std::sort(values.begin(), values.end());
  std::printf("    %s: ", name);
  std::printf(format, values.front());
  std::printf(" / ");
  std::printf(format, values[values.size() / 2]);
  std::printf(" / ");
  std::printf(format, values.back());
  std::printf(" (min / median / max)\n");
}

// The contact map of each commissural leaflet and two columns either side, one character
// per shell (rows from the annulus down to the free edge; ' ' none, '.' < 1/3, 'o' < 2/3,
// '#' more of its area in contact), to see how much of each commissure's fold is in contact.
void print_fold_maps(const ValveModel& valve, const ContactAreaResult& map) {
  const int n = valve.circumferential_divisions, m = valve.radial_divisions;
  if (n <= 0 || m <= 0) return;
  for (const char* name : {"commissural_anterolateral", "commissural_posteromedial"}) {
    const auto found = valve.mesh.shell_sets.find(name);
    if (found == valve.mesh.shell_sets.end()) continue;
    std::vector<int> columns;
    for (const int shell : found->second)
      if (shell < n) columns.push_back(shell);
    if (columns.empty()) continue;
    std::sort(columns.begin(), columns.end());
    // Columns in order around, across the wrap at s = 0 (the posteromedial one straddles it).
    int first = columns.front();
    for (size_t k = 1; k < columns.size(); ++k)
      if (columns[k] - columns[k - 1] > 1) first = columns[k];
    const int count = static_cast<int>(columns.size());
    std::printf("    fold map %s (%d columns, %d rows):\n", name, count, m);
    for (int j = 0; j < m; ++j) {
      std::printf("      |");
      for (int k = -2; k < count + 2; ++k) {
        const int i = ((first + k) % n + n) % n;
        const double f = map.element_contact_fraction[j * n + i];
        std::printf("%c", f <= 0.0 ? ' ' : f < 1.0 / 3.0 ? '.' : f < 2.0 / 3.0 ? 'o' : '#');
      }
      std::printf("|\n");
    }
  }
}

/// The metrics' coaptation gap (fem/metrics/coaptation_gap.hpp; for valves the anterior
/// against the posterior and commissural leaflets, commissure to commissure): an orifice
/// estimate independent of the ROA's wrap and rays, with the open cuts 1 mm apart in the
/// valve frame.
void print_coaptation_gap(const ValveModel& valve, const CoaptationGapProfile& gap) {
  double widest = 0.0;
  for (const CoaptationCut& cut : gap.cuts) widest = std::max(widest, cut.gap);
  std::printf(
      "    coaptation gap on %zu cuts: %.4f cm^2, open over %.1f mm, widest %.2f mm "
      "(%.3f s)\n",
      gap.cuts.size(), gap.area_cm2, gap.open_length, widest, gap.seconds);
  for (std::size_t k = 0; k < gap.cuts.size(); k += 10) {
    const CoaptationCut& cut = gap.cuts[k];
    if (cut.gap <= 0.0) continue;
    const Vec3 a = valve.landmarks.frame.to_local(cut.point_a);
    const Vec3 b = valve.landmarks.frame.to_local(cut.point_b);
    std::printf(
        "      s %.1f mm: gap %.2f mm between A (%.1f, %.1f, %.1f) and P (%.1f, %.1f, "
        "%.1f)\n",
        cut.position, cut.gap, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  }
}

/// The ROA at x with the metric's own numerical parameters moved: how much of it is the
/// method's (README, "The ROA metric").
void print_roa_variants(const ValveModel& valve, const Scenario& scenario, const VectorXd& x) {
  const ClinicalMetricsOptions base = metrics_options(scenario, valve.mesh);
  for (int v = 0; v < 6; ++v) {
    RoaOptions o = base.roa;
    const char* name = "defaults";
    if (v == 1) o.resolution = 0.5 * base.thickness, name = "patch h/2";
    if (v == 2) o.resolution = 2.0 * base.thickness, name = "patch 2h";
    if (v == 3) o.step_fraction = 0.3, name = "beta 0.3";
    if (v == 4) o.step_fraction = 0.8, name = "beta 0.8";
    if (v == 5) o.rays_per_side = 17, name = "17 rays";
    const RoaResult r = regurgitant_orifice_area(valve.mesh, x, base.leaflet_shells,
                                                 base.annulus_loop, base.thickness, o);
    const Vec3 d = r.regions.empty()
                       ? Vec3::Zero()
                       : Vec3(valve.landmarks.frame.axes.transpose() * r.regions[0].direction);
    std::printf(
        "    ROA, %-9s %.4f cm^2, %zu region(s), %d seeds, wrap %d%s, %.2f s, D (%.2f, "
        "%.2f, %.2f)\n",
        name, r.area_cm2, r.regions.size(), r.seed_cells, r.shrink.iterations,
        r.shrink.converged ? "" : " NOT CONVERGED", r.seconds, d.x(), d.y(), d.z());
  }
}

}  // namespace

// Mesh sequencing (--coarse): closes `written` at each of `sizes` in turn, each level from
// the one before carried to its mesh, and returns the last level's closed state carried to
// `valve` (scenario `completed`) as the start of its solve at full load. Prints a line per
// level. A level that fails ends the sequence with the last closed state it reached; none
// closed: no start (the closure runs as without --coarse).
std::optional<SimulationStart> close_coarse_levels(const Scenario& written,
                                                   const std::vector<double>& sizes,
                                                   const ValveModel& valve,
                                                   const Scenario& completed) {
  std::optional<ValveModel> previous;
  VectorXd previous_state;
  auto start_on = [&](const ValveModel& next, const Scenario& next_scenario) {
    SimulationStart carried;
    carried.positions = transfer_grid_state(*previous, previous_state, next);
    carried.time = next_scenario.steps.back().end_time;
    std::printf("    carried to %d nodes: %zu crossing shell pairs\n", next.mesh.node_count(),
                shell_intersections(next.mesh, carried.positions).size());
    return carried;
  };
  for (const double size : sizes) {
    Scenario level = written;
    level.valve->generator.mesh_size = size;
    ValveModel level_valve = load_valve(level);
    level = complete_valve_scenario(level, level_valve);
    validate_scenario(level, level_valve.mesh);
    const auto level_start = std::chrono::steady_clock::now();
    std::optional<SimulationStart> from;
    if (previous) from = start_on(level_valve, level);
    const SimulationResult closed = simulate(level, level_valve.mesh, {}, from ? &*from : nullptr);
    std::printf("  level %.2f mm (%d nodes): %s, Newton %d, %.2f s\n", size,
                level_valve.mesh.node_count(), closed.converged ? "converged" : "FAILED",
                closed.newton_iterations, seconds_since(level_start));
    if (!closed.converged) break;
    previous = std::move(level_valve);
    previous_state = closed.positions.back();
  }
  if (!previous) return std::nullopt;
  return start_on(valve, completed);
}

int run_benchmark(int argc, char** argv) {
  std::string valve_name = "builtin:prolapse";
  double mesh_size = 1.0, damping = -1.0, increment = -1.0;
  int rounds = -1, log_every = 50, samples = 1, held_factor = -1, repeat = 1;
  bool log = false;
  std::string out, settings, save_state, load_state, pairs, scenario_file, trace_file;
  std::string start_state;
  bool start_history = true;
  bool valve_or_mesh_given = false;
  bool roa_variants = false;
  bool fold_map = false;
  std::vector<double> coarse_sizes;
  const std::string usage =
      "usage: valveplan-bench-closure [--valve NAME] [--mesh-size MM] [--damping C]\n"
      "  [--increment DT] [--rounds N] [--log on|off] [--log-every N] [--out DIR]\n"
      "  [--samples N] [--set \"generator_key = value\"]... [--save-state FILE]\n"
      "  [--load-state FILE] [--roa-variants on|off] [--fold-map on|off]\n"
      "  [--pairs points|elements] [--held-factor N] [--scenario FILE]\n"
      "  [--trace-steps FILE] [--coarse H]... [--start-state FILE] [--start-history on|off]\n"
      "  [--repeat N]\n"
      "  (see the file comment)\n";
  if (const std::optional<int> code = valveplan::app::check_benchmark_arguments(
          argc, argv,
          {"--valve",         "--mesh-size",  "--damping",      "--increment", "--rounds",
           "--log",           "--log-every",  "--out",          "--samples",   "--set",
           "--save-state",    "--load-state", "--roa-variants", "--fold-map",  "--pairs",
           "--held-factor",   "--scenario",   "--trace-steps",  "--coarse",    "--start-state",
           "--start-history", "--repeat"},
          "valveplan-bench-closure", usage))
    return *code;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--valve") valve_name = value;
    if (key == "--mesh-size") mesh_size = benchmark_number(key, value);
    if (key == "--valve" || key == "--mesh-size" || key == "--set") valve_or_mesh_given = true;
    if (key == "--scenario") scenario_file = value;
    if (key == "--trace-steps") trace_file = value;
    if (key == "--damping") damping = benchmark_number(key, value);
    if (key == "--increment") increment = benchmark_number(key, value);
    if (key == "--rounds") rounds = benchmark_integer(key, value);
    if (key == "--log") log = value == "on";
    if (key == "--log-every") log_every = std::max(1, benchmark_integer(key, value));
    if (key == "--out") out = value;
    if (key == "--samples") samples = std::max(1, benchmark_integer(key, value));
    if (key == "--set") settings += value + "\n";
    if (key == "--save-state") save_state = value;
    if (key == "--load-state") load_state = value;
    if (key == "--roa-variants") roa_variants = value == "on";
    if (key == "--fold-map") fold_map = value == "on";
    if (key == "--pairs") pairs = value;
    if (key == "--held-factor") held_factor = benchmark_integer(key, value);
    if (key == "--coarse") coarse_sizes.push_back(benchmark_number(key, value));
    if (key == "--start-state") start_state = value;
    if (key == "--start-history") start_history = value == "on";
    if (key == "--repeat") repeat = std::max(1, benchmark_integer(key, value));
  }
  if (!start_state.empty() && !coarse_sizes.empty()) {
    std::fprintf(stderr, "valveplan-bench-closure: --start-state excludes --coarse\n%s",
                 usage.c_str());
    return 2;
  }
  if (!scenario_file.empty() && valve_or_mesh_given) {
    std::fprintf(stderr,
                 "valveplan-bench-closure: --scenario replaces --valve, --mesh-size "
                 "and --set\n%s",
                 usage.c_str());
    return 2;
  }
  // The scenario a user would write, read by the same reader; its text, with the command
  // line (options the scenario cannot hold among them), is the result files' provenance.
  const std::string composed = "valve = \"" + valve_name +
                               "\"\n[generator]\nmesh_size = " + std::to_string(mesh_size) + "\n" +
                               settings;
  // A --scenario file that cannot be read or is not a valid scenario ends the benchmark
  // with its reason (exit 2, benchmark_main), as `valveplan simulate` would refuse it.
  const std::string given = scenario_file.empty() ? composed : read_scenario_text(scenario_file);
  Scenario scenario =
      parse_scenario(given, scenario_file.empty() ? "bench_closure.toml" : scenario_file);
  std::string scenario_text = "# valveplan-bench-closure";
  for (int i = 1; i < argc; ++i) scenario_text += std::string(" ") + argv[i];
  scenario_text += "\n" + given;
  if (!scenario_file.empty()) {
    if (!scenario.valve) {
      std::fprintf(stderr, "valveplan-bench-closure: %s is not a valve scenario (no `valve`)\n",
                   scenario_file.c_str());
      return 2;
    }
    valve_name = scenario_file;
    mesh_size = scenario.valve->generator.mesh_size;
  }
  if (damping >= 0.0) scenario.solver.mass_damping = damping;
  if (!pairs.empty()) scenario.contact.pairs = pairs;
  if (held_factor >= 0) scenario.solver.held_factor_iterations = held_factor;
  if (increment > 0.0) scenario.steps.back().initial_increment = increment;
  const auto start = std::chrono::steady_clock::now();
  const Scenario written = scenario;  // before the valve defaults (each level fills its own)
  const ValveModel valve = load_valve(scenario);
  scenario = complete_valve_scenario(scenario, valve);
  validate_scenario(scenario, valve.mesh);
  Timings timings;
  SimulationHooks hooks;
  hooks.timings = &timings;
  if (log)
    hooks.on_attempt = [&](const IncrementRecord& r) {
      // How the steps went: how many the contact step limit shortened, their median length,
      // and where the residual stood every `log_every` (50) accepted steps.
      const std::vector<double>& lengths = r.newton.step_lengths;
      std::vector<double> shortened;
      for (const double a : lengths)
        if (a < 1.0) shortened.push_back(a);
      std::sort(shortened.begin(), shortened.end());
      if (r.support_share)  // a share of a warm start's support move, at the start's time
        std::printf("  support move to %.5f of the start's (share %.2e)", *r.support_share,
                    r.increment);
      else
        std::printf("  t %.5f dt %.2e", r.time, r.increment);
      std::printf(
          " %s: %d Newton (%d rounds, %zu accepted, %zu shortened, median "
          "%.2g), |r| %.2e %s [%.1f s]\n",
          r.accepted ? "accepted" : "CUT", r.iterations, r.rounds, lengths.size(), shortened.size(),
          shortened.empty() ? 1.0 : shortened[shortened.size() / 2], r.newton.residual,
          r.newton.message.c_str(), seconds_since(start));
      std::printf("    |r|:");
      const std::vector<double>& history = r.newton.residual_history;
      for (std::size_t k = 0; k < history.size(); k += log_every) std::printf(" %.1e", history[k]);
      std::printf("\n");
      std::fflush(stdout);
    };
  // Every pseudo-transient step, for the summary and --trace-steps.
  std::vector<PseudoTransientStep> steps;
  hooks.on_step = [&](const PseudoTransientStep& step) { steps.push_back(step); };
  // The solver options the scenario cannot set (benchmark experiments).
  if (rounds > 0) scenario.solver.max_damped_steps = rounds;
  if (!load_state.empty()) {
    // The metrics' checks on a saved state, without the closure.
    const VectorXd x =
        load_state == "reference"
            ? valve.mesh.reference_positions()
            : read_restart(restart_file_of(load_state), valve.mesh.node_count()).positions;
    print_coaptation_gap(valve,
                         coaptation_gap(valve.mesh, x, metrics_options(scenario, valve.mesh)));
    if (roa_variants) print_roa_variants(valve, scenario, x);
    return 0;
  }
  std::optional<SimulationStart> carried;
  if (!coarse_sizes.empty()) carried = close_coarse_levels(written, coarse_sizes, valve, scenario);
  if (!start_state.empty()) {
    carried = read_restart(restart_file_of(start_state), valve.mesh.node_count());
    carried->time = scenario.steps.back().end_time;  // at full load, whatever it was saved at
    if (!start_history) carried->history.clear();
  }
  // The run's own solver, handed in only to be carried to --repeat's runs (a fresh one: the
  // same run as with none).
  LinearSolver linear_solver;
  const SimulationResult result =
      simulate(scenario, valve.mesh, hooks, carried ? &*carried : nullptr, &linear_solver);
  const double wall = seconds_since(start);
  const Sample first = sample_of(result, scenario.solver.mass_damping);
  const bool converged = result.converged;
  if (!converged) std::printf("  %s\n", result.message.c_str());
  std::printf(
      "closure of %s (mesh size %.2f mm): %d nodes, %d shells, %d chords, %d thread(s)\n",
      valve_name.c_str(), mesh_size, valve.mesh.node_count(),
      static_cast<int>(valve.mesh.shells.size()), static_cast<int>(valve.mesh.springs.size()),
      omp_get_max_threads());
  std::printf("  %s  wall %.2f s (simulation %.2f s)  increments %d (+%d cut back)  Newton %d\n",
              converged ? "converged" : "FAILED", wall, result.wall_seconds, first.increments,
              first.cutbacks, result.newton_iterations);
  print_time_shares(timings, result.wall_seconds, "  ");
  print_linear_algebra(timings, "  ");
  const NodePlaces places = node_places(valve, metrics_options(scenario, valve.mesh));
  print_step_summary(steps, places);
  if (!trace_file.empty() && !write_step_trace(steps, places, trace_file)) {
    std::fprintf(stderr, "valveplan-bench-closure: cannot write %s\n", trace_file.c_str());
    return 3;
  }
  if (!save_state.empty()) {
    // Only a converged state is worth starting from; the bench says so instead.
    if (result.converged)
      write_result_hdf5(save_state, scenario, scenario_text, valve.mesh, result,
                        input_files(scenario));
    else
      std::printf("  --save-state: %s not written, the run did not converge\n", save_state.c_str());
  }
  if (!result.metrics.empty()) {
    const ClinicalMetrics& m = result.metrics.back();
    std::printf(
        "  metrics: ROA %.4f cm^2 (%zu regions, %d seed cells, wrap %d iterations%s, %.2f s) | "
        "CA %.4f cm^2 both "
        "faces (%.3f s) | E1 p95 %.4f | S1 p95 %.1f kPa (%.3f s)\n",
        m.roa.area_cm2, m.roa.regions.size(), m.roa.seed_cells, m.roa.shrink.iterations,
        m.roa.shrink.converged ? "" : " NOT CONVERGED", m.roa_seconds, m.contact.area_cm2,
        m.contact_seconds, m.e1_p95, m.s1_p95_kpa, m.statistics_seconds);
    // Where the orifices are, in the valve frame (x: commissure to commissure, y: toward
    // the anterior annulus, z: toward the atrium) [mm].
    for (const OrificeRegion& region : m.roa.regions) {
      const Vec3 local = valve.landmarks.frame.to_local(region.centroid);
      std::printf("    orifice %.4f cm^2 at (%.1f, %.1f, %.1f) mm\n", region.area_cm2, local.x(),
                  local.y(), local.z());
    }
    const VectorXd& x = result.positions.back();
    double highest = -1e300;
    for (int e : valve.mesh.shell_sets.at("P2"))
      for (int k = 0; k < valve.mesh.shells[e].node_count(); ++k)
        highest = std::max(highest, valve.landmarks.frame
                                        .to_local(x.segment<3>(3 * valve.mesh.shells[e].nodes[k]))
                                        .z());
    std::printf("    highest P2 node %.2f mm above the frame's annular plane\n", highest);
    print_coaptation_gap(valve, m.coaptation_gap);
    if (roa_variants) print_roa_variants(valve, scenario, x);
    // Leaflet shells through each other (or themselves): where, by shell set.
    std::printf("    crossing shell pairs: %zu (%.3f s)\n", m.crossings.size(), m.crossings_seconds);
    auto sets_of = [&](int shell) {
      std::string names;
      for (const auto& [name, shells] : valve.mesh.shell_sets)
        if (name != "leaflets" && std::find(shells.begin(), shells.end(), shell) != shells.end())
          names += (names.empty() ? "" : ",") + name;
      return names;
    };
    std::map<std::string, int> crossing_sets;
    for (const ShellIntersection& pair : m.crossings)
      ++crossing_sets[sets_of(pair.first) + " x " + sets_of(pair.second)];
    for (const auto& [names, count] : crossing_sets)
      std::printf("      %d %s\n", count, names.c_str());
    // CA with a pressure threshold: how much of it is the force law's tail (the pressed
    // zone versus points 0.3-0.5 mm from a partner), for judging its mesh convergence.
    ModelBuild build = build_model(scenario, valve.mesh);
    if (build.contact) {
      build.model->update_state(x);
      std::printf("    CA with contact pressure above");
      for (const double kpa : {0.1, 1.0, 6.666}) {
        ContactAreaOptions options;
        options.pressure_threshold = 1e-3 * kpa;
        std::printf(" %.1f kPa: %.4f cm^2 |", kpa,
                    contact_area_map(valve.mesh, *build.contact, x, options).area_cm2);
      }
      std::printf("\n");
      // Where the contact area is: per region (the metrics' regions) and by the contacting
      // pairs' reference distance (a pair that starts close, e.g. across a commissure's
      // fold, is excluded below the mesh size, so that share moves with the mesh).
      std::printf("    CA by region [mm^2]:");
      for (const auto& [region, area] : m.contact_regions_cm2)
        std::printf(" %s %.2f |", region.c_str(), 100.0 * area);
      std::printf("\n");
      const std::vector<ContactGaussPoint>& points = build.contact->gauss_points();
      std::map<int, int> by_distance;
      for (const ContactPair& pair : build.contact->active_pairs(x)) {
        const double d =
            (points[pair.first].reference_position - points[pair.second].reference_position).norm();
        ++by_distance[d < 1.0 ? 0 : d < 1.5 ? 1 : d < 2.0 ? 2 : d < 3.0 ? 3 : d < 5.0 ? 4 : 5];
      }
      std::printf("    active pairs by reference distance (<1, 1-1.5, 1.5-2, 2-3, 3-5, >5 mm):");
      for (const auto& [bin, count] : by_distance) std::printf(" [%d] %d", bin, count);
      std::printf("\n");
      if (fold_map) print_fold_maps(valve, contact_area_map(valve.mesh, *build.contact, x));
    }
  }
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    write_results(out, scenario, scenario_text, valve.mesh, result);
    // The reference and the last state in the valve frame, for looking at the closed shape.
    Mesh local = valve.mesh;
    for (int n = 0; n < local.node_count(); ++n)
      local.nodes[n] = valve.landmarks.frame.to_local(valve.mesh.nodes[n]);
    write_vtk(local, std::filesystem::path(out) / "reference_valve_frame.vtk");
    if (!result.positions.empty()) {
      for (int n = 0; n < local.node_count(); ++n)
        local.nodes[n] =
            valve.landmarks.frame.to_local(result.positions.back().segment<3>(3 * n));
      write_vtk(local, std::filesystem::path(out) / "closed_valve_frame.vtk");
    }
  }
  if (repeat > 1) {
    std::printf("  repeats (the same run, each with the linear solver of the run before):\n");
    for (int k = 1; k < repeat; ++k)
      print_sample(sample_of(
          simulate(scenario, valve.mesh, {}, carried ? &*carried : nullptr, &linear_solver),
          scenario.solver.mass_damping));
  }
  if (samples > 1) {
    std::printf("  samples (pseudo-inertia scale moved; the closed state should not move):\n");
    std::vector<Sample> all{first};
    print_sample(all.front());
    for (int k = 1; k < samples; ++k) {
      const double change = 0.01 * ((k + 1) / 2) * (k % 2 == 1 ? -1.0 : 1.0);
      Scenario varied = scenario;
      varied.solver.mass_damping = scenario.solver.mass_damping * (1.0 + change);
      // From the same start as the first sample (--coarse, --start-state), if any.
      all.push_back(sample_of(simulate(varied, valve.mesh, {}, carried ? &*carried : nullptr),
                              varied.solver.mass_damping));
      print_sample(all.back());
    }
    auto column = [&](auto field) {
      std::vector<double> values;
      for (const Sample& s : all) values.push_back(field(s));
      return values;
    };
    print_spread("Newton", column([](const Sample& s) { return double(s.newton); }), "%.0f");
    print_spread("wall s", column([](const Sample& s) { return s.wall; }), "%.1f");
    print_spread("ROA cm^2", column([](const Sample& s) { return s.roa; }), "%.4f");
    print_spread("CA cm^2", column([](const Sample& s) { return s.ca; }), "%.4f");
    print_spread("S1 p95 kPa", column([](const Sample& s) { return s.s1; }), "%.1f");
  }
  return converged ? 0 : 1;
}

// An unreadable or foreign state file, or a value that is not a number, ends the benchmark
// with its reason (exit 2) instead of an uncaught exception.
int main(int argc, char** argv) {
  return valveplan::app::benchmark_main("valveplan-bench-closure", argc, argv, run_benchmark);
}
