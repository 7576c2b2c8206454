// Self contact of one folded sheet (fem/terms/contact_term.hpp): pairs across the fold are
// found, neighbours on the sheet are skipped, the energy is the sum over the listed pairs,
// the normal test uses the accepted state and pairs admitted at iterates of the increment,
// the step limit watches facing pairs, and self contact can be switched off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/core/check.hpp"
#include "fem/terms/contact_term.hpp"

namespace valveplan::fem {
namespace {

/// A strip flat in the reference (x along its length, y across), and its state folded into
/// a hairpin in the x-z plane: lower arm z = -radius, a half circle, upper arm z = +radius.
struct FoldedStrip {
  static constexpr double arm = 2.0, radius = 0.15, width = 1.0, h = 0.25;
  Mesh mesh;
  std::vector<int> shells;
  VectorXd folded;

  FoldedStrip() {
    const int arm_cells = 8, bend_cells = 3, width_cells = 4;
    const double bend = std::numbers::pi * radius;
    std::vector<double> arc;
    for (int k = 0; k <= arm_cells; ++k) arc.push_back(arm * k / arm_cells);
    for (int k = 1; k <= bend_cells; ++k) arc.push_back(arm + bend * k / bend_cells);
    for (int k = 1; k <= arm_cells; ++k) arc.push_back(arm + bend + arm * k / arm_cells);
    const int columns = width_cells + 1;
    folded.resize(3 * columns * static_cast<int>(arc.size()));
    for (std::size_t k = 0; k < arc.size(); ++k)
      for (int c = 0; c < columns; ++c) {
        const int node = mesh.node_count();
        const double y = width * c / width_cells;
        mesh.nodes.emplace_back(arc[k], y, 0.0);
        folded.segment<3>(3 * node) = fold(arc[k], y);
      }
    for (int k = 0; k + 1 < static_cast<int>(arc.size()); ++k)
      for (int c = 0; c < width_cells; ++c) {
        const int a = k * columns + c;
        shells.push_back(static_cast<int>(mesh.shells.size()));
        mesh.shells.push_back({{a, a + columns, a + columns + 1, a + 1}});
      }
  }
  static Vec3 fold(double s, double y) {
    const double bend = std::numbers::pi * radius;
    if (s <= arm) return {s, y, -radius};
    if (s <= arm + bend) {
      const double angle = (s - arm) / radius;
      return {arm + radius * std::sin(angle), y, -radius * std::cos(angle)};
    }
    return {arm - (s - arm - bend), y, radius};
  }
};

double reference_distance(const ContactGaussPoint& p, const ContactGaussPoint& q) {
  return (p.reference_position - q.reference_position).norm();
}

bool share_node(const ShellElement& a, const ShellElement& b) {
  for (int k = 0; k < a.node_count(); ++k)
    for (int l = 0; l < b.node_count(); ++l)
      if (a.nodes[k] == b.nodes[l]) return true;
  return false;
}

TEST(ContactSelf, FoldedSheetFindsPairsAcrossTheFoldAndSkipsNeighbours) {
  const FoldedStrip strip;
  ContactTerm term(strip.mesh, {strip.shells}, true, ContactParameters{});
  term.update_state(strip.folded);
  const std::vector<ContactPair> pairs = term.active_pairs(strip.folded);
  const std::vector<Vec3> y = term.gauss_point_positions(strip.folded);
  const auto& points = term.gauss_points();
  ASSERT_FALSE(pairs.empty());

  int across_arms = 0;
  double energy = 0.0;
  for (const ContactPair& pair : pairs) {
    const ContactGaussPoint& p = points[pair.first];
    const ContactGaussPoint& q = points[pair.second];
    EXPECT_NE(p.element, q.element);
    EXPECT_FALSE(share_node(strip.mesh.shells[p.element], strip.mesh.shells[q.element]));
    EXPECT_GE(reference_distance(p, q), FoldedStrip::h - 1e-12);
    EXPECT_LT(pair.distance, 0.5);
    // Points on one flat arm never pair: in-plane directions fail |d^ . n| >= 0.6.
    const bool p_lower = y[pair.first].z() < -0.149, q_lower = y[pair.second].z() < -0.149;
    const bool p_upper = y[pair.first].z() > 0.149, q_upper = y[pair.second].z() > 0.149;
    EXPECT_FALSE((p_lower && q_lower) || (p_upper && q_upper))
        << "same-arm pair " << pair.first << ", " << pair.second;
    if ((p_lower && q_upper) || (p_upper && q_lower)) ++across_arms;
    energy += p.weight * q.weight * term.potential().radial(pair.distance).value;
  }
  // Every arm point (8 x 4 elements x 4 points per arm, 128) has its mirror 0.3 mm away.
  int mirrored = 0;
  for (const ContactPair& pair : pairs) {
    const Vec3 d = y[pair.first] - y[pair.second];
    if (std::abs(std::abs(d.z()) - 0.3) < 1e-12 && d.head<2>().norm() < 1e-12) ++mirrored;
  }
  EXPECT_EQ(mirrored, 128);
  EXPECT_GT(across_arms, 128);
  // Neighbours along the strip (4 elements per row, 4 Gauss points per element): the next
  // element shares nodes; the one after shares none, lies 0.355 mm away in the reference
  // (above the 0.25 mm mesh size) and is skipped by the normal test. Element 0 and its
  // mirror on the upper arm (row 18) do interact.
  EXPECT_FALSE(term.admissible_pair(0, 4 * 4 + 3));
  EXPECT_FALSE(term.admissible_pair(1, 4 * 8 + 0));
  EXPECT_FALSE(term.admissible_pair(0, 4 * 1 + 1));  // next element across the width
  EXPECT_TRUE(term.admissible_pair(0, 4 * (18 * 4) + 3));
  // The energy is the sum over exactly these pairs (each counted once).
  EXPECT_NEAR(term.evaluate(strip.folded, nullptr, nullptr), energy, 1e-12 * energy);

  // Lower-arm points are pushed down (away from the upper arm), upper-arm points up.
  const std::vector<ContactPointTraction> tractions = term.contact_tractions(strip.folded);
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i].x() > 1.8 || y[i].y() < 0.2 || y[i].y() > 0.8) continue;  // arm interior
    if (y[i].z() < -0.149) {
      EXPECT_LT(tractions[i].traction.z(), 0.0);
    } else if (y[i].z() > 0.149) {
      EXPECT_GT(tractions[i].traction.z(), 0.0);
    }
  }
}

TEST(ContactSelf, NormalTestUsesTheAcceptedState) {
  const FoldedStrip strip;
  ContactTerm term(strip.mesh, {strip.shells}, true, ContactParameters{});
  // Accepted state = flat reference: directions across the (future) fold were in-plane
  // there, so the fold is not seen until update_state is called at a folded state.
  EXPECT_TRUE(term.active_pairs(strip.folded).empty());
  EXPECT_EQ(term.evaluate(strip.folded, nullptr, nullptr), 0.0);
  term.update_state(strip.folded);
  EXPECT_GT(term.evaluate(strip.folded, nullptr, nullptr), 0.0);
}

TEST(ContactSelf, IteratesAdmitPairsForTheRestOfTheIncrement) {
  const FoldedStrip strip;
  ContactTerm term(strip.mesh, {strip.shells}, true, ContactParameters{});
  ContactTerm accepted(strip.mesh, {strip.shells}, true, ContactParameters{});
  accepted.update_state(strip.folded);
  const double folded_energy = accepted.evaluate(strip.folded, nullptr, nullptr);
  ASSERT_GT(folded_energy, 0.0);
  // Accepted state flat: an iterate at the folded state admits the pairs facing there, the
  // same set as an accepted folded state (all of them fail the test on the flat strip).
  EXPECT_TRUE(term.update_iterate(strip.folded));
  EXPECT_NEAR(term.evaluate(strip.folded, nullptr, nullptr), folded_energy, 1e-12 * folded_energy);
  EXPECT_EQ(term.active_pairs(strip.folded).size(), accepted.active_pairs(strip.folded).size());
  // A later iterate at the flat reference admits nothing and drops nothing.
  EXPECT_FALSE(term.update_iterate(strip.mesh.reference_positions()));
  term.revert_iterate();  // undoes only that last (empty) admission
  EXPECT_NEAR(term.evaluate(strip.folded, nullptr, nullptr), folded_energy, 1e-12 * folded_energy);
  term.restart_increment();
  EXPECT_EQ(term.evaluate(strip.folded, nullptr, nullptr), 0.0);
  EXPECT_TRUE(term.update_iterate(strip.folded));
  term.revert_iterate();
  EXPECT_EQ(term.evaluate(strip.folded, nullptr, nullptr), 0.0);
  EXPECT_TRUE(term.update_iterate(strip.folded));
  term.update_state(strip.mesh.reference_positions());  // a new accepted state clears them
  EXPECT_EQ(term.evaluate(strip.folded, nullptr, nullptr), 0.0);
}

TEST(ContactSelf, StepLimitWatchesFacingPairsTheAcceptedStateExcludes) {
  const FoldedStrip strip;
  ContactTerm term(strip.mesh, {strip.shells}, true, ContactParameters{});
  // From the fold (arms 0.3 mm apart, facing; not admissible at the flat accepted state)
  // the upper arm is pushed 0.6 mm down, through the lower one: its plane is crossed at
  // t = 1/2, so the step stops at eta t = 1/4 at the latest.
  VectorXd through = strip.folded;
  for (int node = 0; node < strip.mesh.node_count(); ++node)
    if (strip.folded(3 * node + 2) > 0.149) through(3 * node + 2) -= 0.6;
  const double alpha = term.max_step(strip.folded, through);
  EXPECT_LE(alpha, 0.25 + 1e-9);
  EXPECT_GT(alpha, 0.0);
  // Sliding the upper arm along x keeps the gap: no limit.
  VectorXd sliding = strip.folded;
  for (int node = 0; node < strip.mesh.node_count(); ++node)
    if (strip.folded(3 * node + 2) > 0.149) sliding(3 * node + 1) += 0.3;
  EXPECT_EQ(term.max_step(strip.folded, sliding), 1.0);
}

TEST(ContactSelf, SwitchedOffSelfContactIgnoresTheFold) {
  const FoldedStrip strip;
  ContactTerm term(strip.mesh, {strip.shells}, false, ContactParameters{});
  term.update_state(strip.folded);
  EXPECT_TRUE(term.active_pairs(strip.folded).empty());
  VectorXd gradient = VectorXd::Zero(strip.folded.size());
  EXPECT_EQ(term.evaluate(strip.folded, &gradient, nullptr), 0.0);
  EXPECT_EQ(gradient.norm(), 0.0);
  // Split into two surfaces (the strip's two halves) the fold counts as mutual contact.
  std::vector<int> first(strip.shells.begin(), strip.shells.begin() + 38);
  std::vector<int> second(strip.shells.begin() + 38, strip.shells.end());
  ContactTerm mutual(strip.mesh, {first, second}, false, ContactParameters{});
  mutual.update_state(strip.folded);
  EXPECT_GT(mutual.evaluate(strip.folded, nullptr, nullptr), 0.0);
}

TEST(ContactSelf, BadSurfacesAreRejected) {
  const FoldedStrip strip;
  EXPECT_THROW(ContactTerm(strip.mesh, {{0, 1}, {1, 2}}, true, ContactParameters{}), ConfigError);
  EXPECT_THROW(ContactTerm(strip.mesh, {{0, 9999}}, true, ContactParameters{}), ConfigError);
  ContactParameters bad;
  bad.r_out = 0.1;
  EXPECT_THROW(ContactTerm(strip.mesh, {{0}}, true, bad), ConfigError);
  EXPECT_THROW(contact_surfaces_from_sets(strip.mesh, {"no such set"}), ConfigError);
  EXPECT_EQ(contact_surfaces_from_sets(strip.mesh, {}).at(0).size(), strip.shells.size());
}

}  // namespace
}  // namespace valveplan::fem
