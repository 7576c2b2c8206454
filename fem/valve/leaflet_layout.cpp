// Leaflet regions and heights along the annulus (see the header).
#include "fem/valve/leaflet_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "fem/core/check.hpp"

namespace valveplan::fem {

const std::vector<LeafletRegion>& all_leaflet_regions() {
  static const std::vector<LeafletRegion> regions{LeafletRegion::A1,
                                                  LeafletRegion::A2,
                                                  LeafletRegion::A3,
                                                  LeafletRegion::P1,
                                                  LeafletRegion::P2,
                                                  LeafletRegion::P3,
                                                  LeafletRegion::commissural_anterolateral,
                                                  LeafletRegion::commissural_posteromedial};
  return regions;
}

std::string_view region_name(LeafletRegion region) {
  switch (region) {
    case LeafletRegion::A1:
      return "A1";
    case LeafletRegion::A2:
      return "A2";
    case LeafletRegion::A3:
      return "A3";
    case LeafletRegion::P1:
      return "P1";
    case LeafletRegion::P2:
      return "P2";
    case LeafletRegion::P3:
      return "P3";
    case LeafletRegion::commissural_anterolateral:
      return "commissural_anterolateral";
    case LeafletRegion::commissural_posteromedial:
      return "commissural_posteromedial";
  }
  return "";
}

bool is_anterior(LeafletRegion region) {
  return region == LeafletRegion::A1 || region == LeafletRegion::A2 || region == LeafletRegion::A3;
}

bool is_posterior(LeafletRegion region) {
  return region == LeafletRegion::P1 || region == LeafletRegion::P2 || region == LeafletRegion::P3;
}

bool is_commissural(LeafletRegion region) { return !is_anterior(region) && !is_posterior(region); }

LeafletLayout::LeafletLayout(double anterior_arc, double posterior_arc,
                             const MitralValveParameters& parameters)
    : anterior_arc_(anterior_arc),
      posterior_arc_(posterior_arc),
      half_commissure_(0.5 * parameters.commissural_width) {
  VP_CHECK(anterior_arc > 0.0 && posterior_arc > 0.0, "positive arc lengths expected");
  const double width = parameters.commissural_width;
  if (width > 0.4 * std::min(anterior_arc, posterior_arc))
    throw ConfigError("generator.commissural_width",
                      "must be <= 40 % of the shorter annulus arc (" +
                          std::to_string(std::min(anterior_arc, posterior_arc)) + " mm), got " +
                          std::to_string(width));
  const double w = half_commissure_;
  const double anterior_leaflet = anterior_arc - width;
  const double posterior_leaflet = posterior_arc - width;
  const double p2 = parameters.p2_width_fraction * posterior_leaflet;
  const double side = 0.5 * (posterior_leaflet - p2);
  const double posterior_start = anterior_arc + w;
  const double q_anterior = parameters.anterior_profile_exponent;
  const double q_scallop = parameters.scallop_profile_exponent;
  const double v = parameters.indentation_height;
  const double cleft = parameters.posterior_indentation_height;
  scallops_ = {
      {-w, w, parameters.commissural_height, q_scallop, v, v},
      {w, anterior_arc - w, parameters.anterior_height, q_anterior, v, v},
      {anterior_arc - w, anterior_arc + w, parameters.commissural_height, q_scallop, v, v},
      {posterior_start, posterior_start + side, parameters.posterior_side_scallop_height, q_scallop,
       v, cleft},
      {posterior_start + side, posterior_start + side + p2, parameters.posterior_height, q_scallop,
       cleft, cleft},
      {posterior_start + side + p2, perimeter() - w, parameters.posterior_side_scallop_height,
       q_scallop, cleft, v},
  };
  const double third = anterior_leaflet / 3.0;
  regions_ = {
      {LeafletRegion::commissural_posteromedial, {-w, w}},
      {LeafletRegion::A3, {w, w + third}},
      {LeafletRegion::A2, {w + third, w + 2.0 * third}},
      {LeafletRegion::A1, {w + 2.0 * third, anterior_arc - w}},
      {LeafletRegion::commissural_anterolateral, {anterior_arc - w, anterior_arc + w}},
      {LeafletRegion::P1, {posterior_start, posterior_start + side}},
      {LeafletRegion::P2, {posterior_start + side, posterior_start + side + p2}},
      {LeafletRegion::P3, {posterior_start + side + p2, perimeter() - w}},
  };
}

double LeafletLayout::normalized(double arc) const {
  const double length = perimeter();
  double s = std::fmod(arc + half_commissure_, length);
  if (s < 0.0) s += length;
  return s - half_commissure_;
}

double LeafletLayout::height(double arc) const {
  const double s = normalized(arc);
  for (const Scallop& scallop : scallops_) {
    if (s >= scallop.end && &scallop != &scallops_.back()) continue;
    const double u = std::clamp((s - scallop.start) / (scallop.end - scallop.start), 0.0, 1.0);
    const double base = (1.0 - u) * scallop.start_indentation + u * scallop.end_indentation;
    return base +
           (scallop.peak - base) * std::pow(std::sin(std::numbers::pi * u), scallop.exponent);
  }
  return scallops_.back().end_indentation;
}

LeafletRegion LeafletLayout::region(double arc) const {
  const double s = normalized(arc);
  for (const auto& [region, range] : regions_)
    if (s < range.second) return region;
  return regions_.back().first;
}

std::pair<double, double> LeafletLayout::interval(LeafletRegion region) const {
  for (const auto& [candidate, range] : regions_)
    if (candidate == region) return range;
  VP_CHECK(false, "unknown region");
  return {0.0, 0.0};
}

bool LeafletLayout::anterolateral_side(double arc) const {
  const double length = perimeter();
  double s = std::fmod(arc, length);
  if (s < 0.0) s += length;
  return s >= 0.5 * anterior_arc_ && s < anterior_arc_ + 0.5 * posterior_arc_;
}

double LeafletLayout::tallest_height() const {
  double tallest = 0.0;
  for (const Scallop& scallop : scallops_)
    tallest = std::max({tallest, scallop.peak, scallop.start_indentation, scallop.end_indentation});
  return tallest;
}

}  // namespace valveplan::fem
