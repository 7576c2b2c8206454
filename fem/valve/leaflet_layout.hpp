// The layout of the mitral leaflets along the annulus: which leaflet or segment (A1-A3,
// P1-P3, the two commissural leaflets) each annulus position belongs to, the leaflet
// height there, and which papillary muscle serves it.
//
// Positions are arc lengths s along the annulus [mm], counter-clockwise about +z from the
// posteromedial commissure (s = 0); the anterolateral commissure is at s = L_a (the
// anterior arc length), and s is periodic with the perimeter L = L_a + L_p. With w the
// commissural width, the leaflets follow one another as
//     [-w/2, w/2)           posteromedial commissural leaflet
//     [w/2, L_a - w/2)      anterior leaflet: A3, A2, A1 in equal thirds
//     [L_a - w/2, L_a + w/2) anterolateral commissural leaflet
//     [L_a + w/2, L - w/2)  posterior leaflet: P1, P2, P3 (P2 a fraction f of it,
//                           P1 and P3 (1 - f)/2 each)
//
// Heights. Each leaflet or scallop (the anterior leaflet is one scallop; P1, P2, P3 and
// each commissural leaflet are one each) rises from the indentation heights v0 and v1 at
// its ends to its peak height at its middle:
//     h(u) = v(u) + (peak - v(u)) sin(pi u)^q,   v(u) = (1 - u) v0 + u v1,   u in [0, 1],
// with q the anterior or scallop profile exponent (q = 1: sine arches meeting in V-shaped
// indentations; q < 1: sharper, cleft-like ones). The indentations between the posterior
// scallops (P1/P2, P2/P3) are at posterior_indentation_height, the others (between
// leaflets) at indentation_height. h is continuous and >= min(v) > 0, so the leaflet skirt
// is one continuous surface.
//
// Papillary sides. The anterolateral papillary muscle serves [L_a/2, L_a + L_p/2) (from
// the middle of A2 over the anterolateral commissure to the middle of P2), the
// posteromedial one the rest.
#pragma once

#include <string_view>
#include <utility>
#include <vector>

#include "fem/valve/mitral_valve_parameters.hpp"

namespace valveplan::fem {

enum class LeafletRegion {
  A1,
  A2,
  A3,
  P1,
  P2,
  P3,
  commissural_anterolateral,
  commissural_posteromedial,
};

/// All regions, in the order A1, A2, A3, P1, P2, P3, commissural_anterolateral,
/// commissural_posteromedial.
const std::vector<LeafletRegion>& all_leaflet_regions();
/// The shell set name of a region: "A1" ... "P3", "commissural_anterolateral",
/// "commissural_posteromedial".
std::string_view region_name(LeafletRegion region);
bool is_anterior(LeafletRegion region);
bool is_posterior(LeafletRegion region);
bool is_commissural(LeafletRegion region);

class LeafletLayout {
 public:
  /// Arc lengths of the anterior and posterior annulus arcs [mm]. Throws
  /// ConfigError("generator.commissural_width") when a commissural leaflet would take more
  /// than 40 % of either arc.
  LeafletLayout(double anterior_arc, double posterior_arc, const MitralValveParameters& parameters);

  /// Leaflet height h(s) [mm] at annulus arc position s [mm] (any real s, periodic).
  double height(double arc) const;
  /// The region at s (half-open intervals as in the file comment).
  LeafletRegion region(double arc) const;
  /// [start, end) of a region in arc length [mm]; start < 0 for the posteromedial
  /// commissural leaflet, which straddles s = 0.
  std::pair<double, double> interval(LeafletRegion region) const;
  /// True when the anterolateral papillary muscle serves position s.
  bool anterolateral_side(double arc) const;
  /// The largest peak height [mm].
  double tallest_height() const;

  double anterior_arc() const { return anterior_arc_; }
  double posterior_arc() const { return posterior_arc_; }
  double perimeter() const { return anterior_arc_ + posterior_arc_; }

 private:
  struct Scallop {
    double start = 0.0;  ///< [mm]
    double end = 0.0;    ///< [mm]
    double peak = 0.0;   ///< height at the middle [mm]
    double exponent = 1.0;
    double start_indentation = 0.0;  ///< height at start [mm]
    double end_indentation = 0.0;    ///< height at end [mm]
  };
  // s mapped into [-w/2, L - w/2).
  double normalized(double arc) const;

  double anterior_arc_;
  double posterior_arc_;
  double half_commissure_;
  std::vector<Scallop> scallops_;  ///< in arc order, covering [-w/2, L - w/2)
  std::vector<std::pair<LeafletRegion, std::pair<double, double>>> regions_;  ///< in arc order
};

}  // namespace valveplan::fem
