// Valve closure through the same path as `valveplan simulate` (issue 3 checks): the
// built-in normal valve, at the default mesh, closes at 100 mmHg (ROA < 0.05 cm^2, CA >
// 0.5 cm^2); the prolapse and dilated valves converge to a closed equilibrium, the dilated
// valve leaks (ROA > 0.2 cm^2) and the prolapse leaks severely (ROA > 0.4 cm^2, the
// paper's threshold), each ROA within 20 % (the dilated valve's curved slit: 25 %) of the
// coaptation gap summed over cuts, an estimate by another method
// (fem/metrics/coaptation_gap.hpp);
// P2 billows above the annular plane; the normal valve coapts in every segment, A2-P2
// included, and the prolapse's P2 has lost its coaptation (CA by region, which adds up to
// CA); no leaflet passes through another or through itself (no pair of leaflet shells
// crosses, fem/metrics/surface_intersections.hpp, and every interacting contact pair stays
// apart); and the same valve written as .feb, .inp and .vtk and read back is in
// equilibrium at that state with the same metrics within 1 %. The prolapse restarted from
// its closed state with the contact filter it was solved under is in balance there, and
// with stiffer P2 chords closes in a few steps near the cold closure; the closed state's
// derivative in the P2 chords' stiffness (one solve with its tangent) matches central
// differences of warm re-solves. The default valve on the CT
// skeleton of shared/data (a measured annulus) closes to a converged equilibrium, and the
// prolapse valve split into triangles closes as the quad one does. Slow: minutes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>

#include "fem/io/scenario_reader.hpp"
#include "fem/solver/equilibrium_sensitivity.hpp"
#include "fem/solver/model_builder.hpp"
#include "fem/solver/model_problem.hpp"
#include "fem/solver/simulation.hpp"
#include "fem/valve/annulus_csv.hpp"
#include "fem/valve/valve_export.hpp"
#include "fem/valve/valve_import.hpp"
#include "fem/valve/valve_scenario.hpp"
#include "tests/fem/valve/valve_mesh_checks.hpp"

namespace valveplan::fem {
namespace {

/// Wall seconds since `since`.
double seconds_since(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

struct Closure {
  Scenario scenario;
  ValveModel valve;
  SimulationResult result;
  /// The solver the closure factorized with, holding its last factorization.
  std::unique_ptr<LinearSolver> linear_solver = std::make_unique<LinearSolver>();
};

/// The valve with every quad split into two triangles along its shorter reference
/// diagonal (the tri3 path, as an imported triangulated surface would take), sets kept:
/// shell q's triangles are 2q and 2q + 1.
ValveModel triangulated(const ValveModel& valve) {
  ValveModel split = valve;
  split.mesh.shells.clear();
  const auto& nodes = valve.mesh.nodes;
  for (const ShellElement& quad : valve.mesh.shells) {
    EXPECT_TRUE(quad.is_quad());
    const auto& n = quad.nodes;
    const bool first = (nodes[n[2]] - nodes[n[0]]).norm() <= (nodes[n[3]] - nodes[n[1]]).norm();
    if (first) {
      split.mesh.shells.push_back(ShellElement{{n[0], n[1], n[2], -1}});
      split.mesh.shells.push_back(ShellElement{{n[0], n[2], n[3], -1}});
    } else {
      split.mesh.shells.push_back(ShellElement{{n[0], n[1], n[3], -1}});
      split.mesh.shells.push_back(ShellElement{{n[1], n[2], n[3], -1}});
    }
  }
  for (auto& [name, shells] : split.mesh.shell_sets) {
    std::vector<int> halves;
    for (const int q : shells) halves.insert(halves.end(), {2 * q, 2 * q + 1});
    shells = halves;
  }
  split.circumferential_divisions = 0;  // no longer the generator's grid
  split.radial_divisions = 0;
  return split;
}

Closure close_valve(const std::string& name, const std::string& extra = "",
                    const std::function<ValveModel(const ValveModel&)>& remesh = {}) {
  Closure c;
  c.scenario = parse_scenario("valve = \"" + name + "\"\n" + extra, "closure.toml");
  c.valve = load_valve(c.scenario);
  if (remesh) c.valve = remesh(c.valve);
  c.scenario = complete_valve_scenario(c.scenario, c.valve);
  validate_scenario(c.scenario, c.valve.mesh);
  c.result = simulate(c.scenario, c.valve.mesh, {}, nullptr, c.linear_solver.get());
  return c;
}

/// Closest admissible contact pair at x [mm] (R_out when none is within range).
double closest_pair(const Closure& c, const VectorXd& x) {
  ModelBuild build = build_model(c.scenario, c.valve.mesh);
  build.model->update_state(x);  // the accepted state of the contact's normal test
  double closest = build.contact->potential().parameters().r_out;
  for (const ContactPair& pair : build.contact->active_pairs(x))
    closest = std::min(closest, pair.distance);
  return closest;
}

double highest_above_annulus(const Closure& c, const VectorXd& x, const std::string& set) {
  double highest = -1e300;
  for (int e : c.valve.mesh.shell_sets.at(set))
    for (int k = 0; k < c.valve.mesh.shells[e].node_count(); ++k) {
      const Vec3 p = x.segment<3>(3 * c.valve.mesh.shells[e].nodes[k]);
      const AnnularPlane& plane = c.valve.landmarks.annular_plane;
      highest = std::max(highest, (p - plane.centroid).dot(plane.normal));
    }
  return highest;
}

/// Prints the closed valve's metrics (visible with ctest --verbose).
void print_closure(const char* name, const Closure& c) {
  const ClinicalMetrics& m = c.result.metrics.back();
  std::printf(
      "%s: ROA %.3f cm^2 (coaptation gap %.3f, posterior billow %.2f mm), CA %.3f cm^2, "
      "E1 p95 %.3f, S1 p95 "
      "%.1f kPa, P2 %.2f mm above the annular plane, %d Newton iterations, %zu crossing "
      "shell pairs, %d ROA seed cells\n",
      name, m.roa.area_cm2, m.coaptation_gap.area_cm2, m.coaptation_gap.highest_b,
      m.contact.area_cm2, m.e1_p95, m.s1_p95_kpa,
      highest_above_annulus(c, c.result.positions.back(), "P2"), c.result.newton_iterations,
      m.crossings.size(), m.roa.seed_cells);
  std::printf("  CA by region [cm^2]:");
  for (const auto& [region, area] : m.contact_regions_cm2)
    std::printf(" %s %.4f", region.c_str(), area);
  std::printf("\n");
}

/// The ROA's shrink-wrap converged, and the segments and commissures, which partition the
/// generated leaflets, have CA adding up to the whole.
void expect_wrap_converged_and_regions_add_up(const ClinicalMetrics& m) {
  EXPECT_TRUE(m.roa.shrink.converged) << m.roa.message;  // the ROA's wrap settled
  double segments = 0.0;
  for (const char* region : {"A1", "A2", "A3", "P1", "P2", "P3", "commissural_anterolateral",
                             "commissural_posteromedial"})
    segments += m.contact_regions_cm2.at(region);
  EXPECT_NEAR(segments, m.contact.area_cm2, 1e-9 * m.contact.area_cm2);
}

/// Round trip: the same valve from .feb, .inp and .vtk (with its side file) is in
/// equilibrium at the closed state and gives the same metrics within 1 %.
void expect_round_trip(const Closure& c) {
  const ClinicalMetrics& m = c.result.metrics.back();
  const VectorXd& x = c.result.positions.back();
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("valveplan_closure_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const ValveModel& original = c.valve;
  ModelBuild original_build = build_model(c.scenario, original.mesh);
  original_build.model->update_state(x);
  const ModelProblem original_problem(*original_build.model, 1.0);
  VectorXd original_residual(original_problem.size());
  original_problem.evaluate(original_build.model->free_part(x), &original_residual, nullptr);
  for (const std::string extension : {".feb", ".inp", ".vtk"}) {
    const std::filesystem::path mesh = folder / ("valve" + extension);
    const std::filesystem::path side = folder / ("valve" + extension + ".toml");
    if (extension == ".feb") write_valve_feb(original, febio_options_from_scenario(c.scenario), mesh);
    if (extension == ".inp") write_valve_inp(original, mesh);
    if (extension == ".vtk") write_valve_vtk(original, mesh);
    write_valve_side_file(original, side);
    const ValveModel imported = read_valve(mesh, side);
    ASSERT_EQ(imported.mesh.node_count(), original.mesh.node_count()) << extension;
    Scenario scenario = parse_scenario("valve = \"" + mesh.string() + "\"\nlandmarks = \"" +
                                           side.string() + "\"\n",
                                       "closure.toml");
    scenario = complete_valve_scenario(scenario, imported);
    validate_scenario(scenario, imported.mesh);
    ModelBuild build = build_model(scenario, imported.mesh);
    build.model->update_state(x);
    const ModelProblem problem(*build.model, 1.0);
    const VectorXd y = build.model->free_part(x);
    VectorXd residual(problem.size());
    problem.evaluate(y, &residual, nullptr);
    // The same residual as the original model's at x (both with x as the contact's
    // accepted state: the run's own equilibrium used the previous increment's, so neither
    // is exactly zero here).
    EXPECT_LT((residual - original_residual).norm(), 1e-9 * problem.force_scale(y)) << extension;
    ASSERT_TRUE(build.membrane);
    const ClinicalMetricsOptions options = metrics_options(scenario, imported.mesh);
    const std::vector<ElementStressStrain> recovered = membrane_stress_strain(*build.membrane, x);
    std::vector<double> stress(imported.mesh.shells.size()), strain(imported.mesh.shells.size());
    for (size_t k = 0; k < recovered.size(); ++k) {
      const int shell = build.membrane->elements()[k].shell_index;
      stress[shell] = 1e3 * recovered[k].first_principal_stress;
      strain[shell] = recovered[k].first_principal_strain;
    }
    const ClinicalMetrics again =
        clinical_metrics(imported.mesh, x, stress, strain, build.contact.get(), options);
    EXPECT_NEAR(again.roa.area_cm2, m.roa.area_cm2, 0.01 * m.roa.area_cm2) << extension;
    EXPECT_NEAR(again.contact.area_cm2, m.contact.area_cm2, 0.01 * m.contact.area_cm2)
        << extension;
    EXPECT_NEAR(again.s1_p95_kpa, m.s1_p95_kpa, 0.01 * m.s1_p95_kpa) << extension;
    ASSERT_FALSE(again.coaptation_gap.cuts.empty()) << extension;  // its sets came through
    EXPECT_NEAR(again.coaptation_gap.area_cm2, m.coaptation_gap.area_cm2,
                0.01 * m.coaptation_gap.area_cm2)
        << extension;
  }
  std::filesystem::remove_all(folder);
}

TEST(ValveClosureSlow, ProlapseClosesToAnEquilibriumWithP2Billowing) {
  const Closure c = close_valve("builtin:prolapse");
  ASSERT_TRUE(c.result.converged) << c.result.message;
  ASSERT_EQ(c.result.metrics.size(), 1u);
  const ClinicalMetrics& m = c.result.metrics.back();
  const VectorXd& x = c.result.positions.back();
  print_closure("prolapse", c);
  // It leaks through a window under the billowing P2 that opens sideways, measured along
  // the direction that shows it most: 0.49 cm^2 (0.48-0.49 over three paths, 0.46 at the
  // 0.75 mm mesh; README "Where it stands"). Severe: above the paper's 0.4 cm^2. The
  // coaptation gap summed over cuts, a lower bound of the anatomic orifice by other
  // means, gives 0.53.
  EXPECT_GT(m.roa.area_cm2, 0.4);
  EXPECT_NEAR(m.roa.area_cm2 / m.coaptation_gap.area_cm2, 1.0, 0.2);
  EXPECT_GE(m.roa.seed_cells, 20);
  EXPECT_GT(m.contact.area_cm2, 0.0);
  EXPECT_GT(highest_above_annulus(c, x, "P2"), 0.0);  // P2 billows into the atrium
  // The billow profile along the coaptation line (cuts across it): the posterior leaflet
  // rises above the annular plane by about the P2 nodes' height.
  EXPECT_NEAR(m.coaptation_gap.highest_b, highest_above_annulus(c, x, "P2"), 1.0);
  // ... and has lost its coaptation with A2 (the normal valve's P2 has ~0.1 cm^2).
  expect_wrap_converged_and_regions_add_up(m);
  EXPECT_LT(m.contact_regions_cm2.at("P2"), 0.02);
  EXPECT_GT(closest_pair(c, x), 0.05);  // the barrier holds between interacting pairs
  EXPECT_EQ(m.crossings.size(), 0u);    // no leaflet passes through another
  EXPECT_GT(m.s1_p95_kpa, 50.0);
  EXPECT_LT(m.s1_p95_kpa, 2000.0);

  expect_round_trip(c);

  // Warm starts (SimulationStart::history). From the closed state with the contact filter
  // it was solved under, the valve is in balance: no step, the same metrics (with the
  // filter formed anew it took 147 steps). With its P2 chords 20 % stiffer it closes again
  // in a few steps, near where a cold closure of that valve ends (README "Closure
  // benchmark": 4 steps, ROA 0.4825 against the cold 0.4810, CA 0.8653 against 0.8614).
  SimulationStart start{x, c.scenario.steps.back().end_time, c.result.history};
  const SimulationResult again = simulate(c.scenario, c.valve.mesh, {}, &start);
  ASSERT_TRUE(again.converged) << again.message;
  EXPECT_EQ(again.newton_iterations, 0);
  EXPECT_NEAR(again.metrics.back().roa.area_cm2, m.roa.area_cm2, 1e-6);
  EXPECT_NEAR(again.metrics.back().contact.area_cm2, m.contact.area_cm2, 1e-6);
  Closure stiffer;
  stiffer.scenario = parse_scenario(
      "valve = \"builtin:prolapse\"\n[generator]\nprolapse_chord_stiffness = 0.036\n", "p2.toml");
  stiffer.valve = load_valve(stiffer.scenario);
  stiffer.scenario = complete_valve_scenario(stiffer.scenario, stiffer.valve);
  ASSERT_EQ(stiffer.valve.mesh.node_count(), c.valve.mesh.node_count());
  const auto warm_start = std::chrono::steady_clock::now();
  const SimulationResult warm = simulate(stiffer.scenario, stiffer.valve.mesh, {}, &start);
  const double warm_seconds = seconds_since(warm_start);
  ASSERT_TRUE(warm.converged) << warm.message;
  EXPECT_LT(warm.newton_iterations, 20);
  const ClinicalMetrics& w = warm.metrics.back();
  std::printf("prolapse, P2 chords +20 %% from the closed state: %d Newton, ROA %.4f, CA %.4f\n",
              warm.newton_iterations, w.roa.area_cm2, w.contact.area_cm2);
  EXPECT_LT(w.roa.area_cm2, m.roa.area_cm2);         // stiffer chords hold P2 lower
  EXPECT_NEAR(w.roa.area_cm2, 0.481, 0.02 * 0.481);  // the cold closure's, within 2 %
  EXPECT_NEAR(w.contact.area_cm2, 0.861, 0.02 * 0.861);
  EXPECT_EQ(w.crossings.size(), 0u);

  // The closed state's derivative in the P2 chords' stiffness by one solve with its tangent
  // (EquilibriumSensitivity), against central differences of two warm re-solves at -/+ 1 %
  // (measured 2026-12-24: |dx/dk| 18.0 mm per N/mm, the two apart by 9e-5 of it; one-sided
  // differences are 7e-3 off).
  const ScenarioOfParameter p2_stiffness = [](double k) {
    Scenario scenario =
        parse_scenario("valve = \"builtin:prolapse\"\n[generator]\nprolapse_chord_stiffness = " +
                           std::to_string(k) + "\n",
                       "p2.toml");
    return complete_valve_scenario(scenario, load_valve(scenario));
  };
  const double k = 0.03, h = 0.01 * k;
  ASSERT_EQ(p2_stiffness(k).springs.size(), c.scenario.springs.size());
  // With the closure's own last factorization (simulate's linear_solver), and with a
  // factorization of the state's tangent: the same derivative.
  const auto start_own = std::chrono::steady_clock::now();
  const EquilibriumSensitivity own(c.scenario, c.valve.mesh, c.result);
  const VectorXd own_derivative = own.state_derivative(p2_stiffness, k, 1e-4);
  const double own_seconds = seconds_since(start_own);
  const auto start_handed = std::chrono::steady_clock::now();
  const EquilibriumSensitivity sensitivity(c.scenario, c.valve.mesh, c.result,
                                           c.linear_solver.get());
  const VectorXd derivative = sensitivity.state_derivative(p2_stiffness, k, 1e-4);
  const double handed_seconds = seconds_since(start_handed);
  std::printf(
      "prolapse, d x / d k(P2) with the closure's factorization %.2f s, factorizing "
      "%.2f s (%s)\n",
      handed_seconds, own_seconds,
      sensitivity.factorized() ? "it factorized after all" : "no factorization");
  EXPECT_FALSE(sensitivity.factorized());
  EXPECT_LT((derivative - own_derivative).lpNorm<Eigen::Infinity>(),
            1e-6 * own_derivative.lpNorm<Eigen::Infinity>());
  VectorXd resolved[2];
  for (int side = 0; side < 2; ++side) {
    const SimulationResult r =
        simulate(p2_stiffness(k + (side == 0 ? -h : h)), c.valve.mesh, {}, &start);
    ASSERT_TRUE(r.converged) << r.message;
    resolved[side] = r.positions.back();
  }
  const VectorXd differences = (resolved[1] - resolved[0]) / (2.0 * h);
  const double scale = differences.lpNorm<Eigen::Infinity>();
  std::printf("prolapse, d x / d k(P2): |dx/dk| %.3f mm per N/mm, off the differences by %.2e\n",
              scale, (derivative - differences).lpNorm<Eigen::Infinity>() / scale);
  EXPECT_GT(scale, 1.0);
  EXPECT_LT((derivative - differences).lpNorm<Eigen::Infinity>(), 1e-3 * scale);
  // The adjoint of the DOF that moves most gives the same derivative from the transposed
  // tangent (not symmetric here: the follower pressure on leaflets with free edges).
  Eigen::Index moved = 0;
  derivative.cwiseAbs().maxCoeff(&moved);
  const std::vector<int>& free = sensitivity.free_dofs();
  const auto found = std::find(free.begin(), free.end(), static_cast<int>(moved));
  ASSERT_NE(found, free.end());
  VectorXd gradient = VectorXd::Zero(static_cast<int>(free.size()));
  gradient[static_cast<int>(found - free.begin())] = 1.0;
  const double by_adjoint =
      -sensitivity.adjoint(gradient).dot(sensitivity.residual_derivative(p2_stiffness, k, 1e-4));
  std::printf("prolapse, the adjoint of DOF %d: %.6f against the forward %.6f\n",
              static_cast<int>(moved), by_adjoint, derivative[moved]);
  EXPECT_NEAR(by_adjoint, derivative[moved], 1e-6 * std::abs(derivative[moved]));

  // An optimizer's next evaluation: the stiffer valve warm-started again with the closure's
  // solver carried (its ordering and place on the shift ladder): the path and state of a
  // solver of its own (measured 2026-12-24: 4 steps either way, 1.60 s against 1.95 s).
  const auto carried_start = std::chrono::steady_clock::now();
  const SimulationResult carried =
      simulate(stiffer.scenario, stiffer.valve.mesh, {}, &start, c.linear_solver.get());
  const double carried_seconds = seconds_since(carried_start);
  ASSERT_TRUE(carried.converged) << carried.message;
  std::printf(
      "prolapse, P2 chords +20 %% again with the closure's solver: %d Newton, %.2f s "
      "(own solver: %d Newton, %.2f s)\n",
      carried.newton_iterations, carried_seconds, warm.newton_iterations, warm_seconds);
  EXPECT_EQ(carried.newton_iterations, warm.newton_iterations);
  EXPECT_NEAR(carried.metrics.back().roa.area_cm2, w.roa.area_cm2, 1e-3 * w.roa.area_cm2);
  EXPECT_NEAR(carried.metrics.back().contact.area_cm2, w.contact.area_cm2,
              1e-3 * w.contact.area_cm2);
}

TEST(ValveClosureSlow, NormalValveCloses) {
  const Closure c = close_valve("builtin:normal");
  ASSERT_TRUE(c.result.converged) << c.result.message;
  const ClinicalMetrics& m = c.result.metrics.back();
  const VectorXd& x = c.result.positions.back();
  print_closure("normal", c);
  EXPECT_LT(m.roa.area_cm2, 0.05);
  EXPECT_GT(m.contact.area_cm2, 0.5);
  // Coaptation along the whole line, the central A2-P2 included (~0.09 and ~0.11 cm^2).
  expect_wrap_converged_and_regions_add_up(m);
  for (const char* region : {"A1", "A2", "A3", "P1", "P2", "P3"})
    EXPECT_GT(m.contact_regions_cm2.at(region), 0.03) << region;
  EXPECT_GT(closest_pair(c, x), 0.05);  // the barrier holds between interacting pairs
  EXPECT_EQ(m.crossings.size(), 0u);    // no leaflet passes through another
}

TEST(ValveClosureSlow, DilatedValveLeaks) {
  const Closure c = close_valve("builtin:dilated");
  ASSERT_TRUE(c.result.converged) << c.result.message;
  const ClinicalMetrics& m = c.result.metrics.back();
  print_closure("dilated", c);
  // A slit along the curved coaptation line (0.72 cm^2; the coaptation gap 0.78: seen
  // from one direction a curved slit shows less than its anatomic area; the ROA is
  // 0.71-0.72 over three paths, README "Where it stands").
  EXPECT_GT(m.roa.area_cm2, 0.2);
  EXPECT_NEAR(m.roa.area_cm2 / m.coaptation_gap.area_cm2, 1.0, 0.25);
  expect_wrap_converged_and_regions_add_up(m);
  EXPECT_GT(closest_pair(c, c.result.positions.back()), 0.05);
  EXPECT_EQ(m.crossings.size(), 0u);
  expect_round_trip(c);  // on a leaking valve, so that the ROA comparison means something
}

// The default valve generated on the CT skeleton of shared/data (annulus loop and
// papillary points, `[generator] annulus_file / papillary_file`) closes to a converged
// equilibrium with its annulus pinned on the measured loop. It leaks (ROA 0.72 cm^2): the
// CT's papillary points lie 8 mm further posterior than the generator's tips, so the
// chords, taut in the open reference, hold the posterior free edge back while the
// anterior one rides up, and the default leaflets are short for a loop 21 % longer than
// the parametric one (README, "A measured annulus"). Its ROA agrees with the coaptation
// gap, and no leaflet passes through another.
TEST(ValveClosureSlow, ValveOnTheMeasuredAnnulusCloses) {
  const std::string folder = std::string(VALVEPLAN_SHARED_DATA_DIR) + "/mitral_skeleton_ct/";
  const Closure c = close_valve("builtin:normal", "[generator]\nannulus_file = \"" + folder +
                                                      "annulus_mm.csv\"\npapillary_file = \"" +
                                                      folder + "papillary_mm.csv\"\n");
  ASSERT_TRUE(c.result.converged) << c.result.message;
  const ClinicalMetrics& m = c.result.metrics.back();
  const VectorXd& x = c.result.positions.back();
  print_closure("normal on the CT annulus", c);
  const std::vector<Vec3> loop = read_annulus_csv(folder + "annulus_mm.csv");
  for (const int node : c.valve.landmarks.annulus_loop)  // pinned on the measured loop
    EXPECT_LT(test::distance_to_loop(x.segment<3>(3 * node), loop), 1e-9);
  EXPECT_GT(m.roa.area_cm2, 0.2);
  EXPECT_NEAR(m.roa.area_cm2 / m.coaptation_gap.area_cm2, 1.0, 0.25);
  EXPECT_GT(m.contact.area_cm2, 0.1);
  expect_wrap_converged_and_regions_add_up(m);
  EXPECT_GT(closest_pair(c, x), 0.05);
  EXPECT_EQ(m.crossings.size(), 0u);
  EXPECT_GT(m.s1_p95_kpa, 50.0);
  EXPECT_LT(m.s1_p95_kpa, 2000.0);
}

// The tri3 path at valve scale: the prolapse valve with every quad split in two (6,048
// triangles on the same nodes) closes like the quad valve. Measured 2026-12-24: ROA 0.475
// against 0.488 (-2.7 %), CA 0.846 against 0.865 (-2.2 %), S1 p95 403.0 against 393.5 kPa
// (+2.4 %), 302 Newton against 237; 6 % leaves room for the path scatter (CA 0.857-0.874
// over three quad paths). The dilated valve, whose CA is nearly all commissural folds,
// differs more (CA -16 %; README, "Triangles").
TEST(ValveClosureSlow, TriangulatedProlapseClosesAsTheQuadValve) {
  const Closure quads = close_valve("builtin:prolapse");
  const Closure triangles = close_valve("builtin:prolapse", "", triangulated);
  ASSERT_TRUE(quads.result.converged) << quads.result.message;
  ASSERT_TRUE(triangles.result.converged) << triangles.result.message;
  ASSERT_EQ(triangles.valve.mesh.shells.size(), 2 * quads.valve.mesh.shells.size());
  EXPECT_FALSE(triangles.valve.mesh.shells.front().is_quad());
  const ClinicalMetrics& q = quads.result.metrics.back();
  const ClinicalMetrics& t = triangles.result.metrics.back();
  print_closure("prolapse, quads", quads);
  print_closure("prolapse, triangles", triangles);
  EXPECT_GT(t.roa.area_cm2, 0.4);
  EXPECT_NEAR(t.roa.area_cm2, q.roa.area_cm2, 0.06 * q.roa.area_cm2);
  EXPECT_NEAR(t.contact.area_cm2, q.contact.area_cm2, 0.06 * q.contact.area_cm2);
  EXPECT_NEAR(t.s1_p95_kpa, q.s1_p95_kpa, 0.06 * q.s1_p95_kpa);
  EXPECT_NEAR(t.e1_p95, q.e1_p95, 0.06 * q.e1_p95);
  EXPECT_GT(highest_above_annulus(triangles, triangles.result.positions.back(), "P2"), 0.0);
  expect_wrap_converged_and_regions_add_up(t);
  EXPECT_GT(closest_pair(triangles, triangles.result.positions.back()), 0.05);
  EXPECT_EQ(t.crossings.size(), 0u);
}

}  // namespace
}  // namespace valveplan::fem
