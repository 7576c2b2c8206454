// Mesh file dispatch (see the header).
#include "fem/io/mesh_reader.hpp"

#include <system_error>

#include "fem/core/check.hpp"
#include "fem/io/abaqus_reader.hpp"
#include "fem/io/febio_reader.hpp"
#include "fem/io/mesh_checks.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/io/vtk_reader.hpp"
#include "fem/io/vtp_reader.hpp"

namespace valveplan::fem {

MeshSource read_mesh_source(const std::filesystem::path& file) {
  return read_mesh_source(file, nullptr);
}

MeshSource read_mesh_source(const std::filesystem::path& file,
                            std::map<std::string, FebioSpringLaw>* spring_laws) {
  if (spring_laws) spring_laws->clear();
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw InputError(file.string(), 0, "mesh file does not exist");
  if (std::filesystem::is_directory(file, error))
    throw InputError(file.string(), 0, "mesh path is a directory, not a file");
  const std::string extension = to_lower(file.extension().string());
  MeshSource source;
  if (extension == ".inp") {
    source = read_abaqus(file);
  } else if (extension == ".vtk") {
    source = read_vtk(file);
  } else if (extension == ".vtp") {
    source = read_vtp(file);
  } else if (extension == ".feb") {
    FebioMesh febio = read_febio(file);
    source = std::move(febio.source);
    if (spring_laws) *spring_laws = std::move(febio.spring_laws);
  } else {
    throw InputError(file.string(), 0,
                     "unknown mesh format '" + file.extension().string() +
                         "' (supported: .inp Abaqus, .vtk legacy VTK ASCII, .vtp VTK XML "
                         "PolyData, .feb FEBio)");
  }
  if (source.mesh.shells.empty() && source.mesh.springs.empty())
    throw InputError(file.string(), 0, "no shell or spring elements in the mesh file");
  check_elements(source);
  return source;
}

Mesh read_mesh(const std::filesystem::path& file) { return read_mesh_source(file).mesh; }

}  // namespace valveplan::fem
