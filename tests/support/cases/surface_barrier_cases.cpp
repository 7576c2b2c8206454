// Finite-difference cases for the surface barrier (see tests/support/term_cases.hpp): a
// quad sheet under a triangle sheet offset sideways, 0.06 mm apart (built 3 mm apart), and a strip folded
// into a hairpin whose arms are 0.07 mm apart, both with random node perturbations. Each
// state is redrawn until every pair within the barrier distance keeps its closest-feature
// regime when any of its DOFs moves by 2e-4 mm: where the regime switches, the Hessian
// jumps and a finite difference would measure the jump, not the code.
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "fem/terms/primitive_distance.hpp"
#include "fem/terms/surface_barrier_term.hpp"
#include "tests/support/shell_patch_meshes.hpp"
#include "tests/support/term_cases.hpp"

namespace valveplan::test {
namespace {

using fem::Vec3;

int regime(const fem::BarrierPair& pair, const fem::VectorXd& x) {
  const auto& n = pair.nodes;
  auto p = [&](int k) { return fem::node_position(x, n[k]); };
  return pair.edge_edge ? fem::edge_edge_distance(p(0), p(1), p(2), p(3), false).free_directions
                        : fem::point_triangle_distance(p(0), p(1), p(2), p(3), false)
                              .free_directions;
}

bool regimes_stable(const fem::SurfaceBarrierTerm& term, const fem::VectorXd& x) {
  for (const fem::BarrierPair& pair : term.active_pairs(x)) {
    const int at = regime(pair, x);
    for (int node : pair.nodes)
      for (int d = 0; d < 3; ++d)
        for (double s : {2e-4, -2e-4}) {
          fem::VectorXd y = x;
          y[3 * node + d] += s;
          if (regime(pair, y) != at) return false;
        }
  }
  return true;
}

fem::VectorXd perturbed(const fem::SurfaceBarrierTerm& term, const fem::VectorXd& base,
                        double amplitude, std::size_t minimum_pairs, std::mt19937* rng) {
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    fem::VectorXd x = base;
    for (Eigen::Index k = 0; k < x.size(); ++k) x[k] += noise(*rng);
    if (term.active_pairs(x).size() >= minimum_pairs && regimes_stable(term, x)) return x;
  }
  throw std::logic_error("surface_barrier_cases: no perturbation with stable regimes");
}

TermCase two_sheets_case(unsigned seed) {
  auto mesh = std::make_shared<fem::Mesh>();
  std::vector<int> shells = append_sheet(mesh.get(), Vec3(0.0, 0.0, 0.0), Vec3(0.3, 0.0, 0.0),
                                         Vec3(0.0, 0.3, 0.0), 2, 2, false);
  // Built 3 mm up (pairs far apart in the reference keep the full d^), evaluated 0.06 mm up.
  const int upper_first_node = mesh->node_count();
  const std::vector<int> upper = append_sheet(mesh.get(), Vec3(0.13, 0.08, 3.0),
                                              Vec3(0.3, 0.0, 0.0), Vec3(0.0, 0.3, 0.0), 2, 2, true);
  shells.insert(shells.end(), upper.begin(), upper.end());
  auto term = std::make_shared<fem::SurfaceBarrierTerm>(*mesh, shells,
                                                        fem::SurfaceBarrierParameters{});
  std::mt19937 rng(seed);
  TermCase c;
  c.name = "surface_barrier_two_sheets";
  c.term = term;
  c.step = 1e-5;
  fem::VectorXd base = mesh->reference_positions();
  for (int node = upper_first_node; node < mesh->node_count(); ++node) base[3 * node + 2] = 0.06;
  c.states.push_back(perturbed(*term, base, 0.012, 10, &rng));
  c.states.push_back(perturbed(*term, base, 0.02, 10, &rng));
  return c;
}

/// A strip 0.25 mm wide folded into a hairpin of radius 0.035 mm (arms 0.07 mm apart).
TermCase folded_strip_case(unsigned seed) {
  const HairpinStrip hairpin = hairpin_strip(0.6, 0.035, 0.25, 3, 2);
  const fem::VectorXd& state = hairpin.state;
  auto term = std::make_shared<fem::SurfaceBarrierTerm>(hairpin.mesh, hairpin.shells,
                                                        fem::SurfaceBarrierParameters{});
  std::mt19937 rng(seed);
  TermCase c;
  c.name = "surface_barrier_folded_strip";
  c.term = term;
  c.step = 1e-5;
  c.states.push_back(perturbed(*term, state, 0.008, 6, &rng));
  c.states.push_back(perturbed(*term, state, 0.015, 6, &rng));
  return c;
}

}  // namespace

std::vector<TermCase> surface_barrier_term_cases() {
  return {two_sheets_case(21), folded_strip_case(22)};
}

}  // namespace valveplan::test
