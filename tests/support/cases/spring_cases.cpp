// Finite-difference cases for the spring term family (see tests/support/term_cases.hpp):
// linear springs (reference, explicit and zero rest lengths) and tension-only chords with
// slack, at perturbed, stretched, compressed and rotated states. States closer than 1e-3 mm
// to the tension-only kink l = l0 + delta are not used (the law is C1 only there).
#include <cmath>
#include <memory>

#include "fem/terms/anchor_spring_term.hpp"
#include "fem/terms/spring_term.hpp"
#include "tests/support/shell_patch_meshes.hpp"
#include "tests/support/term_cases.hpp"

namespace valveplan::test {
namespace {

fem::Mesh spring_mesh() {
  fem::Mesh mesh;
  mesh.nodes = {{0, 0, 0},        {1.2, 0.1, 0},   {2.0, 1.1, 0.3},
                {0.2, 1.4, -0.2}, {1.0, 0.5, 1.5}, {2.5, -0.5, 1.0}};
  mesh.springs = {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {4, 5}, {1, 4}, {3, 5}};
  return mesh;
}

std::vector<fem::VectorXd> candidate_states(const fem::Mesh& mesh, std::mt19937& rng) {
  const fem::VectorXd reference = mesh.reference_positions();
  const auto scaled = [&](double s) { return fem::VectorXd(s * reference); };
  return {perturbed(reference, 0.05, rng), perturbed(scaled(1.6), 0.05, rng),
          perturbed(scaled(0.7), 0.05, rng),
          perturbed(rigidly_moved(scaled(1.3), {0, 1, 1}, 1.1, {1, 2, 3}), 0.05, rng)};
}

/// The candidates at which no tension-only spring is within 1e-3 mm of its kink.
std::vector<fem::VectorXd> away_from_kinks(const fem::SpringTerm& term,
                                           const std::vector<fem::VectorXd>& candidates) {
  std::vector<fem::VectorXd> states;
  for (const fem::VectorXd& x : candidates) {
    const std::vector<double> lengths = term.lengths(x);
    bool smooth = true;
    for (size_t s = 0; s < lengths.size(); ++s) {
      const fem::Spring& spring = term.springs()[s];
      if (spring.law == fem::SpringLaw::tension_only &&
          std::abs(lengths[s] - spring.rest_length - spring.slack) < 1e-3)
        smooth = false;
    }
    if (smooth) states.push_back(x);
  }
  return states;
}

TermCase make_case(const std::string& name, std::shared_ptr<fem::SpringTerm> term,
                   const fem::Mesh& mesh, std::mt19937& rng) {
  TermCase c;
  c.name = name;
  c.states = away_from_kinks(*term, candidate_states(mesh, rng));
  c.term = std::move(term);
  return c;
}

}  // namespace

std::vector<TermCase> spring_term_cases() {
  std::mt19937 rng(77);
  const fem::Mesh mesh = spring_mesh();
  std::vector<int> all(mesh.springs.size());
  for (size_t s = 0; s < all.size(); ++s) all[s] = static_cast<int>(s);

  fem::SpringParameters linear;
  linear.law = fem::SpringLaw::linear;
  linear.stiffness = 0.3;

  fem::SpringParameters chord;
  chord.law = fem::SpringLaw::tension_only;
  chord.stiffness = 0.06;
  chord.slack = 0.2;

  // Mixed: explicit rest lengths (one zero), both laws.
  std::vector<fem::SpringParameters> mixed(all.size(), linear);
  mixed[1].rest_length = 0.8;
  mixed[2].rest_length = 0.0;
  mixed[3] = chord;
  mixed[4] = chord;
  mixed[4].slack = 0.0;
  mixed[5] = chord;
  mixed[5].rest_length = 0.5;

  std::vector<TermCase> cases;
  cases.push_back(
      make_case("Spring_Linear", std::make_shared<fem::SpringTerm>(mesh, all, linear), mesh, rng));
  cases.push_back(make_case("Spring_TensionOnlyWithSlack",
                            std::make_shared<fem::SpringTerm>(mesh, all, chord), mesh, rng));
  cases.push_back(make_case("Spring_MixedLawsAndRestLengths",
                            std::make_shared<fem::SpringTerm>(mesh, all, mixed), mesh, rng));

  // Anchor springs (compliant annulus): anchors off the reference, unequal stiffnesses.
  std::vector<fem::Anchor> anchors;
  for (int node : {0, 2, 5})
    anchors.push_back({node, mesh.nodes[node] + fem::Vec3(0.1 * node, -0.2, 0.3),
                       0.3 + 0.1 * node});
  TermCase anchor_case;
  anchor_case.name = "Spring_Anchors";
  anchor_case.term = std::make_shared<fem::AnchorSpringTerm>(anchors);
  anchor_case.states = candidate_states(mesh, rng);
  cases.push_back(std::move(anchor_case));
  return cases;
}

}  // namespace valveplan::test
