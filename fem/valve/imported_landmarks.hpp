// Landmarks of an imported valve mesh (valve_landmarks.hpp), computed from the mesh and the
// sets the side file or the mesh names: the atrial direction, the annulus loop ordered and
// oriented, the annular plane, the valve frame, the commissures, trigones, arc midpoints,
// papillary tips and the free-edge loop. Used by valve_import.cpp.
//
// Rules (docs/valve_import.md):
//  - atrial direction: the annulus' best-fit normal, pointing away from the papillary tips
//    when there are any (they lie in the ventricle), otherwise along the leaflets' vector
//    area (the generator's convention: shell normals point to the atrium). When there are
//    tips and the leaflet normals point to the ventricle, every leaflet shell is flipped
//    (node order reversed), so positive pressure still closes the valve;
//  - annulus loop: order "listed" keeps the set's order; "boundary" walks the leaflet
//    surface's boundary edges through the set; "auto" keeps the set's order when it is
//    already a closed loop of mesh edges and walks otherwise. The loop then runs
//    counter-clockwise about the atrial direction (reversed if needed, keeping its first
//    node) and starts at the start node, else (mitral) at the posteromedial commissure,
//    else at the set's first node;
//  - mitral frame: z atrial, x along the commissural line from the anterolateral to the
//    posteromedial commissure, y = z x x toward the anterior arc. The commissures are the
//    two nodes of the commissure set, else the loop nodes extreme along its major in-plane
//    axis. The anterior arc is the one holding more nodes of the "anterior" shell set, else
//    the shorter one; the loop runs from the posteromedial commissure over it;
//  - tricuspid frame: z atrial, x the major in-plane axis (sign: the loop's first node at
//    x >= 0), y = z x x; no commissure, trigone or midpoint landmarks;
//  - a frame given by the side file replaces the computed one (and the atrial direction).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fem/io/mesh_source.hpp"
#include "fem/valve/valve_landmarks.hpp"
#include "fem/valve/valve_model.hpp"

namespace valveplan::fem {

/// What the loader found in the mesh and the side file (node and shell indices).
struct LandmarkInputs {
  ValveKind kind = ValveKind::mitral;
  std::vector<int> leaflet_shells;
  std::vector<int> anterior_shells;          ///< may be empty
  std::vector<int> annulus_members;          ///< in the set's order
  std::string annulus_what;                  ///< e.g. "node set 'annulus'" (messages)
  std::string annulus_order = "auto";        ///< "auto" | "listed" | "boundary"
  std::optional<int> annulus_start;          ///< node index (a member)
  std::vector<int> papillary_nodes;          ///< all papillary tip nodes (may be empty)
  std::vector<int> papillary_anterolateral;  ///< optional groups (mitral)
  std::vector<int> papillary_posteromedial;
  std::optional<std::vector<int>> commissures;  ///< 2 annulus nodes (mitral)
  std::optional<std::vector<int>> trigones;     ///< 2 annulus nodes (mitral)
  std::optional<std::vector<int>> free_edge;    ///< node set, any order
  std::string free_edge_what;                   ///< e.g. "node set 'free_edge'"
  /// A frame given by the side file: its z is the atrial direction, its x the x axis
  /// (the commissure with x > 0 is the posteromedial one), its origin the origin.
  std::optional<ValveFrame> frame;
};

/// Orients the leaflets toward the atrium (flipping them in working->mesh when needed; sets
/// *flipped) and computes the landmarks. Throws InputError naming working->file and the
/// offending node when the annulus is not a loop, is degenerate (collinear), or a landmark
/// set does not hold what it must.
ValveLandmarks imported_landmarks(MeshSource* working, const LandmarkInputs& inputs, bool* flipped);

}  // namespace valveplan::fem
