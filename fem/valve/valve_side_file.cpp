// Valve side files (see the header). JSON is converted to a TOML table first, so both
// syntaxes go through the same checked reader (TomlTableReader: unknown keys, types,
// ranges); JSON values carry no line numbers, so their messages name the file only.
#include "fem/valve/valve_side_file.hpp"

#include <toml++/toml.h>
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fem/core/check.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/io/toml_table_reader.hpp"

namespace valveplan::fem {
namespace {

/// A JSON value as a TOML node (objects -> tables, arrays -> arrays). Null has no TOML
/// equivalent and is refused with the key it sits at.
std::unique_ptr<toml::node> to_toml(const nlohmann::json& value, const std::string& key,
                                    const std::string& file) {
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      auto table = std::make_unique<toml::table>();
      for (const auto& [name, item] : value.items()) {
        std::unique_ptr<toml::node> converted =
            to_toml(item, key.empty() ? name : key + "." + name, file);
        table->insert(name, std::move(*converted));
      }
      return table;
    }
    case nlohmann::json::value_t::array: {
      auto array = std::make_unique<toml::array>();
      for (std::size_t k = 0; k < value.size(); ++k) {
        std::unique_ptr<toml::node> converted =
            to_toml(value[k], key + "[" + std::to_string(k) + "]", file);
        array->push_back(std::move(*converted));
      }
      return array;
    }
    case nlohmann::json::value_t::string:
      return std::make_unique<toml::value<std::string>>(value.get<std::string>());
    case nlohmann::json::value_t::boolean:
      return std::make_unique<toml::value<bool>>(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return std::make_unique<toml::value<int64_t>>(value.get<int64_t>());
    case nlohmann::json::value_t::number_float:
      return std::make_unique<toml::value<double>>(value.get<double>());
    default:
      throw ConfigError(key, "null (or a binary value) is not allowed (" + file + ")");
  }
}

toml::table parse_table(std::string_view text, bool json, const std::string& file) {
  if (!json) {
    try {
      return toml::parse(text, file);
    } catch (const toml::parse_error& error) {
      throw InputError(file, static_cast<int>(error.source().begin.line),
                       "malformed TOML: " + std::string(error.description()));
    }
  }
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    int line = 1;
    for (std::size_t i = 0; i < std::min(error.byte, text.size()); ++i)
      if (text[i] == '\n') ++line;
    throw InputError(file, line, std::string("malformed JSON: ") + error.what());
  }
  if (!document.is_object()) throw InputError(file, 1, "a valve side file must be a JSON object");
  std::unique_ptr<toml::node> table = to_toml(document, "", file);
  return std::move(*table->as_table());
}

std::string required_set_name(const TomlTableReader& table, std::string_view key) {
  const std::optional<std::string> name = table.string(key);
  if (name && name->empty()) table.fail(key, "must name a set (got an empty string)");
  return name.value_or("");
}

std::optional<double> non_negative(const TomlTableReader& table, std::string_view key) {
  const std::optional<double> value = table.real(key);
  if (value && !(*value >= 0.0))
    table.fail(key, "value " + std::to_string(*value) + " is out of range: must be >= 0");
  return value;
}

}  // namespace

ValveSideFile parse_valve_side_file(std::string_view text, bool json,
                                    const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::table root_table = parse_table(text, json, name);
  ValveSideFile side;
  side.source = file;
  const TomlTableReader root(root_table, "", name,
                             {"valve", "annulus", "papillary", "leaflets", "chordae", "landmarks"});

  if (const toml::table* table = root.table("valve")) {
    const TomlTableReader valve(*table, "valve", name, {"name", "kind"});
    side.name = valve.string("name").value_or("");
    if (const std::optional<std::string> kind = valve.string("kind")) {
      if (*kind == "mitral")
        side.kind = ValveKind::mitral;
      else if (*kind == "tricuspid")
        side.kind = ValveKind::tricuspid;
      else
        valve.fail("kind", "must be \"mitral\" or \"tricuspid\", got \"" + *kind + "\"");
    }
  }

  if (const toml::table* table = root.table("annulus")) {
    const TomlTableReader annulus(*table, "annulus", name,
                                  {"node_set", "nodes", "order", "start_node"});
    side.annulus_set = required_set_name(annulus, "node_set");
    if (const toml::array* nodes = annulus.array("nodes")) {
      for (const toml::node& node : *nodes) {
        if (!node.is_integer())
          annulus.fail("nodes", "expected an array of node ids (integers), found " +
                                    describe_toml_node(node));
        side.annulus_nodes.push_back(*node.value<long long>());
      }
      if (side.annulus_nodes.size() < 3) annulus.fail("nodes", "needs at least 3 node ids");
    }
    if (!side.annulus_set.empty() && !side.annulus_nodes.empty())
      annulus.fail("nodes", "give either annulus.node_set or annulus.nodes, not both");
    side.annulus_order = annulus.string("order").value_or("auto");
    if (side.annulus_order != "auto" && side.annulus_order != "listed" &&
        side.annulus_order != "boundary")
      annulus.fail("order", "must be \"auto\", \"listed\" or \"boundary\", got \"" +
                                side.annulus_order + "\"");
    side.annulus_start = annulus.integer("start_node");
  }

  if (const toml::table* table = root.table("papillary")) {
    const TomlTableReader papillary(*table, "papillary", name,
                                    {"node_sets", "anterolateral", "posteromedial"});
    side.papillary_sets = papillary.strings("node_sets").value_or(std::vector<std::string>{});
    side.papillary_anterolateral = required_set_name(papillary, "anterolateral");
    side.papillary_posteromedial = required_set_name(papillary, "posteromedial");
    if (side.papillary_anterolateral.empty() != side.papillary_posteromedial.empty())
      papillary.fail(side.papillary_anterolateral.empty() ? "anterolateral" : "posteromedial",
                     "give both papillary.anterolateral and papillary.posteromedial");
  }

  if (const toml::table* table = root.table("leaflets")) {
    const TomlTableReader leaflets(
        *table, "leaflets", name,
        {"shell_set", "anterior", "posterior", "septal", "commissural", "segments"});
    side.leaflet_set = required_set_name(leaflets, "shell_set");
    for (const char* leaflet : {"anterior", "posterior", "septal", "commissural"}) {
      const std::string set = required_set_name(leaflets, leaflet);
      if (!set.empty()) side.leaflets[leaflet] = set;
    }
    if (const toml::table* segments = leaflets.table("segments")) {
      for (const auto& [key, value] : *segments) {
        if (!value.is_string() || value.value<std::string>()->empty())
          leaflets.fail("segments", "segment '" + std::string(key.str()) +
                                        "' must name a shell set (a non-empty string)");
        side.segments[std::string(key.str())] = *value.value<std::string>();
      }
    }
  }

  if (const toml::table* table = root.table("chordae")) {
    const TomlTableReader chordae(*table, "chordae", name,
                                  {"spring_sets", "stiffness", "slack", "group"});
    side.chordae_sets = chordae.strings("spring_sets").value_or(std::vector<std::string>{});
    side.chord_stiffness = non_negative(chordae, "stiffness");
    side.chord_slack = non_negative(chordae, "slack");
    const std::vector<const toml::table*> groups = chordae.tables("group");
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const std::string key = "chordae.group[" + std::to_string(k) + "]";
      const TomlTableReader group(*groups[k], key, name, {"spring_set", "stiffness", "slack"});
      SideFileChordGroup entry;
      entry.key = key;
      entry.spring_set = required_set_name(group, "spring_set");
      if (entry.spring_set.empty()) group.fail("spring_set", "is required");
      entry.stiffness = non_negative(group, "stiffness");
      entry.slack = non_negative(group, "slack");
      for (const SideFileChordGroup& earlier : side.chord_groups)
        if (earlier.spring_set == entry.spring_set)
          group.fail("spring_set",
                     "names '" + entry.spring_set + "' again (see " + earlier.key + ")");
      side.chord_groups.push_back(std::move(entry));
    }
  }

  if (const toml::table* table = root.table("landmarks")) {
    const TomlTableReader landmarks(*table, "landmarks", name,
                                    {"commissures", "trigones", "free_edge", "frame"});
    side.commissure_set = required_set_name(landmarks, "commissures");
    side.trigone_set = required_set_name(landmarks, "trigones");
    side.free_edge_set = required_set_name(landmarks, "free_edge");
    if (const toml::table* frame_table = landmarks.table("frame")) {
      const TomlTableReader frame(*frame_table, "landmarks.frame", name,
                                  {"origin", "x_axis", "z_axis"});
      auto vector = [&](const char* key) {
        const std::optional<std::vector<double>> values = frame.reals(key);
        if (!values || values->size() != 3) frame.fail(key, "needs 3 numbers [x, y, z]");
        return Vec3((*values)[0], (*values)[1], (*values)[2]);
      };
      ValveFrame valve_frame;
      valve_frame.origin = vector("origin");
      const Vec3 z = vector("z_axis");
      Vec3 x = vector("x_axis");
      if (!(z.norm() > 0.0)) frame.fail("z_axis", "must not be zero");
      x -= x.dot(z.normalized()) * z.normalized();
      if (!(x.norm() > 1e-12 * vector("x_axis").norm()) || !(x.norm() > 0.0))
        frame.fail("x_axis", "must not be zero or parallel to z_axis");
      valve_frame.axes.col(2) = z.normalized();
      valve_frame.axes.col(0) = x.normalized();
      valve_frame.axes.col(1) = valve_frame.axes.col(2).cross(valve_frame.axes.col(0));
      side.frame = valve_frame;
    }
  }
  return side;
}

ValveSideFile read_valve_side_file(const std::filesystem::path& file) {
  const std::string extension = to_lower(file.extension().string());
  if (extension != ".toml" && extension != ".json")
    throw InputError(
        file.string(), 0,
        "unknown side file format '" + file.extension().string() + "' (supported: .toml, .json)");
  std::ifstream input(file, std::ios::binary);
  if (!input) throw InputError(file.string(), 0, "cannot open the valve side file for reading");
  std::ostringstream text;
  text << input.rdbuf();
  return parse_valve_side_file(text.str(), extension == ".json", file);
}

namespace {

toml::array string_array(const std::vector<std::string>& values) {
  toml::array array;
  for (const std::string& value : values) array.push_back(value);
  return array;
}

}  // namespace

std::string valve_side_file_text(const ValveModel& valve) {
  const Mesh& mesh = valve.mesh;
  toml::table root;
  root.insert("valve", toml::table{{"name", valve.name},
                                   {"kind", std::string(valve_kind_name(valve.kind))}});
  // Writers number node i as i + 1, so the loop's first node is named by that id.
  toml::table annulus{{"node_set", "annulus"}, {"order", "auto"}};
  if (!valve.landmarks.annulus_loop.empty())
    annulus.insert("start_node", static_cast<int64_t>(valve.landmarks.annulus_loop.front()) + 1);
  root.insert("annulus", std::move(annulus));
  toml::table papillary;
  if (mesh.node_sets.count("papillary_tips"))
    papillary.insert("node_sets", string_array({"papillary_tips"}));
  if (mesh.node_sets.count("papillary_anterolateral") &&
      mesh.node_sets.count("papillary_posteromedial")) {
    papillary.insert("anterolateral", "papillary_anterolateral");
    papillary.insert("posteromedial", "papillary_posteromedial");
  }
  if (!papillary.empty()) root.insert("papillary", std::move(papillary));
  toml::table leaflets;
  if (mesh.shell_sets.count("leaflets")) leaflets.insert("shell_set", "leaflets");
  for (const char* leaflet : {"anterior", "posterior", "septal", "commissural"})
    if (mesh.shell_sets.count(leaflet)) leaflets.insert(leaflet, leaflet);
  if (!leaflets.empty()) root.insert("leaflets", std::move(leaflets));
  toml::table chordae;
  if (mesh.spring_sets.count("chordae")) chordae.insert("spring_sets", string_array({"chordae"}));
  toml::array groups;
  for (const auto& [group, stiffness] : valve.chord_stiffness) {
    toml::table entry{{"spring_set", group}, {"stiffness", stiffness}};
    const auto slack = valve.chord_slack.find(group);
    if (slack != valve.chord_slack.end()) entry.insert("slack", slack->second);
    groups.push_back(std::move(entry));
  }
  if (!groups.empty()) chordae.insert("group", std::move(groups));
  if (!chordae.empty()) root.insert("chordae", std::move(chordae));
  toml::table landmarks;
  if (mesh.node_sets.count("commissures")) landmarks.insert("commissures", "commissures");
  if (mesh.node_sets.count("trigones")) landmarks.insert("trigones", "trigones");
  if (mesh.node_sets.count("free_edge")) landmarks.insert("free_edge", "free_edge");
  auto vector = [](const Vec3& v) { return toml::array{v.x(), v.y(), v.z()}; };
  const ValveFrame& frame = valve.landmarks.frame;
  landmarks.insert("frame", toml::table{{"origin", vector(frame.origin)},
                                        {"x_axis", vector(frame.x_axis())},
                                        {"z_axis", vector(frame.z_axis())}});
  if (!landmarks.empty()) root.insert("landmarks", std::move(landmarks));
  std::ostringstream out;
  out << "# ValvePlan valve side file (docs/valve_import.md)\n" << root << "\n";
  return out.str();
}

}  // namespace valveplan::fem
