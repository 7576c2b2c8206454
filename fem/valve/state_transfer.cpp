// Carrying a state between two generated grids of one valve (see the header).
#include "fem/valve/state_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

// sigma of each annulus node (i, 0), i = 0 .. N (node N is node 0 again, sigma = 1).
std::vector<double> annulus_fractions(const ValveModel& valve) {
  const int n = valve.circumferential_divisions;
  std::vector<double> sigma(n + 1, 0.0);
  for (int i = 1; i <= n; ++i)
    sigma[i] = sigma[i - 1] + (valve.mesh.nodes[valve.leaflet_node(i, 0)] -
                               valve.mesh.nodes[valve.leaflet_node(i - 1, 0)])
                                  .norm();
  for (double& s : sigma) s /= sigma[n];
  return sigma;
}

// The length of the generator line of column i [mm] (the leaflet height there).
double column_height(const ValveModel& valve, int column) {
  return (valve.mesh.nodes[valve.leaflet_node(column, valve.radial_divisions)] -
          valve.mesh.nodes[valve.leaflet_node(column, 0)])
      .norm();
}

void require_grid(const ValveModel& valve, const char* which) {
  if (valve.circumferential_divisions < 3 || valve.radial_divisions < 1)
    throw ConfigError("transfer", std::string("the ") + which +
                                      " valve has no generator grid (an imported mesh)");
}

}  // namespace

VectorXd transfer_grid_state(const ValveModel& source, const VectorXd& source_positions,
                             const ValveModel& target) {
  require_grid(source, "source");
  require_grid(target, "target");
  if (source_positions.size() != 3 * source.mesh.node_count())
    throw ConfigError("transfer", "the source state has " +
                                      std::to_string(source_positions.size()) + " entries for " +
                                      std::to_string(source.mesh.node_count()) + " nodes");
  auto at = [&](int node) -> Vec3 { return source_positions.segment<3>(3 * node); };
  const std::vector<double> from = annulus_fractions(source), to = annulus_fractions(target);
  const int n_source = source.circumferential_divisions, m_source = source.radial_divisions;
  const int m_target = target.radial_divisions;
  VectorXd x = target.mesh.reference_positions();
  for (int i = 0; i < target.circumferential_divisions; ++i) {
    // The source column interval [k, k + 1] holding sigma, and the weight a of k + 1.
    const double sigma = to[i];
    const auto above = std::upper_bound(from.begin(), from.end(), sigma);
    const int k = std::clamp(static_cast<int>(above - from.begin()) - 1, 0, n_source - 1);
    const double a = std::clamp((sigma - from[k]) / (from[k + 1] - from[k]), 0.0, 1.0);
    const double source_height =
        (1 - a) * column_height(source, k) + a * column_height(source, k + 1);
    const double squeeze = std::min(1.0, column_height(target, i) / source_height);
    for (int j = 0; j <= m_target; ++j) {
      const double row = squeeze * static_cast<double>(j) * m_source / m_target;
      const int l = std::min(static_cast<int>(std::floor(row)), m_source - 1);
      const double b = std::min(row - l, 1.0);
      const Vec3 p00 = at(source.leaflet_node(k, l)), p10 = at(source.leaflet_node(k + 1, l));
      const Vec3 p01 = at(source.leaflet_node(k, l + 1));
      const Vec3 p11 = at(source.leaflet_node(k + 1, l + 1));
      x.segment<3>(3 * target.leaflet_node(i, j)) =
          a >= b ? Vec3(p00 + a * (p10 - p00) + b * (p11 - p10))
                 : Vec3(p00 + b * (p01 - p00) + a * (p11 - p01));
    }
  }
  // The papillary tips follow the leaflet grid (valve_model.hpp).
  const int source_tips = n_source * (m_source + 1);
  const int target_tips = target.circumferential_divisions * (m_target + 1);
  for (int t = 0; t < 2; ++t)
    if (source_tips + t < source.mesh.node_count() && target_tips + t < target.mesh.node_count())
      x.segment<3>(3 * (target_tips + t)) +=
          at(source_tips + t) - source.mesh.nodes[source_tips + t];
  return x;
}

}  // namespace valveplan::fem
