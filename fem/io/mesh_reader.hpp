// Entry point for reading a mesh file of any supported format: dispatches on the file
// extension to the Abaqus, legacy VTK, VTK XML PolyData or FEBio reader, then runs the
// degenerate-element checks.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "fem/io/febio_reader.hpp"
#include "fem/io/mesh_source.hpp"

namespace valveplan::fem {

/// Reads `file` by extension (case-insensitive): ".inp" Abaqus (read_abaqus), ".vtk"
/// legacy VTK ASCII (read_vtk), ".vtp" VTK XML PolyData (read_vtp), ".feb" FEBio
/// (read_febio; its spring laws are dropped here); then check_elements(). Throws
/// InputError naming the file (and line) when the file is missing, unreadable, of an unknown
/// extension, malformed, or has a degenerate element.
MeshSource read_mesh_source(const std::filesystem::path& file);

/// As above; also returns an FEBio file's spring laws in *spring_laws (cleared for the
/// other formats; may be null).
MeshSource read_mesh_source(const std::filesystem::path& file,
                            std::map<std::string, FebioSpringLaw>* spring_laws);

/// read_mesh_source(file).mesh.
Mesh read_mesh(const std::filesystem::path& file);

}  // namespace valveplan::fem
