// The mesh of a model: nodes, shell elements (quad4 and tri3), two-node springs
// (chordae / trusses) and named sets. Plain data, filled by the readers and generators.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "fem/core/types.hpp"

namespace valveplan::fem {

/// A quad4 (nodes[3] >= 0) or tri3 (nodes[3] == -1) shell element, nodes counter-clockwise
/// about the element normal n = (x1 - x0) x (x2 - x0) direction.
struct ShellElement {
  std::array<int, 4> nodes{-1, -1, -1, -1};
  bool is_quad() const { return nodes[3] >= 0; }
  int node_count() const { return is_quad() ? 4 : 3; }
};

struct Mesh {
  std::vector<Vec3> nodes;                              ///< reference positions [mm]
  std::vector<ShellElement> shells;                     ///< leaflet / membrane elements
  std::vector<std::array<int, 2>> springs;              ///< two-node springs (chordae, trusses)
  std::map<std::string, std::vector<int>> node_sets;    ///< name -> node indices
  std::map<std::string, std::vector<int>> shell_sets;   ///< name -> indices into shells
  std::map<std::string, std::vector<int>> spring_sets;  ///< name -> indices into springs

  int node_count() const { return static_cast<int>(nodes.size()); }
  /// Reference positions as a DOF vector [x0 y0 z0 x1 ...].
  VectorXd reference_positions() const;
  /// Shell elements of the named set, or all shells when name is empty.
  std::vector<ShellElement> shells_of(const std::string& set_name) const;
};

/// Median reference edge length of the shells [mm] (each shell's edges, an edge shared by
/// two shells counted twice); 0 without shells.
double median_shell_edge(const Mesh& mesh);

}  // namespace valveplan::fem
