// Topology of an imported leaflet surface: the checks the valve loader runs before it
// trusts a mesh (every edge shared by at most two shells; neighbouring shells oriented
// alike, so no element is inverted relative to its neighbours), the boundary edges in the
// shells' orientation, and ordering a node set into a loop along edges.
//
// Orientation: a shell's nodes run counter-clockwise about its normal (mesh.hpp), so two
// neighbours are oriented alike when they traverse their shared edge in opposite
// directions, and the boundary edges, taken in each shell's node order, run
// counter-clockwise about the normals around the surface's outer boundary.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fem/io/mesh_source.hpp"

namespace valveplan::fem {

/// Throws InputError(file, line, ...) naming the element (by its file id) when the
/// `shells` (indices into source.mesh.shells) have
///  - a non-manifold edge: one edge shared by more than two shells ("non-manifold"),
///  - an inverted element: within a connected patch, shells whose orientation is opposite
///    to the orientation most of the patch has (the first such shell is named, with a
///    neighbour it disagrees with and the shared edge),
///  - no consistent orientation at all (a Möbius-like patch).
/// `what` names the surface in messages ("leaflet surface").
void check_shell_surface(const MeshSource& source, const std::vector<int>& shells,
                         const std::string& what);

/// Boundary edges of the shells (edges used by exactly one of them), each (from, to) in
/// that shell's node order.
std::vector<std::array<int, 2>> boundary_edges(const Mesh& mesh, const std::vector<int>& shells);

/// True when consecutive members (and the last and the first) are joined by an edge of
/// one of the shells, with no member repeated: the list is already a closed loop.
bool is_edge_loop(const Mesh& mesh, const std::vector<int>& shells, const std::vector<int>& loop);

/// The members ordered as one closed loop along the boundary edges joining them, in the
/// edges' direction, starting at `start` (a member). Throws InputError naming the set
/// `what` and a node (file id) when a member is on no boundary edge to another member, has
/// more than one such edge each way (the set does not trace one loop), or the edges form
/// several loops.
std::vector<int> boundary_loop(const MeshSource& source, const std::vector<int>& shells,
                               const std::vector<int>& members, int start, const std::string& what);

/// The closed boundary loops of the shells, each in the edges' direction (every boundary
/// node used once). Boundary chains that do not close, or nodes with more than one outgoing
/// boundary edge, are left out.
std::vector<std::vector<int>> boundary_loops(const Mesh& mesh, const std::vector<int>& shells);

}  // namespace valveplan::fem
