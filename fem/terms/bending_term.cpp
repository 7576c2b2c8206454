// BendingTerm: hinge discovery from the shell connectivity, reference angles and weights,
// and the parallel evaluation over hinges (see bending_term.hpp for the model).
#include "fem/terms/bending_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fem/core/check.hpp"
#include "fem/terms/stencil_assembly.hpp"

namespace valveplan::fem {
namespace {

/// One element edge, keyed by its sorted node pair.
struct EdgeUse {
  int low = 0;
  int high = 0;
  int element = 0;     ///< index into mesh.shells
  int local_edge = 0;  ///< edge from local node k to k + 1
  bool operator<(const EdgeUse& other) const {
    return std::tie(low, high, element, local_edge) <
           std::tie(other.low, other.high, other.element, other.local_edge);
  }
};

void validate_element(const Mesh& mesh, int index) {
  const std::string key = "bending.shells[" + std::to_string(index) + "]";
  if (index < 0 || index >= static_cast<int>(mesh.shells.size()))
    throw ConfigError(key,
                      "shell index out of range [0, " + std::to_string(mesh.shells.size()) + ")");
  const ShellElement& element = mesh.shells[index];
  const int count = element.node_count();
  for (int a = 0; a < count; ++a) {
    if (element.nodes[a] < 0 || element.nodes[a] >= mesh.node_count())
      throw ConfigError(key, "node index " + std::to_string(element.nodes[a]) + " out of range");
    for (int b = 0; b < a; ++b)
      if (element.nodes[a] == element.nodes[b])
        throw ConfigError(key, "repeated node " + std::to_string(element.nodes[a]));
  }
}

/// Coefficients of the element normal over the stencil: tri (p1 - p0) x (p2 - p0), quad
/// (p2 - p0) x (p3 - p1), negated when `flip`.
template <int N>
BilinearNormal<N> element_normal(const ShellElement& element, const std::array<int, N>& nodes,
                                 bool flip) {
  auto local = [&](int k) {
    const int node = element.nodes[k];
    return static_cast<int>(std::find(nodes.begin(), nodes.end(), node) - nodes.begin());
  };
  BilinearNormal<N> normal;
  const double sign = flip ? -1.0 : 1.0;
  if (element.is_quad()) {
    normal.first[local(2)] += sign;
    normal.first[local(0)] -= sign;
    normal.second[local(3)] += 1.0;
    normal.second[local(1)] -= 1.0;
  } else {
    normal.first[local(1)] += sign;
    normal.first[local(0)] -= sign;
    normal.second[local(2)] += 1.0;
    normal.second[local(0)] -= 1.0;
  }
  return normal;
}

template <int N>
StencilPositions<N> gather(const VectorXd& x, const std::array<int, N>& nodes) {
  StencilPositions<N> positions;
  for (int a = 0; a < N; ++a) positions.col(a) = x.segment<3>(3 * nodes[a]);
  return positions;
}

template <int N>
StencilPositions<N> gather_reference(const Mesh& mesh, const std::array<int, N>& nodes) {
  StencilPositions<N> positions;
  for (int a = 0; a < N; ++a) positions.col(a) = mesh.nodes[nodes[a]];
  return positions;
}

double reference_area(const Mesh& mesh, const ShellElement& element) {
  const auto p = [&](int k) { return mesh.nodes[element.nodes[k]]; };
  const Vec3 n =
      element.is_quad() ? (p(2) - p(0)).cross(p(3) - p(1)) : (p(1) - p(0)).cross(p(2) - p(0));
  return 0.5 * n.norm();
}

/// Builds the hinge between element a (edge local_a, traversed p -> q) and element b.
template <int N>
BendingTerm::Hinge<N> make_hinge(const Mesh& mesh, int a, int local_a, int b, int local_b,
                                 const BendingParameters& parameters, double rigidity) {
  const ShellElement& ea = mesh.shells[a];
  const ShellElement& eb = mesh.shells[b];
  const int count_a = ea.node_count();
  const int count_b = eb.node_count();
  BendingTerm::Hinge<N> hinge;
  const int p = ea.nodes[local_a];
  const int q = ea.nodes[(local_a + 1) % count_a];
  int next = 0;
  hinge.nodes[next++] = p;
  hinge.nodes[next++] = q;
  for (int k = 2; k < count_a; ++k) hinge.nodes[next++] = ea.nodes[(local_a + k) % count_a];
  for (int k = 2; k < count_b; ++k) hinge.nodes[next++] = eb.nodes[(local_b + k) % count_b];
  // Consistent orientation: b traverses the shared edge q -> p.
  const bool flip_b = eb.nodes[local_b] == p;
  hinge.stencil.normal_a = element_normal<N>(ea, hinge.nodes, false);
  hinge.stencil.normal_b = element_normal<N>(eb, hinge.nodes, flip_b);

  const auto factor = [&](const ShellElement& e) {
    return e.is_quad() ? parameters.quad_strip_factor : parameters.triangle_strip_factor;
  };
  const double area_a = reference_area(mesh, ea);
  const double area_b = reference_area(mesh, eb);
  if (!(area_a > 0.0))
    throw ConfigError("bending.shells[" + std::to_string(a) + "]", "zero reference area");
  if (!(area_b > 0.0))
    throw ConfigError("bending.shells[" + std::to_string(b) + "]", "zero reference area");
  const double edge_squared = (mesh.nodes[q] - mesh.nodes[p]).squaredNorm();
  hinge.stencil.twist = ea.is_quad() || eb.is_quad();
  hinge.rest.stiffness =
      rigidity * edge_squared / (2.0 * (area_a / factor(ea) + area_b / factor(eb)));
  const HingeAngles angles = hinge_angles<N>(gather_reference<N>(mesh, hinge.nodes), hinge.stencil);
  VP_CHECK(std::isfinite(angles.bending) && std::isfinite(angles.twist),
           "undefined reference hinge angle");
  hinge.rest.bending = angles.bending;
  hinge.rest.twist = angles.twist;
  return hinge;
}

/// Sums the hinges of one stencil size; `hess` is a Triplets* or a (HessianScatter, first
/// triplet index) pair, as assemble_stencils takes them.
template <int N, class... HessianOutput>
double evaluate_hinges(const std::vector<BendingTerm::Hinge<N>>& hinges, const VectorXd& x,
                       VectorXd* grad, const HessianOutput&... hess) {
  const auto nodes_of = [&](int i) { return hinges[i].nodes; };
  const auto kernel = [&](int i, Eigen::Matrix<double, 3 * N, 1>* g,
                          Eigen::Matrix<double, 3 * N, 3 * N>* h) {
    const BendingTerm::Hinge<N>& hinge = hinges[i];
    const double value =
        hinge_bending_energy<N>(gather<N>(x, hinge.nodes), hinge.stencil, hinge.rest, g, h);
    if (!std::isfinite(value)) {  // degenerate element: no derivatives
      if (g) g->setZero();
      if (h) h->setZero();
    }
    return value;
  };
  return assemble_stencils<N>(static_cast<int>(hinges.size()), nodes_of, kernel, grad, hess...);
}

/// Hessian triplets appended per hinge of N nodes.
template <int N>
constexpr std::size_t hinge_triplets = static_cast<std::size_t>(3 * N) * (3 * N);

template <int N>
void append_angle_changes(const std::vector<BendingTerm::Hinge<N>>& hinges, const VectorXd& x,
                          std::vector<double>* out) {
  for (const auto& hinge : hinges) {
    const double theta = hinge_angles<N>(gather<N>(x, hinge.nodes), hinge.stencil).bending;
    out->push_back(unwrapped_bending_change(theta, hinge.rest));
  }
}

template <int N>
void append_stiffnesses(const std::vector<BendingTerm::Hinge<N>>& hinges,
                        std::vector<double>* out) {
  for (const auto& hinge : hinges) out->push_back(hinge.rest.stiffness);
}

}  // namespace

double BendingParameters::flexural_rigidity() const {
  return youngs_modulus * thickness * thickness * thickness /
         (12.0 * (1.0 - poisson_ratio * poisson_ratio));
}

void BendingParameters::validate() const {
  if (!(thickness > 0.0)) throw ConfigError("bending.thickness", "must be > 0 [mm]");
  if (!(youngs_modulus > 0.0)) throw ConfigError("bending.youngs_modulus", "must be > 0 [MPa]");
  if (!(poisson_ratio >= 0.0 && poisson_ratio <= 0.5))
    throw ConfigError("bending.poisson_ratio", "must be in [0, 0.5]");
  if (!(triangle_strip_factor > 0.0))
    throw ConfigError("bending.triangle_strip_factor", "must be > 0");
  if (!(quad_strip_factor > 0.0)) throw ConfigError("bending.quad_strip_factor", "must be > 0");
}

BendingTerm::BendingTerm(const Mesh& mesh, const std::vector<int>& shell_indices, double thickness,
                         double youngs_modulus, double poisson_ratio)
    : BendingTerm(mesh, shell_indices,
                  BendingParameters{thickness, youngs_modulus, poisson_ratio}) {}

BendingTerm::BendingTerm(const Mesh& mesh, const std::vector<int>& shell_indices,
                         const BendingParameters& parameters) {
  parameters.validate();
  flexural_rigidity_ = parameters.flexural_rigidity();

  std::vector<EdgeUse> uses;
  for (int index : shell_indices) {
    validate_element(mesh, index);
    const ShellElement& element = mesh.shells[index];
    const int count = element.node_count();
    for (int k = 0; k < count; ++k) {
      const int a = element.nodes[k];
      const int b = element.nodes[(k + 1) % count];
      uses.push_back({std::min(a, b), std::max(a, b), index, k});
      largest_node_ = std::max(largest_node_, a);
    }
  }
  std::sort(uses.begin(), uses.end());

  for (size_t begin = 0; begin < uses.size();) {
    size_t end = begin + 1;
    while (end < uses.size() && uses[end].low == uses[begin].low &&
           uses[end].high == uses[begin].high)
      ++end;
    if (end - begin > 2)
      throw ConfigError("bending.shells", "edge (" + std::to_string(uses[begin].low) + ", " +
                                              std::to_string(uses[begin].high) + ") is shared by " +
                                              std::to_string(end - begin) +
                                              " elements (non-manifold)");
    if (end - begin == 2) {
      const EdgeUse& a = uses[begin];
      const EdgeUse& b = uses[begin + 1];
      if (a.element == b.element)
        throw ConfigError("bending.shells[" + std::to_string(a.element) + "]",
                          "element listed twice or folded onto itself");
      const int quads = mesh.shells[a.element].is_quad() + mesh.shells[b.element].is_quad();
      if (quads == 0) {
        triangle_pairs_.push_back(make_hinge<4>(mesh, a.element, a.local_edge, b.element,
                                                b.local_edge, parameters, flexural_rigidity_));
      } else if (quads == 2) {
        quad_pairs_.push_back(make_hinge<6>(mesh, a.element, a.local_edge, b.element, b.local_edge,
                                            parameters, flexural_rigidity_));
      } else {
        // The quad is element A so that the stencil is [edge, quad's 2, triangle's 1].
        const EdgeUse& quad = mesh.shells[a.element].is_quad() ? a : b;
        const EdgeUse& triangle = mesh.shells[a.element].is_quad() ? b : a;
        mixed_pairs_.push_back(make_hinge<5>(mesh, quad.element, quad.local_edge, triangle.element,
                                             triangle.local_edge, parameters, flexural_rigidity_));
      }
    }
    begin = end;
  }
}

double BendingTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the mesh");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  double energy = evaluate_hinges<4>(triangle_pairs_, x, grad, hess);
  energy += evaluate_hinges<5>(mixed_pairs_, x, grad, hess);
  energy += evaluate_hinges<6>(quad_pairs_, x, grad, hess);
  return energy;
}

double BendingTerm::evaluate_scatter(const VectorXd& x, VectorXd* grad,
                                     const HessianScatter& hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the mesh");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  std::size_t first = 0;  // evaluate()'s triplet order: triangle pairs, mixed, quad pairs
  double energy = evaluate_hinges<4>(triangle_pairs_, x, grad, hess, first);
  first += triangle_pairs_.size() * hinge_triplets<4>;
  energy += evaluate_hinges<5>(mixed_pairs_, x, grad, hess, first);
  first += mixed_pairs_.size() * hinge_triplets<5>;
  energy += evaluate_hinges<6>(quad_pairs_, x, grad, hess, first);
  return energy;
}

void BendingTerm::hessian_blocks(HessianBlocks* blocks) const {
  for (const auto& hinge : triangle_pairs_) blocks->add(node_dofs<4>(hinge.nodes));
  for (const auto& hinge : mixed_pairs_) blocks->add(node_dofs<5>(hinge.nodes));
  for (const auto& hinge : quad_pairs_) blocks->add(node_dofs<6>(hinge.nodes));
}

int BendingTerm::hinge_count() const {
  return static_cast<int>(triangle_pairs_.size() + mixed_pairs_.size() + quad_pairs_.size());
}

std::vector<double> BendingTerm::hinge_angle_changes(const VectorXd& x) const {
  std::vector<double> out;
  out.reserve(hinge_count());
  append_angle_changes<4>(triangle_pairs_, x, &out);
  append_angle_changes<5>(mixed_pairs_, x, &out);
  append_angle_changes<6>(quad_pairs_, x, &out);
  return out;
}

void BendingTerm::update_state(const VectorXd& x) {
  // hinge_angle_changes lists the hinges in this order.
  const std::vector<double> changes = hinge_angle_changes(x);
  std::size_t k = 0;
  const auto record = [&](auto* hinges) {
    for (auto& hinge : *hinges) {
      if (std::isfinite(changes[k])) hinge.rest.accepted_change = changes[k];
      ++k;
    }
  };
  record(&triangle_pairs_);
  record(&mixed_pairs_);
  record(&quad_pairs_);
}

TermHistory BendingTerm::history() const {
  TermHistory history;
  history.reals.reserve(hinge_count());
  const auto record = [&](const auto& hinges) {
    for (const auto& hinge : hinges) history.reals.push_back(hinge.rest.accepted_change);
  };
  record(triangle_pairs_);
  record(mixed_pairs_);
  record(quad_pairs_);
  return history;
}

void BendingTerm::restore_history(const TermHistory& history) {
  if (history.reals.size() != static_cast<std::size_t>(hinge_count()) || !history.integers.empty())
    throw ConfigError("start.history",
                      "the bending term's history has " + std::to_string(history.reals.size()) +
                          " angles; this term has " + std::to_string(hinge_count()) + " hinges");
  std::size_t k = 0;
  const auto take = [&](auto* hinges) {
    for (auto& hinge : *hinges) hinge.rest.accepted_change = history.reals[k++];
  };
  take(&triangle_pairs_);
  take(&mixed_pairs_);
  take(&quad_pairs_);
}

std::vector<double> BendingTerm::hinge_stiffnesses() const {
  std::vector<double> out;
  out.reserve(hinge_count());
  append_stiffnesses<4>(triangle_pairs_, &out);
  append_stiffnesses<5>(mixed_pairs_, &out);
  append_stiffnesses<6>(quad_pairs_, &out);
  return out;
}

}  // namespace valveplan::fem
