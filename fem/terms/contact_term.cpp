// Contact term between shell surfaces: Gauss points, pair exclusions, energy assembly,
// step limit and traction output (see the header for the formulas and rules).
#include "fem/terms/contact_term.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include <Eigen/Geometry>

#include "fem/core/check.hpp"
#include "fem/terms/spatial_hash.hpp"

namespace valveplan::fem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Below these sizes a parallel region costs more than it saves (and stalls on a loaded
// machine), so small meshes run on one thread.
constexpr int kParallelPoints = 4096;
constexpr int kParallelElements = 512;

/// Gauss rule of a shell element in parent coordinates: quad4 on [-1, 1]^2 with nodes at
/// (-1,-1), (1,-1), (1,1), (-1,1); tri3 on the unit triangle with N = (1 - xi - eta, xi, eta).
struct RulePoint {
  double xi, eta, weight;
};

// `order` points per direction on quads (Gauss-Legendre, Abramowitz & Stegun 25.4.30);
// triangles: the 3-point rule for order 2, the 6-point degree-4 rule (Strang & Fix 1973)
// above it. The weights sum to the parent area (4, 1/2).
std::vector<RulePoint> gauss_rule(bool quad, int order) {
  if (quad) {
    std::vector<std::pair<double, double>> line;  // (abscissa, weight) on [-1, 1]
    if (order == 2) {
      const double g = 1.0 / std::sqrt(3.0);
      line = {{-g, 1.0}, {g, 1.0}};
    } else if (order == 3) {
      const double g = std::sqrt(0.6);
      line = {{-g, 5.0 / 9.0}, {0.0, 8.0 / 9.0}, {g, 5.0 / 9.0}};
    } else {
      const double a = 0.339981043584856, b = 0.861136311594053;
      const double wa = 0.652145154862546, wb = 0.347854845137454;
      line = {{-b, wb}, {-a, wa}, {a, wa}, {b, wb}};
    }
    std::vector<RulePoint> rule;
    for (const auto& [eta, w_eta] : line)
      for (const auto& [xi, w_xi] : line) rule.push_back({xi, eta, w_xi * w_eta});
    return rule;
  }
  if (order == 2)
    return {{1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0},
            {2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0},
            {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0}};
  const double a = 0.445948490915965, wa = 0.5 * 0.223381589678011;
  const double b = 0.091576213509771, wb = 0.5 * 0.109951743655322;
  return {{a, a, wa},           {1.0 - 2.0 * a, a, wa}, {a, 1.0 - 2.0 * a, wa},
          {b, b, wb},           {1.0 - 2.0 * b, b, wb}, {b, 1.0 - 2.0 * b, wb}};
}

// The rule's order for one element: the parameter, or from the element's size (see
// ContactParameters::quadrature).
int quadrature_order(const Mesh& mesh, const ShellElement& element,
                     const ContactParameters& parameters) {
  if (parameters.quadrature > 0) return parameters.quadrature;
  const Vec3& a = mesh.nodes[element.nodes[0]];
  const Vec3& b = mesh.nodes[element.nodes[1]];
  const Vec3& c = mesh.nodes[element.nodes[2]];
  double area = 0.5 * (b - a).cross(c - a).norm();
  if (element.is_quad()) area += 0.5 * (c - a).cross(mesh.nodes[element.nodes[3]] - a).norm();
  const double size = std::sqrt(element.is_quad() ? area : 2.0 * area);
  return std::clamp(static_cast<int>(std::ceil(2.0 * size / parameters.r_out)), 2, 4);
}

void shape_at(bool quad, double xi, double eta, std::array<double, 4>* value,
              std::array<double, 4>* d_xi, std::array<double, 4>* d_eta) {
  if (quad) {
    static constexpr double sx[4] = {-1.0, 1.0, 1.0, -1.0};
    static constexpr double sy[4] = {-1.0, -1.0, 1.0, 1.0};
    for (int a = 0; a < 4; ++a) {
      (*value)[a] = 0.25 * (1.0 + sx[a] * xi) * (1.0 + sy[a] * eta);
      (*d_xi)[a] = 0.25 * sx[a] * (1.0 + sy[a] * eta);
      (*d_eta)[a] = 0.25 * sy[a] * (1.0 + sx[a] * xi);
    }
    return;
  }
  *value = {1.0 - xi - eta, xi, eta, 0.0};
  *d_xi = {-1.0, 1.0, 0.0, 0.0};
  *d_eta = {-1.0, 0.0, 1.0, 0.0};
}

bool share_node(const std::array<int, 4>& a, int a_count, const std::array<int, 4>& b,
                int b_count) {
  for (int k = 0; k < a_count; ++k)
    for (int l = 0; l < b_count; ++l)
      if (a[k] == b[l]) return true;
  return false;
}

/// One element's share of the energy and of the gradient on its own nodes.
struct ElementResult {
  double energy = 0.0;
  std::array<Vec3, 4> gradient{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

/// Appends the 3 x 3 block of nodes (row_node, column_node) as triplets.
void add_block(int row_node, int column_node, const Mat3& block, Triplets* triplets) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      triplets->emplace_back(3 * row_node + r, 3 * column_node + c, block(r, c));
}

}  // namespace

ContactTerm::ContactTerm(const Mesh& mesh, const std::vector<std::vector<int>>& surfaces,
                         bool self_contact, const ContactParameters& parameters)
    : potential_(parameters),
      selection_(parameters.selection),
      self_contact_(self_contact),
      mesh_node_count_(mesh.node_count()) {
  std::set<int> seen;
  for (int s = 0; s < static_cast<int>(surfaces.size()); ++s) {
    for (int shell : surfaces[s]) {
      if (shell < 0 || shell >= static_cast<int>(mesh.shells.size()))
        throw ConfigError("contact.surfaces",
                          "shell element " + std::to_string(shell) + " does not exist in the mesh");
      if (!seen.insert(shell).second)
        throw ConfigError("contact.surfaces", "shell element " + std::to_string(shell) +
                                                  " is listed in more than one surface");
      const ShellElement& shell_element = mesh.shells[shell];
      Element e;
      e.node_count = shell_element.node_count();
      e.surface = s;
      for (int a = 0; a < e.node_count; ++a) {
        const int node = shell_element.nodes[a];
        VP_CHECK(node >= 0 && node < mesh.node_count(), "shell node out of range");
        e.nodes[a] = node;
      }
      for (int a = 0; a < e.node_count; ++a) {
        const Vec3 edge = mesh.nodes[e.nodes[(a + 1) % e.node_count]] - mesh.nodes[e.nodes[a]];
        e.size = std::max(e.size, edge.norm());
      }
      const std::vector<RulePoint> rule =
          gauss_rule(shell_element.is_quad(), quadrature_order(mesh, shell_element, parameters));
      e.first_point = static_cast<int>(shapes_.size());
      e.point_count = static_cast<int>(rule.size());
      const int element_index = static_cast<int>(elements_.size());
      for (const RulePoint& q : rule) {
        PointShape shape;
        shape_at(shell_element.is_quad(), q.xi, q.eta, &shape.value, &shape.d_xi, &shape.d_eta);
        shape.gauss_weight = q.weight;
        Vec3 reference = Vec3::Zero(), x_xi = Vec3::Zero(), x_eta = Vec3::Zero();
        for (int a = 0; a < e.node_count; ++a) {
          reference += shape.value[a] * mesh.nodes[e.nodes[a]];
          x_xi += shape.d_xi[a] * mesh.nodes[e.nodes[a]];
          x_eta += shape.d_eta[a] * mesh.nodes[e.nodes[a]];
        }
        const double jacobian = x_xi.cross(x_eta).norm();
        if (!(jacobian > 0.0))
          throw ConfigError("contact.surfaces",
                            "shell element " + std::to_string(shell) + " has zero reference area");
        shapes_.push_back(shape);
        point_element_.push_back(element_index);
        gauss_points_.push_back({shell, s, q.weight * jacobian, reference});
      }
      elements_.push_back(e);
    }
  }
  candidate_skin_ = candidate_skin_fraction * parameters.r_out;
  update_state(mesh.reference_positions());
}

void ContactTerm::set_candidate_skin(double skin) {
  candidate_skin_ = skin;
  candidates_ = CandidateList{};  // covers nothing until rebuilt
}

bool ContactTerm::candidates_cover(const VectorXd& x) const {
  return candidates_.covers(gauss_point_positions(x));
}

void ContactTerm::check_size(const VectorXd& x) const {
  VP_CHECK(x.size() >= 3 * static_cast<Eigen::Index>(mesh_node_count_),
           "DOF vector shorter than 3 x mesh node count");
}

Vec3 ContactTerm::position(const VectorXd& x, int point) const {
  const Element& e = elements_[point_element_[point]];
  const PointShape& shape = shapes_[point];
  Vec3 p = Vec3::Zero();
  for (int a = 0; a < e.node_count; ++a) p += shape.value[a] * node_position(x, e.nodes[a]);
  return p;
}

Vec3 ContactTerm::tangent_cross(const VectorXd& x, int point) const {
  const Element& e = elements_[point_element_[point]];
  const PointShape& shape = shapes_[point];
  Vec3 x_xi = Vec3::Zero(), x_eta = Vec3::Zero();
  for (int a = 0; a < e.node_count; ++a) {
    x_xi += shape.d_xi[a] * node_position(x, e.nodes[a]);
    x_eta += shape.d_eta[a] * node_position(x, e.nodes[a]);
  }
  return x_xi.cross(x_eta);
}

std::vector<Vec3> ContactTerm::gauss_point_positions(const VectorXd& x) const {
  check_size(x);
  const int n = static_cast<int>(shapes_.size());
  std::vector<Vec3> positions(n);
#pragma omp parallel for schedule(static) if (n > kParallelPoints)
  for (int i = 0; i < n; ++i) positions[i] = position(x, i);
  return positions;
}

std::vector<Vec3> ContactTerm::gauss_point_normals(const VectorXd& x) const {
  check_size(x);
  const int n = static_cast<int>(shapes_.size());
  std::vector<Vec3> normals(n);
#pragma omp parallel for schedule(static) if (n > kParallelPoints)
  for (int i = 0; i < n; ++i) {
    const Vec3 c = tangent_cross(x, i);
    const double length = c.norm();
    normals[i] = length > 0.0 ? Vec3(c / length) : Vec3::Zero();
  }
  return normals;
}

bool ContactTerm::CandidateList::covers(const std::vector<Vec3>& y) const {
  if (origin.empty() || y.size() != origin.size()) return false;
  const double limit = skin * skin;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!((y[i] - origin[i]).squaredNorm() <= limit)) return false;  // NaN: not covered
  return true;
}

void ContactTerm::rebuild_candidates(const std::vector<Vec3>& y) {
  const double r_out = potential_.parameters().r_out;
  CandidateList& list = candidates_;
  if (!(candidate_skin_ > 0.0)) return;  // the list is off (and stays empty)
  list.skin = candidate_skin_;
  // Two points each within the skin of their origins and closer than R_out now had origins
  // closer than R_out + 2 skin.
  const double radius = r_out + 2.0 * list.skin;
  const SpatialHash hash(y, radius);
  const int n = static_cast<int>(y.size());
  list.origin = y;
  // Each pair is found (and its exclusions tested, which are symmetric) once, then listed
  // under both points; each point's partners in increasing order.
  std::vector<std::array<int, 2>> pairs;
  hash.for_each_pair_within(radius, [&](int i, int j, double) {
    if (passes_exclusions(i, j)) pairs.push_back({i, j});
  });
  list.begin.assign(n + 1, 0);
  for (const auto& [i, j] : pairs) {
    ++list.begin[i + 1];
    ++list.begin[j + 1];
  }
  for (int i = 0; i < n; ++i) list.begin[i + 1] += list.begin[i];
  list.partners.resize(list.begin[n]);
  std::vector<int> fill(list.begin.begin(), list.begin.end() - 1);
  for (const auto& [i, j] : pairs) {
    list.partners[fill[i]++] = j;
    list.partners[fill[j]++] = i;
  }
  for (int i = 0; i < n; ++i)
    std::sort(list.partners.begin() + list.begin[i], list.partners.begin() + list.begin[i + 1]);
}

std::optional<SpatialHash> ContactTerm::hash_unless_listed(const std::vector<Vec3>& y,
                                                           double cell) const {
  if (candidates_.covers(y)) return std::nullopt;
  return std::optional<SpatialHash>(std::in_place, y, cell);
}

template <class Visit>
void ContactTerm::for_each_partner_within(const std::vector<Vec3>& y,
                                          const std::optional<SpatialHash>& hash, int i,
                                          double radius, Visit&& visit) const {
  if (hash) {
    hash->for_each_within(y[i], radius, [&](int j, double squared) {
      if (passes_exclusions(i, j)) visit(j, squared);
    });
    return;
  }
  const double limit = radius * radius;
  for (int k = candidates_.begin[i]; k < candidates_.begin[i + 1]; ++k) {
    const int j = candidates_.partners[k];
    const double squared = (y[i] - y[j]).squaredNorm();
    if (squared < limit) visit(j, squared);
  }
}

void ContactTerm::update_state(const VectorXd& x) {
  std::vector<Vec3> y = gauss_point_positions(x);
  for (const Vec3& p : y) VP_CHECK(p.allFinite(), "accepted state is not finite");
  if (!candidates_.covers(y)) rebuild_candidates(y);
  solved_positions_ = std::move(accepted_positions_);
  solved_normals_ = std::move(accepted_normals_);
  solved_log_ = admitted_log_;
  accepted_normals_ = gauss_point_normals(x);
  accepted_positions_ = std::move(y);
  const bool elements = selection_ == ContactPairSelection::elements;
  admitted_partners_.assign(elements ? elements_.size() : gauss_points_.size(), {});
  admitted_log_.clear();
  if (elements) admit_facing_pairs(accepted_positions_, accepted_normals_);
  accepted_admissions_ = admitted_log_.size();
  admitted_before_last_ = accepted_admissions_;
}

bool ContactTerm::update_iterate(const VectorXd& x) {
  const std::vector<Vec3> y = gauss_point_positions(x);
  admitted_before_last_ = admitted_log_.size();
  for (const Vec3& p : y)
    if (!p.allFinite()) return false;
  if (!candidates_.covers(y)) rebuild_candidates(y);
  admit_facing_pairs(y, gauss_point_normals(x));
  return admitted_log_.size() > admitted_before_last_;
}

void ContactTerm::admit_facing_pairs(const std::vector<Vec3>& y, const std::vector<Vec3>& normals) {
  const double r_out = potential_.parameters().r_out;
  const bool elements = selection_ == ContactPairSelection::elements;
  const std::optional<SpatialHash> hash = hash_unless_listed(y, r_out);  // list off
  const int n = static_cast<int>(y.size());
  for (int i = 0; i < n; ++i)
    for_each_partner_within(y, hash, i, r_out, [&](int j, double) {
      if (j <= i || passes_filter(i, j) || !faces(y[i] - y[j], normals[i], normals[j])) return;
      const int a = elements ? point_element_[i] : i, b = elements ? point_element_[j] : j;
      admitted_partners_[a].push_back(b);
      admitted_partners_[b].push_back(a);
      admitted_log_.emplace_back(a, b);
    });
}

void ContactTerm::revert_iterate() {
  while (admitted_log_.size() > admitted_before_last_) {
    const auto [a, b] = admitted_log_.back();
    admitted_partners_[a].pop_back();
    admitted_partners_[b].pop_back();
    admitted_log_.pop_back();
  }
}

void ContactTerm::restart_increment() {
  admitted_before_last_ = accepted_admissions_;
  revert_iterate();
}

TermHistory ContactTerm::history() const {
  const bool updated = !solved_positions_.empty();  // else: the reference's, as accepted
  const std::vector<Vec3>& positions = updated ? solved_positions_ : accepted_positions_;
  const std::vector<Vec3>& normals = updated ? solved_normals_ : accepted_normals_;
  const std::vector<std::pair<int, int>>& log = updated ? solved_log_ : admitted_log_;
  TermHistory history;
  history.reals.reserve(6 * positions.size());
  for (const std::vector<Vec3>* points : {&positions, &normals})
    for (const Vec3& p : *points) history.reals.insert(history.reals.end(), p.data(), p.data() + 3);
  history.integers.reserve(1 + 2 * log.size());
  history.integers.push_back(selection_ == ContactPairSelection::elements ? 1 : 0);
  for (const auto& [a, b] : log) history.integers.insert(history.integers.end(), {a, b});
  return history;
}

void ContactTerm::restore_history(const TermHistory& history) {
  const std::size_t n = gauss_points_.size();
  const bool elements = selection_ == ContactPairSelection::elements;
  const int units = static_cast<int>(elements ? elements_.size() : n);
  const auto fail = [](const std::string& why) {
    throw ConfigError("start.history", "the contact term's history " + why);
  };
  if (history.reals.size() != 6 * n)
    fail("has " + std::to_string(history.reals.size()) + " numbers; this term's " +
         std::to_string(n) + " Gauss points need " + std::to_string(6 * n) +
         " (the start was solved on other contact surfaces: another valve, mesh or contact "
         "quadrature)");
  if (history.integers.empty() || history.integers.size() % 2 == 0)
    fail("has no selection and pairs");
  if (history.integers[0] != (elements ? 1 : 0))
    fail("is of the other pair selection ('" + std::string(elements ? "points" : "elements") +
         "')");
  for (std::size_t k = 1; k < history.integers.size(); ++k)
    if (history.integers[k] < 0 || history.integers[k] >= units)
      fail("admits unit " + std::to_string(history.integers[k]) + " of " + std::to_string(units));
  std::vector<Vec3> positions(n), normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    positions[i] = Vec3(history.reals[3 * i], history.reals[3 * i + 1], history.reals[3 * i + 2]);
    const std::size_t m = 3 * (n + i);
    normals[i] = Vec3(history.reals[m], history.reals[m + 1], history.reals[m + 2]);
  }
  accepted_positions_ = positions;
  accepted_normals_ = normals;
  admitted_partners_.assign(units, {});
  admitted_log_.clear();
  for (std::size_t k = 1; k + 1 < history.integers.size(); k += 2) {
    const int a = history.integers[k], b = history.integers[k + 1];
    admitted_partners_[a].push_back(b);
    admitted_partners_[b].push_back(a);
    admitted_log_.emplace_back(a, b);
  }
  accepted_admissions_ = admitted_log_.size();
  admitted_before_last_ = accepted_admissions_;
  solved_positions_ = std::move(positions);
  solved_normals_ = std::move(normals);
  solved_log_ = admitted_log_;
}

bool ContactTerm::admissible_pair(int i, int j) const {
  const int n = static_cast<int>(gauss_points_.size());
  VP_CHECK(i >= 0 && i < n && j >= 0 && j < n, "Gauss point index out of range");
  return admissible(i, j);
}

bool ContactTerm::passes_exclusions(int i, int j) const {
  const int element_i = point_element_[i], element_j = point_element_[j];
  if (element_i == element_j) return false;
  const Element& a = elements_[element_i];
  const Element& b = elements_[element_j];
  if (a.surface == b.surface && !self_contact_) return false;
  // The reference distance first: it rejects the neighbours on the same sheet, most of
  // the pairs a search meets, in one subtraction.
  const double mesh_size = std::max(a.size, b.size);
  if ((gauss_points_[i].reference_position - gauss_points_[j].reference_position).squaredNorm() <
      mesh_size * mesh_size)
    return false;
  return !share_node(a.nodes, a.node_count, b.nodes, b.node_count);
}

bool ContactTerm::faces(const Vec3& d, const Vec3& n_i, const Vec3& n_j) const {
  const double r = d.norm();
  const double bound = potential_.parameters().w_tol * r;
  return r > 0.0 && std::abs(d.dot(n_i)) >= bound && std::abs(d.dot(n_j)) >= bound;
}

bool ContactTerm::admitted(int a, int b) const {
  const std::vector<int>& partners = admitted_partners_[a];
  return std::find(partners.begin(), partners.end(), b) != partners.end();
}

bool ContactTerm::passes_filter(int i, int j) const {
  if (selection_ == ContactPairSelection::elements)
    return admitted(point_element_[i], point_element_[j]);
  return faces(accepted_positions_[i] - accepted_positions_[j], accepted_normals_[i],
               accepted_normals_[j]) ||
         admitted(i, j);
}

bool ContactTerm::admissible(int i, int j) const {
  return passes_exclusions(i, j) && passes_filter(i, j);
}

double ContactTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  VP_CHECK(grad == nullptr || grad->size() == x.size(), "gradient size differs from x");
  const std::vector<Vec3> y = gauss_point_positions(x);
  for (const Vec3& p : y)
    if (!p.allFinite()) return kInfinity;
  const double r_out = potential_.parameters().r_out;
  const std::optional<SpatialHash> hash = hash_unless_listed(y, r_out);
  const int element_count = static_cast<int>(elements_.size());
  std::vector<ElementResult> results(element_count);
  std::vector<Triplets> thread_triplets(hess ? omp_get_max_threads() : 0);

  // Each element visits every admissible partner of its own Gauss points and writes only
  // its own nodes' rows: gradient and the (own, own) Hessian blocks from all partners, the
  // (own, partner) blocks and their transposes only for partners of higher element index,
  // and the energy once per pair (partner of higher index).
#pragma omp parallel if (element_count > kParallelElements)
  {
    Triplets* triplets = hess ? &thread_triplets[omp_get_thread_num()] : nullptr;
    std::vector<int> slot_of_node(hess ? mesh_node_count_ : 0, -1);
    std::vector<int> partner_nodes;
    std::vector<std::array<Mat3, 4>> cross;  // per partner node: blocks with own nodes a
#pragma omp for schedule(static, 8)
    for (int ea = 0; ea < element_count; ++ea) {
      const Element& a = elements_[ea];
      ElementResult& result = results[ea];
      std::array<Mat3, 16> own{};  // (own a, own a') blocks, row-major a * 4 + a'
      if (hess) own.fill(Mat3::Zero());
      for (int i = a.first_point; i < a.first_point + a.point_count; ++i) {
        const std::array<double, 4>& n_i = shapes_[i].value;
        Mat3 point_hessian = Mat3::Zero();
        for_each_partner_within(y, hash, i, r_out, [&](int j, double) {
          if (!passes_filter(i, j)) return;
          const int eb = point_element_[j];
          const PairEnergy pair = contact_pair_energy(y[i] - y[j], potential_);
          const double w = gauss_points_[i].weight * gauss_points_[j].weight;
          if (eb > ea) result.energy += w * pair.value;
          if (!grad && !hess) return;
          for (int c = 0; c < a.node_count; ++c) result.gradient[c] += n_i[c] * w * pair.gradient;
          if (!hess) return;
          const Mat3 wh = w * pair.hessian;
          point_hessian += wh;
          if (eb < ea) return;
          const Element& b = elements_[eb];
          for (int c = 0; c < b.node_count; ++c) {
            const int node = b.nodes[c];
            if (slot_of_node[node] < 0) {
              slot_of_node[node] = static_cast<int>(partner_nodes.size());
              partner_nodes.push_back(node);
              cross.emplace_back();
              cross.back().fill(Mat3::Zero());
            }
            const double m_j = shapes_[j].value[c];
            std::array<Mat3, 4>& blocks = cross[slot_of_node[node]];
            for (int e = 0; e < a.node_count; ++e) blocks[e] -= (n_i[e] * m_j) * wh;
          }
        });
        if (hess)
          for (int c = 0; c < a.node_count; ++c)
            for (int e = 0; e < a.node_count; ++e)
              own[4 * c + e] += (n_i[c] * n_i[e]) * point_hessian;
      }
      if (!hess) continue;
      for (int c = 0; c < a.node_count; ++c)
        for (int e = 0; e < a.node_count; ++e)
          add_block(a.nodes[c], a.nodes[e], own[4 * c + e], triplets);
      for (std::size_t k = 0; k < partner_nodes.size(); ++k) {
        for (int e = 0; e < a.node_count; ++e) {
          add_block(a.nodes[e], partner_nodes[k], cross[k][e], triplets);
          add_block(partner_nodes[k], a.nodes[e], cross[k][e].transpose(), triplets);
        }
        slot_of_node[partner_nodes[k]] = -1;
      }
      partner_nodes.clear();
      cross.clear();
    }
  }

  double total = 0.0;
  for (const ElementResult& result : results) total += result.energy;
  if (!std::isfinite(total)) return kInfinity;
  if (grad)
    for (int ea = 0; ea < element_count; ++ea)
      for (int c = 0; c < elements_[ea].node_count; ++c)
        grad->segment<3>(3 * elements_[ea].nodes[c]) += results[ea].gradient[c];
  if (hess)
    for (const Triplets& t : thread_triplets) hess->insert(hess->end(), t.begin(), t.end());
  return total;
}

double ContactTerm::max_step(const VectorXd& x0, const VectorXd& x1) const {
  const std::vector<Vec3> y0 = gauss_point_positions(x0);
  const std::vector<Vec3> y1 = gauss_point_positions(x1);
  const std::vector<Vec3> n0 = gauss_point_normals(x0);
  const std::vector<Vec3> n1 = gauss_point_normals(x1);
  const int n = static_cast<int>(y0.size());
  std::vector<Vec3> midpoints(n);
  std::vector<double> moves(n);
  double largest_move = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!y0[i].allFinite() || !y1[i].allFinite()) return 1.0;  // evaluate() rejects it
    midpoints[i] = 0.5 * (y0[i] + y1[i]);
    moves[i] = (y1[i] - y0[i]).norm();
    largest_move = std::max(largest_move, moves[i]);
  }
  if (largest_move == 0.0) return 1.0;
  const double r_out = potential_.parameters().r_out;
  const double eta = step_distance_fraction;
  const double w_tol = potential_.parameters().w_tol;

  // Pairs the limit watches: the admissible ones, and those that face each other at x0 or
  // x1, which update_iterate admits as soon as they come within R_out.
  auto limited = [&](int i, int j) {
    return passes_exclusions(i, j) &&
           (passes_filter(i, j) || faces(y0[i] - y0[j], n0[i], n0[j]) ||
            faces(y1[i] - y1[j], n1[i], n1[j]));
  };

  // Whether the pair comes within R_out on the step (pair_limit is 1 otherwise): the cheap
  // test, run before the exclusions and normal tests.
  auto approaches = [&](int i, int j) {
    const Vec3 d0 = y0[i] - y0[j];
    const Vec3 motion = (y1[i] - y0[i]) - (y1[j] - y0[j]);
    const double a = motion.squaredNorm();
    const double t = a > 0.0 ? std::clamp(-d0.dot(motion) / a, 0.0, 1.0) : 0.0;
    return (d0 + t * motion).squaredNorm() < r_out * r_out;
  };

  // The cap of one candidate pair (1 when it does not limit); symmetric in i and j.
  auto pair_limit = [&](int i, int j) {
    double alpha = 1.0;
    const Vec3 d0 = y0[i] - y0[j];
    const Vec3 motion = (y1[i] - y0[i]) - (y1[j] - y0[j]);
    const double a = motion.squaredNorm();
    const double r0 = d0.norm();
    if (a == 0.0 || r0 == 0.0) return alpha;
    const double closest_time = std::clamp(-d0.dot(motion) / a, 0.0, 1.0);
    const double closest = (d0 + closest_time * motion).norm();
    if (closest >= r_out) return alpha;
    // (a) |d0 + t D| >= floor: first root of a t^2 + b t + c = 0 (b < 0 when closing).
    const double distance_floor = eta * std::min(r0, r_out);
    if (closest < distance_floor) {
      const double b = 2.0 * d0.dot(motion);
      const double c = r0 * r0 - distance_floor * distance_floor;
      const double discriminant = std::max(b * b - 4.0 * a * c, 0.0);
      alpha = std::min(alpha, 2.0 * c / (-b + std::sqrt(discriminant)));
    }
    // (b) crossing of either point's tangent plane near the other point.
    for (const Vec3& normal : {n0[j], n0[i]}) {
      const double g0 = d0.dot(normal);
      // Only a pair that faces the plane (within the normal test's cone) can tunnel
      // through it; an oblique pair crossing it moves sideways past the point, and
      // capping it would stall Newton (the cap shrinks with g0 at every iteration).
      if (std::abs(g0) < w_tol * r0) continue;
      const double g1 = (d0 + motion).dot(normal);
      if (!((g0 > 0.0 && g1 < 0.0) || (g0 < 0.0 && g1 > 0.0))) continue;
      const double crossing = g0 / (g0 - g1);
      if ((d0 + crossing * motion).norm() < r_out) alpha = std::min(alpha, eta * crossing);
    }
    return alpha;
  };

  // Points within the candidate list's skin at both ends of the step ("listed") stay
  // within it all along the straight step (the distance to the origin is convex along it),
  // so every pair of two listed points that comes within R_out on the step is in the list.
  std::vector<char> listed(n, 0);
  int unlisted = n;
  if (static_cast<int>(candidates_.origin.size()) == n) {
    const double skin_squared = candidates_.skin * candidates_.skin;
    for (int i = 0; i < n; ++i) {
      listed[i] = (y0[i] - candidates_.origin[i]).squaredNorm() <= skin_squared &&
                  (y1[i] - candidates_.origin[i]).squaredNorm() <= skin_squared;
      unlisted -= listed[i];
    }
  }
  const bool use_list = unlisted <= n / 10;

  // The other pairs by a broad phase on step midpoints. Two points whose distance falls
  // below R_out somewhere on the step have |m_i - m_j| < R_out + (|D_i| + |D_j|) / 2 (D the
  // displacements). One search radius for all, R_out + the largest move, makes a few fast
  // points (a free edge swinging by millimetres in an early Newton step) inflate every query
  // to thousands of candidates; so the "slow" points share a grid of cell R_out + s (s their
  // largest move) and the "fast" ones search with their own radius: against the slow ones
  // R_out + (|D_f| + s) / 2, against each other R_out + (|D_f| + the largest) / 2. With the
  // list, the slow points are the listed ones (and their pairs come from the list); without
  // it, the slowest 90 %.
  std::vector<char> fast(n, 0);
  double slow_move = 0.0;
  if (use_list) {
    for (int i = 0; i < n; ++i) {
      fast[i] = !listed[i];
      if (listed[i]) slow_move = std::max(slow_move, moves[i]);
    }
  } else {
    std::vector<double> sorted_moves = moves;
    const auto percentile = sorted_moves.begin() + (9 * (n - 1)) / 10;
    std::nth_element(sorted_moves.begin(), percentile, sorted_moves.end());
    slow_move = *percentile;
    for (int i = 0; i < n; ++i) fast[i] = moves[i] > slow_move;
  }
  std::vector<int> fast_points;
  for (int i = 0; i < n; ++i)
    if (fast[i]) fast_points.push_back(i);
  const int fast_count = static_cast<int>(fast_points.size());
  const double slow_radius = r_out + slow_move;
  std::optional<SpatialHash> hash;
  if (!use_list || fast_count > 0) hash.emplace(midpoints, slow_radius);
  double alpha = 1.0;
  if (use_list) {
#pragma omp parallel for schedule(static, 64) reduction(min : alpha) if (n > kParallelPoints)
    for (int i = 0; i < n; ++i) {
      if (fast[i]) continue;
      const int ea = point_element_[i];
      for (int k = candidates_.begin[i]; k < candidates_.begin[i + 1]; ++k) {
        const int j = candidates_.partners[k];
        if (fast[j] || point_element_[j] <= ea || !approaches(i, j)) continue;
        if (!(passes_filter(i, j) || faces(y0[i] - y0[j], n0[i], n0[j]) ||
              faces(y1[i] - y1[j], n1[i], n1[j])))
          continue;
        alpha = std::min(alpha, pair_limit(i, j));
      }
    }
  } else {
#pragma omp parallel for schedule(static, 64) reduction(min : alpha) if (n > kParallelPoints)
    for (int i = 0; i < n; ++i) {
      if (fast[i]) continue;
      const int ea = point_element_[i];
      hash->for_each_within(midpoints[i], slow_radius, [&](int j, double) {
        if (fast[j] || point_element_[j] <= ea || !approaches(i, j) || !limited(i, j)) return;
        alpha = std::min(alpha, pair_limit(i, j));
      });
    }
  }
  if (fast_count == 0) return std::clamp(alpha, std::numeric_limits<double>::min(), 1.0);
  std::vector<Vec3> fast_midpoints;
  for (const int f : fast_points) fast_midpoints.push_back(midpoints[f]);
  const SpatialHash fast_hash(fast_midpoints, r_out + largest_move);
#pragma omp parallel for schedule(dynamic, 8) reduction(min : alpha) if (fast_count > 256)
  for (int k = 0; k < fast_count; ++k) {
    const int f = fast_points[k];
    const int ef = point_element_[f];
    hash->for_each_within_any(midpoints[f], r_out + 0.5 * (moves[f] + slow_move),
                              [&](int j, double) {
                                if (fast[j] || !approaches(f, j) || !limited(f, j)) return;
                                alpha = std::min(alpha, pair_limit(f, j));
                              });
    fast_hash.for_each_within(midpoints[f], r_out + 0.5 * (moves[f] + largest_move),
                              [&](int l, double) {
                                const int g = fast_points[l];
                                if (point_element_[g] <= ef || !approaches(f, g) || !limited(f, g))
                                  return;
                                alpha = std::min(alpha, pair_limit(f, g));
                              });
  }
  return std::clamp(alpha, std::numeric_limits<double>::min(), 1.0);
}

std::vector<ContactPointTraction> ContactTerm::contact_tractions(const VectorXd& x) const {
  const std::vector<Vec3> y = gauss_point_positions(x);
  const int n = static_cast<int>(y.size());
  std::vector<ContactPointTraction> out(n);
  for (const Vec3& p : y) VP_CHECK(p.allFinite(), "contact tractions at a non-finite state");
  const double r_out = potential_.parameters().r_out;
  const SpatialHash hash(y, r_out);
#pragma omp parallel for schedule(static, 64) if (n > kParallelPoints)
  for (int i = 0; i < n; ++i) {
    ContactPointTraction& t = out[i];
    t.element = gauss_points_[i].element;
    t.surface = gauss_points_[i].surface;
    t.reference_area = gauss_points_[i].weight;
    t.area = shapes_[i].gauss_weight * tangent_cross(x, i).norm();
    hash.for_each_within(y[i], r_out, [&](int j, double squared) {
      if (!admissible(i, j)) return;
      const double r = std::sqrt(squared);
      if (!(r > 0.0)) return;
      t.traction += potential_.force(r) * gauss_points_[j].weight / r * (y[i] - y[j]);
    });
    t.magnitude = t.traction.norm();
  }
  return out;
}

std::vector<ContactPair> ContactTerm::active_pairs(const VectorXd& x) const {
  const std::vector<Vec3> y = gauss_point_positions(x);
  for (const Vec3& p : y) VP_CHECK(p.allFinite(), "contact pairs at a non-finite state");
  const double r_out = potential_.parameters().r_out;
  const SpatialHash hash(y, r_out);
  std::vector<ContactPair> pairs;
  for (int i = 0; i < static_cast<int>(y.size()); ++i)
    hash.for_each_within(y[i], r_out, [&](int j, double squared) {
      if (point_element_[j] > point_element_[i] && admissible(i, j))
        pairs.push_back({i, j, std::sqrt(squared)});
    });
  std::sort(pairs.begin(), pairs.end(), [](const ContactPair& p, const ContactPair& q) {
    return p.first != q.first ? p.first < q.first : p.second < q.second;
  });
  return pairs;
}

double contact_area(const std::vector<ContactPointTraction>& tractions,
                    const std::vector<int>& surfaces) {
  double area = 0.0;
  for (const ContactPointTraction& t : tractions) {
    if (t.magnitude == 0.0) continue;
    if (!surfaces.empty() &&
        std::find(surfaces.begin(), surfaces.end(), t.surface) == surfaces.end())
      continue;
    area += t.area;
  }
  return area;
}

std::vector<std::vector<int>> contact_surfaces_from_sets(const Mesh& mesh,
                                                         const std::vector<std::string>& names) {
  if (names.empty()) {
    std::vector<int> all(mesh.shells.size());
    for (std::size_t e = 0; e < all.size(); ++e) all[e] = static_cast<int>(e);
    return {all};
  }
  std::vector<std::vector<int>> surfaces;
  for (const std::string& name : names) {
    auto it = mesh.shell_sets.find(name);
    if (it == mesh.shell_sets.end())
      throw ConfigError("contact.surfaces", "unknown shell set '" + name + "'");
    surfaces.push_back(it->second);
  }
  return surfaces;
}

}  // namespace valveplan::fem
