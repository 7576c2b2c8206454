// FEBio .feb reader (see the header). Two passes, as the Abaqus reader: the first walks the
// XML tree and keeps every definition with its line; the second sorts nodes and elements
// by id, resolves ids to indices and reports a reference to a missing entity at the line
// that makes it. Spring laws are decoded last, from <Discrete> and <LoadData>.
#include "fem/io/febio_reader.hpp"

#include <algorithm>
#include <cmath>
#include <pugixml.hpp>
#include <unordered_map>

#include "fem/core/check.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/io/xml_document.hpp"

namespace valveplan::fem {
namespace {

struct RawNode {
  long long id;
  int line;
  Vec3 position;
};

struct RawElement {
  long long id;
  int line;
  bool shell;
  std::vector<long long> nodes;
};

/// One id of a set, with the line where the file lists it.
struct RawId {
  long long id;
  int line;
};

struct RawSet {
  std::string name;
  int line = 0;
  std::vector<RawId> ids;
};

struct RawFacet {
  int line;
  std::vector<long long> nodes;
};

struct RawSurface {
  std::string name;
  std::vector<RawFacet> facets;
};

struct RawPair {
  int line;
  long long first;
  long long second;
};

struct RawDiscreteSet {
  std::string name;
  std::vector<RawPair> pairs;
};

/// A piecewise curve of <LoadData> or an inline point function.
struct Curve {
  std::vector<std::array<double, 2>> points;
  std::string interpolate = "linear";  // lower case
  std::string extend = "constant";     // lower case
  int line = 0;
};

struct DiscreteMaterial {
  std::string id;
  std::string name;
  std::string type;
  int line = 0;
  pugi::xml_node element;
};

std::string lower(std::string_view text) { return to_lower(trim(text)); }

class FebioParser {
 public:
  explicit FebioParser(const XmlDocument& xml) : xml_(xml), file_(xml.file()) {}

  void read() {
    const pugi::xml_node root = xml_.document().child("febio_spec");
    if (!root) throw InputError(file_, 1, "not an FEBio input file (no <febio_spec> element)");
    for (pugi::xml_node section = root.first_child(); section; section = section.next_sibling()) {
      if (section.type() != pugi::node_element) continue;
      const std::string name = section.name();
      if (name == "Include")
        throw InputError(file_, xml_.line_of(section),
                         "<Include> is not supported: paste the included file in place");
      if (name == "Mesh" || name == "Geometry") read_mesh_section(section);
      if (name == "Discrete") read_discrete_section(section);
      if (name == "LoadData") read_load_data(section);
    }
  }

  FebioMesh resolve() const;

 private:
  [[noreturn]] void fail(const pugi::xml_node& at, const std::string& message) const {
    throw InputError(file_, xml_.line_of(at), message);
  }

  std::string required_attribute(const pugi::xml_node& element, const char* name) const {
    const pugi::xml_attribute attribute = element.attribute(name);
    if (!attribute || std::string(attribute.value()).empty())
      fail(element, std::string("<") + element.name() + "> without " + name + "=");
    return attribute.value();
  }

  long long id_attribute(const pugi::xml_node& element) const {
    return parse_integer(required_attribute(element, "id"), file_, xml_.line_of(element),
                         std::string(element.name()) + " id");
  }

  std::vector<long long> integers(const pugi::xml_node& element, const std::string& what) const {
    std::vector<long long> values;
    for (const XmlWord& word : xml_.words(element))
      values.push_back(parse_integer(word.text, file_, word.line, what));
    return values;
  }

  void read_mesh_section(const pugi::xml_node& section) {
    for (pugi::xml_node part = section.first_child(); part; part = part.next_sibling()) {
      if (part.type() != pugi::node_element) continue;
      const std::string tag = part.name();
      if (tag == "Nodes")
        read_nodes(part);
      else if (tag == "Elements")
        read_elements(part);
      else if (tag == "NodeSet")
        node_sets_.push_back(read_id_set(part, "node"));
      else if (tag == "ElementSet")
        element_sets_.push_back(read_id_set(part, "element"));
      else if (tag == "Surface")
        read_surface(part);
      else if (tag == "DiscreteSet")
        read_discrete_set(part);
      else if (tag == "Part" || tag == "Instance")
        fail(part, "<" + tag + "> is not supported: flatten the parts into one mesh");
    }
  }

  void read_nodes(const pugi::xml_node& nodes) {
    if (nodes.attribute("from")) fail(nodes, "from= is not supported: paste the nodes in place");
    RawSet set;
    set.name = nodes.attribute("name").value();
    set.line = xml_.line_of(nodes);
    for (pugi::xml_node node = nodes.first_child(); node; node = node.next_sibling()) {
      if (node.type() != pugi::node_element) continue;
      const long long id = id_attribute(node);
      const std::vector<XmlWord> words = xml_.words(node);
      if (words.size() != 3)
        fail(node, "node " + std::to_string(id) + " needs 3 coordinates 'x,y,z', found " +
                       std::to_string(words.size()));
      Vec3 position;
      for (int d = 0; d < 3; ++d)
        position[d] = parse_real(words[d].text, file_, words[d].line, "node coordinate");
      nodes_.push_back({id, xml_.line_of(node), position});
      set.ids.push_back({id, xml_.line_of(node)});
    }
    if (!set.name.empty()) node_sets_.push_back(std::move(set));
  }

  void read_elements(const pugi::xml_node& elements) {
    const std::string type = lower(required_attribute(elements, "type"));
    int count = 0;
    bool shell = true;
    if (type == "quad4")
      count = 4;
    else if (type == "tri3")
      count = 3;
    else if (type == "line2" || type == "truss2") {
      count = 2;
      shell = false;
    } else
      fail(elements, "unsupported element type '" +
                         std::string(elements.attribute("type").value()) +
                         "' (supported: quad4, tri3 shells; line2, truss2 springs)");
    RawSet set;
    set.name = elements.attribute("name").value();
    set.line = xml_.line_of(elements);
    for (pugi::xml_node element = elements.first_child(); element;
         element = element.next_sibling()) {
      if (element.type() != pugi::node_element) continue;
      const long long id = id_attribute(element);
      std::vector<long long> nodes = integers(element, "node id");
      if (static_cast<int>(nodes.size()) != count)
        fail(element, "element " + std::to_string(id) + ": expected " + std::to_string(count) +
                          " nodes for " + type + ", found " + std::to_string(nodes.size()));
      elements_.push_back({id, xml_.line_of(element), shell, std::move(nodes)});
      set.ids.push_back({id, xml_.line_of(element)});
    }
    if (!set.name.empty()) element_sets_.push_back(std::move(set));
  }

  /// A set listed as text ("1,2,3", FEBio 4) or as children with id attributes (3.0, 2.5).
  RawSet read_id_set(const pugi::xml_node& element, const std::string& kind) const {
    RawSet set;
    set.name = required_attribute(element, "name");
    set.line = xml_.line_of(element);
    for (const XmlWord& word : xml_.words(element))
      set.ids.push_back({parse_integer(word.text, file_, word.line, kind + " id"), word.line});
    for (pugi::xml_node child = element.first_child(); child; child = child.next_sibling())
      if (child.type() == pugi::node_element)
        set.ids.push_back({id_attribute(child), xml_.line_of(child)});
    return set;
  }

  void read_surface(const pugi::xml_node& element) {
    RawSurface surface;
    surface.name = required_attribute(element, "name");
    for (pugi::xml_node facet = element.first_child(); facet; facet = facet.next_sibling()) {
      if (facet.type() != pugi::node_element) continue;
      const std::string tag = lower(facet.name());
      const std::size_t count = tag == "quad4" ? 4 : tag == "tri3" ? 3 : 0;
      if (count == 0)
        fail(facet, "surface '" + surface.name + "': facet <" + facet.name() +
                        "> is not supported (quad4, tri3)");
      std::vector<long long> nodes = integers(facet, "node id");
      if (nodes.size() != count)
        fail(facet, "surface '" + surface.name + "': " + tag + " facet with " +
                        std::to_string(nodes.size()) + " nodes");
      surface.facets.push_back({xml_.line_of(facet), std::move(nodes)});
    }
    surfaces_.push_back(std::move(surface));
  }

  void read_discrete_set(const pugi::xml_node& element) {
    RawDiscreteSet set;
    set.name = required_attribute(element, "name");
    if (element.attribute("generate")) fail(element, "generate= discrete sets are not supported");
    for (pugi::xml_node pair = element.first_child(); pair; pair = pair.next_sibling()) {
      if (pair.type() != pugi::node_element) continue;
      const std::vector<long long> nodes = integers(pair, "node id");
      if (nodes.size() != 2)
        fail(pair, "discrete set '" + set.name + "': <delem> needs 2 node ids, found " +
                       std::to_string(nodes.size()));
      set.pairs.push_back({xml_.line_of(pair), nodes[0], nodes[1]});
    }
    discrete_sets_.push_back(std::move(set));
  }

  void read_discrete_section(const pugi::xml_node& section) {
    for (pugi::xml_node child = section.first_child(); child; child = child.next_sibling()) {
      const std::string tag = child.name();
      if (tag == "discrete_material") {
        materials_.push_back({child.attribute("id").value(), child.attribute("name").value(),
                              child.attribute("type").value(), xml_.line_of(child), child});
      } else if (tag == "discrete") {
        bindings_.push_back({required_attribute(child, "discrete_set"),
                             required_attribute(child, "dmat"), xml_.line_of(child)});
      }
    }
  }

  Curve read_points(const pugi::xml_node& owner) const {
    Curve curve;
    curve.line = xml_.line_of(owner);
    const pugi::xml_node points = owner.child("points") ? owner.child("points") : owner;
    for (pugi::xml_node point = points.first_child(); point; point = point.next_sibling()) {
      const std::string tag = point.name();
      if (tag != "pt" && tag != "point") continue;
      const std::vector<XmlWord> words = xml_.words(point);
      if (words.size() != 2) fail(point, "a curve point needs 'x,y'");
      curve.points.push_back({parse_real(words[0].text, file_, words[0].line, "curve point"),
                              parse_real(words[1].text, file_, words[1].line, "curve point")});
    }
    if (owner.child("interpolate"))
      curve.interpolate = lower(xml_.text_of(owner.child("interpolate")));
    if (owner.child("extend")) curve.extend = lower(xml_.text_of(owner.child("extend")));
    return curve;
  }

  void read_load_data(const pugi::xml_node& section) {
    for (pugi::xml_node child = section.first_child(); child; child = child.next_sibling()) {
      const std::string tag = child.name();
      if (tag != "load_controller" && tag != "loadcurve") continue;
      Curve curve = read_points(child);
      if (tag == "loadcurve") {  // FEBio 2.5: type= and extend= attributes
        if (child.attribute("type")) curve.interpolate = lower(child.attribute("type").value());
        if (child.attribute("extend")) curve.extend = lower(child.attribute("extend").value());
      } else if (lower(child.attribute("type").value()) != "loadcurve") {
        continue;
      }
      curves_[child.attribute("id").value()] = std::move(curve);
    }
  }

  FebioSpringLaw decode_law(const DiscreteMaterial& material) const;

  struct Binding {
    std::string set;
    std::string material;
    int line;
  };

  const XmlDocument& xml_;
  std::string file_;
  std::vector<RawNode> nodes_;
  std::vector<RawElement> elements_;
  std::vector<RawSet> node_sets_;
  std::vector<RawSet> element_sets_;
  std::vector<RawSurface> surfaces_;
  std::vector<RawDiscreteSet> discrete_sets_;
  std::vector<DiscreteMaterial> materials_;
  std::vector<Binding> bindings_;
  std::map<std::string, Curve> curves_;
};

/// F = f_s max(0, Δl − δ) from a piecewise-linear force-elongation curve, when it is one.
FebioSpringLaw law_from_curve(Curve curve, double scale, FebioSpringLaw law) {
  auto refuse = [&](const std::string& why) {
    law.representable = false;
    law.reason = why;
    return law;
  };
  if (curve.points.size() < 2) return refuse("the force curve has fewer than 2 points");
  if (curve.interpolate != "linear") return refuse("the force curve is not linearly interpolated");
  for (auto& point : curve.points) point[1] *= scale;
  for (std::size_t k = 1; k < curve.points.size(); ++k)
    if (!(curve.points[k][0] > curve.points[k - 1][0]))
      return refuse("the force curve's elongations do not increase");
  double largest = 0.0;
  for (const auto& point : curve.points) largest = std::max(largest, std::abs(point[1]));
  const double tolerance = 1e-9 * std::max(largest, 1e-300);
  std::size_t first = 0;
  while (first < curve.points.size() && std::abs(curve.points[first][1]) <= tolerance) ++first;
  if (first == curve.points.size()) {
    law.representable = true;
    law.stiffness = 0.0;
    law.slack = 0.0;
    return law;
  }
  if (first == 0) return refuse("the force is not zero at the smallest elongation listed");
  if (first == 1 && curve.extend == "extrapolate")
    return refuse("extrapolated below its first point, the force turns compressive");
  const double slack = curve.points[first - 1][0];
  const double stiffness = curve.points[first][1] / (curve.points[first][0] - slack);
  if (slack < 0.0) return refuse("the spring carries force at zero elongation (slack < 0)");
  if (stiffness <= 0.0) return refuse("the force does not grow with elongation");
  for (std::size_t k = first + 1; k < curve.points.size(); ++k)
    if (std::abs(curve.points[k][1] - stiffness * (curve.points[k][0] - slack)) > 1e-9 * largest)
      return refuse("the force curve is not linear beyond the slack");
  if (curve.extend != "extrapolate")
    return refuse("the force is held constant past the last point (use extend = extrapolate)");
  law.representable = true;
  law.stiffness = stiffness;
  law.slack = slack;
  return law;
}

FebioSpringLaw FebioParser::decode_law(const DiscreteMaterial& material) const {
  FebioSpringLaw law;
  law.material = material.name.empty() ? material.id : material.name;
  law.type = material.type;
  law.line = material.line;
  const std::string type = lower(material.type);
  auto number = [&](const char* key, double fallback) {
    const pugi::xml_node child = material.element.child(key);
    if (!child) return fallback;
    const std::vector<XmlWord> words = xml_.words(child);
    if (words.size() != 1) fail(child, std::string("<") + key + "> needs one number");
    return parse_real(words[0].text, file_, words[0].line, key);
  };
  if (type == "tension-only linear spring" || type == "linear spring") {
    law.stiffness = number("E", 0.0);
    law.slack = 0.0;
    law.representable = type == "tension-only linear spring";
    if (!law.representable)
      law.reason = "a linear spring also pushes in compression; ValvePlan chords are tension-only";
    return law;
  }
  if (type != "nonlinear spring") {
    law.reason = "discrete material type '" + material.type + "' has no ValvePlan equivalent";
    return law;
  }
  const pugi::xml_node measure = material.element.child("measure");
  if (measure && lower(xml_.text_of(measure)) != "elongation") {
    law.reason = "measure '" + std::string(xml_.text_of(measure)) +
                 "' (only elongation maps to a chord's slack and stiffness)";
    return law;
  }
  const double scale = number("scale", 1.0);
  const pugi::xml_node force = material.element.child("force");
  if (!force) fail(material.element, "nonlinear spring '" + law.material + "' without <force>");
  if (force.attribute("lc")) {
    const std::string id = force.attribute("lc").value();
    const auto curve = curves_.find(id);
    if (curve == curves_.end())
      fail(force, "nonlinear spring '" + law.material + "': load curve " + id + " is not defined");
    const std::vector<XmlWord> words = xml_.words(force);
    const double factor =
        words.empty() ? 1.0 : parse_real(words[0].text, file_, words[0].line, "force");
    return law_from_curve(curve->second, scale * factor, law);
  }
  if (lower(force.attribute("type").value()) != "point") {
    law.reason = "force function type '" + std::string(force.attribute("type").value()) +
                 "' (only type=\"point\" curves are decoded)";
    return law;
  }
  return law_from_curve(read_points(force), scale, law);
}

FebioMesh FebioParser::resolve() const {
  FebioMesh out;
  MeshSource& source = out.source;
  source.file = file_;
  source.element_word = "element";
  Mesh& mesh = source.mesh;

  std::vector<RawNode> nodes = nodes_;
  std::stable_sort(nodes.begin(), nodes.end(),
                   [](const RawNode& a, const RawNode& b) { return a.id < b.id; });
  std::unordered_map<long long, int> node_index;
  for (const RawNode& node : nodes) {
    if (!node_index.emplace(node.id, mesh.node_count()).second)
      throw InputError(file_, node.line, "duplicate node id " + std::to_string(node.id));
    mesh.nodes.push_back(node.position);
    source.nodes.push_back({node.id, node.line});
  }
  auto node_of = [&](long long id, int line, const std::string& who) {
    const auto it = node_index.find(id);
    if (it == node_index.end())
      throw InputError(file_, line,
                       who + " references node " + std::to_string(id) + ", which is not defined");
    return it->second;
  };

  std::vector<RawElement> elements = elements_;
  std::stable_sort(elements.begin(), elements.end(),
                   [](const RawElement& a, const RawElement& b) { return a.id < b.id; });
  struct Slot {
    bool shell;
    int index;
  };
  std::unordered_map<long long, Slot> element_slot;
  long long largest_element_id = 0;
  for (const RawElement& element : elements) {
    const std::string who = "element " + std::to_string(element.id);
    const int index = element.shell ? static_cast<int>(mesh.shells.size())
                                    : static_cast<int>(mesh.springs.size());
    if (!element_slot.emplace(element.id, Slot{element.shell, index}).second)
      throw InputError(file_, element.line, "duplicate element id " + std::to_string(element.id));
    largest_element_id = std::max(largest_element_id, element.id);
    if (element.shell) {
      ShellElement shell;
      for (std::size_t a = 0; a < element.nodes.size(); ++a)
        shell.nodes[a] = node_of(element.nodes[a], element.line, who);
      mesh.shells.push_back(shell);
      source.shells.push_back({element.id, element.line});
    } else {
      mesh.springs.push_back({node_of(element.nodes[0], element.line, who),
                              node_of(element.nodes[1], element.line, who)});
      source.springs.push_back({element.id, element.line});
    }
  }

  // Springs of the discrete sets: one per distinct node pair, in order of appearance.
  const bool mixed = !mesh.springs.empty();
  if (!mixed) source.spring_word = "discrete element";
  std::map<std::pair<int, int>, int> spring_of_pair;
  for (int s = 0; s < static_cast<int>(mesh.springs.size()); ++s)
    spring_of_pair[{std::min(mesh.springs[s][0], mesh.springs[s][1]),
                    std::max(mesh.springs[s][0], mesh.springs[s][1])}] = s;
  for (const RawDiscreteSet& set : discrete_sets_) {
    std::vector<int>& members = mesh.spring_sets[set.name];
    for (const RawPair& pair : set.pairs) {
      const std::string who = "discrete set '" + set.name + "'";
      const int a = node_of(pair.first, pair.line, who);
      const int b = node_of(pair.second, pair.line, who);
      const auto [it, added] = spring_of_pair.emplace(
          std::make_pair(std::min(a, b), std::max(a, b)), static_cast<int>(mesh.springs.size()));
      if (added) {
        mesh.springs.push_back({a, b});
        const long long k = static_cast<long long>(mesh.springs.size());
        source.springs.push_back({mixed ? largest_element_id + k : k, pair.line});
      }
      if (std::find(members.begin(), members.end(), it->second) == members.end())
        members.push_back(it->second);
    }
  }

  for (const RawSet& set : node_sets_) {
    std::vector<int>& members = mesh.node_sets[set.name];
    for (const RawId& id : set.ids) {
      const int node = node_of(id.id, id.line, "node set '" + set.name + "'");
      if (std::find(members.begin(), members.end(), node) == members.end()) members.push_back(node);
    }
  }

  auto add_sorted = [](std::vector<int>* set, int value) {
    const auto at = std::lower_bound(set->begin(), set->end(), value);
    if (at == set->end() || *at != value) set->insert(at, value);
  };
  for (const RawSet& set : element_sets_) {
    std::vector<int> shells;
    std::vector<int> springs;
    for (const RawId& id : set.ids) {
      const auto it = element_slot.find(id.id);
      if (it == element_slot.end())
        throw InputError(file_, id.line,
                         "element set '" + set.name + "' references element " +
                             std::to_string(id.id) + ", which is not defined");
      add_sorted(it->second.shell ? &shells : &springs, it->second.index);
    }
    if (!shells.empty() || springs.empty()) {
      std::vector<int>& members = mesh.shell_sets[set.name];
      for (int e : shells) add_sorted(&members, e);
    }
    for (int s : springs) add_sorted(&mesh.spring_sets[set.name], s);
  }

  std::map<std::vector<int>, int> shell_of_nodes;
  for (int e = 0; e < static_cast<int>(mesh.shells.size()); ++e) {
    std::vector<int> key(mesh.shells[e].nodes.begin(),
                         mesh.shells[e].nodes.begin() + mesh.shells[e].node_count());
    std::sort(key.begin(), key.end());
    shell_of_nodes[key] = e;
  }
  for (const RawSurface& surface : surfaces_) {
    std::vector<int>& members = mesh.shell_sets[surface.name];
    for (const RawFacet& facet : surface.facets) {
      std::vector<int> key;
      for (long long id : facet.nodes)
        key.push_back(node_of(id, facet.line, "surface '" + surface.name + "'"));
      std::sort(key.begin(), key.end());
      const auto it = shell_of_nodes.find(key);
      if (it == shell_of_nodes.end())
        throw InputError(file_, facet.line,
                         "surface '" + surface.name +
                             "': the facet is not a shell element of the "
                             "mesh (only shell surfaces are read)");
      add_sorted(&members, it->second);
    }
  }

  for (const Binding& binding : bindings_) {
    const DiscreteMaterial* material = nullptr;
    for (const DiscreteMaterial& candidate : materials_)
      if (candidate.id == binding.material || candidate.name == binding.material)
        material = &candidate;
    if (!material)
      throw InputError(file_, binding.line,
                       "<discrete> refers to discrete material '" + binding.material +
                           "', which is not defined");
    if (!mesh.spring_sets.count(binding.set))
      throw InputError(
          file_, binding.line,
          "<discrete> refers to discrete set '" + binding.set + "', which is not defined");
    out.spring_laws[binding.set] = decode_law(*material);
  }
  return out;
}

}  // namespace

FebioMesh parse_febio(std::string text, const std::filesystem::path& file) {
  const XmlDocument xml(std::move(text), file.string());
  FebioParser parser(xml);
  parser.read();
  return parser.resolve();
}

FebioMesh read_febio(const std::filesystem::path& file) {
  return parse_febio(read_file_text(file.string()), file);
}

}  // namespace valveplan::fem
