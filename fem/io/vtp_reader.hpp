// Reader of VTK XML PolyData files (.vtp, as 3D Slicer / SlicerHeart and ParaView save
// surface models) into a Mesh, with node sets from point-data arrays and shell/spring sets
// from cell-data labels, by the same rules as the legacy VTK reader (vtk_reader.hpp).
// docs/valve_import.md states the rules for users.
#pragma once

#include <filesystem>
#include <string>

#include "fem/io/mesh_source.hpp"

namespace valveplan::fem {

/// Reads a VTK XML PolyData file: <VTKFile type="PolyData"> with one or more <Piece>s.
///  - Data arrays in any of VTK's encodings: format="ascii", format="binary" (base64,
///    inline) and format="appended" (<AppendedData encoding="raw"> or "base64"), header
///    UInt32 or UInt64, either byte order, uncompressed or compressed by
///    vtkZLibDataCompressor (zlib). Other compressors (LZ4, LZMA) are refused.
///    Types Int8 ... UInt64, Float32, Float64; string and bit arrays are skipped.
///  - <Polys> of 3 or 4 points become tri3/quad4 shells, <Lines> become springs (a
///    polyline of k points becomes k - 1 springs), <Verts> are ignored, non-empty
///    <Strips> are refused. Cells are numbered from 1 in VTK's order (per piece: verts,
///    lines, strips, polys; pieces one after another); messages call them "cell k".
///  - <PointData>: every one-component numeric array N defines node set N = the points
///    where it is non-zero, ordered by increasing value (ties in point order), so an
///    array holding 1, 2, 3, ... along a loop keeps the loop order.
///  - <CellData>: every one-component array N of an integer type, or of a real type whose
///    values are all whole, defines for each distinct non-zero value v the set "N=v" of
///    its cells (shells to Mesh::shell_sets, springs to Mesh::spring_sets); an array named
///    "set:S" is a membership flag: its non-zero cells form set S.
/// Node ids (in messages and side files) are 1-based point numbers over all pieces. Lines
/// in messages are those of the number (ASCII arrays) or of the <DataArray> (binary data).
/// Throws InputError(file, line, ...) for: unreadable file, malformed XML, a file that is
/// not PolyData, unknown data type or compressor, truncated or malformed data, a cell
/// referencing a missing point, array sizes not matching the point/cell counts.
MeshSource read_vtp(const std::filesystem::path& file);

/// Same as read_vtp on the file's text; `file` names the source in messages.
MeshSource parse_vtp(std::string text, const std::filesystem::path& file);

}  // namespace valveplan::fem
