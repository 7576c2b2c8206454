// Contact area and per-element contact map from the contact term's Gauss-point tractions.
#include "fem/metrics/contact_area_map.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

namespace valveplan::fem {
namespace {

/// Current unit normal of a shell at its centre: (x2 - x0) x (x3 - x1) for quad4,
/// (x1 - x0) x (x2 - x0) for tri3.
Vec3 element_normal(const Mesh& mesh, const VectorXd& x, int shell) {
  const auto& n = mesh.shells[shell].nodes;
  const Vec3 x0 = node_position(x, n[0]);
  const Vec3 normal = mesh.shells[shell].is_quad()
                          ? Vec3((node_position(x, n[2]) - x0)
                                     .cross(node_position(x, n[3]) - node_position(x, n[1])))
                          : Vec3((node_position(x, n[1]) - x0).cross(node_position(x, n[2]) - x0));
  const double length = normal.norm();
  return length > 0.0 ? Vec3(normal / length) : Vec3::Zero();
}

}  // namespace

void ContactAreaOptions::validate() const {
  if (!(pressure_threshold >= 0.0 && std::isfinite(pressure_threshold)))
    throw ConfigError("contact_area.pressure_threshold", "must be >= 0 MPa");
}

ContactAreaResult contact_area_map(const Mesh& mesh, const ContactTerm& term, const VectorXd& x,
                                   const ContactAreaOptions& options) {
  options.validate();
  VP_CHECK(x.size() >= 3 * mesh.node_count(), "state shorter than 3 x node count");
  const std::vector<ContactPointTraction> tractions = term.contact_tractions(x);
  const int shell_count = static_cast<int>(mesh.shells.size());
  int surface_count = 0;
  for (const ContactGaussPoint& g : term.gauss_points())
    surface_count = std::max(surface_count, g.surface + 1);
  std::vector<char> counted(surface_count, options.surfaces.empty() ? 1 : 0);
  for (int s : options.surfaces) {
    if (s < 0 || s >= surface_count)
      throw ConfigError("contact_area.surfaces", "surface " + std::to_string(s) +
                                                     " out of range [0, " +
                                                     std::to_string(surface_count) + ")");
    counted[s] = 1;
  }

  ContactAreaResult result;
  result.surface_area_mm2.assign(surface_count, 0.0);
  result.element_contact_fraction.assign(shell_count, 0.0);
  result.element_pressure_kpa.assign(shell_count, 0.0);
  result.element_contact_area_mm2.assign(shell_count, 0.0);
  std::vector<double> element_area(shell_count, 0.0);
  std::vector<Vec3> normal(shell_count, Vec3::Zero());
  std::vector<char> has_normal(shell_count, 0);
  for (const ContactPointTraction& t : tractions) {
    VP_CHECK(t.element >= 0 && t.element < shell_count, "contact point outside the mesh");
    if (!counted[t.surface]) continue;
    element_area[t.element] += t.area;
    if (!(t.magnitude > 0.0)) continue;
    if (!has_normal[t.element]) {
      normal[t.element] = element_normal(mesh, x, t.element);
      has_normal[t.element] = 1;
    }
    const double pressure = std::abs(t.traction.dot(normal[t.element]));
    if (!(pressure > options.pressure_threshold)) continue;
    ++result.contact_points;
    result.area_mm2 += t.area;
    result.surface_area_mm2[t.surface] += t.area;
    result.element_contact_area_mm2[t.element] += t.area;
    result.element_pressure_kpa[t.element] += 1e3 * pressure * t.area;
  }
  for (int e = 0; e < shell_count; ++e) {
    if (!(element_area[e] > 0.0)) continue;
    result.element_contact_fraction[e] = result.element_contact_area_mm2[e] / element_area[e];
    result.element_pressure_kpa[e] /= element_area[e];
  }
  result.area_cm2 = result.area_mm2 / 100.0;
  result.one_sided_area_cm2 = 0.5 * result.area_cm2;
  return result;
}

std::map<std::string, double> contact_area_by_region_cm2(
    const ContactAreaResult& result, const std::map<std::string, std::vector<int>>& regions) {
  const int shell_count = static_cast<int>(result.element_contact_area_mm2.size());
  std::map<std::string, double> areas;
  for (const auto& [name, shells] : regions) {
    double area = 0.0;
    for (const int e : shells)
      if (e >= 0 && e < shell_count) area += result.element_contact_area_mm2[e];
    areas[name] = area / 100.0;
  }
  return areas;
}

}  // namespace valveplan::fem
