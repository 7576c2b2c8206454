// Range checks of the parametric mitral valve parameters (see the header).
#include "fem/valve/mitral_valve_parameters.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

std::string key(const char* member) { return std::string("generator.") + member; }

template <typename T>
std::string got(T value) {
  std::ostringstream out;
  out << ", got " << value;
  return out.str();
}

// Throws unless low < value < high (open interval; infinities allowed as bounds).
void require_open(const char* member, double value, double low, double high,
                  const std::string& range) {
  if (!(std::isfinite(value) && value > low && value < high))
    throw ConfigError(key(member), "must be " + range + got(value));
}

// Throws unless low <= value <= high.
void require_closed(const char* member, double value, double low, double high,
                    const std::string& range) {
  if (!(std::isfinite(value) && value >= low && value <= high))
    throw ConfigError(key(member), "must be " + range + got(value));
}

}  // namespace

void MitralValveParameters::validate() const {
  constexpr double infinity = std::numeric_limits<double>::infinity();
  require_open("anteroposterior_diameter", anteroposterior_diameter, 0.0, infinity, "> 0 [mm]");
  require_open("intercommissural_diameter", intercommissural_diameter, 0.0, infinity, "> 0 [mm]");
  require_closed("saddle_height_ratio", saddle_height_ratio, 0.0, 0.5, "in [0, 0.5]");
  require_closed("anterior_depth_fraction", anterior_depth_fraction, 0.1, 0.9, "in [0.1, 0.9]");
  require_closed("trigone_fraction", trigone_fraction, 0.0, 0.5, "in [0, 0.5]");
  require_closed("dilation_percent", dilation_percent, -50.0, 100.0, "in [-50, 100] [%]");

  require_open("anterior_height", anterior_height, 0.0, infinity, "> 0 [mm]");
  require_open("posterior_height", posterior_height, 0.0, infinity, "> 0 [mm]");
  require_open("posterior_side_scallop_height", posterior_side_scallop_height, 0.0, infinity,
               "> 0 [mm]");
  require_open("commissural_height", commissural_height, 0.0, infinity, "> 0 [mm]");
  require_open("indentation_height", indentation_height, 0.0, infinity, "> 0 [mm]");
  require_open("posterior_indentation_height", posterior_indentation_height, 0.0, infinity,
               "> 0 [mm]");
  // Every scallop must rise from its indentations, so the free edge is scalloped.
  const struct {
    const char* member;
    double value;
    const char* indentation;
    double indentation_value;
  } peaks[] = {
      {"anterior_height", anterior_height, "indentation_height", indentation_height},
      {"commissural_height", commissural_height, "indentation_height", indentation_height},
      {"posterior_side_scallop_height", posterior_side_scallop_height, "indentation_height",
       indentation_height},
      {"posterior_side_scallop_height", posterior_side_scallop_height,
       "posterior_indentation_height", posterior_indentation_height},
      {"posterior_height", posterior_height, "posterior_indentation_height",
       posterior_indentation_height},
  };
  for (const auto& peak : peaks)
    if (peak.value < peak.indentation_value)
      throw ConfigError(key(peak.member), "must be >= " + key(peak.indentation) + " (" +
                                              std::to_string(peak.indentation_value) + " mm)" +
                                              got(peak.value));
  require_open("commissural_width", commissural_width, 0.0, infinity, "> 0 [mm]");
  require_closed("p2_width_fraction", p2_width_fraction, 0.1, 0.8, "in [0.1, 0.8]");
  if (!(leaflet_scale == 0.0 || (leaflet_scale >= 0.25 && leaflet_scale <= 4.0)))
    throw ConfigError(key("leaflet_scale"),
                      "must be 0 (automatic) or in [0.25, 4]" + got(leaflet_scale));
  require_closed("anterior_profile_exponent", anterior_profile_exponent, 0.1, 4.0, "in [0.1, 4]");
  require_closed("scallop_profile_exponent", scallop_profile_exponent, 0.1, 4.0, "in [0.1, 4]");
  require_closed("opening_angle_degrees", opening_angle_degrees, 0.0, 75.0, "in [0, 75] [deg]");

  require_open("mesh_size", mesh_size, 0.0, infinity, "> 0 [mm]");
  if (circumferential_divisions != 0 && circumferential_divisions < 24)
    throw ConfigError(key("circumferential_divisions"),
                      "must be 0 (from mesh_size) or >= 24" + got(circumferential_divisions));
  require_closed("commissural_refinement", commissural_refinement, 1.0, 8.0, "in [1, 8]");
  if (radial_divisions != 0 && radial_divisions < 2)
    throw ConfigError(key("radial_divisions"),
                      "must be 0 (from mesh_size) or >= 2" + got(radial_divisions));

  require_open("papillary_depth", papillary_depth, 0.0, infinity, "> 0 [mm]");
  require_closed("papillary_inset", papillary_inset, 0.0, 1.5, "in [0, 1.5]");
  require_closed("papillary_posterior_offset", papillary_posterior_offset, -50.0, 50.0,
                 "in [-50, 50] [mm]");

  require_open("marginal_chord_spacing", marginal_chord_spacing, 0.0, infinity, "> 0 [mm]");
  if (strut_chords_per_side < 0 || strut_chords_per_side > 10)
    throw ConfigError(key("strut_chords_per_side"),
                      "must be in [0, 10]" + got(strut_chords_per_side));
  require_closed("strut_height_fraction", strut_height_fraction, 0.05, 0.95, "in [0.05, 0.95]");
  if (basal_chords_per_scallop < 0 || basal_chords_per_scallop > 10)
    throw ConfigError(key("basal_chords_per_scallop"),
                      "must be in [0, 10]" + got(basal_chords_per_scallop));
  require_closed("basal_height_fraction", basal_height_fraction, 0.05, 0.95, "in [0.05, 0.95]");
  require_closed("chord_stiffness", chord_stiffness, 0.0, infinity, ">= 0 [N/mm]");
  require_closed("prolapse_chord_stiffness", prolapse_chord_stiffness, 0.0, infinity,
                 ">= 0 [N/mm]");
  require_closed("chord_slack", chord_slack, 0.0, infinity, ">= 0 [mm]");
  require_closed("prolapse_chord_slack", prolapse_chord_slack, 0.0, infinity, ">= 0 [mm]");
}

MitralValveParameters MitralValveParameters::with_leaflets_scaled(double factor) const {
  VP_CHECK(factor > 0.0, "a positive leaflet scale expected");
  MitralValveParameters scaled = *this;
  for (double* length : {&scaled.anterior_height, &scaled.posterior_height,
                         &scaled.posterior_side_scallop_height, &scaled.commissural_height,
                         &scaled.indentation_height, &scaled.posterior_indentation_height,
                         &scaled.commissural_width, &scaled.marginal_chord_spacing,
                         &scaled.papillary_depth, &scaled.papillary_posterior_offset})
    *length *= factor;
  scaled.leaflet_scale = 1.0;
  return scaled;
}

}  // namespace valveplan::fem
