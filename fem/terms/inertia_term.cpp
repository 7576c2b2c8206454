// Pseudo-inertia term and lumped masses (formulas in the header).
#include "fem/terms/inertia_term.hpp"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "fem/core/check.hpp"

namespace valveplan::fem {

VectorXd lumped_nodal_masses(const Mesh& mesh, const std::vector<int>& shell_indices,
                             double thickness, double density) {
  if (!(thickness > 0.0)) throw ConfigError("inertia.thickness", "must be > 0 [mm]");
  if (!(density > 0.0)) throw ConfigError("inertia.density", "must be > 0 [tonne/mm^3]");
  VectorXd masses = VectorXd::Zero(mesh.node_count());
  const double per_area = density * thickness;
  const double g = 1.0 / std::sqrt(3.0);
  const double points[4][2] = {{-g, -g}, {g, -g}, {g, g}, {-g, g}};
  constexpr double node_xi[4] = {-1.0, 1.0, 1.0, -1.0};
  constexpr double node_eta[4] = {-1.0, -1.0, 1.0, 1.0};
  for (int index : shell_indices) {
    const std::string key = "inertia.shells[" + std::to_string(index) + "]";
    if (index < 0 || index >= static_cast<int>(mesh.shells.size()))
      throw ConfigError(key, "shell index out of range");
    const ShellElement& element = mesh.shells[index];
    for (int a = 0; a < element.node_count(); ++a)
      if (element.nodes[a] < 0 || element.nodes[a] >= mesh.node_count())
        throw ConfigError(key, "node index out of range");
    const auto p = [&](int a) { return mesh.nodes[element.nodes[a]]; };
    if (!element.is_quad()) {
      const double area = 0.5 * (p(1) - p(0)).cross(p(2) - p(0)).norm();
      for (int a = 0; a < 3; ++a) masses[element.nodes[a]] += per_area * area / 3.0;
      continue;
    }
    for (const auto& point : points) {
      Vec3 x_xi = Vec3::Zero(), x_eta = Vec3::Zero();
      double shape[4];
      for (int a = 0; a < 4; ++a) {
        shape[a] = 0.25 * (1.0 + node_xi[a] * point[0]) * (1.0 + node_eta[a] * point[1]);
        x_xi += 0.25 * node_xi[a] * (1.0 + node_eta[a] * point[1]) * p(a);
        x_eta += 0.25 * node_eta[a] * (1.0 + node_xi[a] * point[0]) * p(a);
      }
      const double area_element = x_xi.cross(x_eta).norm();
      for (int a = 0; a < 4; ++a) masses[element.nodes[a]] += per_area * shape[a] * area_element;
    }
  }
  return masses;
}

VectorXd dof_masses_from_nodal(const VectorXd& nodal_masses) {
  VectorXd out(3 * nodal_masses.size());
  for (int a = 0; a < nodal_masses.size(); ++a) out.segment<3>(3 * a).setConstant(nodal_masses[a]);
  return out;
}

VectorXd implicit_euler_anchor(const VectorXd& previous_positions,
                               const VectorXd& previous_velocities, double time_step) {
  VP_CHECK(previous_positions.size() == previous_velocities.size(),
           "positions and velocities differ in size");
  return previous_positions + time_step * previous_velocities;
}

InertiaTerm::InertiaTerm(VectorXd dof_masses, double time_step, VectorXd anchor)
    : dof_masses_(std::move(dof_masses)) {
  for (int i = 0; i < dof_masses_.size(); ++i)
    if (!(dof_masses_[i] >= 0.0) || !std::isfinite(dof_masses_[i]))
      throw ConfigError("inertia.masses[" + std::to_string(i) + "]",
                        "must be finite and >= 0 [tonne]");
  set_time_step(time_step);
  set_anchor(anchor);
}

void InertiaTerm::set_anchor(const VectorXd& anchor) {
  if (anchor.size() < dof_masses_.size())
    throw ConfigError("inertia.anchor", "has " + std::to_string(anchor.size()) +
                                            " entries, needs " +
                                            std::to_string(dof_masses_.size()));
  anchor_ = anchor.head(dof_masses_.size());
}

void InertiaTerm::set_time_step(double time_step) {
  if (!(time_step > 0.0) || !std::isfinite(time_step))
    throw ConfigError("inertia.time_step", "must be finite and > 0 [s]");
  time_step_ = time_step;
}

double InertiaTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  const Eigen::Index n = dof_masses_.size();
  VP_CHECK(x.size() >= n, "DOF vector shorter than the mass vector");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  const double scale = 1.0 / (time_step_ * time_step_);
  const VectorXd difference = x.head(n) - anchor_;
  if (grad) grad->head(n) += scale * dof_masses_.cwiseProduct(difference);
  if (hess) {
    hess->reserve(hess->size() + n);
    for (Eigen::Index i = 0; i < n; ++i)  // zero masses too: a fixed sparsity pattern
      hess->emplace_back(static_cast<int>(i), static_cast<int>(i), scale * dof_masses_[i]);
  }
  return 0.5 * scale * difference.dot(dof_masses_.cwiseProduct(difference));
}

void InertiaTerm::hessian_blocks(HessianBlocks* blocks) const {
  for (Eigen::Index i = 0; i < dof_masses_.size(); ++i)
    blocks->add(std::array<int, 1>{static_cast<int>(i)});
}

double InertiaTerm::evaluate_scatter(const VectorXd& x, VectorXd* grad,
                                     const HessianScatter& hess) const {
  const Eigen::Index n = dof_masses_.size();
  VP_CHECK(x.size() >= n, "DOF vector shorter than the mass vector");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  const double scale = 1.0 / (time_step_ * time_step_);
  const VectorXd difference = x.head(n) - anchor_;
  if (grad) grad->head(n) += scale * dof_masses_.cwiseProduct(difference);
  for (Eigen::Index i = 0; i < n; ++i)
    hess.add(static_cast<std::size_t>(i), scale * dof_masses_[i]);
  return 0.5 * scale * difference.dot(dof_masses_.cwiseProduct(difference));
}

}  // namespace valveplan::fem
