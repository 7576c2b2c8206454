// Small shell meshes built in code for the term tests and finite-difference cases:
// structured rectangles (quad4, tri3 with several diagonal patterns, mixed), a closed
// cube surface, and position maps (cylinder wrap, rigid motion, random perturbation).
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "fem/core/mesh.hpp"

namespace valveplan::test {

/// How each cell of a structured rectangle is split into two triangles.
enum class Diagonal {
  rising,       ///< every cell split along (i, j) - (i+1, j+1)
  alternating,  ///< rising and falling diagonals in a checkerboard
};

/// nx x ny rectangles of length x width [mm] in the z = 0 plane, node (i, j) at index
/// j (nx + 1) + i, elements counter-clockwise about +z.
fem::Mesh rectangle_quad_mesh(int nx, int ny, double length, double width);
/// The same grid with every cell split into two triangles.
fem::Mesh rectangle_triangle_mesh(int nx, int ny, double length, double width,
                                  Diagonal diagonal = Diagonal::rising);
/// The grid with the cells of even i + j as quads and the others split into triangles.
fem::Mesh rectangle_mixed_mesh(int nx, int ny, double length, double width);

/// Near-equilateral triangles of side length/n filling [0, length] x [0, ~length]: rows
/// offset by half a side. Interior nodes are moved by uniform noise of `jitter` x side in x
/// and y (seeded, so the mesh is reproducible); 0 = exactly equilateral.
fem::Mesh equilateral_triangle_mesh(int n, double length, double jitter = 0.0);

/// Surface of the cube [0, side]^3 with n x n quads per face, normals outward.
/// With `triangles`, every face cell is split into two triangles instead.
fem::Mesh cube_surface_mesh(int n, double side, bool triangles = false);

/// Appends to *mesh a flat nu x nv grid of cells spanning origin + [0, nu] u + [0, nv] v
/// (u, v: the cells' edge vectors [mm]), node (i, j) at first + j (nu + 1) + i, of quads
/// (i, j), (i+1, j), (i+1, j+1), (i, j+1) or of triangles (each quad split along its
/// (i, j) - (i+1, j+1) diagonal). Returns the indices of the new shells.
std::vector<int> append_sheet(fem::Mesh* mesh, const fem::Vec3& origin, const fem::Vec3& u,
                              const fem::Vec3& v, int nu, int nv, bool triangles = false);

/// Indices 0 .. mesh.shells.size() - 1 (every shell of the mesh).
std::vector<int> all_shells(const fem::Mesh& mesh);

/// A copy of the mesh whose reference nodes are mapped by f (curved references).
fem::Mesh with_mapped_nodes(fem::Mesh mesh, const std::function<fem::Vec3(const fem::Vec3&)>& f);

/// x with every node mapped by f.
fem::VectorXd map_positions(const fem::VectorXd& x,
                            const std::function<fem::Vec3(const fem::Vec3&)>& f);

/// Isometric wrap of the plane z = 0 onto the cylinder of radius R whose axis is parallel
/// to y through (0, 0, R): (x, y, 0) -> (R sin(x/R), y, R (1 - cos(x/R))).
fem::Vec3 wrap_onto_cylinder(const fem::Vec3& p, double radius);

/// A rigid motion: rotation by `angle` [rad] about `axis` then translation.
fem::VectorXd rigidly_moved(const fem::VectorXd& x, const fem::Vec3& axis, double angle,
                            const fem::Vec3& translation);

/// A strip one element wide (`width` [mm] along y), flat along x in the reference, and a
/// `state` folding it into a hairpin in the xz plane: two arms of length `arm` [mm]
/// (arm_cells elements each) joined by a half circle of `radius` [mm] (bend_cells
/// elements), the arms 2 radius apart. Node 2k + side at the k-th cross section (side 0:
/// y = 0); quads (2k, 2k+2, 2k+3, 2k+1), listed in `shells`.
struct HairpinStrip {
  fem::Mesh mesh;
  fem::VectorXd state;
  std::vector<int> shells;
};
HairpinStrip hairpin_strip(double arm, double radius, double width, int arm_cells,
                           int bend_cells);

/// x plus independent uniform noise in [-amplitude, amplitude] [mm] on every DOF.
fem::VectorXd perturbed(const fem::VectorXd& x, double amplitude, std::mt19937& rng);

/// Two parallel square sheets of cells x cells quads (or triangles) of side `length`
/// [mm], centred on the z axis, built 5 mm apart (the reference-distance rule of the
/// contact then admits every pair of their points, and every pair faces there).
struct TwoSheets {
  fem::Mesh mesh;
  std::vector<int> lower, upper;  ///< shell indices of the sheets
  int upper_first_node = 0;

  TwoSheets(int cells, double length, bool triangles);
  /// Lower sheet at z = 0, upper sheet at z = gap, shifted in-plane by `shift`.
  fem::VectorXd state(double gap, const fem::Vec3& shift = fem::Vec3::Zero()) const;
};

}  // namespace valveplan::test
