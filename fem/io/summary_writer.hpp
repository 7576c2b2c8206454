// summary.json: the small machine-readable report of a simulation run (status, per-step
// solver statistics, timing, peak displacement per node set, provenance), for scripts,
// the batch runner and the optimizer's logs.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "fem/core/mesh.hpp"
#include "fem/io/provenance.hpp"
#include "fem/io/scenario.hpp"
#include "fem/solver/simulation.hpp"

namespace valveplan::fem {

/// The summary document. Keys:
///  - status: "converged" | "failed"; message: the simulation's message ("" when none);
///  - version, git_hash, created (UTC ISO 8601), scenario, mesh (paths);
///  - mesh_counts: {nodes, quads, triangles, springs};
///  - steps: [{name, converged, end_time, increments, failed_increments,
///    newton_iterations, residual}, ...] (StepReport, with message);
///  - newton_iterations (total), wall_seconds;
///  - final_state: {index, step} of the last converged state (nulls when there is none);
///  - max_displacement_mm: {set: max over the set's nodes of |x - X| at the final state
///    [mm]} for scenario.report_node_sets, or every node set of the mesh when that is
///    empty; null values when there is no converged state or the set is not in the mesh;
///  - valve scenarios: valve (its source); with metrics enabled, at the final state
///    roa_cm2, contact_area_cm2 (CA over both faces), e1_p95 [-], s1_p95_kpa (nulls
///    without a converged state), and metrics: one metrics_json() per converged state;
///  - inputs: [{role, path, sha256}] of `inputs` (input_files(scenario), provenance.hpp).
nlohmann::json make_summary(const Scenario& scenario, const Mesh& mesh,
                            const SimulationResult& result, const std::vector<InputFile>& inputs);

/// The metrics of one state: {step, roa: {area_cm2, regions: [{area_cm2, centroid_mm,
/// cells}], message, seconds}, contact_area: {area_cm2, one_sided_area_cm2,
/// contact_points, pressure_threshold_kpa, seconds}, statistics: {percentile,
/// area_weighted, e1: {percentile, mean, max, min, count, regions: {name: {...}}}, s1_kpa:
/// {...}, seconds}, e1_p95, s1_p95_kpa}. Non-finite values are written as null.
nlohmann::json metrics_json(const ClinicalMetrics& metrics, const MetricsSpec& spec,
                            const std::string& step);

/// Largest |x - X| over `nodes` [mm]; `positions` is a DOF vector [x0 y0 z0 ...].
double max_displacement(const Mesh& mesh, const VectorXd& positions, const std::vector<int>& nodes);

/// Writes make_summary(...) as indented JSON to `file`, atomically. Throws OutputError.
void write_summary(const std::filesystem::path& file, const Scenario& scenario, const Mesh& mesh,
                   const SimulationResult& result, const std::vector<InputFile>& inputs);

}  // namespace valveplan::fem
