// The valve loader (see the header): resolves the side file's names against the mesh,
// checks the leaflet surface and the chordae, computes the landmarks
// (imported_landmarks.hpp) and the chord groups, and recognises the generator's grid.
#include "fem/valve/valve_import.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

#include "fem/core/check.hpp"
#include "fem/io/mesh_reader.hpp"
#include "fem/valve/imported_landmarks.hpp"
#include "fem/valve/leaflet_topology.hpp"
#include "fem/valve/mitral_valve_parameters.hpp"

namespace valveplan::fem {
namespace {

const char* const leaflet_names[] = {"anterior", "posterior", "septal", "commissural"};

std::string names_of(const std::map<std::string, std::vector<int>>& sets) {
  std::string out;
  for (const auto& [name, members] : sets) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

std::vector<int> sorted_unique(std::vector<int> values) {
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

bool is_subset(const std::vector<int>& part, const std::set<int>& whole) {
  for (int value : part)
    if (!whole.count(value)) return false;
  return true;
}

class ValveImport {
 public:
  ValveImport(const MeshSource& source, const ValveSideFile& side,
              const std::map<std::string, FebioSpringLaw>& laws)
      : working_(source),
        side_(side),
        laws_(laws),
        file_(source.file.string()),
        mesh_(working_.mesh) {
    for (int i = 0; i < mesh_.node_count(); ++i) node_of_id_[working_.nodes[i].id] = i;
  }

  ValveModel build();

 private:
  std::string side_key_where() const {
    return side_.source.empty() ? "" : " (" + side_.where() + ")";
  }

  /// A set the side file names: it must exist.
  const std::vector<int>& named_set(const std::map<std::string, std::vector<int>>& sets,
                                    const std::string& name, const std::string& key,
                                    const std::string& kind) const {
    const auto it = sets.find(name);
    if (it == sets.end())
      throw ConfigError(key, "names " + kind + " set '" + name + "', which " + file_ +
                                 " does not have (its " + kind + " sets: " + names_of(sets) + ")" +
                                 side_key_where());
    return it->second;
  }

  int node_of_id(long long id, const std::string& key) const {
    const auto it = node_of_id_.find(id);
    if (it == node_of_id_.end())
      throw ConfigError(key,
                        "node " + std::to_string(id) + " is not in " + file_ + side_key_where());
    return it->second;
  }

  std::string node_name(int node) const { return std::to_string(working_.nodes[node].id); }

  void choose_leaflets();
  void choose_papillary();
  void check_chordae();
  void choose_annulus(LandmarkInputs* inputs) const;
  void landmark_sets(LandmarkInputs* inputs) const;
  void chord_groups(ValveModel* valve);
  void detect_grid(ValveModel* valve) const;

  MeshSource working_;
  const ValveSideFile& side_;
  const std::map<std::string, FebioSpringLaw>& laws_;
  std::string file_;
  Mesh& mesh_;
  std::unordered_map<long long, int> node_of_id_;
  std::vector<int> leaflet_shells_;
  std::set<int> leaflet_nodes_;
  std::vector<int> papillary_;
  std::vector<int> papillary_anterolateral_;
  std::vector<int> papillary_posteromedial_;
  bool papillary_named_ = false;
  std::vector<int> chords_;
};

void ValveImport::choose_leaflets() {
  // Canonical leaflet and segment names first, so the defaults below can see them.
  for (const auto& [leaflet, set] : side_.leaflets)
    mesh_.shell_sets[leaflet] = named_set(mesh_.shell_sets, set, "leaflets." + leaflet, "shell");
  for (const auto& [segment, set] : side_.segments)
    mesh_.shell_sets[segment] =
        named_set(mesh_.shell_sets, set, "leaflets.segments." + segment, "shell");
  if (!side_.leaflet_set.empty()) {
    leaflet_shells_ = named_set(mesh_.shell_sets, side_.leaflet_set, "leaflets.shell_set", "shell");
  } else if (mesh_.shell_sets.count("leaflets")) {
    leaflet_shells_ = mesh_.shell_sets.at("leaflets");
  } else {
    for (const char* leaflet : leaflet_names)
      if (mesh_.shell_sets.count(leaflet))
        for (int e : mesh_.shell_sets.at(leaflet)) leaflet_shells_.push_back(e);
    if (leaflet_shells_.empty())
      for (int e = 0; e < static_cast<int>(mesh_.shells.size()); ++e) leaflet_shells_.push_back(e);
  }
  leaflet_shells_ = sorted_unique(leaflet_shells_);
  if (leaflet_shells_.empty())
    throw InputError(file_, 0, "no leaflet shells: the mesh has no shell elements");
  const std::set<int> leaflets(leaflet_shells_.begin(), leaflet_shells_.end());
  for (const char* leaflet : leaflet_names) {
    const auto it = mesh_.shell_sets.find(leaflet);
    if (it == mesh_.shell_sets.end() || is_subset(it->second, leaflets)) continue;
    throw InputError(file_, 0,
                     std::string("shell set '") + leaflet +
                         "' has shells outside the leaflet shells (shell set '" +
                         (side_.leaflet_set.empty() ? "leaflets" : side_.leaflet_set) + "')");
  }
  mesh_.shell_sets["leaflets"] = leaflet_shells_;
  for (int e : leaflet_shells_)
    for (int a = 0; a < mesh_.shells[e].node_count(); ++a)
      leaflet_nodes_.insert(mesh_.shells[e].nodes[a]);
  check_shell_surface(working_, leaflet_shells_, "leaflet surface");
}

void ValveImport::choose_papillary() {
  auto add = [&](const std::vector<int>& nodes) {
    for (int node : nodes) papillary_.push_back(node);
  };
  if (!side_.papillary_anterolateral.empty()) {
    papillary_anterolateral_ = named_set(mesh_.node_sets, side_.papillary_anterolateral,
                                         "papillary.anterolateral", "node");
    papillary_posteromedial_ = named_set(mesh_.node_sets, side_.papillary_posteromedial,
                                         "papillary.posteromedial", "node");
  } else if (mesh_.node_sets.count("papillary_anterolateral") &&
             mesh_.node_sets.count("papillary_posteromedial")) {
    papillary_anterolateral_ = mesh_.node_sets.at("papillary_anterolateral");
    papillary_posteromedial_ = mesh_.node_sets.at("papillary_posteromedial");
  }
  add(papillary_anterolateral_);
  add(papillary_posteromedial_);
  for (std::size_t k = 0; k < side_.papillary_sets.size(); ++k)
    add(named_set(mesh_.node_sets, side_.papillary_sets[k],
                  "papillary.node_sets[" + std::to_string(k) + "]", "node"));
  if (side_.papillary_sets.empty() && mesh_.node_sets.count("papillary_tips"))
    add(mesh_.node_sets.at("papillary_tips"));
  papillary_ = sorted_unique(papillary_);
  papillary_named_ = !papillary_.empty();
  for (int node : papillary_)
    if (leaflet_nodes_.count(node))
      throw InputError(file_, working_.nodes[node].line,
                       "papillary tip node " + node_name(node) + " is on a leaflet shell");
}

void ValveImport::check_chordae() {
  if (!side_.chordae_sets.empty()) {
    for (std::size_t k = 0; k < side_.chordae_sets.size(); ++k)
      for (int s : named_set(mesh_.spring_sets, side_.chordae_sets[k],
                             "chordae.spring_sets[" + std::to_string(k) + "]", "spring"))
        chords_.push_back(s);
  } else if (mesh_.spring_sets.count("chordae")) {
    chords_ = mesh_.spring_sets.at("chordae");
  } else {
    for (int s = 0; s < static_cast<int>(mesh_.springs.size()); ++s) chords_.push_back(s);
  }
  chords_ = sorted_unique(chords_);
  const std::set<int> papillary(papillary_.begin(), papillary_.end());
  std::vector<int> derived;
  for (int s : chords_) {
    std::array<int, 2>& spring = mesh_.springs[s];
    const SourceEntity& where = working_.springs[s];
    const std::string chord =
        "chord (" + working_.spring_name() + " " + std::to_string(where.id) + ")";
    const bool on_leaflet[2] = {leaflet_nodes_.count(spring[0]) > 0,
                                leaflet_nodes_.count(spring[1]) > 0};
    if (!on_leaflet[0] && !on_leaflet[1])
      throw InputError(file_, where.line,
                       chord + " connects nodes " + node_name(spring[0]) + " and " +
                           node_name(spring[1]) + ", neither of which is on a leaflet shell");
    for (int end = 0; end < 2; ++end) {
      if (on_leaflet[end]) continue;
      if (papillary_named_ && !papillary.count(spring[end]))
        throw InputError(file_, where.line,
                         chord + " is attached to node " + node_name(spring[end]) +
                             ", which is neither on a leaflet shell nor in a papillary node set");
      derived.push_back(spring[end]);
    }
    if (on_leaflet[0] && !on_leaflet[1]) std::swap(spring[0], spring[1]);
  }
  if (!papillary_named_) papillary_ = sorted_unique(derived);
  if (!chords_.empty()) mesh_.spring_sets["chordae"] = chords_;
}

void ValveImport::choose_annulus(LandmarkInputs* inputs) const {
  std::vector<int> members;
  if (!side_.annulus_nodes.empty()) {
    for (std::size_t k = 0; k < side_.annulus_nodes.size(); ++k)
      members.push_back(node_of_id(side_.annulus_nodes[k], "annulus.nodes"));
    inputs->annulus_what = "the annulus nodes of " + side_.where();
  } else if (!side_.annulus_set.empty()) {
    members = named_set(mesh_.node_sets, side_.annulus_set, "annulus.node_set", "node");
    inputs->annulus_what = "annulus node set '" + side_.annulus_set + "'";
  } else if (mesh_.node_sets.count("annulus")) {
    members = mesh_.node_sets.at("annulus");
    inputs->annulus_what = "annulus node set 'annulus'";
  } else {
    throw InputError(file_, 0,
                     "no annulus: the mesh has no node set 'annulus' and no side file names one "
                     "(annulus.node_set or annulus.nodes); its node sets: " +
                         names_of(mesh_.node_sets));
  }
  std::vector<int> unique;
  for (int node : members)
    if (std::find(unique.begin(), unique.end(), node) == unique.end()) unique.push_back(node);
  if (unique.size() < 3)
    throw InputError(file_, 0,
                     inputs->annulus_what + " has " + std::to_string(unique.size()) +
                         " nodes; an annulus loop needs at least 3");
  for (int node : unique)
    if (!leaflet_nodes_.count(node))
      throw InputError(
          file_, working_.nodes[node].line,
          inputs->annulus_what + ": node " + node_name(node) + " is not on a leaflet shell");
  inputs->annulus_members = unique;
  inputs->annulus_order = side_.annulus_order;
  if (side_.annulus_start) {
    const int start = node_of_id(*side_.annulus_start, "annulus.start_node");
    if (std::find(unique.begin(), unique.end(), start) == unique.end())
      throw ConfigError("annulus.start_node", "node " + std::to_string(*side_.annulus_start) +
                                                  " is not an annulus node" + side_key_where());
    inputs->annulus_start = start;
  }
}

void ValveImport::landmark_sets(LandmarkInputs* inputs) const {
  const std::set<int> annulus(inputs->annulus_members.begin(), inputs->annulus_members.end());
  auto pair_set = [&](const std::string& side_name, const char* default_name,
                      const char* key) -> std::optional<std::vector<int>> {
    if (inputs->kind != ValveKind::mitral) return std::nullopt;
    const std::string name = side_name.empty() ? std::string(default_name) : side_name;
    if (side_name.empty() && !mesh_.node_sets.count(default_name)) return std::nullopt;
    const std::vector<int>& listed = named_set(mesh_.node_sets, name, key, "node");
    const std::vector<int> nodes = sorted_unique(listed);
    if (nodes.size() != 2 || !is_subset(nodes, annulus))
      throw InputError(file_, 0,
                       "node set '" + name + "' must hold exactly 2 annulus nodes (it has " +
                           std::to_string(nodes.size()) + " nodes" +
                           (is_subset(nodes, annulus) ? "" : ", not all on the annulus") + ")");
    // Keep the file's order (the generator lists the posteromedial one first).
    return std::vector<int>{listed[0], listed[0] == nodes[0] ? nodes[1] : nodes[0]};
  };
  inputs->commissures = pair_set(side_.commissure_set, "commissures", "landmarks.commissures");
  inputs->trigones = pair_set(side_.trigone_set, "trigones", "landmarks.trigones");
  if (!side_.free_edge_set.empty()) {
    inputs->free_edge =
        named_set(mesh_.node_sets, side_.free_edge_set, "landmarks.free_edge", "node");
    inputs->free_edge_what = "free-edge node set '" + side_.free_edge_set + "'";
  } else if (mesh_.node_sets.count("free_edge")) {
    inputs->free_edge = mesh_.node_sets.at("free_edge");
    inputs->free_edge_what = "free-edge node set 'free_edge'";
  } else {
    std::vector<std::vector<int>> others;
    for (const std::vector<int>& loop : boundary_loops(mesh_, leaflet_shells_)) {
      bool touches = false;
      for (int node : loop) touches = touches || annulus.count(node) > 0;
      if (!touches) others.push_back(loop);
    }
    if (others.size() == 1) {
      inputs->free_edge = others.front();
      inputs->free_edge_what = "the leaflets' free edge";
    }
  }
  if (inputs->free_edge)
    for (int node : *inputs->free_edge)
      if (!leaflet_nodes_.count(node))
        throw InputError(
            file_, working_.nodes[node].line,
            inputs->free_edge_what + ": node " + node_name(node) + " is not on a leaflet shell");
}

void ValveImport::chord_groups(ValveModel* valve) {
  if (chords_.empty()) return;
  const std::set<int> chords(chords_.begin(), chords_.end());
  struct Group {
    std::string name;
    const SideFileChordGroup* entry = nullptr;
  };
  std::vector<Group> groups;
  std::map<int, std::string> owner;  // spring -> group
  auto claim = [&](const std::string& name, const std::vector<int>& springs,
                   const std::string& key) {
    for (int s : springs) {
      const auto [it, fresh] = owner.emplace(s, name);
      if (!fresh)
        throw ConfigError(key, "chord groups '" + it->second + "' and '" + name + "' share " +
                                   working_.spring_name() + " " +
                                   std::to_string(working_.springs[s].id) +
                                   "; the groups must be disjoint" + side_key_where());
    }
  };
  if (!side_.chord_groups.empty()) {
    for (const SideFileChordGroup& entry : side_.chord_groups) {
      const std::vector<int>& springs =
          named_set(mesh_.spring_sets, entry.spring_set, entry.key + ".spring_set", "spring");
      for (int s : springs)
        if (!chords.count(s))
          throw ConfigError(entry.key + ".spring_set",
                            "spring set '" + entry.spring_set + "' holds " +
                                working_.spring_name() + " " +
                                std::to_string(working_.springs[s].id) + ", which is not a chord" +
                                side_key_where());
      claim(entry.spring_set, springs, entry.key + ".spring_set");
      groups.push_back({entry.spring_set, &entry});
    }
  } else {
    std::vector<std::string> candidates;
    for (const auto& [name, springs] : mesh_.spring_sets)
      if (name != "chordae" && !springs.empty() && is_subset(springs, chords))
        candidates.push_back(name);
    bool disjoint = true;
    std::set<int> seen;
    for (const std::string& name : candidates)
      for (int s : mesh_.spring_sets.at(name)) disjoint = disjoint && seen.insert(s).second;
    if (disjoint)
      for (const std::string& name : candidates) {
        claim(name, mesh_.spring_sets.at(name), "chordae.group");
        groups.push_back({name, nullptr});
      }
  }
  std::vector<int> ungrouped;
  for (int s : chords_)
    if (!owner.count(s)) ungrouped.push_back(s);
  if (groups.empty()) {
    groups.push_back({"chordae", nullptr});
  } else if (!ungrouped.empty()) {
    mesh_.spring_sets["chordae_ungrouped"] = ungrouped;
    groups.push_back({"chordae_ungrouped", nullptr});
  }

  // Chords the file gives no law for get DESIGN.md §2's f_s = 60 mN/mm and delta
  // (design_chord_slack), whatever the generator's defaults.
  const MitralValveParameters defaults;
  for (const Group& group : groups) {
    double stiffness = side_.chord_stiffness.value_or(defaults.chord_stiffness);
    double slack = side_.chord_slack.value_or(design_chord_slack);
    const auto law = laws_.find(group.name);
    const bool entry_complete = group.entry && group.entry->stiffness && group.entry->slack;
    if (law != laws_.end() && !entry_complete) {
      if (law->second.representable) {
        stiffness = law->second.stiffness;
        slack = law->second.slack;
      } else if (!side_.chord_stiffness || !side_.chord_slack) {
        throw InputError(file_, law->second.line,
                         "discrete material '" + law->second.material + "' of discrete set '" +
                             group.name +
                             "' cannot be a ValvePlan chord law: " + law->second.reason +
                             "; give its stiffness and slack in the side "
                             "file ([[chordae.group]] spring_set = \"" +
                             group.name + "\")");
      }
    }
    if (group.entry && group.entry->stiffness) stiffness = *group.entry->stiffness;
    if (group.entry && group.entry->slack) slack = *group.entry->slack;
    valve->chord_stiffness[group.name] = stiffness;
    valve->chord_slack[group.name] = slack;
  }
}

void ValveImport::detect_grid(ValveModel* valve) const {
  const std::vector<int>& loop = valve->landmarks.annulus_loop;
  const int n = static_cast<int>(loop.size());
  const int shells = static_cast<int>(leaflet_shells_.size());
  if (n == 0 || shells % n != 0 || leaflet_shells_.back() != shells - 1) return;
  const int m = shells / n;
  if (static_cast<long long>(n) * (m + 1) > mesh_.node_count()) return;
  for (int i = 0; i < n; ++i)
    if (loop[i] != i) return;
  auto node = [&](int i, int j) { return j * n + ((i % n) + n) % n; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const std::array<int, 4> expected{node(i, j), node(i + 1, j), node(i + 1, j + 1),
                                        node(i, j + 1)};
      if (mesh_.shells[j * n + i].nodes != expected) return;
    }
  valve->circumferential_divisions = n;
  valve->radial_divisions = m;
}

ValveModel ValveImport::build() {
  choose_leaflets();
  choose_papillary();
  check_chordae();

  LandmarkInputs inputs;
  inputs.kind = side_.kind.value_or(mesh_.shell_sets.count("septal") ? ValveKind::tricuspid
                                                                     : ValveKind::mitral);
  inputs.leaflet_shells = leaflet_shells_;
  if (mesh_.shell_sets.count("anterior")) inputs.anterior_shells = mesh_.shell_sets.at("anterior");
  inputs.papillary_nodes = papillary_;
  inputs.papillary_anterolateral = papillary_anterolateral_;
  inputs.papillary_posteromedial = papillary_posteromedial_;
  inputs.frame = side_.frame;
  choose_annulus(&inputs);
  landmark_sets(&inputs);

  ValveModel valve;
  valve.kind = inputs.kind;
  valve.name = side_.name.empty() ? file_ : side_.name;
  bool flipped = false;
  valve.landmarks = imported_landmarks(&working_, inputs, &flipped);
  const ValveLandmarks& landmarks = valve.landmarks;

  mesh_.node_sets["annulus"] = landmarks.annulus_loop;
  if (!landmarks.free_edge_loop.empty()) mesh_.node_sets["free_edge"] = landmarks.free_edge_loop;
  if (landmarks.commissure_posteromedial >= 0 && !mesh_.node_sets.count("commissures"))
    mesh_.node_sets["commissures"] = {landmarks.commissure_posteromedial,
                                      landmarks.commissure_anterolateral};
  if (!papillary_.empty() && !mesh_.node_sets.count("papillary_tips")) {
    mesh_.node_sets["papillary_tips"] = papillary_;
    if (valve.kind == ValveKind::mitral && landmarks.papillary_anterolateral >= 0 &&
        !mesh_.node_sets.count("papillary_anterolateral")) {
      std::vector<int>& left = mesh_.node_sets["papillary_anterolateral"];
      std::vector<int>& right = mesh_.node_sets["papillary_posteromedial"];
      for (int node : papillary_)
        (landmarks.frame.to_local(mesh_.nodes[node]).x() < 0.0 ? left : right).push_back(node);
    }
  }
  chord_groups(&valve);
  detect_grid(&valve);
  valve.mesh = std::move(mesh_);
  return valve;
}

}  // namespace

ValveModel valve_from_mesh(const MeshSource& source, const ValveSideFile& side,
                           const std::map<std::string, FebioSpringLaw>& spring_laws) {
  ValveImport import(source, side, spring_laws);
  return import.build();
}

ValveModel read_valve(const std::filesystem::path& mesh,
                      const std::optional<std::filesystem::path>& side_file) {
  std::map<std::string, FebioSpringLaw> laws;
  const MeshSource source = read_mesh_source(mesh, &laws);
  const ValveSideFile side = side_file ? read_valve_side_file(*side_file) : ValveSideFile{};
  return valve_from_mesh(source, side, laws);
}

}  // namespace valveplan::fem
