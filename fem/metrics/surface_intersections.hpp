// Where shell surfaces pass through each other at a state: the geometric check behind "no
// leaflet passes through another" (issue 3). The contact barrier keeps facing Gauss points
// R_in-ish apart, but a sheet can still cross another where no Gauss-point pair held it
// (a free edge poking through a face edge-on, a step that tunnelled between points); the
// closest contact pair does not show that, the surfaces' intersection does.
//
// Each shell is split into triangles (a quad along its 0-2 diagonal; the ROA's leaflet
// surface, fem/metrics/leaflet_surface.hpp, splits along the shorter current diagonal, so a
// warped quad's two triangulations differ by up to its warp height), and two shells that share no
// node intersect when an edge of a triangle of one crosses a triangle of the other
// (segment-triangle test, Moller-Trumbore). Coplanar overlaps (measure zero for moving sheets) are
// not reported. Candidate pairs come from a hash grid over the shells' centroids with cell = twice
// the largest circumradius about the centroid, so the cost is O(n) for a spread-out surface. Shells
// that share a node are neighbours whose triangles touch at that node by construction, and are
// skipped.
#pragma once

#include <vector>

#include "fem/core/mesh.hpp"

namespace valveplan::fem {

/// Two shells (indices into Mesh::shells, first < second) whose surfaces cross.
struct ShellIntersection {
  int first = -1;
  int second = -1;
};

/// The pairs of `shells` (indices into mesh.shells; all shells when empty) that share no
/// node and whose surfaces cross at state x (3 DOFs per mesh node first), sorted by
/// (first, second). x must be finite at those shells' nodes (VP_CHECK).
std::vector<ShellIntersection> shell_intersections(const Mesh& mesh, const VectorXd& x,
                                                   const std::vector<int>& shells = {});

}  // namespace valveplan::fem
