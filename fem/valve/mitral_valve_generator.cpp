// The parametric mitral valve generator and the built-in variants (see the header).
#include "fem/valve/mitral_valve_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/valve/chordae_layout.hpp"
#include "fem/valve/leaflet_layout.hpp"
#include "fem/valve/saddle_annulus.hpp"

namespace valveplan::fem {
namespace {

// Circumferential divisions (anterior arc, posterior arc) for an annulus of the given
// anterior arc length and perimeter [mm].
std::pair<int, int> split_divisions(double anterior_arc, double perimeter,
                                    const MitralValveParameters& parameters) {
  const int total =
      parameters.circumferential_divisions > 0
          ? parameters.circumferential_divisions
          : std::max(24, static_cast<int>(std::lround(perimeter / parameters.mesh_size)));
  const int anterior =
      std::clamp(static_cast<int>(std::lround(total * anterior_arc / perimeter)), 3, total - 3);
  return {anterior, total - anterior};
}

// Points of the dense saddle polyline the divisions and the automatic leaflet scale are
// measured on.
constexpr int annulus_samples = 4096;

// Throws ConfigError unless the dilation is in (-50, 100] %.
void check_dilation(double dilation_percent) {
  if (!(dilation_percent > -50.0 && dilation_percent <= 100.0))
    throw ConfigError("generator.dilation_percent",
                      "must be in (-50, 100] [%], got " + std::to_string(dilation_percent));
}

// Adds the shell sets of the regions, the leaflets and "leaflets".
void add_shell_sets(const std::vector<LeafletRegion>& column_regions, int radial, Mesh* mesh) {
  const int n = static_cast<int>(column_regions.size());
  for (int j = 0; j < radial; ++j)
    for (int i = 0; i < n; ++i) {
      const int shell = j * n + i;
      const LeafletRegion region = column_regions[i];
      mesh->shell_sets[std::string(region_name(region))].push_back(shell);
      const char* leaflet = is_anterior(region)    ? "anterior"
                            : is_posterior(region) ? "posterior"
                                                   : "commissural";
      mesh->shell_sets[leaflet].push_back(shell);
      mesh->shell_sets["leaflets"].push_back(shell);
    }
}

}  // namespace

std::pair<Vec3, Vec3> default_papillary_tips(const AnnulusCurve& curve,
                                             const MitralValveParameters& parameters) {
  auto tip_below = [&](const Vec3& commissure) {
    return Vec3(parameters.papillary_inset * commissure.x(),
                parameters.papillary_inset * commissure.y() - parameters.papillary_posterior_offset,
                -parameters.papillary_depth);
  };
  return {tip_below(curve.points[curve.anterolateral_commissure]), tip_below(curve.points[0])};
}

ValveModel generate_mitral_valve(const AnnulusCurve& curve, const Vec3& tip_anterolateral,
                                 const Vec3& tip_posteromedial, const ValveFrame& frame,
                                 const MitralValveParameters& parameters, std::string name) {
  return generate_mitral_valve(curve, curve, tip_anterolateral, tip_posteromedial, frame,
                               parameters, std::move(name));
}

ValveModel generate_mitral_valve(const AnnulusCurve& curve, const AnnulusCurve& layout_curve,
                                 const Vec3& tip_anterolateral, const Vec3& tip_posteromedial,
                                 const ValveFrame& frame, const MitralValveParameters& parameters,
                                 std::string name) {
  parameters.validate();
  const int n = static_cast<int>(curve.points.size());
  const int k = curve.anterolateral_commissure;
  VP_CHECK(n >= 6 && k > 0 && k < n, "an annulus curve with both commissures expected");
  VP_CHECK(static_cast<int>(layout_curve.points.size()) == n &&
               layout_curve.anterolateral_commissure == k,
           "the layout curve must have the annulus curve's points and commissures");
  if (!winds_once_about_axis(curve.points))
    throw ConfigError("generator.annulus",
                      "must wind once counter-clockwise about the valve axis "
                      "(star-shaped about its centroid)");
  const std::vector<double> arc = cumulative_arc_length(layout_curve.points);
  const double perimeter = closed_loop_perimeter(layout_curve.points);
  const LeafletLayout layout(arc[k], perimeter - arc[k], parameters);
  const int m = parameters.radial_divisions > 0
                    ? parameters.radial_divisions
                    : std::max(2, static_cast<int>(std::ceil(
                                      layout.tallest_height() / parameters.mesh_size - 1e-9)));
  const double alpha = parameters.opening_angle_degrees * std::numbers::pi / 180.0;

  ValveModel valve;
  valve.name = std::move(name);
  valve.parameters = parameters;
  valve.circumferential_divisions = n;
  valve.radial_divisions = m;
  Mesh& mesh = valve.mesh;
  const LeafletGrid grid{n, m, arc};

  // Leaflet nodes along the generator lines.
  mesh.nodes.resize(static_cast<size_t>(n) * (m + 1));
  for (int i = 0; i < n; ++i) {
    const Vec3& annulus = curve.points[i];
    const double height = layout.height(arc[i]);
    const double radius = annulus.head<2>().norm();
    const double lean = height * std::sin(alpha);
    if (lean > 0.9 * radius) {
      std::ostringstream message;
      message << "too large: the leaflet at annulus node " << i << " (height " << height
              << " mm) would lean " << lean << " mm inward, past 90 % of its distance " << radius
              << " mm from the axis";
      throw ConfigError("generator.opening_angle_degrees", message.str());
    }
    const Vec3 inward(-annulus.x() / radius, -annulus.y() / radius, 0.0);
    const Vec3 free_edge = annulus + lean * inward - height * std::cos(alpha) * Vec3::UnitZ();
    for (int j = 0; j <= m; ++j)
      mesh.nodes[grid.node(i, j)] =
          frame.to_world(annulus + (static_cast<double>(j) / m) * (free_edge - annulus));
  }

  // Quad shells, counter-clockwise about the atrial-side normal, and their regions.
  std::vector<LeafletRegion> column_regions(n);
  for (int i = 0; i < n; ++i) {
    const double next = i + 1 < n ? arc[i + 1] : perimeter;
    column_regions[i] = layout.region(0.5 * (arc[i] + next));
  }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      mesh.shells.push_back(
          {{grid.node(i, j), grid.node(i + 1, j), grid.node(i + 1, j + 1), grid.node(i, j + 1)}});
  add_shell_sets(column_regions, m, &mesh);

  // Papillary tips and chordae.
  const int anterolateral_tip = mesh.node_count();
  mesh.nodes.push_back(frame.to_world(tip_anterolateral));
  const int posteromedial_tip = mesh.node_count();
  mesh.nodes.push_back(frame.to_world(tip_posteromedial));
  const std::vector<std::string> groups =
      add_chordae(grid, layout, anterolateral_tip, posteromedial_tip, parameters, &mesh);
  for (const std::string& group : groups) {
    valve.chord_stiffness[group] = parameters.chord_stiffness;
    valve.chord_slack[group] = parameters.chord_slack;
  }

  // Landmarks and node sets.
  ValveLandmarks& landmarks = valve.landmarks;
  landmarks.frame = frame;
  for (int i = 0; i < n; ++i) {
    landmarks.annulus_loop.push_back(grid.node(i, 0));
    landmarks.free_edge_loop.push_back(grid.node(i, m));
  }
  const double anterior_arc = layout.anterior_arc();
  const double trigone = parameters.trigone_fraction * anterior_arc;
  landmarks.commissure_posteromedial = grid.node(0, 0);
  landmarks.commissure_anterolateral = grid.node(k, 0);
  landmarks.trigone_posteromedial = grid.node(grid.nearest_column(trigone, perimeter), 0);
  landmarks.trigone_anterolateral =
      grid.node(grid.nearest_column(anterior_arc - trigone, perimeter), 0);
  landmarks.anterior_midpoint = grid.node(grid.nearest_column(0.5 * anterior_arc, perimeter), 0);
  landmarks.posterior_midpoint =
      grid.node(grid.nearest_column(anterior_arc + 0.5 * layout.posterior_arc(), perimeter), 0);
  landmarks.papillary_anterolateral = anterolateral_tip;
  landmarks.papillary_posteromedial = posteromedial_tip;
  landmarks.papillary_anterolateral_position = mesh.nodes[anterolateral_tip];
  landmarks.papillary_posteromedial_position = mesh.nodes[posteromedial_tip];
  std::vector<Vec3> annulus_world;
  for (const int node : landmarks.annulus_loop) annulus_world.push_back(mesh.nodes[node]);
  landmarks.annular_plane = fit_plane(annulus_world);
  if (landmarks.annular_plane.normal.dot(frame.z_axis()) < 0.0)
    landmarks.annular_plane.normal = -landmarks.annular_plane.normal;

  mesh.node_sets["annulus"] = landmarks.annulus_loop;
  mesh.node_sets["free_edge"] = landmarks.free_edge_loop;
  mesh.node_sets["commissures"] = {landmarks.commissure_posteromedial,
                                   landmarks.commissure_anterolateral};
  mesh.node_sets["trigones"] = {landmarks.trigone_posteromedial, landmarks.trigone_anterolateral};
  mesh.node_sets["papillary_anterolateral"] = {anterolateral_tip};
  mesh.node_sets["papillary_posteromedial"] = {posteromedial_tip};
  mesh.node_sets["papillary_tips"] = {anterolateral_tip, posteromedial_tip};
  return valve;
}

ValveModel parametric_mitral_valve(const MitralValveParameters& given, double dilation_percent) {
  given.validate();
  check_dilation(dilation_percent);
  const MitralValveParameters parameters =
      given.with_leaflets_scaled(given.leaflet_scale > 0.0 ? given.leaflet_scale : 1.0);
  const std::vector<Vec3> dense = saddle_annulus_polyline(parameters, annulus_samples);
  const auto [anterior, posterior] = split_divisions(
      arc_length_between(dense, 0, annulus_samples / 2), closed_loop_perimeter(dense), parameters);
  const AnnulusCurve layout_curve = saddle_annulus(parameters, anterior, posterior);
  AnnulusCurve curve = layout_curve;
  dilate_in_plane(&curve, 1.0 + dilation_percent / 100.0);
  const auto [tip_anterolateral, tip_posteromedial] = default_papillary_tips(curve, parameters);
  return generate_mitral_valve(curve, layout_curve, tip_anterolateral, tip_posteromedial,
                               ValveFrame{}, parameters, "parametric");
}

const std::vector<std::string>& builtin_valve_names() {
  static const std::vector<std::string> names{"builtin:normal", "builtin:prolapse",
                                              "builtin:dilated"};
  return names;
}

namespace {

// The built-in variant `name` on the geometry `generate(dilation_percent)` gives.
template <class Generate>
ValveModel builtin_variant(std::string_view name, const MitralValveParameters& parameters,
                           const Generate& generate) {
  ValveModel valve;
  if (name == "builtin:normal") {
    valve = generate(0.0);
  } else if (name == "builtin:prolapse") {
    valve = generate(0.0);
    for (auto& [group, stiffness] : valve.chord_stiffness)
      if (group.ends_with("_P2")) stiffness = parameters.prolapse_chord_stiffness;
    for (auto& [group, slack] : valve.chord_slack)
      if (group.ends_with("_P2")) slack = parameters.prolapse_chord_slack;
  } else if (name == "builtin:dilated") {
    valve = generate(parameters.dilation_percent);
  } else {
    std::string known;
    for (const std::string& candidate : builtin_valve_names())
      known += (known.empty() ? "" : ", ") + candidate;
    throw ConfigError("valve",
                      "unknown built-in valve '" + std::string(name) + "'; known: " + known);
  }
  valve.name = std::string(name);
  return valve;
}

}  // namespace

ValveModel builtin_valve(std::string_view name, const MitralValveParameters& parameters) {
  return builtin_variant(name, parameters, [&](double dilation_percent) {
    return parametric_mitral_valve(parameters, dilation_percent);
  });
}

ValveModel builtin_valve(std::string_view name, const MitralValveParameters& parameters,
                         const MeasuredValveSkeleton& skeleton) {
  ValveModel valve = builtin_variant(name, parameters, [&](double dilation_percent) {
    return mitral_valve_from_skeleton(skeleton, parameters, dilation_percent);
  });
  valve.name = std::string(name) + " on " + skeleton.annulus_source;
  return valve;
}

ValveModel mitral_valve_from_skeleton(const MeasuredValveSkeleton& skeleton,
                                      const MitralValveParameters& given, double dilation_percent) {
  given.validate();
  check_dilation(dilation_percent);
  const MeasuredAnnulus annulus = orient_measured_annulus(skeleton);
  const double scale =
      given.leaflet_scale > 0.0
          ? given.leaflet_scale
          : closed_loop_perimeter(annulus.loop) /
                closed_loop_perimeter(saddle_annulus_polyline(given, annulus_samples));
  const MitralValveParameters parameters = given.with_leaflets_scaled(scale);
  const auto [anterior, posterior] =
      split_divisions(arc_length_between(annulus.loop, 0, annulus.anterolateral_commissure),
                      closed_loop_perimeter(annulus.loop), parameters);
  const AnnulusCurve layout_curve = resample_measured_annulus(
      annulus, anterior, posterior, parameters.commissural_refinement_zone(),
      parameters.commissural_refinement);
  AnnulusCurve curve = layout_curve;
  dilate_in_plane(&curve, 1.0 + dilation_percent / 100.0);
  if (!winds_once_about_axis(curve.points))
    throw InputError(skeleton.annulus_source, 0,
                     "the annulus loop does not wind once about its best-fit axis (it is not "
                     "star-shaped about its centroid), which the valve generator requires");
  std::pair<Vec3, Vec3> tips;
  if (skeleton.papillary_points.empty()) {
    tips = default_papillary_tips(curve, parameters);
  } else {
    std::vector<Vec3> local;
    for (const Vec3& point : skeleton.papillary_points)
      local.push_back(annulus.frame.to_local(point));
    tips = cluster_papillary_tips(local, skeleton.papillary_source);
  }
  return generate_mitral_valve(curve, layout_curve, tips.first, tips.second, annulus.frame,
                               parameters, skeleton.annulus_source);
}

}  // namespace valveplan::fem
