// Degenerate-element checks (see the header).
#include "fem/io/mesh_checks.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

[[noreturn]] void degenerate(const MeshSource& source, const SourceEntity& element,
                             const std::string& why, bool spring = false) {
  throw InputError(source.file.string(), element.line,
                   (spring ? source.spring_name() : source.element_word) + " " +
                       std::to_string(element.id) + " is degenerate: " + why);
}

void check_shell(const MeshSource& source, int index) {
  const ShellElement& shell = source.mesh.shells[index];
  const SourceEntity& where = source.shells[index];
  const int n = shell.node_count();
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (shell.nodes[a] == shell.nodes[b])
        degenerate(source, where,
                   "repeated node " + std::to_string(source.nodes[shell.nodes[a]].id));
  std::array<Vec3, 4> x;
  for (int a = 0; a < n; ++a) x[a] = source.mesh.nodes[shell.nodes[a]];
  double longest = 0.0;
  for (int a = 0; a < n; ++a) longest = std::max(longest, (x[(a + 1) % n] - x[a]).norm());
  const double length_floor = degeneracy_tolerance * longest;
  const double area_floor = degeneracy_tolerance * longest * longest;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if ((x[b] - x[a]).norm() <= length_floor)
        degenerate(source, where,
                   "nodes " + std::to_string(source.nodes[shell.nodes[a]].id) + " and " +
                       std::to_string(source.nodes[shell.nodes[b]].id) + " coincide");
  const Vec3 vector_area = n == 3 ? Vec3(0.5 * (x[1] - x[0]).cross(x[2] - x[0]))
                                  : Vec3(0.5 * (x[2] - x[0]).cross(x[3] - x[1]));
  if (vector_area.norm() <= area_floor) degenerate(source, where, "zero area");
  if (n == 4) {
    const Vec3 normal = vector_area.normalized();
    for (int a = 0; a < 4; ++a) {
      const Vec3 corner = (x[(a + 1) % 4] - x[a]).cross(x[(a + 3) % 4] - x[a]);
      if (corner.dot(normal) <= area_floor)
        degenerate(source, where,
                   "not convex at node " + std::to_string(source.nodes[shell.nodes[a]].id) +
                       " (folded, self-crossing or with collinear corners)");
    }
  }
}

void check_spring(const MeshSource& source, int index) {
  const std::array<int, 2>& spring = source.mesh.springs[index];
  const SourceEntity& where = source.springs[index];
  if (spring[0] == spring[1])
    degenerate(source, where, "repeated node " + std::to_string(source.nodes[spring[0]].id), true);
  const double length = (source.mesh.nodes[spring[1]] - source.mesh.nodes[spring[0]]).norm();
  const double scale =
      std::max(source.mesh.nodes[spring[0]].norm(), source.mesh.nodes[spring[1]].norm());
  if (length <= degeneracy_tolerance * std::max(scale, 1.0))
    degenerate(source, where, "zero length", true);
}

}  // namespace

void check_elements(const MeshSource& source) {
  VP_CHECK(source.shells.size() == source.mesh.shells.size() &&
               source.springs.size() == source.mesh.springs.size() &&
               source.nodes.size() == source.mesh.nodes.size(),
           "MeshSource entity lists must match the mesh");
  for (int e = 0; e < static_cast<int>(source.mesh.shells.size()); ++e) check_shell(source, e);
  for (int s = 0; s < static_cast<int>(source.mesh.springs.size()); ++s) check_spring(source, s);
}

}  // namespace valveplan::fem
