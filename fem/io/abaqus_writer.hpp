// Writes a Mesh as an Abaqus .inp file (*NODE, *ELEMENT S4/S3/T3D2, *NSET, *ELSET) that
// read_abaqus() reads back to the same mesh. Ids are 1-based in index order; shells are
// numbered first, then springs.
#pragma once

#include <filesystem>
#include <ostream>

#include "fem/core/mesh.hpp"

namespace valveplan::fem {

/// Writes the mesh to a stream (full precision coordinates). Set names with blanks are
/// quoted; a name with a comma, quote or line break throws OutputError.
void write_abaqus(const Mesh& mesh, std::ostream& out);
/// Writes the mesh to a file atomically; throws OutputError when it cannot be written.
void write_abaqus(const Mesh& mesh, const std::filesystem::path& file);

}  // namespace valveplan::fem
