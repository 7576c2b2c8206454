// `valveplan info FILE`: reads a mesh file, or a scenario (.toml: the valve it generates or
// imports, or its mesh file), with the same checks as `simulate`, and prints what the mesh
// holds: counts of nodes, quads, triangles, springs, the bounding box and the named sets
// with their sizes (and the valve's name for a valve scenario).
#pragma once

#include <filesystem>

namespace valveplan::app {

struct InfoOptions {
  std::filesystem::path mesh;  ///< a mesh file or a scenario (.toml)
  bool json = false;  ///< print one JSON object instead of text
};

/// Prints the report on stdout; returns an ExitCode (2 for a bad mesh, message on stderr).
int run_info(const InfoOptions& options);

}  // namespace valveplan::app
