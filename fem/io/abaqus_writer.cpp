// Abaqus .inp writer (see the header).
#include "fem/io/abaqus_writer.hpp"

#include <iomanip>
#include <sstream>

#include "fem/io/atomic_file.hpp"

namespace valveplan::fem {
namespace {

// Writes ids 16 to a line, as Abaqus data lines allow.
void write_id_list(std::ostream& out, const std::vector<int>& ids, int offset) {
  for (size_t k = 0; k < ids.size(); ++k) {
    out << ids[k] + offset;
    out << ((k + 1) % 16 == 0 || k + 1 == ids.size() ? "\n" : ", ");
  }
}

/// A set name as an option value: quoted when it holds blanks; commas, quotes and line
/// breaks cannot be written (the reader splits options at commas).
std::string set_name(const std::string& name) {
  bool blank = false;
  for (char c : name) {
    if (c == ',' || c == '"' || c == '\n' || c == '\r')
      throw OutputError("cannot write set '" + name +
                        "' to Abaqus: names must not contain commas, quotes or line breaks");
    blank = blank || c == ' ' || c == '\t';
  }
  return blank ? "\"" + name + "\"" : name;
}

}  // namespace

void write_abaqus(const Mesh& mesh, std::ostream& out) {
  out << "** ValvePlan mesh\n*NODE\n" << std::setprecision(17);
  for (size_t i = 0; i < mesh.nodes.size(); ++i)
    out << i + 1 << ", " << mesh.nodes[i].x() << ", " << mesh.nodes[i].y() << ", "
        << mesh.nodes[i].z() << "\n";
  bool quads = false, triangles = false;
  for (const auto& e : mesh.shells) (e.is_quad() ? quads : triangles) = true;
  if (quads) {
    out << "*ELEMENT, TYPE=S4\n";
    for (size_t e = 0; e < mesh.shells.size(); ++e) {
      const auto& n = mesh.shells[e].nodes;
      if (mesh.shells[e].is_quad())
        out << e + 1 << ", " << n[0] + 1 << ", " << n[1] + 1 << ", " << n[2] + 1 << ", " << n[3] + 1
            << "\n";
    }
  }
  if (triangles) {
    out << "*ELEMENT, TYPE=S3\n";
    for (size_t e = 0; e < mesh.shells.size(); ++e) {
      const auto& n = mesh.shells[e].nodes;
      if (!mesh.shells[e].is_quad())
        out << e + 1 << ", " << n[0] + 1 << ", " << n[1] + 1 << ", " << n[2] + 1 << "\n";
    }
  }
  const int spring_offset = static_cast<int>(mesh.shells.size()) + 1;
  if (!mesh.springs.empty()) {
    out << "*ELEMENT, TYPE=T3D2\n";
    for (size_t s = 0; s < mesh.springs.size(); ++s)
      out << s + spring_offset << ", " << mesh.springs[s][0] + 1 << ", " << mesh.springs[s][1] + 1
          << "\n";
  }
  for (const auto& [name, nodes] : mesh.node_sets) {
    if (nodes.empty()) continue;
    out << "*NSET, NSET=" << set_name(name) << "\n";
    write_id_list(out, nodes, 1);
  }
  for (const auto& [name, shells] : mesh.shell_sets) {
    if (shells.empty()) continue;
    out << "*ELSET, ELSET=" << set_name(name) << "\n";
    write_id_list(out, shells, 1);
  }
  for (const auto& [name, springs] : mesh.spring_sets) {
    if (springs.empty()) continue;
    out << "*ELSET, ELSET=" << set_name(name) << "\n";
    write_id_list(out, springs, spring_offset);
  }
}

void write_abaqus(const Mesh& mesh, const std::filesystem::path& file) {
  std::ostringstream text;
  write_abaqus(mesh, text);
  write_text_atomically(file, text.str());
}

}  // namespace valveplan::fem
