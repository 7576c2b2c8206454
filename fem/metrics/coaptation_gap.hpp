// The coaptation gap along a valve's commissural line (DESIGN.md §5, "leaflet profile along
// a cut"): the leaflets at a state x cut by planes perpendicular to the line, and in each
// cut the narrowest opening between the two sides' thickened leaflets. Summed along the
// line it is an estimate of the orifice area independent of the ROA's shrink-wrap and rays
// (regurgitant_orifice_area.hpp): the area of the ruled surface of the cuts' narrowest
// segments, which spans the orifice where the leaflets leave it open.
//
// Method (lengths in mm, h = leaflet thickness):
//  - Solid. Every triangle of the mid-surface (leaflet_surface.hpp) is thickened into the
//    prism between its corners offset by -h/2 and +h/2 along the face normal; prisms
//    stand for the thickened leaflet (at a free edge the prism's side is the flat wall the
//    ROA's solid has there too).
//  - Cuts. Planes with unit normal e = (end - start) / |end - start| through start + s e,
//    s = (k + 1/2) spacing, k = 0 .. floor(|end - start| / spacing) - 1.
//  - Section. Each prism that straddles a cut gives a convex polygon (the convex hull of
//    the plane's crossings of the prism's 9 edges), on side A or B by its shell.
//  - Gap. The distance between the union of side A's polygons and the union of side B's,
//    0 where any two overlap: in a plane, the throat between two obstacles attached to
//    opposite walls of the channel is their closest approach, which every path from one
//    chamber to the other crosses.
// Area = sum over the cuts of gap x spacing. Given a plane (the annular plane), each cut
// also records the highest point of each side's mid-surface section above it: the billow
// profile along the line (a prolapsing P2 rises above the annular plane). The sections
// run up to the annulus, so on a saddle-shaped annulus a cut's height is at least the
// annulus' own there: a billow is a height above the annulus' highest point.
//
// What it is, and is not. A 2D throat per cut: it sees an opening whose narrowest section
// lies in the cut plane, whatever its direction in that plane (sideways under a billowing
// leaflet as well as along the valve axis), but the opening's extent along the line is
// counted along e, so an orifice whose line turns by theta from e is counted cos(theta)
// short, and a cut that grazes a leaflet at an angle sees it thicker than h. A third piece
// of leaflet between the two sides (a fold, a chord's tent) is counted with the side it
// belongs to by its shell and is not an obstacle of its own. A shell on both sides closes
// every cut through it. The annulus walls are not obstacles: where a leaflet comes closer
// to the opposite chamber wall than to the other side's leaflet, the narrowest opening
// runs to that wall and the cut overstates it (in the built-in valves the walls are far).
// With that proviso the sum is a lower bound of the anatomic orifice area: a surface that
// spans the orifice meets every cut in a curve that joins the two sides, at least the
// cut's gap long, and its area is at least the integral of those lengths (coarea).
#pragma once

#include <limits>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/core/types.hpp"

namespace valveplan::fem {

/// One cut of the coaptation-gap profile.
struct CoaptationCut {
  double position = 0.0;        ///< s: distance of the cut plane from `start` along e [mm]
  double gap = 0.0;             ///< narrowest opening between the sides [mm]; 0 = they touch
  bool sides_present = false;   ///< both sides cross this cut (else gap = 0)
  Vec3 point_a = Vec3::Zero();  ///< closest point of side A's section [mm] (when gap > 0)
  Vec3 point_b = Vec3::Zero();  ///< closest point of side B's section [mm]
  /// Highest point of side A's / B's mid-surface section above the plane (the billow
  /// profile) [mm]; -inf where the side does not cross the cut or no plane was given.
  double height_a = -std::numeric_limits<double>::infinity();
  double height_b = -std::numeric_limits<double>::infinity();
};

struct CoaptationGapProfile {
  std::vector<CoaptationCut> cuts;  ///< in order of position
  double spacing = 0.0;             ///< between cuts [mm]
  double area_mm2 = 0.0;            ///< sum of gap x spacing [mm^2]
  double area_cm2 = 0.0;            ///< the same [cm^2]
  double open_length = 0.0;         ///< spacing x the number of cuts with gap > 0 [mm]
  /// The highest height_a / height_b over the cuts (billow above the plane) [mm].
  double highest_a = -std::numeric_limits<double>::infinity();
  double highest_b = -std::numeric_limits<double>::infinity();
  double seconds = 0.0;             ///< wall time of the call
};

/// The profile of the shells `side_a` and `side_b` (indices into mesh.shells) at DOF
/// vector x [mm] (3 per mesh node first) between the points `start` and `end` [mm], for
/// leaflet thickness `thickness` and cut spacing `spacing` [mm]; with a non-zero
/// `up_direction` also the sections' heights above the plane through `plane_origin` with
/// that normal (the annular plane, toward the atrium: the billow profile). Throws
/// ConfigError ("coaptation_gap.*") for an out-of-range shell, an empty side, start = end,
/// or thickness or spacing <= 0.
CoaptationGapProfile coaptation_gap_profile(const Mesh& mesh, const VectorXd& x,
                                            const std::vector<int>& side_a,
                                            const std::vector<int>& side_b, const Vec3& start,
                                            const Vec3& end, double thickness, double spacing,
                                            const Vec3& plane_origin = Vec3::Zero(),
                                            const Vec3& up_direction = Vec3::Zero());

}  // namespace valveplan::fem
