// The parametric mitral valve generator (DESIGN.md §4): leaflets, papillary tips and
// chordae on a D-shaped saddle annulus or on a measured annulus, and the built-in variants
// builtin:normal, builtin:prolapse and builtin:dilated. The mesh layout is described in
// valve_model.hpp, the frame in valve_landmarks.hpp.
//
// Reference shape (open, mid-diastolic). Each annulus node P_i (valve frame, arc position
// s_i) hangs one straight generator line of length h(s_i) (leaflet_layout.hpp) into the
// ventricle, leaning toward the valve axis by the opening angle alpha:
//     F_i = P_i + h_i (sin(alpha) r_i - cos(alpha) z),   r_i = -(P_i,x, P_i,y, 0) / |.|,
// and the leaflet nodes divide P_i F_i into M equal parts: node (i, j) = P_i + (j/M)(F_i -
// P_i). Every generator line lies in the half-plane through the axis at the polar angle of
// P_i, and the annulus winds once about the axis with increasing polar angle (checked), so
// the leaflet surface is a graph over (polar angle, j) and cannot intersect itself; the
// free edge is a closed loop inside the annulus and the orifice is open. The leaflet
// height measured along the surface is exactly h(s_i). Because the inward lean is
// h sin(alpha), independent of the annulus size, a dilated annulus keeps the leaflets and
// opens the orifice.
//
// Papillary tips (parametric, or a measured annulus without papillary points): tip =
// papillary_inset x (the commissure's in-plane offset from the centroid), shifted by
// papillary_posterior_offset toward -y, papillary_depth below the annular plane (z = 0).
// Slack consistency. Chords run from the tips to their leaflet nodes with rest length =
// reference length, so in the open reference every chord is slack by delta. Closing
// moves the free edges up and toward a coaptation line; the tips are placed so that, for
// a crude closed state (free edges on a line a third of the anteroposterior diameter from
// the posterior annulus, 4 mm below the annular plane), the marginal chords of both
// leaflets lengthen: by ~3.4 mm (anterior) and ~3.1 mm (posterior, P1-P3) on average
// for the defaults, i.e. they engage after ~2 mm more of leaflet stretch or billowing.
// The short posterior leaflet swings about its hinge partly toward the tips, so plausible
// tip positions do not lengthen its chords by the full delta = 5 mm; ValveModel::chord_slack
// is per group so a smaller posterior slack can be set or calibrated. Closure runs must
// confirm all of this.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "fem/valve/annulus_curve.hpp"
#include "fem/valve/measured_annulus.hpp"
#include "fem/valve/mitral_valve_parameters.hpp"
#include "fem/valve/valve_model.hpp"

namespace valveplan::fem {

/// The valve on a prepared annulus: `curve` and the tips in the valve frame, `frame`
/// mapping them to world coordinates. Validates the parameters; throws ConfigError
/// ("generator.<key>") when the annulus does not wind once about the axis ("generator.annulus") or
/// a leaflet would lean past the axis ("generator.opening_angle_degrees").
ValveModel generate_mitral_valve(const AnnulusCurve& curve, const Vec3& tip_anterolateral,
                                 const Vec3& tip_posteromedial, const ValveFrame& frame,
                                 const MitralValveParameters& parameters, std::string name);

/// As above, with the leaflets laid out (heights, regions, chord insertions: everything
/// per grid column) by the arc lengths of `layout_curve` instead of `curve`'s own; the two
/// must have the same point count and commissure index. A dilated valve passes the
/// undilated annulus, so each column keeps its height, region and chords.
ValveModel generate_mitral_valve(const AnnulusCurve& curve, const AnnulusCurve& layout_curve,
                                 const Vec3& tip_anterolateral, const Vec3& tip_posteromedial,
                                 const ValveFrame& frame, const MitralValveParameters& parameters,
                                 std::string name);

/// The default papillary tips (anterolateral, posteromedial) for an annulus curve, in the
/// valve frame (see the file comment).
std::pair<Vec3, Vec3> default_papillary_tips(const AnnulusCurve& curve,
                                             const MitralValveParameters& parameters);

/// The parametric valve on the saddle annulus dilated in-plane by `dilation_percent` [%]
/// about its centroid (z kept). The divisions and the leaflet layout come from the
/// undilated annulus, so every dilation gives the same mesh topology, sets and chords
/// (indices correspond) and the same leaflet height in every grid column; only the
/// annulus, and with it the leaflets and the papillary tips, moves outward.
ValveModel parametric_mitral_valve(const MitralValveParameters& parameters,
                                   double dilation_percent = 0.0);

/// The names builtin_valve() accepts: "builtin:normal", "builtin:prolapse", "builtin:dilated".
const std::vector<std::string>& builtin_valve_names();

/// A built-in valve:
///  - builtin:normal: parametric_mitral_valve(parameters);
///  - builtin:prolapse: the same geometry, the P2 chord groups ("marginal_P2",
///    "basal_P2") weakened and elongated: prolapse_chord_stiffness (DESIGN.md §2: 30 mN/mm)
///    and prolapse_chord_slack (DESIGN.md §2's delta, 5 mm);
///  - builtin:dilated: parametric_mitral_valve(parameters, parameters.dilation_percent).
/// Throws ConfigError("valve") for an unknown name, listing the known ones.
ValveModel builtin_valve(std::string_view name, const MitralValveParameters& parameters);

/// The same built-in variant generated on a measured skeleton instead of the saddle
/// annulus (mitral_valve_from_skeleton; builtin:dilated dilates the measured loop), in
/// world (scanner) coordinates.
ValveModel builtin_valve(std::string_view name, const MitralValveParameters& parameters,
                         const MeasuredValveSkeleton& skeleton);

/// A valve on a measured annulus (measured_annulus.hpp), in world coordinates: the loop
/// resampled to the circumferential divisions, the tips clustered from the papillary
/// points or placed by the parameters. With `dilation_percent` the resampled loop is
/// dilated in its plane about its centroid as in parametric_mitral_valve (the leaflet
/// layout from the measured loop; default tips follow the dilated loop, measured ones stay
/// where they were measured). Throws InputError naming the source when the loop is
/// degenerate or does not wind once about its axis, ConfigError for a dilation outside
/// (-50, 100] %.
ValveModel mitral_valve_from_skeleton(const MeasuredValveSkeleton& skeleton,
                                      const MitralValveParameters& parameters,
                                      double dilation_percent = 0.0);

}  // namespace valveplan::fem
