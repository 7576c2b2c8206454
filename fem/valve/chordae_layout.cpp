// Chordae of the parametric valve (see the header).
#include "fem/valve/chordae_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "fem/core/check.hpp"

namespace valveplan::fem {

int LeafletGrid::nearest_column(double arc_position, double perimeter) const {
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < circumferential; ++i) {
    double distance = std::fmod(std::abs(arc[i] - arc_position), perimeter);
    distance = std::min(distance, perimeter - distance);
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

namespace {

// Collects chords per group, skipping repeated (tip, node) pairs.
class ChordCollector {
 public:
  ChordCollector(int tip_anterolateral, int tip_posteromedial)
      : tip_anterolateral_(tip_anterolateral), tip_posteromedial_(tip_posteromedial) {}

  void add(const std::string& group, bool anterolateral, int leaflet_node) {
    const int tip = anterolateral ? tip_anterolateral_ : tip_posteromedial_;
    if (!used_.insert({tip, leaflet_node}).second) return;
    auto found = std::find_if(groups_.begin(), groups_.end(),
                              [&](const auto& entry) { return entry.first == group; });
    if (found == groups_.end()) {
      groups_.push_back({group, {}});
      found = groups_.end() - 1;
    }
    found->second.push_back({tip, leaflet_node});
  }

  std::vector<std::string> write(Mesh* mesh) const {
    std::vector<std::string> names;
    for (const auto& [group, chords] : groups_) {
      for (const auto& chord : chords) {
        mesh->spring_sets[group].push_back(static_cast<int>(mesh->springs.size()));
        mesh->spring_sets["chordae"].push_back(static_cast<int>(mesh->springs.size()));
        mesh->springs.push_back(chord);
      }
      names.push_back(group);
    }
    return names;
  }

 private:
  int tip_anterolateral_;
  int tip_posteromedial_;
  std::set<std::pair<int, int>> used_;
  std::vector<std::pair<std::string, std::vector<std::array<int, 2>>>> groups_;
};

std::string segment_suffix(LeafletRegion region) {
  return is_commissural(region) ? std::string("commissural") : std::string(region_name(region));
}

// Grid row nearest to `fraction` of the height, kept off the annulus and the free edge.
int interior_row(double fraction, int radial) {
  return std::clamp(static_cast<int>(std::lround(fraction * radial)), 1, std::max(1, radial - 1));
}

}  // namespace

std::vector<std::string> add_chordae(const LeafletGrid& grid, const LeafletLayout& layout,
                                     int tip_anterolateral, int tip_posteromedial,
                                     const MitralValveParameters& parameters, Mesh* mesh) {
  const int n = grid.circumferential;
  const int m = grid.radial;
  VP_CHECK(n > 0 && m > 0 && static_cast<int>(grid.arc.size()) == n, "bad leaflet grid");
  const double perimeter = layout.perimeter();
  ChordCollector chords(tip_anterolateral, tip_posteromedial);

  // Marginal chords at equal arc steps along the free edge, each to the nearest free-edge
  // node: the count depends on the spacing and the perimeter only, not on the mesh.
  const int marginal = std::max(
      1, static_cast<int>(std::lround(perimeter / parameters.marginal_chord_spacing)));
  for (int k = 0; k < marginal; ++k) {
    const double arc = grid.arc[0] + k * perimeter / marginal;
    const int column = grid.nearest_column(arc, perimeter);
    chords.add("marginal_" + segment_suffix(layout.region(grid.arc[column])),
               layout.anterolateral_side(grid.arc[column]), grid.node(column, m));
  }

  // Strut chords into the anterior leaflet belly, mirrored about the middle of A2.
  const auto anterior_start = layout.interval(LeafletRegion::A3).first;
  const auto anterior_end = layout.interval(LeafletRegion::A1).second;
  const int struts = parameters.strut_chords_per_side;
  const int strut_row = interior_row(parameters.strut_height_fraction, m);
  for (int k = 0; k < struts; ++k) {
    const double u = 0.25 + 0.2 * (k + 0.5) / struts;
    for (const double fraction : {u, 1.0 - u}) {
      const double arc = anterior_start + fraction * (anterior_end - anterior_start);
      chords.add("strut", layout.anterolateral_side(arc),
                 grid.node(grid.nearest_column(arc, perimeter), strut_row));
    }
  }

  // Basal chords near the annulus of each posterior scallop.
  const int basal = parameters.basal_chords_per_scallop;
  const int basal_row = interior_row(parameters.basal_height_fraction, m);
  for (const LeafletRegion scallop : {LeafletRegion::P1, LeafletRegion::P2, LeafletRegion::P3}) {
    const auto [start, end] = layout.interval(scallop);
    for (int k = 0; k < basal; ++k) {
      const double arc = start + (k + 0.5) / basal * (end - start);
      chords.add("basal_" + std::string(region_name(scallop)), layout.anterolateral_side(arc),
                 grid.node(grid.nearest_column(arc, perimeter), basal_row));
    }
  }
  return chords.write(mesh);
}

}  // namespace valveplan::fem
