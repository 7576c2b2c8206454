// Finite-difference cases for the contact term family (see tests/support/term_cases.hpp):
// two small sheets (quad-quad, tri-tri, quad-tri) at separations that straddle R_in and
// R_out, with random node perturbations, and one folded strip in self contact. Each state
// is redrawn until no admissible Gauss-point pair lies within 5e-4 mm of R_in or R_out
// (the FD steps move a pair by at most 1.5e-4 mm): there the third derivative of the pair
// energy jumps, and a finite difference of the Hessian would measure the kink, not the code.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>

#include "fem/terms/contact_term.hpp"
#include "tests/support/shell_patch_meshes.hpp"
#include "tests/support/term_cases.hpp"

namespace valveplan::test {
namespace {

using fem::Vec3;

/// True when no admissible pair of Gauss points lies within `margin` of a branch radius of
/// the force law.
bool clear_of_kinks(const fem::ContactTerm& term, const fem::VectorXd& x, double margin) {
  const std::vector<Vec3> y = term.gauss_point_positions(x);
  const fem::ContactParameters& p = term.potential().parameters();
  const int n = static_cast<int>(y.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!term.admissible_pair(i, j)) continue;
      const double r = (y[i] - y[j]).norm();
      if (std::abs(r - p.r_in) < margin || std::abs(r - p.r_out) < margin) return false;
    }
  return true;
}

/// Whether admissible pairs lie on both sides of `radius` (within R_out + 0.1 mm).
bool straddles(const fem::ContactTerm& term, const fem::VectorXd& x, double radius) {
  const std::vector<Vec3> y = term.gauss_point_positions(x);
  const double reach = term.potential().parameters().r_out + 0.1;
  bool below = false, above = false;
  for (int i = 0; i < static_cast<int>(y.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(y.size()); ++j) {
      if (!term.admissible_pair(i, j)) continue;
      const double r = (y[i] - y[j]).norm();
      below = below || r < radius;
      above = above || (r > radius && r < reach);
    }
  return below && above;
}

/// `base` plus uniform noise in [-amplitude, amplitude] on every DOF, redrawn until clear
/// of the kinks.
fem::VectorXd perturbed(const fem::ContactTerm& term, const fem::VectorXd& base, double amplitude,
                        std::mt19937* rng) {
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    fem::VectorXd x = base;
    for (Eigen::Index k = 0; k < x.size(); ++k) x[k] += noise(*rng);
    if (clear_of_kinks(term, x, 5e-4)) return x;
  }
  throw std::logic_error("contact_cases: no perturbation clear of the force-law kinks");
}

/// Two `cells` x `cells` sheets (default 2) of edge 0.6 mm, built 3 mm apart (so the reference-distance rule
/// admits them), evaluated with the upper sheet lowered to separations 0.2 mm (pairs on
/// both sides of R_in) and 0.42 mm (pairs on both sides of R_out); `quadrature` is the
/// contact rule's order (ContactParameters::quadrature).
TermCase two_sheets_case(const std::string& name, bool lower_triangles, bool upper_triangles,
                         unsigned seed, int quadrature = 2, int cells = 2,
                         fem::ContactPairSelection selection = fem::ContactPairSelection::points) {
  auto mesh = std::make_shared<fem::Mesh>();
  const std::vector<int> lower =
      append_sheet(mesh.get(), Vec3(-0.3, -0.3, 0.0), Vec3(0.6 / cells, 0.0, 0.0),
                   Vec3(0.0, 0.6 / cells, 0.0), cells, cells, lower_triangles);
  const int upper_first_node = mesh->node_count();
  const std::vector<int> upper =
      append_sheet(mesh.get(), Vec3(-0.3, -0.3, 3.0), Vec3(0.6 / cells, 0.0, 0.0),
                   Vec3(0.0, 0.6 / cells, 0.0), cells, cells, upper_triangles);
  fem::ContactParameters parameters;
  parameters.quadrature = quadrature;
  parameters.selection = selection;
  auto term = std::make_shared<fem::ContactTerm>(*mesh, std::vector<std::vector<int>>{lower, upper},
                                                 false, parameters);
  std::mt19937 rng(seed);
  TermCase c;
  c.name = name;
  c.term = term;
  const fem::ContactParameters& p = term->potential().parameters();
  // One element per sheet has fewer pairs: sit a little inside R_in so some are.
  const double near = cells == 1 ? 0.14 : 0.2;
  const auto lowered = [&](double separation) {
    fem::VectorXd x = mesh->reference_positions();
    for (int node = upper_first_node; node < mesh->node_count(); ++node)
      x[3 * node + 2] = separation;
    return x;
  };
  // Element pairs are admitted within R_out only, and 3 mm apart (the reference, the
  // accepted state of point pairs, which all face there) none are: accept the near state
  // and admit the far one's pairs as an iterate would, so both states see the union.
  if (selection == fem::ContactPairSelection::elements) {
    term->update_state(lowered(near));
    term->update_iterate(lowered(0.42));
  }
  for (auto [separation, radius] : {std::pair{near, p.r_in}, std::pair{0.42, p.r_out}}) {
    c.states.push_back(perturbed(*term, lowered(separation), 0.04, &rng));
    if (!straddles(*term, c.states.back(), radius))
      throw std::logic_error("contact_cases: " + name + " state does not straddle a radius");
  }
  return c;
}

/// A strip one element (0.25 mm) wide, flat in the reference, folded in the state into a
/// hairpin: two arms of 0.75 mm joined by a half circle of radius 0.15 mm (arms 0.3 mm
/// apart). The accepted state is the fold, so the arms face each other.
TermCase folded_strip_case(unsigned seed) {
  const HairpinStrip hairpin = hairpin_strip(0.75, 0.15, 0.25, 3, 3);
  const fem::VectorXd& state = hairpin.state;
  auto term = std::make_shared<fem::ContactTerm>(
      hairpin.mesh, std::vector<std::vector<int>>{hairpin.shells}, true, fem::ContactParameters{});
  term->update_state(state);
  std::mt19937 rng(seed);
  TermCase c;
  c.name = "contact_folded_strip_self";
  c.term = term;
  c.states.push_back(perturbed(*term, state, 0.02, &rng));
  c.states.push_back(perturbed(*term, state, 0.04, &rng));
  return c;
}

}  // namespace

std::vector<TermCase> contact_term_cases() {
  std::vector<TermCase> cases;
  cases.push_back(two_sheets_case("contact_two_sheets_quad", false, false, 11));
  cases.push_back(two_sheets_case("contact_two_sheets_tri", true, true, 12));
  cases.push_back(two_sheets_case("contact_two_sheets_quad_tri", false, true, 13));
  // Higher contact quadrature (one element per sheet keeps the pairs few enough to find
  // states clear of the force law's kinks).
  cases.push_back(two_sheets_case("contact_two_sheets_quad_order3", false, false, 15, 3, 1));
  cases.push_back(two_sheets_case("contact_two_sheets_tri_order3", true, true, 16, 3, 1));
  cases.push_back(folded_strip_case(14));
  cases.push_back(two_sheets_case("contact_two_sheets_quad_element_pairs", false, false, 17, 2, 2,
                                  fem::ContactPairSelection::elements));
  cases.push_back(two_sheets_case("contact_two_sheets_tri_element_pairs", true, true, 18, 2, 2,
                                  fem::ContactPairSelection::elements));
  return cases;
}

}  // namespace valveplan::test
