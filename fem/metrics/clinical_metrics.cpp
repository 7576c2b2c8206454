// The clinical metrics of a valve state (see the header).
#include "fem/metrics/clinical_metrics.hpp"

#include <chrono>

#include "fem/metrics/leaflet_surface.hpp"

namespace valveplan::fem {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

CoaptationGapProfile coaptation_gap(const Mesh& mesh, const VectorXd& x,
                                    const ClinicalMetricsOptions& options) {
  const CoaptationGapOptions& c = options.coaptation;
  VP_CHECK(c.enabled(), "coaptation gap options not set");
  std::vector<Vec3> loop;
  for (int node : options.annulus_loop) loop.push_back(node_position(x, node));
  const AnnulusFrame plane = annulus_frame(loop);
  const Vec3 up =
      c.up.norm() > 0.0 && plane.normal.dot(c.up) < 0.0 ? Vec3(-plane.normal) : plane.normal;
  return coaptation_gap_profile(mesh, x, c.side_a, c.side_b, node_position(x, c.start_node),
                                node_position(x, c.end_node), options.thickness, c.spacing,
                                plane.centroid, up);
}

ClinicalMetrics clinical_metrics(const Mesh& mesh, const VectorXd& x,
                                 const std::vector<double>& stress_kpa,
                                 const std::vector<double>& strain, const ContactTerm* contact,
                                 const ClinicalMetricsOptions& options) {
  VP_CHECK(stress_kpa.size() == mesh.shells.size() && strain.size() == mesh.shells.size(),
           "one S1 and E1 value per shell expected");
  ClinicalMetrics metrics;
  auto start = std::chrono::steady_clock::now();
  metrics.roa = regurgitant_orifice_area(mesh, x, options.leaflet_shells, options.annulus_loop,
                                         options.thickness, options.roa);
  metrics.roa_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  if (contact) {
    metrics.contact = contact_area_map(mesh, *contact, x, options.contact);
  } else {
    metrics.contact.element_contact_fraction.assign(mesh.shells.size(), 0.0);
    metrics.contact.element_pressure_kpa.assign(mesh.shells.size(), 0.0);
    metrics.contact.element_contact_area_mm2.assign(mesh.shells.size(), 0.0);
  }
  metrics.contact_regions_cm2 = contact_area_by_region_cm2(metrics.contact, options.regions);
  metrics.contact_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::vector<double> areas;
  if (options.statistics.area_weighted) {
    areas.assign(mesh.shells.size(), 0.0);
    for (int e : options.leaflet_shells) areas[e] = shell_area(mesh, x, e);
    for (const auto& [name, shells] : options.regions)
      for (int e : shells)
        if (e >= 0 && e < static_cast<int>(areas.size())) areas[e] = shell_area(mesh, x, e);
  }
  metrics.first_principal_strain = shell_field_statistics(strain, areas, options.leaflet_shells,
                                                          options.regions, options.statistics);
  metrics.first_principal_stress_kpa = shell_field_statistics(
      stress_kpa, areas, options.leaflet_shells, options.regions, options.statistics);
  StatisticsOptions p95 = options.statistics;
  p95.percentile = 95.0;
  metrics.e1_p95 = options.statistics.percentile == 95.0
                       ? metrics.first_principal_strain.all.percentile_value
                       : shell_field_statistics(strain, areas, options.leaflet_shells, {}, p95)
                             .all.percentile_value;
  metrics.s1_p95_kpa = options.statistics.percentile == 95.0
                           ? metrics.first_principal_stress_kpa.all.percentile_value
                           : shell_field_statistics(stress_kpa, areas, options.leaflet_shells, {},
                                                    p95)
                                 .all.percentile_value;
  metrics.statistics_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  metrics.crossings = shell_intersections(mesh, x, options.leaflet_shells);
  metrics.crossings_seconds = seconds_since(start);

  if (options.coaptation.enabled()) {
    start = std::chrono::steady_clock::now();
    metrics.coaptation_gap = coaptation_gap(mesh, x, options);
    metrics.coaptation_seconds = seconds_since(start);
  }
  return metrics;
}

}  // namespace valveplan::fem
