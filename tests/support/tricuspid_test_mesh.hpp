// A small three-leaflet (tricuspid-like) valve mesh built in code for the import tests:
// a circular annulus, leaflets hanging into the ventricle as a funnel of quads, three
// leaflet shell sets, three papillary tips and marginal chordae. It is not anatomy, only a
// valve-shaped mesh with the topology the loader must accept.
#pragma once

#include "fem/core/mesh.hpp"

namespace valveplan::test {

/// Layout (node (i, j) = j n + i, i = 0 .. n - 1 counter-clockwise about +z on the annulus
/// of radius 20 mm in z = 0, j = 0 .. m rows down to the free edge at z = -12 mm and
/// radius 14 mm; quads (i, j), (i+1, j), (i+1, j+1), (i, j+1), normals toward +z and the
/// axis, as the mitral generator's):
///  - shell sets "anterior" (columns [0, n/3)), "posterior" ([n/3, 2n/3)), "septal" (the
///    rest) and "leaflets" (all);
///  - node sets "annulus" (j = 0, in loop order), "papillary_tips" (3 nodes, one below
///    the middle of each leaflet, z = -25 mm);
///  - springs "chordae": from each leaflet's tip to every second free-edge node of that
///    leaflet ([0] = tip, [1] = leaflet node).
/// n must be a multiple of 3 and >= 9; m >= 1.
fem::Mesh tricuspid_test_mesh(int circumferential = 36, int radial = 4);

}  // namespace valveplan::test
