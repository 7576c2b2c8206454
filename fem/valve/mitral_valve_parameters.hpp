// Parameters of the parametric mitral valve (DESIGN.md §4): the D-shaped saddle annulus,
// the leaflet height profile (anterior leaflet, P1-P3 scallops, commissural leaflets), the
// open reference shape, the mesh resolution, the papillary tips and the chordae. One plain
// struct; every member gives its unit and default, and validate() rejects out-of-range
// values with a ConfigError naming the key ("generator.<member>").
//
// The defaults describe a normal adult valve: anteroposterior 28 mm, intercommissural
// 34 mm, saddle height 12 % of the intercommissural width, anterior leaflet 21 mm high,
// P2 12.5 mm, P1/P3 11 mm, commissures 9 mm, broad leaflet profiles, ~1 mm elements.
// Chord slack: 0 on this generator's open reference, not DESIGN §2's 5 mm (the paper's
// value for its image-derived valve after its iterative chord tuning). Here the free
// edges travel only ~3 mm away from the tips on closing, so with 5 mm the normal valve
// domes into the atrium and leaks (ROA 1.1 cm^2); the README ("Valve closure") has the
// runs that led to these defaults.
// The frame the dimensions refer to is described in valve_landmarks.hpp.
#pragma once

namespace valveplan::fem {

struct MitralValveParameters {
  // --- Annulus (parametric D-shaped saddle, saddle_annulus.hpp) ---
  /// Anteroposterior diameter: anterior to posterior annulus midpoint, in the annular
  /// plane [mm]. Default 28.
  double anteroposterior_diameter = 28.0;
  /// Intercommissural diameter: commissure to commissure [mm]. Default 34.
  double intercommissural_diameter = 34.0;
  /// Saddle height (highest minus lowest annulus point along z) as a fraction of the
  /// intercommissural diameter [-]. Default 0.12 (4.08 mm for the defaults).
  double saddle_height_ratio = 0.12;
  /// Fraction of the anteroposterior diameter on the anterior side of the commissural
  /// line [-]: the anterior side of the D is the flatter one. Default 0.35.
  double anterior_depth_fraction = 0.35;
  /// Position of each fibrous trigone on the anterior annulus, as a fraction of the
  /// anterior arc length measured from the nearer commissure [-]. Default 0.15.
  double trigone_fraction = 0.15;
  /// Diameter increase of builtin:dilated [%]: the annulus is scaled in the annular plane
  /// about its centroid, leaflet heights kept. Default 20 (the paper's valve: 2.8 %; 20 %
  /// is chosen so the dilated valve leaks; provisional until closure runs calibrate it).
  double dilation_percent = 20.0;

  // --- Leaflets (leaflet_layout.hpp) ---
  /// Anterior leaflet height at its middle (A2), along the leaflet [mm]. Default 21.
  double anterior_height = 21.0;
  /// Posterior leaflet height at the middle scallop P2 [mm]. Default 12.5.
  double posterior_height = 12.5;
  /// Height of the lateral posterior scallops P1 and P3 at their middles [mm]. Default 11.
  double posterior_side_scallop_height = 11.0;
  /// Height of each commissural leaflet at its commissure [mm]. Default 9.
  double commissural_height = 9.0;
  /// Height at the indentations between neighbouring leaflets (each commissural leaflet and
  /// the anterior leaflet, P1 or P3) [mm]: the free edge dips to it. Default 7.
  double indentation_height = 7.0;
  /// Height at the indentations between the posterior scallops (P1/P2, P2/P3) [mm]. Default
  /// 8: each cleft then reaches 36 % of the way down P2 (4.5 of 12.5 mm) and 27 % down P1
  /// or P3. Normal indentations are shallower than half the adjacent scallop (cleft-like
  /// indentations, a finding of myxomatous disease, are defined as reaching at least half
  /// of it: Mantovani et al., Heart Valve Society 2014). At 7 (44 % of P2) the normal
  /// valve's clefts did not quite seal at 100 mmHg: ROA 0.045-0.061 cm^2 over three
  /// solution paths, the check being < 0.05; at 8, 0 on all three (README, "Where it
  /// stands").
  double posterior_indentation_height = 8.0;
  /// Annulus arc length of each commissural leaflet, centred on its commissure [mm].
  /// Default 8.
  double commissural_width = 8.0;
  /// Fraction of the posterior leaflet's annulus arc taken by P2 [-]; P1 and P3 share the
  /// rest equally. Default 0.4.
  double p2_width_fraction = 0.4;
  /// Exponent q of the anterior leaflet's profile h = v + (peak - v) sin(pi u)^q [-].
  /// q = 1 (a sine arch) leaves A1 and A3 low (~12.5 mm for a 19 mm A2) and the valve
  /// gaps between A1/A3 and P1/P3 on closing; q < 1 gives a broader dome but indentations
  /// with vertical tangents, where the free-edge elements get long and skewed (q = 0.5:
  /// edges up to ~4 mm, angles down to ~12 deg at the default mesh). Default 0.5.
  double anterior_profile_exponent = 0.5;
  /// Exponent q of the posterior scallops' and commissural leaflets' profiles [-]
  /// (q < 1 broadens them and sharpens the clefts, as above). Default 0.6.
  double scallop_profile_exponent = 0.6;
  /// Factor on the leaflets' lengths [-]: every height above (the peaks and both
  /// indentations), commissural_width, marginal_chord_spacing (so the chord count stays)
  /// and the default papillary tips' papillary_depth and papillary_posterior_offset; not
  /// the annulus, the mesh size, the chords' stiffness or slack. Default 1: the lengths as
  /// given. 0 = automatic: on a measured annulus its perimeter over that of the parametric
  /// annulus of these diameters (99.9 mm for the defaults; 1.21 for the 120.5 mm CT loop
  /// of shared/data), leaflets in the default valve's proportions (geometric similarity);
  /// on the parametric annulus 1 (builtin:dilated keeps its leaflets).
  double leaflet_scale = 1.0;
  /// Opening angle of the open (mid-diastolic) reference shape: angle between each leaflet
  /// generator line and the valve axis, the leaflets leaning inward [deg]. 0 = a vertical
  /// curtain, larger = a flatter funnel. Default 20.
  double opening_angle_degrees = 20.0;

  // --- Mesh ---
  /// Target element size [mm], used for the divisions left at 0. Default 1.
  double mesh_size = 1.0;
  /// Elements around the annulus N [-]; 0 = round(perimeter / mesh_size). Minimum 24.
  /// Counted at the uniform spacing: the commissural zones (below) add their extra columns.
  int circumferential_divisions = 0;
  /// Circumferential refinement of the commissures [-], in [1, 8]: within
  /// commissural_refinement_zone() of each commissure along the annulus, the columns are
  /// this many times closer than elsewhere (the rows are the leaflets' own: the short
  /// commissural leaflets already have rows 9 / 21 mm apart at the default mesh); 1 = a
  /// uniform grid. Default 3. Each commissural leaflet closes by folding onto itself about
  /// a radial crease. On the dilated valve, where the folds are all the contact there is, the
  /// folds' contact area with uniform columns was 22.5, 29.0 and 33.2 mm² at 1.0, 0.75 and
  /// 0.6 mm (first order in the element size, with a large constant); with columns 3 times
  /// closer, 41.3 mm² at 1.0 mm and 42.0 mm² at 0.75 mm (README, "Mesh refinement"), at
  /// 1.4-2x the closure time. With 3, the CA and S1 p95 of the three built-in valves and the
  /// ROA of the two leaking ones change by less than 7 % from 1.0 to 0.75 mm (medians over
  /// three paths for the dilated valve; the normal valve's ROA is 0 at both); with 1 (and
  /// every indentation at 7 mm) the dilated CA changed by +23-26 %, and the normal and
  /// prolapse CA were 10-12 % under the refined ones.
  double commissural_refinement = 3.0;
  /// How far the refined columns reach past each commissural leaflet into its neighbours
  /// [mm] (the zone is commissural_width / 2 + this from the commissure).
  static constexpr double commissural_refinement_margin = 1.5;
  /// Half-length of each commissure's refined zone along the annulus [mm].
  double commissural_refinement_zone() const {
    return 0.5 * commissural_width + commissural_refinement_margin;
  }
  /// Elements from the annulus to the free edge M [-]; 0 = ceil(tallest leaflet height /
  /// mesh_size). Minimum 2.
  int radial_divisions = 0;

  // --- Papillary tips (used when no measured tips are given) ---
  /// Depth of the papillary tips below the annular plane [mm]. Default 22.
  double papillary_depth = 22.0;
  /// In-plane position of each tip as a fraction of its commissure's distance from the
  /// annulus centroid [-] (under the commissure, slightly inward). Default 0.85.
  double papillary_inset = 0.85;
  /// Shift of both tips toward the posterior side, in the annular plane [mm]. Default 6:
  /// with it, a crude closed state (free edges on a coaptation line a third of the
  /// anteroposterior diameter from the posterior annulus, 4 mm below the annular plane)
  /// lengthens the anterior and posterior marginal chords by similar amounts (~3.4 and
  /// ~3.1 mm on average, mitral_valve_generator_test.cpp); see the generator's header.
  double papillary_posterior_offset = 6.0;

  // --- Chordae (chordae_layout.hpp) ---
  /// Spacing of marginal chord insertions, measured along the annulus above them [mm]
  /// (N = round(perimeter / spacing) chords at equal arc steps). Default 2.5.
  double marginal_chord_spacing = 2.5;
  /// Strut chords per papillary muscle into the anterior leaflet belly [-]. Default 2.
  int strut_chords_per_side = 2;
  /// Height of the strut insertions as a fraction of the leaflet height [-]. Default 0.4.
  double strut_height_fraction = 0.4;
  /// Basal chords per posterior scallop [-]. Default 2.
  int basal_chords_per_scallop = 2;
  /// Height of the basal insertions as a fraction of the leaflet height [-]. Default 0.2.
  double basal_height_fraction = 0.2;
  /// Chord stiffness f_s of every group [N/mm]. Default 0.06 (60 mN/mm, DESIGN.md §2).
  double chord_stiffness = 0.06;
  /// Chord stiffness of the P2 groups in builtin:prolapse [N/mm]. Default 0.03.
  double prolapse_chord_stiffness = 0.03;
  /// Chord slack delta [mm], applied by the tension-only spring law on top of the
  /// reference length. Default 0: the chords are just taut in the open reference. DESIGN
  /// §2's 5 mm belongs to the paper's valve and reference; on this generator's open
  /// reference the free edges travel only ~3 mm away from the tips on closing, so 5 mm lets
  /// them rise to the annular plane and the normal valve leaks (README, "Valve closure").
  /// The chord calibration (DESIGN §7) is the tool to set it per valve.
  double chord_slack = 0.0;
  /// Chord slack of the P2 groups in builtin:prolapse [mm]: elongated P2 chords, with
  /// prolapse_chord_stiffness the weakened ones. Default 10, chosen (like
  /// dilation_percent) so the prolapse valve leaks: weakened to 30 mN/mm alone, or
  /// elongated by 5 mm, P2 billows but the long anterior leaflet still covers it (README).
  double prolapse_chord_slack = 10.0;

  /// Throws ConfigError("generator.<member>", allowed range) for the first bad value.
  void validate() const;
  /// A copy with the lengths leaflet_scale names multiplied by `factor` (> 0) and
  /// leaflet_scale set to 1 (the factor is applied).
  MitralValveParameters with_leaflets_scaled(double factor) const;
};

}  // namespace valveplan::fem
