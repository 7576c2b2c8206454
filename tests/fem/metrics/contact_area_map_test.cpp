// Contact area (fem/metrics/contact_area_map.hpp) of two flat sheets overlapping on a known
// 2 x 3 mm rectangle at a separation where the contact potential acts, d = 0.25 mm.
// Lower sheet [0, 4] x [0, 3] at z = 0, upper sheet [2, 6] x [0, 3] at z = d, 0.1 mm quads.
// Both sheets end at y = 0 and y = 3, so the only open edges of the overlap are the lower
// sheet's edge at x = 4 (seen by the upper sheet) and the upper sheet's edge at x = 2 (seen
// by the lower one). How the test accounts for the range of the potential (R_out = 0.5 mm):
//  - with a pressure threshold of half the parallel-sheet pressure T(d), a point above a
//    partner's straight edge sees half a plane, so the zone ends on the edge: each sheet's
//    contact area is the 6 mm^2 overlap (corners rounded within R_out: the test allows 3 %);
//  - with threshold 0 (DESIGN's rule), every point with a partner within R_out and inside
//    the w_tol cone counts: the zone reaches l = min(sqrt(R_out^2 - d^2),
//    d sqrt(1 - w_tol^2) / w_tol) = 1/3 mm past the open edge, so each sheet has
//    (2 + l) x 3 = 7 mm^2 (discretely a little less, 6.9: the reach counts from the
//    partner's outermost Gauss point, 0.21 of a cell inside its edge, in steps of the
//    Gauss-point spacing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "fem/metrics/contact_area_map.hpp"
#include "tests/support/shell_patch_meshes.hpp"

namespace valveplan::fem {
namespace {

constexpr double kCell = 0.1;  // element size [mm]

struct OverlappingSheets {
  Mesh mesh;
  std::vector<int> lower, upper;
  int upper_first_node = 0;
  OverlappingSheets() {
    // [0, 4] x [0, 3] mm at z = 0 and [2, 6] x [0, 3] built apart at z = 5 (every pair
    // admissible), cells of kCell.
    const Vec3 u(kCell, 0.0, 0.0), v(0.0, kCell, 0.0);
    lower = test::append_sheet(&mesh, Vec3(0.0, 0.0, 0.0), u, v, 40, 30);
    upper_first_node = mesh.node_count();
    upper = test::append_sheet(&mesh, Vec3(2.0, 0.0, 5.0), u, v, 40, 30);
  }
  VectorXd state(double gap) const {
    VectorXd x = mesh.reference_positions();
    for (int node = upper_first_node; node < mesh.node_count(); ++node) x[3 * node + 2] = gap;
    return x;
  }
};

/// Normal traction between parallel infinite sheets at separation d with the w_tol cut:
/// T = 2 pi d (Phi(d) - Phi(d / w_tol)).
double cut_parallel_pressure(const ContactPotential& potential, double d) {
  const double w = potential.parameters().w_tol;
  return 2.0 * std::numbers::pi * d * (potential.radial(d).value - potential.radial(d / w).value);
}

TEST(ContactAreaMap, HalfPressureThresholdGivesTheOverlap) {
  const OverlappingSheets sheets;
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const double d = 0.25;
  const VectorXd x = sheets.state(d);
  term.update_state(x);
  ContactAreaOptions options;
  options.pressure_threshold = 0.5 * cut_parallel_pressure(term.potential(), d);
  const ContactAreaResult r = contact_area_map(sheets.mesh, term, x, options);
  std::printf("threshold %.3f kPa: lower %.4f, upper %.4f mm^2 (overlap 6), total %.4f cm^2\n",
              1e3 * options.pressure_threshold, r.surface_area_mm2[0], r.surface_area_mm2[1],
              r.area_cm2);
  ASSERT_EQ(r.surface_area_mm2.size(), 2u);
  EXPECT_NEAR(r.surface_area_mm2[0] / 6.0, 1.0, 0.03);
  EXPECT_NEAR(r.surface_area_mm2[1] / 6.0, 1.0, 0.03);
  EXPECT_NEAR(r.one_sided_area_cm2 / 0.06, 1.0, 0.03);
  EXPECT_NEAR(r.area_cm2, r.area_mm2 / 100.0, 1e-15);
  EXPECT_NEAR(r.area_mm2, r.surface_area_mm2[0] + r.surface_area_mm2[1], 1e-12);
  // Contact map: an upper element in the middle of the overlap is fully in contact, with
  // about the parallel-sheet pressure; one 1 mm past the lower sheet's edge is not.
  auto upper_element_at = [&](double px, double py) {
    const int i = static_cast<int>((px - 2.0) / kCell), j = static_cast<int>(py / kCell);
    return sheets.upper[j * 40 + i];
  };
  const int inside = upper_element_at(3.05, 1.55), outside = upper_element_at(5.05, 1.55);
  EXPECT_EQ(r.element_contact_fraction[inside], 1.0);
  EXPECT_NEAR(r.element_pressure_kpa[inside] / (2e3 * options.pressure_threshold), 1.0, 0.02);
  EXPECT_EQ(r.element_contact_fraction[outside], 0.0);
  EXPECT_EQ(r.element_pressure_kpa[outside], 0.0);
}

TEST(ContactAreaMap, ElementPairsPressBetweenTheCutAndTheUncutSheets) {
  // Selected by element pairs, pairs of points just past the w_tol cone count when another
  // pair of their elements faces (ContactTerm rule 4): the pressure in the overlap lies
  // between that of the cut and that of every pair within R_out.
  const OverlappingSheets sheets;
  ContactParameters parameters;
  parameters.selection = ContactPairSelection::elements;
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, parameters);
  const double d = 0.25;
  const VectorXd x = sheets.state(d);
  term.update_state(x);
  const double cut = cut_parallel_pressure(term.potential(), d);
  const double uncut = 2.0 * std::numbers::pi * d * term.potential().radial(d).value;
  ASSERT_GT(uncut, 1.03 * cut);
  ContactAreaOptions options;
  options.pressure_threshold = 0.5 * cut;
  const ContactAreaResult r = contact_area_map(sheets.mesh, term, x, options);
  const auto upper_element_at = [&](double px, double py) {
    const int i = static_cast<int>((px - 2.0) / kCell), j = static_cast<int>(py / kCell);
    return sheets.upper[j * 40 + i];
  };
  const double pressure = 1e-3 * r.element_pressure_kpa[upper_element_at(3.05, 1.55)];
  std::printf("element pairs: pressure %.3f kPa (cut %.3f, uncut %.3f)\n", 1e3 * pressure,
              1e3 * cut, 1e3 * uncut);
  EXPECT_GT(pressure, 1.01 * cut);
  EXPECT_LT(pressure, 1.02 * uncut);
  EXPECT_NEAR(r.surface_area_mm2[1] / 6.0, 1.0, 0.03);
}

TEST(ContactAreaMap, ZeroThresholdAddsTheRangeOfThePotential) {
  const OverlappingSheets sheets;
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const double d = 0.25;
  const VectorXd x = sheets.state(d);
  term.update_state(x);
  const ContactParameters& p = term.potential().parameters();
  const double reach = std::min(std::sqrt(p.r_out * p.r_out - d * d),
                                d * std::sqrt(1.0 - p.w_tol * p.w_tol) / p.w_tol);
  const double expected = (2.0 + reach) * 3.0;
  const ContactAreaResult r = contact_area_map(sheets.mesh, term, x);
  std::printf("threshold 0: lower %.4f, upper %.4f mm^2 (expected %.4f, reach %.3f mm)\n",
              r.surface_area_mm2[0], r.surface_area_mm2[1], expected, reach);
  EXPECT_NEAR(r.surface_area_mm2[0] / expected, 1.0, 0.03);
  EXPECT_NEAR(r.surface_area_mm2[1] / expected, 1.0, 0.03);
  // Same as the contact term's own helper (both faces, any non-zero traction).
  EXPECT_NEAR(r.area_mm2, contact_area(term.contact_tractions(x)), 1e-9);
  // Per element and per region: the in-contact areas add up to each sheet's and to CA.
  double total = 0.0;
  for (double a : r.element_contact_area_mm2) total += a;
  EXPECT_NEAR(total, r.area_mm2, 1e-12);
  std::vector<int> upper_left, upper_right;  // the upper sheet split at x = 4
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i)
      (i < 20 ? upper_left : upper_right).push_back(sheets.upper[j * 40 + i]);
  const std::map<std::string, double> regions =
      contact_area_by_region_cm2(r, {{"lower", sheets.lower},
                                     {"upper", sheets.upper},
                                     {"upper_left", upper_left},
                                     {"upper_right", upper_right},
                                     {"out_of_range", {-1, 1 << 30}}});
  EXPECT_NEAR(regions.at("lower"), r.surface_area_mm2[0] / 100.0, 1e-14);
  EXPECT_NEAR(regions.at("upper"), r.surface_area_mm2[1] / 100.0, 1e-14);
  // The upper sheet's left half ([2, 4]) lies over the lower sheet; its right half sees
  // the lower sheet's edge within the reach only.
  EXPECT_NEAR(regions.at("upper_left"), 0.06, 0.03 * 0.06);
  EXPECT_NEAR(regions.at("upper_right") * 100.0, expected - 6.0, 0.1 * (expected - 6.0));
  EXPECT_NEAR(regions.at("upper_left") + regions.at("upper_right"), regions.at("upper"), 1e-14);
  EXPECT_EQ(regions.at("out_of_range"), 0.0);
  // Only the upper surface counted.
  ContactAreaOptions upper_only;
  upper_only.surfaces = {1};
  EXPECT_NEAR(contact_area_map(sheets.mesh, term, x, upper_only).area_mm2, r.surface_area_mm2[1],
              1e-12);
}

TEST(ContactAreaMap, SheetsOutOfRangeHaveNoContactAndBadOptionsThrow) {
  const OverlappingSheets sheets;
  ContactTerm term(sheets.mesh, {sheets.lower, sheets.upper}, false, ContactParameters{});
  const VectorXd x = sheets.state(0.6);  // beyond R_out
  term.update_state(x);
  const ContactAreaResult r = contact_area_map(sheets.mesh, term, x);
  EXPECT_EQ(r.area_mm2, 0.0);
  EXPECT_EQ(r.contact_points, 0);
  for (double f : r.element_contact_fraction) EXPECT_EQ(f, 0.0);
  ContactAreaOptions bad;
  bad.pressure_threshold = -1.0;
  EXPECT_THROW(contact_area_map(sheets.mesh, term, x, bad), ConfigError);
  bad.pressure_threshold = 0.0;
  bad.surfaces = {2};
  EXPECT_THROW(contact_area_map(sheets.mesh, term, x, bad), ConfigError);
}

}  // namespace
}  // namespace valveplan::fem
