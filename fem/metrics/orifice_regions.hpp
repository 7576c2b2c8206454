// Step 6 of the ROA metric (regurgitant_orifice_area.hpp): orifice regions grown from the
// ray-confirmed patch cells out to the leaflet edges, each measured as its open shadow
// along the direction in which that shadow is largest.
//
// Seeds. Confirmed cells sharing an edge form components; each has the vector area
// V = sum (cell area x oriented unit normal) and the seeds' direction D0 = V / |V|.
// Components are grown largest |V| first, so that a big region, not a speck, takes the
// cells they share.
// Growth along a direction D. Breadth-first from the component's cells into edge
// neighbours not yet owned by an earlier region: each reached cell's orifice fraction phi
// is the share of its s^2 sub-triangle centroids whose rays +-D are clear
// (orifice_rays.hpp); cells with phi > 0 join and grow further, and so do cells off the
// leaflets (candidates of step 4, farther than 0.7 h from them) whatever their phi: a
// strip of the patch that no sampled line crosses open must not cut the growth off from
// the rest of the same hole. Cells lying on the leaflets with phi = 0 stop the growth. A
// component that reaches a cell of an earlier region (or whose own cells were reached by
// one) is merged into it.
// Open shadow along D. Across D a square grid of spacing delta, one line along D through a
// jittered point of each square (straight orifice edges then do not alias with the
// grid); a line that crosses one of the region's cells at a point whose rays +-D are clear
// counts delta^2. Each line counts once, however often the cells cross it: where the patch
// folds over itself (it runs down a sideways window and back along the leaflet beneath)
// summing the cells' projected open areas would count those lines twice, and a search over
// D would seek out the directions that do. From every crossing of a line its two rays are
// the same line, so any crossing decides.
// Direction. D maximizes the open shadow over the cap of directions within 60 deg of D0:
// a survey of 61 directions (rings 15 deg apart, s = 1), then a pattern search from the
// best (6 directions at radius 8 deg around the current best, moving to the best of them
// or halving the radius, down to 2 deg; s = 2; at most 48 growths); both on a grid of
// about 200 lines across the region as seen along D0 (delta between the final grid and
// half a patch cell). The area is the open shadow of the final growth along D with the
// full s and delta = (mean patch edge) / s. Why the largest: a window that opens sideways
// under a billowing leaflet, or a slit along a curved coaptation line, is crossed by
// straight lines only in a narrow range of directions, and the seeds' vector area (the
// patch's own orientation there) is not among them; measured along D0 the prolapse's
// orifice read 0.375 or 0.59 cm^2 depending on which cells the shrink-wrap left as seeds
// (two fixed points of the wrap), along the best D 0.58-0.59 for both.
// Area of a merged region: the sum of its components' shadows. Its centroid: the mean of
// its cell centroids weighted by phi x (cell area) x |n . D|; its direction: D of its
// first (largest) component. Regions below the minimum area are dropped; the rest are
// sorted by area, largest first.
#pragma once

#include <vector>

#include "fem/metrics/orifice_patch.hpp"
#include "fem/metrics/orifice_rays.hpp"

namespace valveplan::fem {

struct GrownRegion {
  double area_mm2 = 0.0;          ///< open shadow along the direction [mm^2]
  Vec3 centroid = Vec3::Zero();   ///< [mm]
  Vec3 direction = Vec3::Zero();  ///< D, unit (sign arbitrary)
  int cell_count = 0;             ///< cells with phi > 0
};

struct GrownRegions {
  std::vector<GrownRegion> regions;   ///< kept regions, largest first
  std::vector<int> cell_region;       ///< per patch cell: index into regions, -1 = none
  std::vector<double> cell_fraction;  ///< per patch cell: phi in a kept region, else 0
};

/// Grows the regions over `patch` (cells = its triangles) from the cells flagged in
/// `confirmed`, through the cells flagged in `off_leaflets` (one flag per cell each), with
/// rays of `blockers`, s = `subdivisions` (>= 1), and drops regions whose area is below
/// `minimum_area` [mm^2]. `fallback_direction` (unit) is used for a seed whose
/// vector area vanishes.
GrownRegions grow_orifice_regions(const OrificePatch& patch, const std::vector<char>& confirmed,
                                  const std::vector<char>& off_leaflets,
                                  const RayBlockers& blockers, int subdivisions,
                                  double minimum_area, const Vec3& fallback_direction);

}  // namespace valveplan::fem
