// summary.json (see the header).
#include "fem/io/summary_writer.hpp"

#include <algorithm>
#include <cmath>

#include "fem/io/atomic_file.hpp"
#include "fem/io/provenance.hpp"

namespace valveplan::fem {

double max_displacement(const Mesh& mesh, const VectorXd& positions,
                        const std::vector<int>& nodes) {
  double largest = 0.0;
  for (int node : nodes)
    largest = std::max(largest, (node_position(positions, node) - mesh.nodes.at(node)).norm());
  return largest;
}

namespace {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json field_json(const FieldSummary& field) {
  return {{"percentile", number_or_null(field.percentile_value)},
          {"mean", number_or_null(field.mean)},
          {"max", number_or_null(field.maximum)},
          {"min", number_or_null(field.minimum)},
          {"count", field.count}};
}

nlohmann::json regional_json(const RegionalSummary& summary) {
  nlohmann::json out = field_json(summary.all);
  nlohmann::json regions = nlohmann::json::object();
  for (const auto& [name, field] : summary.regions) regions[name] = field_json(field);
  out["regions"] = regions;
  return out;
}

/// The coaptation gap's summary, or null when the metrics did not compute it.
nlohmann::json coaptation_json(const ClinicalMetrics& metrics) {
  const CoaptationGapProfile& gap = metrics.coaptation_gap;
  if (gap.cuts.empty()) return nullptr;
  double widest = 0.0;
  for (const CoaptationCut& cut : gap.cuts) widest = std::max(widest, cut.gap);
  return {
      {"area_cm2", gap.area_cm2},
      {"open_length_mm", gap.open_length},
      {"widest_mm", widest},
      {"cuts", gap.cuts.size()},
      {"spacing_mm", gap.spacing},
      {"billow_mm",
       {{"anterior", number_or_null(gap.highest_a)}, {"posterior", number_or_null(gap.highest_b)}}},
      {"seconds", metrics.coaptation_seconds}};
}

}  // namespace

nlohmann::json metrics_json(const ClinicalMetrics& metrics, const MetricsSpec& spec,
                            const std::string& step) {
  using nlohmann::json;
  json regions = json::array();
  for (const OrificeRegion& region : metrics.roa.regions)
    regions.push_back({{"area_cm2", region.area_cm2},
                       {"centroid_mm", {region.centroid.x(), region.centroid.y(), region.centroid.z()}},
                       {"cells", region.cell_count}});
  json contact_surfaces = json::array();
  return {{"step", step},
          {"roa",
           {{"area_cm2", metrics.roa.area_cm2},
            {"regions", regions},
            {"seed_cells", metrics.roa.seed_cells},
            {"message", metrics.roa.message},
            {"seconds", metrics.roa_seconds}}},
          {"contact_area",
           {{"area_cm2", metrics.contact.area_cm2},
            {"one_sided_area_cm2", metrics.contact.one_sided_area_cm2},
            {"contact_points", metrics.contact.contact_points},
            {"regions_cm2", metrics.contact_regions_cm2},
            {"pressure_threshold_kpa", spec.contact_pressure_threshold_kpa},
            {"seconds", metrics.contact_seconds}}},
          {"statistics",
           {{"percentile", spec.percentile},
            {"area_weighted", spec.area_weighted},
            {"e1", regional_json(metrics.first_principal_strain)},
            {"s1_kpa", regional_json(metrics.first_principal_stress_kpa)},
            {"seconds", metrics.statistics_seconds}}},
          {"crossing_shell_pairs",
           {{"count", metrics.crossings.size()}, {"seconds", metrics.crossings_seconds}}},
          {"coaptation_gap", coaptation_json(metrics)},
          {"e1_p95", number_or_null(metrics.e1_p95)},
          {"s1_p95_kpa", number_or_null(metrics.s1_p95_kpa)}};
}

nlohmann::json make_summary(const Scenario& scenario, const Mesh& mesh,
                            const SimulationResult& result, const std::vector<InputFile>& inputs) {
  using nlohmann::json;
  json summary;
  summary["status"] = result.converged ? "converged" : "failed";
  summary["message"] = result.message;
  summary["version"] = program_version();
  summary["git_hash"] = program_git_hash();
  summary["created"] = utc_timestamp();
  summary["scenario"] = scenario.source.string();
  summary["mesh"] = scenario.valve && scenario.valve->builtin ? scenario.valve->source
                                                             : scenario.mesh.string();
  json files = json::array();
  for (const InputFile& file : inputs)
    files.push_back({{"role", file.role}, {"path", file.path.string()}, {"sha256", file.sha256}});
  summary["inputs"] = files;
  int quads = 0;
  for (const ShellElement& shell : mesh.shells) quads += shell.is_quad() ? 1 : 0;
  summary["mesh_counts"] = {{"nodes", mesh.node_count()},
                            {"quads", quads},
                            {"triangles", static_cast<int>(mesh.shells.size()) - quads},
                            {"springs", static_cast<int>(mesh.springs.size())}};
  json steps = json::array();
  for (const StepReport& step : result.steps)
    steps.push_back({{"name", step.name},
                     {"converged", step.converged},
                     {"end_time", step.end_time},
                     {"increments", step.increments},
                     {"failed_increments", step.failed_increments},
                     {"newton_iterations", step.newton_iterations},
                     {"residual", step.residual},
                     {"message", step.message}});
  summary["steps"] = steps;
  summary["newton_iterations"] = result.newton_iterations;
  summary["wall_seconds"] = result.wall_seconds;

  const bool has_state = !result.positions.empty();
  const int last = static_cast<int>(result.positions.size()) - 1;
  summary["final_state"] = {{"index", has_state ? json(last) : json(nullptr)},
                            {"step", has_state && last < static_cast<int>(result.steps.size())
                                         ? json(result.steps[last].name)
                                         : json(nullptr)}};
  std::vector<std::string> names = scenario.report_node_sets;
  if (names.empty())
    for (const auto& [name, nodes] : mesh.node_sets) names.push_back(name);
  json displacements = json::object();
  for (const std::string& name : names) {
    const auto it = mesh.node_sets.find(name);
    displacements[name] = has_state && it != mesh.node_sets.end()
                              ? json(max_displacement(mesh, result.positions.back(), it->second))
                              : json(nullptr);
  }
  summary["max_displacement_mm"] = displacements;
  if (scenario.valve) {
    summary["valve"] = scenario.valve->source;
    // The measured skeleton the built-in valve was generated on (docs/scenario.md).
    if (!scenario.valve->annulus_file.empty())
      summary["valve_annulus_file"] = scenario.valve->annulus_file.string();
    if (!scenario.valve->papillary_file.empty())
      summary["valve_papillary_file"] = scenario.valve->papillary_file.string();
  }
  if (scenario.metrics.enabled) {
    const bool has_metrics = !result.metrics.empty() && has_state;
    const ClinicalMetrics* final_metrics = has_metrics ? &result.metrics.back() : nullptr;
    summary["roa_cm2"] = final_metrics ? json(final_metrics->roa.area_cm2) : json(nullptr);
    summary["contact_area_cm2"] =
        final_metrics ? json(final_metrics->contact.area_cm2) : json(nullptr);
    summary["e1_p95"] = final_metrics ? json(final_metrics->e1_p95) : json(nullptr);
    summary["s1_p95_kpa"] = final_metrics ? json(final_metrics->s1_p95_kpa) : json(nullptr);
    summary["crossing_shell_pairs"] =
        final_metrics ? json(final_metrics->crossings.size()) : json(nullptr);
    summary["coaptation_gap_cm2"] = final_metrics && !final_metrics->coaptation_gap.cuts.empty()
                                        ? json(final_metrics->coaptation_gap.area_cm2)
                                        : json(nullptr);
    json per_state = json::array();
    for (size_t k = 0; k < result.metrics.size(); ++k)
      per_state.push_back(metrics_json(result.metrics[k], scenario.metrics,
                                       k < result.steps.size() ? result.steps[k].name : ""));
    summary["metrics"] = per_state;
  }
  return summary;
}

void write_summary(const std::filesystem::path& file, const Scenario& scenario, const Mesh& mesh,
                   const SimulationResult& result, const std::vector<InputFile>& inputs) {
  write_text_atomically(file,
                        make_summary(scenario, mesh, result, inputs)
                                .dump(2, ' ', false, nlohmann::json::error_handler_t::replace) +
                            "\n");
}

}  // namespace valveplan::fem
