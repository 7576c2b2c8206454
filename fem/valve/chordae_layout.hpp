// Where the chordae tendineae of the parametric valve run (DESIGN.md §3 "Chordae"): each
// chord is a two-node spring from a papillary tip to a leaflet node, grouped by kind and
// segment so each group's f_s can be set (prolapse) or calibrated.
//
// Kinds, each papillary muscle serving the half of the valve on its side
// (LeafletLayout::anterolateral_side):
//  - marginal: N = max(1, round(perimeter / marginal_chord_spacing)) chords at equal arc
//    steps from the first grid column (the posteromedial commissure), each to the free-edge
//    node of the nearest column, so N does not change with the mesh; groups "marginal_A1"
//    ... "marginal_P3" and "marginal_commissural" by the segment of the node;
//  - strut: strut_chords_per_side per muscle into the anterior leaflet belly at
//    strut_height_fraction of the height, spread over 25-45 % (posteromedial side) and
//    55-75 % (anterolateral side) of the anterior leaflet's annulus arc; group "strut";
//  - basal: basal_chords_per_scallop per posterior scallop near the annulus, at
//    basal_height_fraction of the height, evenly spread across the scallop; groups
//    "basal_P1", "basal_P2", "basal_P3" (P2's chords split between the two muscles).
// Insertions are snapped to the nearest grid column and row (rows 1 .. M - 1 for strut
// and basal chords). Rest lengths are the reference lengths (the spring term's default);
// the slack delta is applied by the tension-only law on top.
#pragma once

#include <string>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/valve/leaflet_layout.hpp"
#include "fem/valve/mitral_valve_parameters.hpp"

namespace valveplan::fem {

/// The structured leaflet grid: node (i, j) = j N + i (valve_model.hpp).
struct LeafletGrid {
  int circumferential = 0;  ///< N
  int radial = 0;           ///< M
  std::vector<double> arc;  ///< annulus arc position of column i's annulus node [mm], size N

  int node(int i, int j) const {
    return j * circumferential + ((i % circumferential) + circumferential) % circumferential;
  }
  /// The column whose annulus node is nearest (periodically) to arc position s [mm].
  int nearest_column(double arc_position, double perimeter) const;
};

/// Appends the chordae to mesh->springs, from tip node `tip_anterolateral` or
/// `tip_posteromedial` to leaflet nodes, and adds one spring set per non-empty group plus
/// "chordae". Returns the group names in creation order.
std::vector<std::string> add_chordae(const LeafletGrid& grid, const LeafletLayout& layout,
                                     int tip_anterolateral, int tip_posteromedial,
                                     const MitralValveParameters& parameters, Mesh* mesh);

}  // namespace valveplan::fem
