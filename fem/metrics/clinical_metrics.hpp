// The clinical metrics of one converged valve state (DESIGN.md §5), in one call: ROA by
// shrink-wrap and ray casting from the annulus loop, CA from the leaflet-leaflet contact
// tractions with its per-element map, and the E1 / S1 statistics (percentile, mean, max)
// over the leaflets and per region, and the leaflet shells that cross each other (a check of
// the state), and, when its sides are given, the coaptation gap on cuts across the
// commissural line (the leaflet profile along cuts, and an orifice estimate by other means).
// Each is timed (the benchmark reports them).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/metrics/coaptation_gap.hpp"
#include "fem/metrics/contact_area_map.hpp"
#include "fem/metrics/field_statistics.hpp"
#include "fem/metrics/regurgitant_orifice_area.hpp"
#include "fem/metrics/surface_intersections.hpp"

namespace valveplan::fem {

/// The coaptation gap's inputs (coaptation_gap.hpp); off unless both sides and both ends
/// are given.
struct CoaptationGapOptions {
  std::vector<int> side_a, side_b;     ///< shells of the two sides (anterior, posterior)
  int start_node = -1, end_node = -1;  ///< the line's ends (e.g. the commissures)
  double spacing = 0.1;                ///< between cuts [mm]
  /// The billow profile's "up" (the atrial side; zero: the annulus loop's Newell normal);
  /// heights are above the best-fit plane of the annulus loop at the state.
  Vec3 up = Vec3::Zero();
  bool enabled() const {
    return !side_a.empty() && !side_b.empty() && start_node >= 0 && end_node >= 0;
  }
};

struct ClinicalMetricsOptions {
  std::vector<int> annulus_loop;    ///< annulus node indices in loop order
  std::vector<int> leaflet_shells;  ///< shells the ROA and the statistics cover
  /// Regions (name -> shells) of the per-region statistics and CA.
  std::map<std::string, std::vector<int>> regions;
  double thickness = 0.396;         ///< leaflet thickness h [mm] (the ROA's thickened solid)
  RoaOptions roa;
  ContactAreaOptions contact;
  StatisticsOptions statistics;     ///< percentile (95: the paper's) and weighting
  CoaptationGapOptions coaptation;
};

struct ClinicalMetrics {
  RoaResult roa;                       ///< ROA [cm^2] and its regions
  ContactAreaResult contact;           ///< CA (both faces) and the per-element map
  /// CA per region of the options (both faces) [cm^2]: where the leaflets meet.
  std::map<std::string, double> contact_regions_cm2;
  RegionalSummary first_principal_strain;      ///< E1 [-] at the options' percentile
  RegionalSummary first_principal_stress_kpa;  ///< S1 [kPa]
  /// Pairs of leaflet shells whose surfaces cross (a leaflet through another or itself):
  /// not a clinical metric but a check of the state the others are read from; empty when
  /// the contact held (fem/metrics/surface_intersections.hpp).
  std::vector<ShellIntersection> crossings;
  /// The coaptation gap on cuts across the line between the options' ends: an orifice
  /// estimate (a lower bound of the anatomic area) independent of the ROA's wrap and rays;
  /// empty (no cuts) when the options do not enable it.
  CoaptationGapProfile coaptation_gap;
  double e1_p95 = 0.0;      ///< 95th percentile of E1 over the leaflets [-]
  double s1_p95_kpa = 0.0;  ///< 95th percentile of S1 [kPa]
  double roa_seconds = 0.0;
  double contact_seconds = 0.0;
  double statistics_seconds = 0.0;
  double crossings_seconds = 0.0;
  double coaptation_seconds = 0.0;
};

/// The metrics at state x (3 DOFs per mesh node first). `stress_kpa` and `strain` hold S1
/// and E1 per mesh shell (NaN where inadmissible); `contact` may be null (then CA = 0 and
/// the map is all zeros). Throws ConfigError for bad options (roa.*, contact_area.*,
/// statistics.*).
ClinicalMetrics clinical_metrics(const Mesh& mesh, const VectorXd& x,
                                 const std::vector<double>& stress_kpa,
                                 const std::vector<double>& strain, const ContactTerm* contact,
                                 const ClinicalMetricsOptions& options);

/// The coaptation gap of clinical_metrics() alone (options.coaptation enabled): the cuts
/// between its two end nodes, heights above the best-fit plane of the annulus loop at x
/// toward options.coaptation.up (or the loop's Newell normal).
CoaptationGapProfile coaptation_gap(const Mesh& mesh, const VectorXd& x,
                                    const ClinicalMetricsOptions& options);

}  // namespace valveplan::fem
