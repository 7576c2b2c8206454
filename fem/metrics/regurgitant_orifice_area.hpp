// Regurgitant orifice area (ROA, DESIGN.md §5) by the shrink-wrap and ray-casting method
// of the FEBio/SlicerHeart workflow, automatic from the annulus loop.
//
// Method (lengths in mm, h = leaflet thickness):
//  1. Surface. The leaflet shells at the state x are triangulated (leaflet_surface.hpp)
//     into the mid-surface, whose BVH (triangle_bvh.hpp) gives the distance field, and
//     thickened into a solid of thickness h (offsets +-h/2 along the vertex normals plus
//     side walls at the free edges, as SlicerHeart does), whose BVH blocks the rays.
//  2. Patch. A ring patch spans the annulus loop (orifice_patch.hpp) with edge length
//     `resolution` and is dropped along -u onto the thickened leaflets from a lid above
//     them, holes filled harmonically; u is the atrial side: the side of
//     `atrial_direction` when given (valves give their frame's z), else -n when the
//     area-weighted mean height of the leaflets along the annulus (Newell) normal n is
//     positive, else +n. The guess fails for a closed valve whose leaflets rise above the
//     annular plane (the prolapse and dilated valves: it laid the patch from the ventricle).
//  3. Shrink-wrap onto the thickened surface (d = h/2) along the distance field with
//     smoothing, spanning holes (orifice_patch.hpp).
//  4. Candidates: patch cells whose centroid lies farther than candidate_distance_factor x h
//     (0.7 h) from the mid-surface (they are not lying on a leaflet).
//  5. Confirmation by rays. From a candidate's centroid, along its unit normal n_c and
//     along -n_c, a cone of rays_per_side rays (the axis, and rays_per_side - 1 rays at
//     cone_half_angle from it, evenly spread in azimuth). Each ray runs until it leaves the
//     valve's slab (the leaflets' extent along u, widened by h on each side; at most the
//     annulus mean diameter plus the slab thickness), or for ray_length when that is set.
//     A ray is clear when it reaches the chamber it heads for without passing leaflet
//     solid: it leaves the slab unhit, or it meets the annulus wall (the ruled surface from
//     each annulus segment along u, standing for the atrial and ventricular walls) and the
//     way on along the wall, up for a rising ray, down for a falling one, is free of tissue
//     to the slab's face (orifice_rays.hpp: a ray that met the other chamber's wall is
//     stopped by the leaflets' root at the annulus). A side passes when at least
//     clear_fraction of its rays are clear; the cell is confirmed when both sides pass
//     (flow can cross the valve there both ways).
//  6. Regions (orifice_regions.hpp). Confirmed cells sharing edges form seeds; each grows,
//     largest seed first, into neighbouring cells (the band between the confirmed cells and
//     the leaflets that step 4 cut off) that are open to some line along a direction D
//     (phi > 0: some of the cell's s^2 sub-triangle centroids, s = subdivisions, have both
//     rays +-D clear) or lie off the leaflets. Its area is its open shadow along D: the
//     lines along D, on a grid of (patch edge) / s across it, that cross the region at a
//     point whose rays both ways are clear, each line once. D is the direction within 60 deg
//     of the seeds' unit vector area in which that shadow is largest (a survey, then a
//     pattern search). Regions that meet are merged; regions smaller than
//     minimum_region_factor x h^2 are dropped.
// ROA = the sum of the kept regions' areas, in cm^2 (1 cm^2 = 100 mm^2).
//
// What it measures: the area of the opening between the thickened leaflets as seen along
// the direction from which it looks largest: the cross-section, across that direction, of
// the straight lines of sight through the valve. It is a lower bound of the anatomic
// orifice (every surface spanning the orifice is crossed by each of those lines), and it
// depends on the wrapped patch only through which of its cells a region reaches. Its
// edge is the shadow of the solid's edge, to within the grid. A free edge where the
// leaflet slopes by alpha from the plane normal to D casts a shadow (h/2) sin alpha
// wider than the mid-surface edge (its upper corner sticks out when the leaflet falls
// towards the hole, its lower corner when it rises), so a gap g between two such edges
// measures g - h sin alpha: g between horizontal edges, g - h between parallel vertical
// sheets. A gap narrower than about h holds no candidate (its middle, h/2 above the edges,
// is within 0.7 h of them) and counts as closed. An orifice whose opening turns along its
// length (a slit along a curved coaptation line) is seen whole from no one direction and
// measures short of its anatomic area: the dilated valve's 0.69 cm^2 against 0.80 for the
// coaptation gap summed over cuts (coaptation_gap.hpp, another lower bound), where the
// prolapse's window gives 0.59 against 0.63.
//
// Limits. Straight rays only, but a ray may end on the chamber's wall: an orifice that
// opens sideways under a billowing leaflet is confirmed when its rays run under the billow
// to the ventricular wall (before the wall rule, they had to leave the slab, and such a
// window was confirmed by one or two cells, or none, depending on the rays per cone); an
// orifice behind which leaflet tissue lies across every line of sight in the cone (flow
// that must turn around a flap) is not confirmed, as in SlicerHeart. The
// patch is laid from the atrial side along u, so an opening hidden under an overhanging
// leaflet from that side is not reached. A curved orifice loses 1 - cos(theta) of its
// area where its opening turns by theta from D. Difference from SlicerHeart's
// module, which reports the area of the cells beyond 0.7 h: that misses a band about h/2
// wide along every orifice edge (40 % of a 1 mm gap); step 6 grows the regions back to the
// edges.
#pragma once

#include <string>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/core/mesh.hpp"
#include "fem/metrics/orifice_patch.hpp"

namespace valveplan::fem {

/// Options of regurgitant_orifice_area(). Lengths in mm, angles in rad.
struct RoaOptions {
  double resolution = 0.0;            ///< patch edge length [mm]; 0 = the thickness h
  int max_iterations = 60;            ///< shrink-wrap iterations, >= 1
  double tolerance = 1e-2;            ///< stop when the largest normal move < tolerance x h, > 0
  double step_fraction = 0.5;         ///< shrink step beta in (0, 1]
  double smoothing_weight = 0.2;      ///< Laplacian weight mu > 0 against the attraction (1)
  double wrap_distance_factor = 0.5;  ///< patch settles at this x h from the mid-surface
  double candidate_distance_factor = 0.7;       ///< candidate cells: centroid farther than this x h
  double cone_half_angle = 0.5235987755982988;  ///< 30 degrees, in [0, pi/2)
  int rays_per_side = 9;               ///< rays per cone (axis + the rest on the cone), >= 1
  double clear_fraction = 0.5;         ///< share of clear rays for a side to pass, in (0, 1]
  double ray_length = 0.0;             ///< [mm]; 0 = until the ray leaves the valve's slab
  int subdivisions = 4;                ///< s: s^2 ray samples per grown cell, >= 1
  double minimum_region_factor = 1.0;  ///< drop regions smaller than this x h^2, >= 0
  /// Atrial side of the valve; zero = automatic (see the file comment).
  Vec3 atrial_direction = Vec3::Zero();

  /// Throws ConfigError naming the key ("roa.resolution", ...) and the allowed range.
  void validate() const;
};

/// One connected orifice region.
struct OrificeRegion {
  double area_cm2 = 0.0;          ///< [cm^2]
  Vec3 centroid = Vec3::Zero();   ///< area-weighted centroid [mm]
  Vec3 direction = Vec3::Zero();  ///< D: the direction it is measured along (unit, sign arbitrary)
  int cell_count = 0;             ///< patch cells with phi > 0
};

/// Per patch cell, for output (e.g. as cell data of the patch in VTK).
struct OrificeCell {
  double distance = 0.0;          ///< centroid distance to the leaflet mid-surface [mm]
  bool candidate = false;         ///< step 4
  bool confirmed = false;         ///< step 5
  double orifice_fraction = 0.0;  ///< phi of step 6, along the region's D (0 outside kept regions)
  int region = -1;                ///< index into RoaResult::regions, -1 = none
};

struct RoaResult {
  double area_cm2 = 0.0;               ///< ROA [cm^2]
  double area_mm2 = 0.0;               ///< the same [mm^2]
  std::vector<OrificeRegion> regions;  ///< kept regions, largest first
  OrificePatch patch;                  ///< the shrunk patch (nodes, triangles)
  std::vector<OrificeCell> cells;      ///< per patch triangle
  ShrinkWrapReport shrink;
  Vec3 atrial_direction = Vec3::Zero();  ///< u used (unit)
  int spanned_nodes = 0;                 ///< patch nodes whose drop passed through a hole
  /// Candidate cells confirmed by the cone test (step 5): the seeds of the regions. A
  /// region grown from one or two seeds is marginal (its cones only just find a way
  /// through; docs/closure_history.md, "The prolapse's orifice").
  int seed_cells = 0;
  double seconds = 0.0;                  ///< wall time of the call
  std::string message;  ///< warnings, e.g. an unconverged shrink-wrap (empty when none)
};

/// ROA of the leaflet shells `shells` (indices into mesh.shells) at DOF vector x [mm]
/// (3 per mesh node first), with the annulus given as an ordered closed loop of mesh node
/// indices (either orientation) and leaflet thickness `thickness` [mm] (> 0). Throws
/// ConfigError for bad options, an empty or out-of-range shell list, a loop of fewer than
/// 3 nodes or an out-of-range node, or thickness <= 0. Cost: a few shrink iterations of
/// one closest-point query per patch node and one sparse solve, then rays near orifices.
RoaResult regurgitant_orifice_area(const Mesh& mesh, const VectorXd& x,
                                   const std::vector<int>& shells,
                                   const std::vector<int>& annulus_loop, double thickness,
                                   const RoaOptions& options = {});

}  // namespace valveplan::fem
