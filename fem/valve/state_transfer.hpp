// Carrying a deformed state from one generated mesh of a valve to another mesh of the same
// valve at another mesh size: the start of mesh sequencing, where a closure solved on a
// coarse mesh starts the finer mesh's solve (`valveplan-bench-closure --coarse`;
// docs/closure_history.md, "Closure benchmark, 2026-12-24", where it is measured: the
// default mesh reaches the ramp's equilibrium from the carried state, but in no fewer steps).
//
// Both meshes are the generator's leaflet grids (valve_model.hpp): node (i, j) lies on the
// generator line of annulus node i at the fraction j / M of the leaflet height, so every
// leaflet node has grid coordinates (sigma, tau): sigma in [0, 1) the arc length along the
// mesh's own annulus polygon from node 0 (the posteromedial commissure in both) over the
// perimeter, tau = j / M. A target node is placed on the source's deformed leaflet surface
// at the source grid point (sigma, tau'), tau' = tau min(1, h_target / h_source): h the
// generator line's length (the leaflet height) at sigma, the source's interpolated
// linearly between its columns. Within a source cell the point is interpolated linearly
// over the cell's two triangles split along the diagonal from node (k, l) to (k+1, l+1),
// the split the crossing check (surface_intersections.hpp) uses.
//
// So every carried node lies on the source's deformed surface, and two leaflets that do
// not cross there do not cross in the carried state (measured on the prolapse closed at
// 2.5 and 2.0 mm: 0 crossing shell pairs). What each choice avoids, measured the same way
// (2026-12-24):
//  - a closest-point projection onto the source's reference shells collapsed the target's
//    rows past the coarse free edge onto it (the leaflet heights each grid resolves at the
//    commissural indentations differ by up to 0.9 mm at 2.5 mm): the tangent at the
//    carried state was indefinite beyond the shift ladder (an LU factorization each step);
//  - the displacement interpolated instead (the target's reference plus the source's
//    displacement), or the reference difference turned by the cell's deformation
//    gradient, put free-edge nodes through the other leaflet (3-12 crossing pairs);
//  - the bilinear cell instead of its triangles left 3-4 crossing pairs where the sheets
//    touch (the bilinear patch and its triangles differ by its twist, ~0.1 mm).
// Where the target leaflet is taller than the source's interpolation, its column is
// squeezed by h_source / h_target (at most ~13 % at 2.5 mm); where it is shorter, its free
// edge ends inside the source's last cell. The papillary tips take the source tips'
// displacements.
#pragma once

#include "fem/core/types.hpp"
#include "fem/valve/valve_model.hpp"

namespace valveplan::fem {

/// Target positions (3 per node [mm]) carried from `source_positions` (3 per source node)
/// as the file comment describes. Throws ConfigError("transfer") when either valve has no
/// generator grid (an imported mesh) or source_positions has the wrong size.
VectorXd transfer_grid_state(const ValveModel& source, const VectorXd& source_positions,
                             const ValveModel& target);

}  // namespace valveplan::fem
