// Writes a Mesh as a legacy VTK ASCII file (POLYDATA) that read_vtk() reads back to the same
// mesh and sets, and that ParaView and 3D Slicer open: springs as LINES, shells as
// POLYGONS, every node set as a POINT_DATA array, every shell and spring set as a
// CELL_DATA membership flag "set:<name>".
#pragma once

#include <filesystem>
#include <ostream>

#include "fem/core/mesh.hpp"

namespace valveplan::fem {

/// Writes the mesh to a stream:
///  - POINTS in double precision (17 significant digits) [mm];
///  - LINES: one 2-point line per spring, in spring order (cells 1 .. S); POLYGONS: the
///    shells in order (cells S + 1 ...), so the reader's cell order is the mesh's;
///  - POINT_DATA: node set N as "SCALARS N int": 0 off the set, k + 1 at its k-th member,
///    so the reader restores the set in its order (an annulus loop stays a loop);
///  - CELL_DATA: shell/spring set N as "SCALARS set:N int", 1 on its cells.
/// Empty sets are not written. Throws OutputError when a set name contains a blank
/// (legacy VTK names are single words).
void write_vtk(const Mesh& mesh, std::ostream& out);
/// Writes the mesh to a file atomically; throws OutputError when it cannot be written.
void write_vtk(const Mesh& mesh, const std::filesystem::path& file);

}  // namespace valveplan::fem
