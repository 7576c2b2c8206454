// A mesh as read from a file, with where each entity came from: the readers (Abaqus, VTK)
// fill it so the checks that run after reading (degenerate elements) and any later
// message can name an element by its id as written in the file and point at its line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fem/core/mesh.hpp"

namespace valveplan::fem {

/// The origin, in the file, of one node or element.
struct SourceEntity {
  long long id = 0;  ///< id as written in the file (Abaqus, FEBio label; VTK: 1-based index)
  int line = 0;      ///< 1-based line of the definition (0 = unknown)
};

/// A mesh plus, index by index, the file id and line of its nodes, shells and springs.
/// Sizes: nodes.size() == mesh.nodes.size(), shells.size() == mesh.shells.size(),
/// springs.size() == mesh.springs.size().
struct MeshSource {
  std::filesystem::path file;
  Mesh mesh;
  std::vector<SourceEntity> nodes;
  std::vector<SourceEntity> shells;
  std::vector<SourceEntity> springs;
  /// How elements are called in messages: "element" (Abaqus, FEBio), "cell" (VTK).
  std::string element_word = "element";
  /// How springs are called when it differs from element_word (FEBio discrete elements:
  /// "discrete element"); empty = element_word.
  std::string spring_word;

  /// The word for springs in messages: spring_word, or element_word when it is empty.
  const std::string& spring_name() const {
    return spring_word.empty() ? element_word : spring_word;
  }
};

}  // namespace valveplan::fem
