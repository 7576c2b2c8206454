// The valve loader (DESIGN.md §4 "Import"): a ValveModel from an imported mesh (.vtk,
// .vtp, .feb, .inp: fem/io/mesh_reader.hpp) and an optional side file
// (valve_side_file.hpp) that names the annulus, papillary tips, leaflets and chordae when
// the mesh does not use the generator's names. docs/valve_import.md is the user's guide.
//
// Defaults, when the side file does not say otherwise (the generator's names):
//  - leaflet shells: shell set "leaflets", else the union of the leaflet sets ("anterior",
//    "posterior", "septal", "commissural") present, else every shell;
//  - annulus: node set "annulus"; its loop order as described in imported_landmarks.hpp;
//  - papillary tips: node sets "papillary_anterolateral" + "papillary_posteromedial" and
//    "papillary_tips" when present, else the chord ends that are not on a leaflet;
//  - chordae: spring set "chordae", else every spring; chord groups: the spring sets inside
//    the chordae other than "chordae" when they are disjoint (the generator's groups),
//    else the one group "chordae"; chords in no group form the group "chordae_ungrouped";
//  - chord stiffness and slack per group: [[chordae.group]] of the side file, else the
//    FEBio file's own spring law for that set (febio_reader.hpp), else chordae.stiffness /
//    chordae.slack of the side file, else 60 mN/mm and 5 mm (DESIGN.md §2);
//  - kind: valve.kind, else tricuspid when there is a shell set "septal", else mitral;
//  - landmark sets "commissures", "trigones", "free_edge" when present (else the
//    commissures are detected and the free edge is the leaflets' other boundary loop).
// The ValveModel's mesh keeps every set of the file and gains the generator's names:
// node sets "annulus" (replaced by the ordered loop), "free_edge", "commissures",
// "papillary_tips" (and the two papillary sets for a mitral valve); shell sets "leaflets"
// and the canonical leaflet and segment names the side file maps; spring set "chordae"
// (replaced by the chordae chosen) and "chordae_ungrouped" when needed. Chords run from
// their papillary end (springs[c][0]) to their leaflet end, as the generator's.
// circumferential_divisions/radial_divisions are set only when the mesh is laid out as
// the generator's grid (valve_model.hpp), so a generated valve written and read back is
// the same ValveModel; otherwise they are 0 and `parameters` keeps its defaults.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "fem/io/febio_reader.hpp"
#include "fem/io/mesh_source.hpp"
#include "fem/valve/valve_model.hpp"
#include "fem/valve/valve_side_file.hpp"

namespace valveplan::fem {

/// Slack delta of imported chords the file and side file give no law for [mm]: DESIGN.md
/// §2's 5 mm, the paper's value for its image-derived valves (not the generator's default).
inline constexpr double design_chord_slack = 5.0;

/// Reads the mesh (read_mesh_source: any supported extension, degenerate-element checks)
/// and the side file when given (read_valve_side_file), and builds the valve.
/// Throws InputError naming the mesh file and the element or node (id and line) when the
/// valve is unusable: no annulus, leaflet surface with a non-manifold edge or an inverted
/// element, an annulus that is not a loop along the leaflets' boundary, a chord attached
/// to a node that is neither on a leaflet nor a papillary set (or to no leaflet at all),
/// an unusable FEBio spring law; ConfigError naming the side-file key when a key names a
/// set or node the mesh lacks or values conflict.
ValveModel read_valve(const std::filesystem::path& mesh,
                      const std::optional<std::filesystem::path>& side_file = std::nullopt);

/// The valve of a mesh already read. `side` may be default-constructed (no side file);
/// `spring_laws` are the FEBio file's (empty for the other formats). Same errors.
ValveModel valve_from_mesh(const MeshSource& source, const ValveSideFile& side,
                           const std::map<std::string, FebioSpringLaw>& spring_laws = {});

}  // namespace valveplan::fem
