// Reader of legacy VTK ASCII files (.vtk), POLYDATA or UNSTRUCTURED_GRID, into a Mesh,
// with node sets from point-data arrays and shell/spring sets from cell-data labels.
// docs/scenario.md ("Mesh files") states the rules for users.
#pragma once

#include <filesystem>
#include <istream>

#include "fem/io/mesh_source.hpp"

namespace valveplan::fem {

/// Reads a legacy VTK ASCII file (versions 2.0-5.1, old and OFFSETS/CONNECTIVITY layouts).
///  - POLYDATA: POINTS; POLYGONS with 3 or 4 vertices become tri3/quad4 shells; LINES
///    become springs (a polyline of k points becomes k-1 springs); VERTICES are ignored;
///    TRIANGLE_STRIPS are rejected.
///  - UNSTRUCTURED_GRID: CELLS + CELL_TYPES: 5 triangle, 9 quad, 7 polygon of 3 or 4
///    points (shells); 3 line, 4 polyline (springs); 1, 2 vertices (ignored); any other
///    type is rejected.
///  - POINT_DATA: every one-component array (SCALARS, or an array of a FIELD) named N
///    defines node set N = the points where it is non-zero (no set when all are zero),
///    ordered by increasing value (ties in point order: a 0/1 flag keeps point order).
///    VECTORS, NORMALS, TENSORS, ... and multi-component arrays are skipped.
///  - CELL_DATA: every one-component array N of an integer type, or of a real type whose
///    values are all whole numbers, defines for each distinct non-zero value v the set
///    "N=v" of its cells: shells go to Mesh::shell_sets, springs to Mesh::spring_sets. An
///    array named "set:S" is a membership flag instead: its non-zero cells form set S
///    (what write_vtk writes for every shell and spring set).
///    Cell order is VTK's: VERTICES, LINES, POLYGONS for POLYDATA; CELLS order otherwise.
/// Elements are named in messages as "cell k", k the 1-based index in that cell order.
/// Throws InputError(file, line, ...) for: unreadable file, BINARY files, unsupported
/// dataset or cell type, malformed or missing numbers, cell referencing a missing point,
/// attribute sizes not matching the point/cell counts.
MeshSource read_vtk(const std::filesystem::path& file);

/// Same as read_vtk on text from a stream; `file` names the source in messages.
MeshSource parse_vtk(std::istream& input, const std::filesystem::path& file);

}  // namespace valveplan::fem
