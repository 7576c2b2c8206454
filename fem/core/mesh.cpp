// Mesh helpers.
#include "fem/core/mesh.hpp"

#include <algorithm>

#include "fem/core/check.hpp"

namespace valveplan::fem {

VectorXd Mesh::reference_positions() const {
  VectorXd x(3 * nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) x.segment<3>(3 * i) = nodes[i];
  return x;
}

std::vector<ShellElement> Mesh::shells_of(const std::string& set_name) const {
  if (set_name.empty()) return shells;
  auto it = shell_sets.find(set_name);
  VP_CHECK(it != shell_sets.end(), "unknown shell set " + set_name);
  std::vector<ShellElement> out;
  out.reserve(it->second.size());
  for (int e : it->second) out.push_back(shells.at(e));
  return out;
}

double median_shell_edge(const Mesh& mesh) {
  std::vector<double> lengths;
  lengths.reserve(4 * mesh.shells.size());
  for (const ShellElement& shell : mesh.shells)
    for (int k = 0; k < shell.node_count(); ++k)
      lengths.push_back(
          (mesh.nodes.at(shell.nodes[(k + 1) % shell.node_count()]) - mesh.nodes.at(shell.nodes[k]))
              .norm());
  if (lengths.empty()) return 0.0;
  const auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

}  // namespace valveplan::fem
