// FEBio 4 writer (see the header). The file is assembled section by section in FEBio's
// order (Module, Control, Globals, Material, Mesh, MeshDomains, Boundary, Loads, Contact,
// Discrete, LoadData, Output); names and numbers are written so read_febio() restores the
// mesh exactly (17 significant digits, sets in their order).
#include "fem/io/febio_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/io/atomic_file.hpp"
#include "fem/io/xml_document.hpp"

namespace valveplan::fem {
namespace {

/// Shortest text that reads back to the same double (coordinates).
std::string number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// 15 significant digits: parameters after a unit conversion (13.332 kPa / 1000 prints
/// as 0.013332, not as the nearest double's 17 digits).
std::string parameter(double value) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 15);
  return std::string(buffer, result.ptr);
}

std::string id_list(const std::vector<int>& indices) {
  std::string out;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (k > 0) out += (k % 16 == 0) ? ",\n        " : ",";
    out += std::to_string(indices[k] + 1);
  }
  return out;
}

std::vector<int> sorted(std::vector<int> values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<int> all_indices(std::size_t count) {
  std::vector<int> out(count);
  for (std::size_t k = 0; k < count; ++k) out[k] = static_cast<int>(k);
  return out;
}

/// The name of a set in `sets` whose members are exactly `members` (as sets), preferring
/// `preferred`; empty when none.
std::string set_equal_to(const std::map<std::string, std::vector<int>>& sets,
                         const std::vector<int>& members, const std::string& preferred) {
  const std::vector<int> wanted = sorted(members);
  const auto it = sets.find(preferred);
  if (it != sets.end() && sorted(it->second) == wanted) return preferred;
  for (const auto& [name, set] : sets)
    if (!set.empty() && sorted(set) == wanted) return name;
  return "";
}

const std::vector<int>& required_set(const std::map<std::string, std::vector<int>>& sets,
                                     const std::string& name, const std::string& key,
                                     const std::string& kind) {
  const auto it = sets.find(name);
  if (it == sets.end())
    throw ConfigError(key, "names " + kind + " set '" + name + "', which the mesh does not have");
  return it->second;
}

class FebioWriter {
 public:
  FebioWriter(const Mesh& mesh, const FebioExport& model, std::ostream& out)
      : mesh_(mesh), model_(model), out_(out) {}

  void write() {
    prepare();
    out_ << "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n";
    write_header_comment();
    out_ << "<febio_spec version=\"4.0\">\n  <Module type=\"solid\"/>\n";
    write_control();
    out_ << "  <Globals>\n    <Constants><T>0</T><P>0</P><R>0</R><Fc>0</Fc></Constants>\n"
            "  </Globals>\n";
    write_material();
    write_mesh();
    write_domains();
    write_boundary();
    write_loads();
    write_contact();
    write_discrete();
    write_load_data();
    out_ << "  <Output>\n    <plotfile type=\"febio\">\n      <var type=\"displacement\"/>\n"
            "      <var type=\"stress\"/>\n      <var type=\"Lagrange strain\"/>\n";
    if (model_.contact.enabled) out_ << "      <var type=\"contact traction\"/>\n";
    out_ << "    </plotfile>\n  </Output>\n</febio_spec>\n";
  }

 private:
  struct Block {
    std::string type;
    std::string name;
    std::vector<int> shells;
  };

  /// Names of the surfaces to write, each with its shells.
  std::string surface_for(const std::vector<int>& shells, const std::string& name) {
    const std::string chosen = name.empty() ? all_shells_name_ : name;
    surfaces_.emplace(chosen, shells);
    return chosen;
  }

  void prepare() {
    // Load curves: the given ones plus "ramp".
    std::vector<CurveSpec> curves = model_.curves;
    bool ramp = false;
    for (const CurveSpec& curve : curves) ramp = ramp || curve.name == "ramp";
    if (!ramp) curves.push_back({"ramp", {{0.0, 0.0}, {1.0, 1.0}}});
    for (std::size_t k = 0; k < curves.size(); ++k)
      curve_id_[curves[k].name] = static_cast<int>(k) + 1;
    curves_ = curves;

    for (const char* type : {"quad4", "tri3"}) {
      Block block{type, "", {}};
      for (int e = 0; e < static_cast<int>(mesh_.shells.size()); ++e)
        if (mesh_.shells[e].is_quad() == (std::string(type) == "quad4")) block.shells.push_back(e);
      if (block.shells.empty()) continue;
      block.name = set_equal_to(mesh_.shell_sets, block.shells, "leaflets");
      if (block.name.empty()) block.name = std::string("shells_") + type;
      blocks_.push_back(block);
    }
    all_shells_name_ = set_equal_to(mesh_.shell_sets, all_indices(mesh_.shells.size()), "leaflets");
    if (all_shells_name_.empty()) all_shells_name_ = "all_shells";

    if (model_.pressure) {
      const std::vector<int> shells = model_.pressure->surface.empty()
                                          ? all_indices(mesh_.shells.size())
                                          : required_set(mesh_.shell_sets, model_.pressure->surface,
                                                         "pressure.surface", "shell");
      pressure_surface_ = surface_for(shells, model_.pressure->surface);
    }
    const ContactSpec& contact = model_.contact;
    if (contact.enabled) {
      auto shells_of = [&](std::size_t k) {
        return required_set(mesh_.shell_sets, contact.surfaces[k],
                            "contact.surfaces[" + std::to_string(k) + "]", "shell");
      };
      if (!contact.self_contact && contact.surfaces.size() == 2) {
        primary_ = surface_for(shells_of(0), contact.surfaces[0]);
        secondary_ = surface_for(shells_of(1), contact.surfaces[1]);
      } else if (contact.surfaces.size() == 1) {
        primary_ = secondary_ = surface_for(shells_of(0), contact.surfaces[0]);
      } else if (contact.surfaces.empty()) {
        primary_ = secondary_ = surface_for(all_indices(mesh_.shells.size()), "");
      } else {
        std::vector<int> together;
        for (std::size_t k = 0; k < contact.surfaces.size(); ++k)
          for (int e : shells_of(k)) together.push_back(e);
        together = sorted(together);
        const std::string name = set_equal_to(mesh_.shell_sets, together, "leaflets");
        primary_ = secondary_ = surface_for(together, name.empty() ? "contact_surface" : name);
      }
    }

    all_springs_name_ =
        set_equal_to(mesh_.spring_sets, all_indices(mesh_.springs.size()), "chordae");
    if (all_springs_name_.empty()) all_springs_name_ = "springs";
    for (std::size_t k = 0; k < model_.springs.size(); ++k)
      if (!model_.springs[k].spring_set.empty())
        required_set(mesh_.spring_sets, model_.springs[k].spring_set,
                     "springs[" + std::to_string(k) + "].spring_set", "spring");
    for (std::size_t k = 0; k < model_.boundaries.size(); ++k) {
      const BoundarySpec& boundary = model_.boundaries[k];
      required_set(mesh_.node_sets, boundary.node_set,
                   "boundary[" + std::to_string(k) + "].node_set", "node");
      if (!boundary.curve.empty())
        curve(boundary.curve, "boundary[" + std::to_string(k) + "].curve");
    }
    if (model_.pressure) curve(model_.pressure->curve, "pressure.curve");
  }

  int curve(const std::string& name, const std::string& key) const {
    const auto it = curve_id_.find(name);
    if (it == curve_id_.end())
      throw ConfigError(key, "names curve '" + name + "', which is not defined");
    return it->second;
  }

  double longest_edge() const {
    double longest = 0.0;
    for (const ShellElement& shell : mesh_.shells)
      for (int a = 0; a < shell.node_count(); ++a)
        longest = std::max(longest, (mesh_.nodes[shell.nodes[(a + 1) % shell.node_count()]] -
                                     mesh_.nodes[shell.nodes[a]])
                                        .norm());
    return longest;
  }

  void write_header_comment() {
    // A comment's text is not parsed for entities (so it is not escaped), and "--" may not
    // appear in it.
    std::string title = model_.title;
    for (std::size_t at = title.find("--"); at != std::string::npos; at = title.find("--"))
      title.replace(at, 2, "- ");
    out_ << "<!--\n  " << title
         << "\n  Written by ValvePlan. Units: mm, N, MPa (kPa inputs / 1000), tonne/mm^3.\n"
            "  Approximations of ValvePlan's model (docs/valve_import.md, FEBio export):\n"
            "  FEBio shells replace the membrane + hinge-bending leaflet; the material is\n"
            "  FEBio's uncoupled form with bulk modulus k; chordae are nonlinear springs,\n"
            "  zero force up to the slack, then linear; the pressure value is negative\n"
            "  because FEBio pushes against the facet normal and ValvePlan along it.\n-->\n";
  }

  void write_control() {
    const StepSpec& step = model_.step;
    const int steps =
        std::max(1, static_cast<int>(std::ceil(step.end_time / step.initial_increment - 1e-9)));
    out_ << "  <Control>\n    <analysis>STATIC</analysis>\n"
         << "    <time_steps>" << steps << "</time_steps>\n"
         << "    <step_size>" << parameter(step.end_time / steps) << "</step_size>\n"
         << "    <plot_zero_state>1</plot_zero_state>\n"
         << "    <time_stepper type=\"default\">\n      <max_retries>10</max_retries>\n"
         << "      <opt_iter>10</opt_iter>\n      <dtmin>" << number(step.min_increment)
         << "</dtmin>\n      <dtmax>" << number(step.max_increment) << "</dtmax>\n"
         << "    </time_stepper>\n    <solver type=\"solid\">\n"
         << "      <max_refs>" << model_.solver.max_iterations << "</max_refs>\n"
         << "      <qn_method type=\"BFGS\">\n        <max_ups>0</max_ups>\n      </qn_method>\n"
         << "    </solver>\n  </Control>\n";
  }

  void write_material() {
    const MaterialSpec& m = model_.material;
    out_ << "  <Material>\n";
    if (m.type == "lee-sacks") {
      out_ << "    <material id=\"1\" name=\"leaflet\" type=\"uncoupled isotropic Lee-Sacks\">\n"
           << "      <density>" << number(model_.density) << "</density>\n"
           << "      <k>" << parameter(m.bulk_modulus_kpa / 1000.0) << "</k>\n"
           << "      <c0>" << parameter(m.c0_kpa / 1000.0) << "</c0>\n"
           << "      <c1>" << parameter(m.c1_kpa / 1000.0) << "</c1>\n"
           << "      <c2>" << number(m.c2) << "</c2>\n"
           << "      <tangent_scale>1</tangent_scale>\n    </material>\n";
    } else if (m.type == "neo-hookean") {
      out_ << "    <material id=\"1\" name=\"leaflet\" type=\"Mooney-Rivlin\">\n"
           << "      <density>" << number(model_.density) << "</density>\n"
           << "      <k>" << parameter(m.bulk_modulus_kpa / 1000.0) << "</k>\n"
           << "      <c1>" << parameter(0.5 * m.shear_modulus_kpa / 1000.0) << "</c1>\n"
           << "      <c2>0</c2>\n    </material>\n";
    } else {
      throw ConfigError("material.type",
                        "'" + m.type + "' has no FEBio export (lee-sacks, neo-hookean)");
    }
    out_ << "  </Material>\n";
  }

  void write_mesh() {
    out_ << "  <Mesh>\n    <Nodes>\n";
    for (int i = 0; i < mesh_.node_count(); ++i) {
      const Vec3& x = mesh_.nodes[i];
      out_ << "      <node id=\"" << i + 1 << "\">" << number(x.x()) << "," << number(x.y()) << ","
           << number(x.z()) << "</node>\n";
    }
    out_ << "    </Nodes>\n";
    std::set<std::string> block_names;
    for (const Block& block : blocks_) {
      block_names.insert(block.name);
      out_ << "    <Elements type=\"" << block.type << "\" name=\"" << xml_escape(block.name)
           << "\">\n";
      for (int e : block.shells) {
        const ShellElement& shell = mesh_.shells[e];
        out_ << "      <elem id=\"" << e + 1 << "\">";
        for (int a = 0; a < shell.node_count(); ++a) out_ << (a ? "," : "") << shell.nodes[a] + 1;
        out_ << "</elem>\n";
      }
      out_ << "    </Elements>\n";
    }
    for (const auto& [name, members] : mesh_.node_sets) {
      if (members.empty()) continue;
      out_ << "    <NodeSet name=\"" << xml_escape(name) << "\">" << id_list(members)
           << "</NodeSet>\n";
    }
    for (const auto& [name, members] : mesh_.shell_sets) {
      if (members.empty() || block_names.count(name)) continue;
      out_ << "    <ElementSet name=\"" << xml_escape(name) << "\">" << id_list(sorted(members))
           << "</ElementSet>\n";
    }
    for (const auto& [name, shells] : surfaces_) {
      out_ << "    <Surface name=\"" << xml_escape(name) << "\">\n";
      for (std::size_t k = 0; k < shells.size(); ++k) {
        const ShellElement& shell = mesh_.shells[shells[k]];
        const char* tag = shell.is_quad() ? "quad4" : "tri3";
        out_ << "      <" << tag << " id=\"" << k + 1 << "\">";
        for (int a = 0; a < shell.node_count(); ++a) out_ << (a ? "," : "") << shell.nodes[a] + 1;
        out_ << "</" << tag << ">\n";
      }
      out_ << "    </Surface>\n";
    }
    if (model_.contact.enabled)
      out_ << "    <SurfacePair name=\"contact\">\n      <primary>" << xml_escape(primary_)
           << "</primary>\n      <secondary>" << xml_escape(secondary_)
           << "</secondary>\n    </SurfacePair>\n";
    if (!mesh_.springs.empty()) {
      auto discrete_set = [&](const std::string& name, const std::vector<int>& springs) {
        out_ << "    <DiscreteSet name=\"" << xml_escape(name) << "\">\n";
        for (int s : springs)
          out_ << "      <delem>" << mesh_.springs[s][0] + 1 << "," << mesh_.springs[s][1] + 1
               << "</delem>\n";
        out_ << "    </DiscreteSet>\n";
      };
      // The first set lists every spring in index order: the reader numbers springs by
      // first appearance.
      discrete_set(all_springs_name_, all_indices(mesh_.springs.size()));
      for (const auto& [name, members] : mesh_.spring_sets)
        if (!members.empty() && name != all_springs_name_) discrete_set(name, members);
    }
    out_ << "  </Mesh>\n";
  }

  void write_domains() {
    if (blocks_.empty()) return;
    out_ << "  <MeshDomains>\n";
    for (const Block& block : blocks_)
      out_ << "    <ShellDomain name=\"" << xml_escape(block.name) << "\" mat=\"leaflet\">\n"
           << "      <shell_thickness>" << number(model_.thickness) << "</shell_thickness>\n"
           << "    </ShellDomain>\n";
    out_ << "  </MeshDomains>\n";
  }

  void write_boundary() {
    if (model_.boundaries.empty()) return;
    out_ << "  <Boundary>\n";
    const char* const dofs[3] = {"x", "y", "z"};
    for (std::size_t k = 0; k < model_.boundaries.size(); ++k) {
      const BoundarySpec& b = model_.boundaries[k];
      const std::string name = xml_escape(b.node_set);
      if (b.curve.empty()) {
        out_ << "    <bc name=\"fixed_" << name << "\" node_set=\"" << name
             << "\" type=\"zero displacement\">\n";
        for (int d = 0; d < 3; ++d)
          out_ << "      <" << dofs[d] << "_dof>" << (b.components[d] ? 1 : 0) << "</" << dofs[d]
               << "_dof>\n";
        out_ << "    </bc>\n";
        continue;
      }
      const int lc = curve(b.curve, "boundary[" + std::to_string(k) + "].curve");
      for (int d = 0; d < 3; ++d) {
        if (!b.components[d]) continue;
        out_ << "    <bc name=\"moved_" << name << "_" << dofs[d] << "\" node_set=\"" << name
             << "\" type=\"prescribed displacement\">\n      <dof>" << dofs[d] << "</dof>\n"
             << "      <value lc=\"" << lc << "\">" << number(b.displacement[d]) << "</value>\n"
             << "      <relative>0</relative>\n    </bc>\n";
      }
    }
    out_ << "  </Boundary>\n";
  }

  void write_loads() {
    if (!model_.pressure) return;
    const PressureSpec& p = *model_.pressure;
    const double value = (p.reverse ? 1.0 : -1.0) * p.value_kpa / 1000.0;
    out_ << "  <Loads>\n    <surface_load name=\"pressure\" type=\"pressure\" surface=\""
         << xml_escape(pressure_surface_) << "\">\n      <pressure lc=\""
         << curve(p.curve, "pressure.curve") << "\">" << parameter(value) << "</pressure>\n"
         << "      <symmetric_stiffness>1</symmetric_stiffness>\n      <linear>0</linear>\n"
         << "      <shell_bottom>0</shell_bottom>\n    </surface_load>\n  </Loads>\n";
  }

  void write_contact() {
    const ContactSpec& c = model_.contact;
    if (!c.enabled) return;
    const double edge = longest_edge();
    out_ << "  <Contact>\n    <contact name=\"leaflet_contact\" type=\"contact potential\" "
            "surface_pair=\"contact\">\n"
         << "      <kc>" << number(c.k_c) << "</kc>\n      <p>" << number(c.p) << "</p>\n"
         << "      <R_in>" << number(c.r_in) << "</R_in>\n      <R_out>" << number(c.r_out)
         << "</R_out>\n      <R0_min>" << parameter(edge * edge) << "</R0_min>\n"
         << "      <w_tol>" << number(c.w_tol) << "</w_tol>\n    </contact>\n  </Contact>\n";
  }

  void write_discrete() {
    if (model_.springs.empty() || mesh_.springs.empty()) return;
    out_ << "  <Discrete>\n";
    for (std::size_t k = 0; k < model_.springs.size(); ++k) {
      const SpringSpec& s = model_.springs[k];
      const std::string set = s.spring_set.empty() ? all_springs_name_ : s.spring_set;
      out_ << "    <discrete_material id=\"" << k + 1 << "\" name=\"" << xml_escape(set) << "\" ";
      if (s.law == "linear") {
        out_ << "type=\"linear spring\">\n      <E>" << number(s.stiffness) << "</E>\n";
      } else if (s.law == "tension-only") {
        out_ << "type=\"nonlinear spring\">\n      <scale>1</scale>\n"
             << "      <measure>elongation</measure>\n      <force type=\"point\">\n"
             << "        <interpolate>linear</interpolate>\n"
             << "        <extend>extrapolate</extend>\n        <points>\n"
             << "          <pt>" << number(s.slack - 1.0) << ",0</pt>\n"
             << "          <pt>" << number(s.slack) << ",0</pt>\n"
             << "          <pt>" << number(s.slack + 1.0) << "," << number(s.stiffness) << "</pt>\n"
             << "        </points>\n      </force>\n";
      } else {
        throw ConfigError("springs[" + std::to_string(k) + "].law",
                          "'" + s.law + "' has no FEBio export (tension-only, linear)");
      }
      out_ << "    </discrete_material>\n";
    }
    for (std::size_t k = 0; k < model_.springs.size(); ++k) {
      const std::string set =
          model_.springs[k].spring_set.empty() ? all_springs_name_ : model_.springs[k].spring_set;
      out_ << "    <discrete dmat=\"" << k + 1 << "\" discrete_set=\"" << xml_escape(set)
           << "\"/>\n";
    }
    out_ << "  </Discrete>\n";
  }

  void write_load_data() {
    out_ << "  <LoadData>\n";
    for (const CurveSpec& c : curves_) {
      out_ << "    <load_controller id=\"" << curve_id_.at(c.name) << "\" name=\""
           << xml_escape(c.name)
           << "\" type=\"loadcurve\">\n      <interpolate>LINEAR</interpolate>\n"
           << "      <extend>CONSTANT</extend>\n      <points>\n";
      for (const auto& [t, v] : c.points)
        out_ << "        <pt>" << number(t) << "," << number(v) << "</pt>\n";
      out_ << "      </points>\n    </load_controller>\n";
    }
    out_ << "  </LoadData>\n";
  }

  const Mesh& mesh_;
  const FebioExport& model_;
  std::ostream& out_;
  std::vector<Block> blocks_;
  std::vector<CurveSpec> curves_;
  std::map<std::string, int> curve_id_;
  std::map<std::string, std::vector<int>> surfaces_;
  std::string all_shells_name_;
  std::string all_springs_name_;
  std::string pressure_surface_;
  std::string primary_, secondary_;
};

}  // namespace

void write_febio(const Mesh& mesh, const FebioExport& model, std::ostream& out) {
  FebioWriter writer(mesh, model, out);
  writer.write();
}

void write_febio(const Mesh& mesh, const FebioExport& model, const std::filesystem::path& file) {
  std::ostringstream text;
  write_febio(mesh, model, text);
  write_text_atomically(file, text.str());
}

}  // namespace valveplan::fem
