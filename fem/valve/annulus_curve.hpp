// The annulus as the valve generator meshes it (an ordered loop of points in the valve
// frame with the two commissures marked), and the closed-polyline geometry used on the way:
// arc length, arc-length resampling, the best-fit plane, in-plane dilation.
#pragma once

#include <vector>

#include "fem/core/types.hpp"
#include "fem/valve/valve_landmarks.hpp"

namespace valveplan::fem {

/// An annulus loop ready for meshing, in the valve frame (valve_landmarks.hpp).
/// points[0] is the posteromedial commissure; the points run counter-clockwise about +z;
/// points[anterolateral_commissure] is the other commissure, so [0, k] is the anterior
/// arc and [k, n) + [0] the posterior arc. Each point becomes one annulus node.
struct AnnulusCurve {
  std::vector<Vec3> points;          ///< [mm], valve frame
  int anterolateral_commissure = 0;  ///< index k of the anterolateral commissure, 0 < k < n
};

/// Length of the closed polyline loop[0], ..., loop[n-1], loop[0] [mm].
double closed_loop_perimeter(const std::vector<Vec3>& loop);

/// Arc length from loop[0] to each point along the loop [mm]; size n, first entry 0.
std::vector<double> cumulative_arc_length(const std::vector<Vec3>& loop);

/// Length of the closed loop's arc from loop[first] forward (increasing index, wrapping)
/// to loop[last] [mm].
double arc_length_between(const std::vector<Vec3>& loop, int first, int last);

/// Points along the closed loop's arc from loop[first] forward to loop[last] (linear
/// interpolation between the loop's points; the first is loop[first], loop[last] itself is
/// excluded), `factor` (>= 1) times denser within `end_zone` [mm] of either end of the arc
/// (each zone at most half the arc): the spacing is length / count between the zones and
/// that / factor in them, so the point count is round(count x (length + (factor - 1) x the
/// zones' length) / length). factor 1 or end_zone 0: `count` points at uniform arc-length
/// spacing. count >= 1.
std::vector<Vec3> resample_arc_refined_ends(const std::vector<Vec3>& loop, int first, int last,
                                            int count, double end_zone, double factor);
/// The closed loop (loop[0] the posteromedial commissure, loop[commissure] the
/// anterolateral one) as an AnnulusCurve: the anterior arc loop[0] -> loop[commissure] and
/// the posterior arc back to loop[0], each by resample_arc_refined_ends with its divisions.
AnnulusCurve resample_annulus_arcs(const std::vector<Vec3>& loop, int commissure,
                                   int anterior_divisions, int posterior_divisions, double end_zone,
                                   double factor);

/// Least-squares plane of the closed loop, each segment weighted by its length (so an
/// uneven point density does not bias it): centroid and unit normal (the eigenvector of
/// the smallest eigenvalue of the second-moment matrix). The normal is oriented so the
/// loop runs counter-clockwise about it. Requires >= 3 non-collinear points.
AnnularPlane fit_plane(const std::vector<Vec3>& loop);

/// Principal axes of the closed loop's arc-length weighted second moment about its
/// centroid (as in fit_plane): columns in decreasing order of the moment, so column 0 is
/// the major in-plane axis and column 2 the plane normal (signs arbitrary).
Mat3 principal_axes(const std::vector<Vec3>& loop);

/// Polar angle of `point` about the z axis [rad], in (-pi, pi].
double polar_angle(const Vec3& point);

/// True when the loop (valve frame) winds exactly once counter-clockwise about the z axis
/// with strictly increasing polar angle, i.e. it is star-shaped about the axis.
bool winds_once_about_axis(const std::vector<Vec3>& loop);

/// Scales the x and y components of every point by `factor` about the z axis (the
/// annulus centroid in the valve frame); z is kept (in-plane dilation).
void dilate_in_plane(AnnulusCurve* curve, double factor);

}  // namespace valveplan::fem
