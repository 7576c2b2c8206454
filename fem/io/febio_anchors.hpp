// Anchor springs (a compliant annulus, DESIGN.md §2; AnchorSpringTerm) written for FEBio,
// which has no spring from a node to a fixed point: each anchored node gets three linear
// discrete springs of the anchor's stiffness k, along x, y and z, to three new ground nodes
// at X + L e_x, X + L e_y, X + L e_z (X its reference position), held by a zero-displacement
// condition. With u = x - X, the spring along e has length |L e - u| = L - u.e +
// (|u|^2 - (u.e)^2) / (2 L) + O(|u|^3 / L^2), so the three springs' energy
//     sum_e k/2 (|L e - u| - L)^2 = k/2 |u|^2 + O(k |u|^3 / L),
// the anchor's own energy k/2 |u|^2, and their force is k u to first order in |u| / L: the
// relative error is at most about sqrt(3) |u| / L over the directions of u (1.73 |u| / L
// sampled), 3.5e-3 for a 2 mm annulus motion at the default L = 1000 mm. (A spring pulling
// only radially, as DESIGN.md §2 words it, would leave the node free along the annulus and
// the axis; AnchorSpringTerm holds it with the same k in every direction, and so do these.)
#pragma once

#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/io/febio_writer.hpp"
#include "fem/io/scenario.hpp"

namespace valveplan::fem {

/// Default distance L from an anchored node to its ground nodes [mm].
inline constexpr double default_ground_spring_length = 1000.0;

/// Adds to *mesh, for every node of every anchor's node set (in set order; a node in two
/// anchors gets springs for each, as the model builder adds both anchors), three ground
/// nodes and the three springs to them (see the file comment), with per anchor a spring
/// set "anchor_<set>" and a node set "anchor_<set>_ground" (a suffix _2, _3, ... when the
/// name is taken), and to *model a linear SpringSpec of stiffness k on that spring set and a
/// fixed BoundarySpec on that node set. A model spring entry with an empty set (all
/// springs) is first given a set of the springs the mesh had, "valve_springs" (suffixed when
/// taken), so that it does not cover the new ones. Throws ConfigError ("anchor.node_set") for
/// a set the mesh lacks and ("anchor.length") unless length > 0.
void add_ground_springs(const std::vector<AnchorSpec>& anchors, double length, Mesh* mesh,
                        FebioExport* model);

}  // namespace valveplan::fem
