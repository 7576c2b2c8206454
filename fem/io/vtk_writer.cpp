// Legacy VTK writer (see the header).
#include "fem/io/vtk_writer.hpp"

#include <iomanip>
#include <sstream>

#include "fem/io/atomic_file.hpp"

namespace valveplan::fem {
namespace {

void check_name(const std::string& name) {
  for (char c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
      throw OutputError("cannot write set '" + name +
                        "' to legacy VTK: array names are single words (rename the set)");
}

/// Writes `values` ten to a line.
void write_values(std::ostream& out, const std::vector<int>& values) {
  for (size_t k = 0; k < values.size(); ++k)
    out << values[k] << ((k + 1) % 10 == 0 || k + 1 == values.size() ? "\n" : " ");
}

}  // namespace

void write_vtk(const Mesh& mesh, std::ostream& out) {
  const int nodes = mesh.node_count();
  const int springs = static_cast<int>(mesh.springs.size());
  const int shells = static_cast<int>(mesh.shells.size());
  out << "# vtk DataFile Version 3.0\nValvePlan mesh\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << nodes << " double\n" << std::setprecision(17);
  for (const Vec3& x : mesh.nodes) out << x.x() << " " << x.y() << " " << x.z() << "\n";
  if (springs > 0) {
    out << "LINES " << springs << " " << 3 * springs << "\n";
    for (const auto& spring : mesh.springs) out << "2 " << spring[0] << " " << spring[1] << "\n";
  }
  if (shells > 0) {
    int size = 0;
    for (const ShellElement& shell : mesh.shells) size += shell.node_count() + 1;
    out << "POLYGONS " << shells << " " << size << "\n";
    for (const ShellElement& shell : mesh.shells) {
      out << shell.node_count();
      for (int a = 0; a < shell.node_count(); ++a) out << " " << shell.nodes[a];
      out << "\n";
    }
  }
  bool point_data = false;
  for (const auto& [name, members] : mesh.node_sets) {
    if (members.empty()) continue;
    check_name(name);
    if (!point_data) out << "POINT_DATA " << nodes << "\n";
    point_data = true;
    std::vector<int> values(nodes, 0);
    for (size_t k = 0; k < members.size(); ++k) values[members[k]] = static_cast<int>(k) + 1;
    out << "SCALARS " << name << " int 1\nLOOKUP_TABLE default\n";
    write_values(out, values);
  }
  // Cell sets: springs are cells 0 .. S-1, shells S ...; a name may be a shell and a spring
  // set at once (an Abaqus element set of both kinds): one flag array holds both.
  std::map<std::string, std::vector<int>> flags;
  for (const auto& [name, members] : mesh.spring_sets)
    for (int s : members) flags[name].push_back(s);
  for (const auto& [name, members] : mesh.shell_sets)
    for (int e : members) flags[name].push_back(springs + e);
  bool cell_data = false;
  for (const auto& [name, cells] : flags) {
    if (cells.empty()) continue;
    check_name(name);
    if (!cell_data) out << "CELL_DATA " << springs + shells << "\n";
    cell_data = true;
    std::vector<int> values(springs + shells, 0);
    for (int c : cells) values[c] = 1;
    out << "SCALARS set:" << name << " int 1\nLOOKUP_TABLE default\n";
    write_values(out, values);
  }
}

void write_vtk(const Mesh& mesh, const std::filesystem::path& file) {
  std::ostringstream text;
  write_vtk(mesh, text);
  write_text_atomically(file, text.str());
}

}  // namespace valveplan::fem
