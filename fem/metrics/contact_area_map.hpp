// Contact (coaptation) area, CA (DESIGN.md §5): the leaflet area at Gauss points that
// carry leaflet-leaflet contact traction, with a per-element contact map for output.
//
// Input: the leaflet-leaflet ContactTerm (fem/terms/contact_term.hpp) and a state x. Its
// contact_tractions(x) give, per contact Gauss point i, the traction t_i (summed over the
// admissible partners within R_out) and the point's current area a_i. The point counts
// as in contact when
//     |t_i| > 0   and   p_i = |t_i . n_e| > pressure_threshold,
// n_e the current unit normal of its element (at the element centre) and p_i its normal
// contact pressure. With the default threshold 0 this is DESIGN's rule, every point with
// non-zero traction. Then
//     CA = sum of a_i over the points in contact [mm^2] (reported in cm^2),
// over both faces of every contact zone (two leaflets pressed together count twice); the
// one-sided area, CA / 2, is the zone's area seen from one leaflet.
//
// Edge effect. The potential acts up to R_out = 0.5 mm, so with threshold 0 a contact
// zone reaches past the partner's edge by the range of the force law, as far as
// l = min(sqrt(R_out^2 - d^2), d sqrt(1 - w_tol^2) / w_tol) at separation d (0.33 mm at
// d = 0.25 mm with the defaults); the zone's perimeter thus adds about l per unit length.
// A point above a straight partner edge sees half a plane, so half the pressure of the
// zone's interior: a threshold of half the pressure that presses the leaflets (e.g. half
// the systolic 13.3 kPa) puts the zone's edge on the partner's edge instead (corners are
// then rounded within about R_out).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/core/mesh.hpp"
#include "fem/terms/contact_term.hpp"

namespace valveplan::fem {

struct ContactAreaOptions {
  /// Normal contact pressure a point must exceed [MPa] (>= 0; 0 = any non-zero traction).
  double pressure_threshold = 0.0;
  /// Contact surfaces counted (indices in the ContactTerm's surface order); empty = all.
  std::vector<int> surfaces;

  /// Throws ConfigError ("contact_area.pressure_threshold") for a negative or non-finite
  /// threshold.
  void validate() const;
};

struct ContactAreaResult {
  double area_cm2 = 0.0;                 ///< CA over the counted surfaces, both faces [cm^2]
  double one_sided_area_cm2 = 0.0;       ///< CA / 2 [cm^2]
  double area_mm2 = 0.0;                 ///< CA [mm^2]
  std::vector<double> surface_area_mm2;  ///< per contact surface of the term [mm^2]
  int contact_points = 0;                ///< Gauss points in contact
  /// Per mesh shell: the in-contact share of its Gauss points' current area, in [0, 1];
  /// 0 for shells outside the counted surfaces.
  std::vector<double> element_contact_fraction;
  /// Per mesh shell: area-weighted mean normal contact pressure of its Gauss points [kPa]
  /// (points out of contact count as 0).
  std::vector<double> element_pressure_kpa;
  /// Per mesh shell: the current area of its Gauss points in contact [mm^2]; sums to
  /// area_mm2.
  std::vector<double> element_contact_area_mm2;
};

/// CA and the per-element contact map of `term` at state x (see the file comment). `mesh`
/// is the mesh the term was built on (shell count and nodes for the element normals).
ContactAreaResult contact_area_map(const Mesh& mesh, const ContactTerm& term, const VectorXd& x,
                                   const ContactAreaOptions& options = {});

/// CA per region [cm^2, both faces]: the in-contact area of the region's shells (indices
/// into the map's shells; a shell in several regions counts in each, indices out of range
/// are skipped), e.g. A1-P3 and the commissures of a valve.
std::map<std::string, double> contact_area_by_region_cm2(
    const ContactAreaResult& result, const std::map<std::string, std::vector<int>>& regions);

}  // namespace valveplan::fem
