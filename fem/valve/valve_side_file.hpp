// The side file of an imported valve mesh (TOML or JSON, by extension): which node set is
// the annulus and how it is ordered, the papillary tips, the leaflet shell sets, the chordae
// spring sets with their stiffness and slack, and the landmark sets. Every key is optional;
// what a missing key means is stated in docs/valve_import.md and valve_import.hpp.
//
// TOML layout (JSON: the same nesting as objects, [[chordae.group]] as an array of objects):
//   [valve]     name = "...", kind = "mitral" | "tricuspid"
//   [annulus]   node_set = "annulus", nodes = [ids...], order = "auto"|"listed"|"boundary",
//               start_node = id
//   [papillary] node_sets = [...], anterolateral = "set", posteromedial = "set"
//   [leaflets]  shell_set = "leaflets", anterior = "set", posterior = "set", septal = "set",
//               commissural = "set"; [leaflets.segments] A1 = "set", ... (any names)
//   [chordae]   spring_sets = [...], stiffness = f_s [N/mm], slack = delta [mm];
//               [[chordae.group]] spring_set = "set", stiffness = ..., slack = ...
//   [landmarks] commissures = "set", trigones = "set", free_edge = "set";
//               [landmarks.frame] origin = [x, y, z], x_axis = [...], z_axis = [...]
// Node ids are those of the mesh file (Abaqus/FEBio labels; VTK: 1-based point numbers).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fem/valve/valve_model.hpp"

namespace valveplan::fem {

/// One chord group of the side file ([[chordae.group]]).
struct SideFileChordGroup {
  std::string spring_set;
  std::optional<double> stiffness;  ///< f_s [N/mm] (>= 0)
  std::optional<double> slack;      ///< delta [mm] (>= 0)
  std::string key;                  ///< "chordae.group[k]" for messages
};

/// What a side file says. Empty strings / vectors and nullopt mean "not given".
struct ValveSideFile {
  std::filesystem::path source;   ///< the side file; empty when there is none
  std::string name;               ///< valve.name
  std::optional<ValveKind> kind;  ///< valve.kind

  std::string annulus_set;                 ///< annulus.node_set
  std::vector<long long> annulus_nodes;    ///< annulus.nodes: node ids, in loop order
  std::string annulus_order = "auto";      ///< annulus.order: "auto" | "listed" | "boundary"
  std::optional<long long> annulus_start;  ///< annulus.start_node: node id

  std::vector<std::string> papillary_sets;  ///< papillary.node_sets
  std::string papillary_anterolateral;      ///< papillary.anterolateral (node set)
  std::string papillary_posteromedial;      ///< papillary.posteromedial (node set)

  std::string leaflet_set;                      ///< leaflets.shell_set
  std::map<std::string, std::string> leaflets;  ///< anterior/posterior/septal/commissural -> set
  std::map<std::string, std::string> segments;  ///< leaflets.segments: region name -> set

  std::vector<std::string> chordae_sets;         ///< chordae.spring_sets
  std::optional<double> chord_stiffness;         ///< chordae.stiffness [N/mm]
  std::optional<double> chord_slack;             ///< chordae.slack [mm]
  std::vector<SideFileChordGroup> chord_groups;  ///< [[chordae.group]]

  std::string commissure_set;  ///< landmarks.commissures
  std::string trigone_set;     ///< landmarks.trigones
  std::string free_edge_set;   ///< landmarks.free_edge
  /// landmarks.frame = {origin = [x, y, z], x_axis = [...], z_axis = [...]} [mm, world]:
  /// the valve frame to use instead of the one computed from the mesh (z toward the
  /// atrium; x is made orthogonal to z).
  std::optional<ValveFrame> frame;

  /// "FILE" for messages about keys of this side file ("" when there is none).
  std::string where() const { return source.string(); }
};

/// Reads a side file: ".toml" or ".json" (case-insensitive). Throws InputError(file, line)
/// when the file cannot be read or parsed, ConfigError("<key>", ... "(FILE:LINE)") for an
/// unknown key, a value of the wrong type or out of range.
ValveSideFile read_valve_side_file(const std::filesystem::path& file);

/// Same on text; `json` selects the syntax, `file` names the source in messages.
ValveSideFile parse_valve_side_file(std::string_view text, bool json,
                                    const std::filesystem::path& file);

/// The side file that describes `valve` for a mesh written by write_valve_inp/vtk/feb
/// (valve_export.hpp), whose node ids are index + 1: kind, name, annulus (node set
/// "annulus", order "auto", start_node = the id of the loop's first node), papillary sets,
/// leaflet sets, chord groups with their stiffness and slack, landmark sets and the valve
/// frame. TOML text.
std::string valve_side_file_text(const ValveModel& valve);

}  // namespace valveplan::fem
