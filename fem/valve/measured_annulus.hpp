// A measured (image-derived) valve skeleton, an annulus loop and optional papillary tip
// points in scanner coordinates, turned into what the valve generator needs: the valve
// frame (valve_landmarks.hpp), the loop reordered in that frame, and two papillary tips.
//
// Frame detection:
//  1. the best-fit plane of the loop (arc-length weighted, annulus_curve.hpp) gives the
//     origin (centroid) and the axis; the axis points away from the papillary points when
//     they are given (the tips lie in the ventricle, at -z), otherwise it is the
//     orientation about which the loop runs counter-clockwise (the loop order is then
//     taken to be counter-clockwise seen from the atrium);
//  2. the commissures are the two loop points extreme along the major in-plane axis;
//  3. the anterior arc is the one containing the loop point nearest to an anterior hint
//     point when given, otherwise the flatter one: the arc whose farthest point from the
//     commissural line is nearer (the straight side of the D lies close to the line);
//  4. y points from the commissural line toward the anterior arc, x = y x z; the
//     commissure with x > 0 is the posteromedial one.
// Papillary tips: the points are clustered into two groups by k-means (k = 2, started
// from the two points extreme along x); each tip is its cluster's mean, the one at
// smaller x being the anterolateral tip.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fem/valve/annulus_curve.hpp"
#include "fem/valve/valve_landmarks.hpp"

namespace valveplan::fem {

/// Measured input, in world (scanner) coordinates [mm].
struct MeasuredValveSkeleton {
  std::vector<Vec3> annulus;           ///< ordered closed loop, >= 8 points, last != first
  std::string annulus_source;          ///< names the loop in messages (its file)
  std::vector<Vec3> papillary_points;  ///< optional: chordal origins of both muscles, >= 2
  std::string papillary_source;        ///< names the papillary points in messages
  std::optional<Vec3> anterior_hint;   ///< optional: a point on the anterior (aortic) side
};

/// The loop in its valve frame.
struct MeasuredAnnulus {
  ValveFrame frame;
  /// The input points in the valve frame, reordered to run counter-clockwise about z from
  /// the posteromedial commissure (loop[0]).
  std::vector<Vec3> loop;
  int anterolateral_commissure = 0;  ///< index into loop
};

/// Finds the frame and commissures (see the file comment). Throws InputError naming
/// annulus_source for fewer than 8 points or a degenerate (collinear) loop.
MeasuredAnnulus orient_measured_annulus(const MeasuredValveSkeleton& skeleton);

/// The loop resampled for meshing: the anterior arc in `anterior_divisions` and the
/// posterior arc in `posterior_divisions` uniform arc-length segments, `factor` times
/// shorter (and more) within `end_zone` [mm] of the commissures
/// (resample_arc_refined_ends).
AnnulusCurve resample_measured_annulus(const MeasuredAnnulus& annulus, int anterior_divisions,
                                       int posterior_divisions, double end_zone, double factor);

/// Two tips (anterolateral, posteromedial) in the valve frame from points given in the
/// valve frame, by k-means with k = 2. Throws InputError naming `source` when there are
/// fewer than 2 points or they do not split into two clusters (all coincide along x).
std::pair<Vec3, Vec3> cluster_papillary_tips(const std::vector<Vec3>& points,
                                             const std::string& source);

}  // namespace valveplan::fem
