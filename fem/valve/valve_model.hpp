// A generated mitral valve: the mesh (leaflets, papillary tip nodes, chordae as springs,
// named sets), its landmarks, the chord groups' stiffness, and the structured leaflet grid
// the generator used. What mitral_valve_generator.hpp returns and the repairs/metrics use.
//
// Mesh contents (mitral_valve_generator.hpp builds them):
//  - leaflet nodes on an N x (M + 1) grid: node (i, j) = j N + i, i = 0 .. N - 1 around
//    the annulus (counter-clockwise about the frame's z, i = 0 the posteromedial
//    commissure), j = 0 (annulus) .. M (free edge); then the anterolateral and the
//    posteromedial papillary tip nodes (indices N (M + 1) and N (M + 1) + 1);
//  - quad4 shells (i, j), (i+1, j), (i+1, j+1), (i, j+1): shell index j N + i. Their
//    normals n = (x1 - x0) x (x2 - x0) point to the atrial side of the leaflets (into the
//    funnel and toward +z), so a PressureTerm with positive p (PressureSpec::reverse =
//    false) pushes the leaflets toward the atrium: systolic pressure closes the valve;
//  - springs: the chordae, from a papillary tip (springs[c][0]) to a leaflet node
//    (springs[c][1]);
//  - node sets "annulus", "free_edge" (both in loop order), "commissures", "trigones",
//    "papillary_anterolateral", "papillary_posteromedial", "papillary_tips";
//  - shell sets "A1", "A2", "A3", "P1", "P2", "P3", "commissural_anterolateral",
//    "commissural_posteromedial", "anterior" (A1-A3), "posterior" (P1-P3), "commissural"
//    (both commissural leaflets), "leaflets" (all). The eight segment sets partition
//    "leaflets", and so do "anterior", "posterior" and "commissural";
//  - spring sets: one per chord group, "marginal_<segment>" (segment = A1 ... P3 or
//    "commissural"), "strut", "basal_P1", "basal_P2", "basal_P3" (non-empty groups only;
//    they partition the chordae), and "chordae" (all).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "fem/core/mesh.hpp"
#include "fem/io/scenario.hpp"
#include "fem/valve/mitral_valve_parameters.hpp"
#include "fem/valve/valve_landmarks.hpp"

namespace valveplan::fem {

/// Which atrioventricular valve a model is: two leaflets (anterior, posterior, and the
/// commissural ones) or three (anterior, posterior, septal).
enum class ValveKind { mitral, tricuspid };

/// "mitral" or "tricuspid".
std::string_view valve_kind_name(ValveKind kind);

struct ValveModel {
  std::string name;  ///< "builtin:normal", "builtin:prolapse", "builtin:dilated", or the source
  ValveKind kind = ValveKind::mitral;
  Mesh mesh;
  ValveLandmarks landmarks;
  /// Stiffness f_s of each chord group [N/mm], keyed by the group's spring set name (every
  /// spring set but "chordae"; an imported valve without chord groups has the one group
  /// "chordae", see valve_import.hpp). The groups partition the chordae.
  std::map<std::string, double> chord_stiffness;
  /// Slack delta of each chord group's tension-only law [mm], keyed as chord_stiffness;
  /// the rest length of each chord is its reference length.
  std::map<std::string, double> chord_slack;
  /// N: annulus nodes (and leaflet element columns). 0 for an imported valve whose mesh
  /// is not laid out as the generator's grid (then leaflet_node/leaflet_shell must not be
  /// called).
  int circumferential_divisions = 0;
  int radial_divisions = 0;  ///< M: element rows from the annulus to the free edge
  /// The parameters the valve was generated with (defaults for an imported valve).
  MitralValveParameters parameters;

  /// Index of leaflet grid node (i, j), i taken modulo N, 0 <= j <= M.
  int leaflet_node(int i, int j) const;
  /// Index of the shell in grid column i (modulo N) and row j, 0 <= j < M.
  int leaflet_shell(int i, int j) const;
};

/// One tension-only SpringSpec per chord group (its spring set, f_s from chord_stiffness,
/// slack chord_slack, rest length = reference length), ready for Scenario::springs.
std::vector<SpringSpec> chord_spring_specs(const ValveModel& valve);

}  // namespace valveplan::fem
