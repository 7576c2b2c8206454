// Two-node spring laws, kernel and term (formulas in the header).
#include "fem/terms/spring_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fem/core/check.hpp"
#include "fem/terms/stencil_assembly.hpp"

namespace valveplan::fem {
namespace {

std::string spring_key(int index, const char* field) {
  return "springs[" + std::to_string(index) + "]." + field;
}

Spring resolve(const Mesh& mesh, int index, const SpringParameters& parameters) {
  if (index < 0 || index >= static_cast<int>(mesh.springs.size()))
    throw ConfigError("springs[" + std::to_string(index) + "]",
                      "spring index out of range [0, " + std::to_string(mesh.springs.size()) + ")");
  parameters.validate();
  Spring spring;
  spring.nodes = mesh.springs[index];
  for (int node : spring.nodes)
    if (node < 0 || node >= mesh.node_count())
      throw ConfigError(spring_key(index, "nodes"),
                        "node index " + std::to_string(node) + " out of range");
  spring.law = parameters.law;
  spring.stiffness = parameters.stiffness;
  spring.slack = parameters.slack;
  spring.rest_length = parameters.rest_length.value_or(
      (mesh.nodes[spring.nodes[1]] - mesh.nodes[spring.nodes[0]]).norm());
  return spring;
}

}  // namespace

void SpringParameters::validate() const {
  if (!(stiffness >= 0.0)) throw ConfigError("springs.stiffness", "must be >= 0 [N/mm]");
  if (!(slack >= 0.0)) throw ConfigError("springs.slack", "must be >= 0 [mm]");
  if (law == SpringLaw::linear && slack != 0.0)
    throw ConfigError("springs.slack", "must be 0 for the linear law (tension-only only)");
  if (rest_length && !(*rest_length >= 0.0))
    throw ConfigError("springs.rest_length", "must be >= 0 [mm]");
}

double spring_law(const Spring& spring, double length, SpringForce* force) {
  const double k = spring.stiffness;
  double stretch = length - spring.rest_length;
  bool active = true;
  if (spring.law == SpringLaw::tension_only) {
    stretch -= spring.slack;
    active = stretch > 0.0;
    if (!active) stretch = 0.0;
  }
  if (force) {
    force->tension = k * stretch;
    force->stiffness = active ? k : 0.0;
  }
  return 0.5 * k * stretch * stretch;
}

double spring_energy(const Vec3& position_a, const Vec3& position_b, const Spring& spring,
                     Eigen::Matrix<double, 6, 1>* gradient, Eigen::Matrix<double, 6, 6>* hessian) {
  const Vec3 d = position_b - position_a;
  const double length = d.norm();
  SpringForce force;
  const double energy = spring_law(spring, length, &force);
  if (!gradient && !hessian) return energy;

  Vec3 direction = Vec3::Zero();
  Mat3 k_block = force.stiffness * Mat3::Identity();
  if (length > 0.0) {
    direction = d / length;
    const Mat3 axial = direction * direction.transpose();
    k_block = force.stiffness * axial + (force.tension / length) * (Mat3::Identity() - axial);
  }
  if (gradient) {
    const Vec3 f = force.tension * direction;
    gradient->head<3>() = -f;
    gradient->tail<3>() = f;
  }
  if (hessian) {
    hessian->topLeftCorner<3, 3>() = k_block;
    hessian->topRightCorner<3, 3>() = -k_block;
    hessian->bottomLeftCorner<3, 3>() = -k_block;
    hessian->bottomRightCorner<3, 3>() = k_block;
  }
  return energy;
}

namespace {

/// Sums the springs; `hess` is a Triplets* or a (HessianScatter, first triplet index) pair,
/// as assemble_stencils takes them.
template <class... HessianOutput>
double sum_springs(const std::vector<Spring>& springs, const VectorXd& x, VectorXd* grad,
                   const HessianOutput&... hess) {
  const auto nodes_of = [&](int i) { return springs[i].nodes; };
  const auto kernel = [&](int i, Eigen::Matrix<double, 6, 1>* g, Eigen::Matrix<double, 6, 6>* h) {
    const Spring& spring = springs[i];
    return spring_energy(x.segment<3>(3 * spring.nodes[0]), x.segment<3>(3 * spring.nodes[1]),
                         spring, g, h);
  };
  return assemble_stencils<2>(static_cast<int>(springs.size()), nodes_of, kernel, grad, hess...);
}

}  // namespace

SpringTerm::SpringTerm(const Mesh& mesh, const std::vector<int>& spring_indices,
                       const SpringParameters& parameters)
    : SpringTerm(mesh, spring_indices,
                 std::vector<SpringParameters>(spring_indices.size(), parameters)) {}

SpringTerm::SpringTerm(const Mesh& mesh, const std::vector<int>& spring_indices,
                       const std::vector<SpringParameters>& parameters) {
  if (parameters.size() != spring_indices.size())
    throw ConfigError("springs", "got " + std::to_string(parameters.size()) +
                                     " parameter sets for " +
                                     std::to_string(spring_indices.size()) + " springs");
  springs_.reserve(spring_indices.size());
  for (size_t s = 0; s < spring_indices.size(); ++s)
    springs_.push_back(resolve(mesh, spring_indices[s], parameters[s]));
  for (const Spring& spring : springs_)
    largest_node_ = std::max({largest_node_, spring.nodes[0], spring.nodes[1]});
}

SpringTerm::SpringTerm(std::vector<Spring> springs) : springs_(std::move(springs)) {
  for (size_t s = 0; s < springs_.size(); ++s) {
    const Spring& spring = springs_[s];
    const int index = static_cast<int>(s);
    if (spring.nodes[0] < 0 || spring.nodes[1] < 0)
      throw ConfigError(spring_key(index, "nodes"), "negative node index");
    if (!(spring.stiffness >= 0.0))
      throw ConfigError(spring_key(index, "stiffness"), "must be >= 0 [N/mm]");
    if (!(spring.rest_length >= 0.0))
      throw ConfigError(spring_key(index, "rest_length"), "must be >= 0 [mm]");
    if (!(spring.slack >= 0.0) || (spring.law == SpringLaw::linear && spring.slack != 0.0))
      throw ConfigError(spring_key(index, "slack"), "must be >= 0, and 0 for the linear law [mm]");
    largest_node_ = std::max({largest_node_, spring.nodes[0], spring.nodes[1]});
  }
}

double SpringTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the springs");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  return sum_springs(springs_, x, grad, hess);
}

double SpringTerm::evaluate_scatter(const VectorXd& x, VectorXd* grad,
                                    const HessianScatter& hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the springs");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  return sum_springs(springs_, x, grad, hess, std::size_t{0});
}

void SpringTerm::hessian_blocks(HessianBlocks* blocks) const {
  for (const Spring& spring : springs_) blocks->add(node_dofs<2>(spring.nodes));
}

std::vector<double> SpringTerm::lengths(const VectorXd& x) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the springs");
  std::vector<double> out;
  out.reserve(springs_.size());
  for (const Spring& spring : springs_)
    out.push_back((x.segment<3>(3 * spring.nodes[1]) - x.segment<3>(3 * spring.nodes[0])).norm());
  return out;
}

std::vector<double> SpringTerm::tensions(const VectorXd& x) const {
  const std::vector<double> current = lengths(x);
  std::vector<double> out(springs_.size());
  for (size_t s = 0; s < springs_.size(); ++s) {
    SpringForce force;
    spring_law(springs_[s], current[s], &force);
    out[s] = force.tension;
  }
  return out;
}

void SpringTerm::set_stiffness(int index, double stiffness) {
  VP_CHECK(index >= 0 && index < static_cast<int>(springs_.size()), "spring index out of range");
  if (!(stiffness >= 0.0)) throw ConfigError(spring_key(index, "stiffness"), "must be >= 0 [N/mm]");
  springs_[index].stiffness = stiffness;
}

}  // namespace valveplan::fem
