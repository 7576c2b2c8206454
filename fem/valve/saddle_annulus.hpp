// The parametric D-shaped saddle annulus of the built-in mitral valve (DESIGN.md §4).
//
// Two half-ellipses share the commissural line: with D_ic the intercommissural and D_ap
// the anteroposterior diameter, f_a the anterior depth fraction and H = ratio D_ic the
// saddle height, the curve parameter theta in [0, 2 pi) gives (about the midpoint of the
// commissural line)
//     x = (D_ic / 2) cos(theta),
//     y = b(theta) sin(theta),   b = f_a D_ap (anterior, sin >= 0), (1 - f_a) D_ap (posterior),
//     z = -(H / 2) cos(2 theta).
// theta = 0 is the posteromedial commissure, pi/2 the anterior midpoint, pi the
// anterolateral commissure, 3 pi/2 the posterior midpoint (valve_landmarks.hpp frame). The
// anterior half-ellipse is the shallower one (f_a < 1/2): the flat side of the D. The
// curve is C1 (both halves have vertical tangents at the commissures). The saddle's low
// points are the commissures and its high points (toward the atrium) the anterior and
// posterior midpoints. The curve is then shifted so its arc-length centroid is the origin.
#pragma once

#include <vector>

#include "fem/valve/annulus_curve.hpp"
#include "fem/valve/mitral_valve_parameters.hpp"

namespace valveplan::fem {

/// The curve at parameter theta [rad], about the commissural line's midpoint [mm]
/// (before the shift to the centroid).
Vec3 saddle_annulus_point(double theta, const MitralValveParameters& parameters);

/// The curve sampled at `samples` uniform parameter steps (theta = 2 pi k / samples, k =
/// 0 .. samples - 1; samples even, so both commissures are samples), shifted so the
/// arc-length centroid is the origin [mm].
std::vector<Vec3> saddle_annulus_polyline(const MitralValveParameters& parameters,
                                          int samples = 4096);

/// The curve as an AnnulusCurve: the anterior arc (posteromedial to anterolateral
/// commissure) in `anterior_divisions` segments and the posterior arc in
/// `posterior_divisions` segments, of uniform arc length [mm] except within
/// parameters.commissural_refinement_zone() of the commissures, where they are
/// commissural_refinement times shorter (resample_arc_refined_ends; more segments).
AnnulusCurve saddle_annulus(const MitralValveParameters& parameters, int anterior_divisions,
                            int posterior_divisions);

}  // namespace valveplan::fem
