// Follower pressure kernels and term (formulas in the header).
#include "fem/terms/pressure_term.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "fem/core/check.hpp"
#include "fem/terms/stencil_assembly.hpp"

namespace valveplan::fem {
namespace {

Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Bilinear shape functions N_a and derivatives at (xi, eta) on [-1, 1]^2, nodes
/// (-1,-1), (1,-1), (1,1), (-1,1).
struct QuadShape {
  Eigen::Vector4d value, d_xi, d_eta;
  QuadShape(double xi, double eta) {
    constexpr double node_xi[4] = {-1.0, 1.0, 1.0, -1.0};
    constexpr double node_eta[4] = {-1.0, -1.0, 1.0, 1.0};
    for (int a = 0; a < 4; ++a) {
      value[a] = 0.25 * (1.0 + node_xi[a] * xi) * (1.0 + node_eta[a] * eta);
      d_xi[a] = 0.25 * node_xi[a] * (1.0 + node_eta[a] * eta);
      d_eta[a] = 0.25 * node_eta[a] * (1.0 + node_xi[a] * xi);
    }
  }
};

template <int N>
Eigen::Matrix<double, 3, N> gather(const VectorXd& x, const std::array<int, N>& nodes) {
  Eigen::Matrix<double, 3, N> positions;
  for (int a = 0; a < N; ++a) positions.col(a) = x.segment<3>(3 * nodes[a]);
  return positions;
}

/// Sums -p V and adds -f, -df/dx over one element family; `hess` is a Triplets* or a
/// (HessianScatter, first triplet index) pair, as assemble_stencils takes them.
template <int N, class Kernel, class... HessianOutput>
double assemble_family(const std::vector<std::array<int, N>>& elements, const VectorXd& x,
                       double pressure, const Kernel& element_kernel, VectorXd* grad,
                       const HessianOutput&... hess) {
  const auto nodes_of = [&](int i) { return elements[i]; };
  const auto kernel = [&](int i, Eigen::Matrix<double, 3 * N, 1>* g,
                          Eigen::Matrix<double, 3 * N, 3 * N>* h) {
    const double volume = element_kernel(gather<N>(x, elements[i]), pressure, g, h);
    if (g) *g = -*g;
    if (h) *h = -*h;
    return -pressure * volume;
  };
  return assemble_stencils<N>(static_cast<int>(elements.size()), nodes_of, kernel, grad, hess...);
}

}  // namespace

double triangle_pressure(const Eigen::Matrix<double, 3, 3>& positions, double pressure,
                         Eigen::Matrix<double, 9, 1>* force,
                         Eigen::Matrix<double, 9, 9>* jacobian) {
  const Vec3 x0 = positions.col(0), x1 = positions.col(1), x2 = positions.col(2);
  if (force) {
    const Vec3 f = pressure / 6.0 * (x1 - x0).cross(x2 - x0);
    for (int a = 0; a < 3; ++a) force->segment<3>(3 * a) = f;
  }
  if (jacobian) {
    const Mat3 d0 = pressure / 6.0 * cross_matrix(x2 - x1);
    const Mat3 d1 = -pressure / 6.0 * cross_matrix(x2 - x0);
    const Mat3 d2 = pressure / 6.0 * cross_matrix(x1 - x0);
    for (int a = 0; a < 3; ++a) {
      jacobian->block<3, 3>(3 * a, 0) = d0;
      jacobian->block<3, 3>(3 * a, 3) = d1;
      jacobian->block<3, 3>(3 * a, 6) = d2;
    }
  }
  return x0.dot(x1.cross(x2)) / 6.0;
}

double quad_pressure(const Eigen::Matrix<double, 3, 4>& positions, double pressure,
                     Eigen::Matrix<double, 12, 1>* force, Eigen::Matrix<double, 12, 12>* jacobian) {
  const double g = 1.0 / std::sqrt(3.0);
  const double points[4][2] = {{-g, -g}, {g, -g}, {g, g}, {-g, g}};
  if (force) force->setZero();
  if (jacobian) jacobian->setZero();
  double volume = 0.0;
  for (const auto& point : points) {
    const QuadShape shape(point[0], point[1]);
    const Vec3 x = positions * shape.value;
    const Vec3 x_xi = positions * shape.d_xi;
    const Vec3 x_eta = positions * shape.d_eta;
    const Vec3 n = x_xi.cross(x_eta);
    volume += x.dot(n) / 3.0;
    if (force)
      for (int a = 0; a < 4; ++a) force->segment<3>(3 * a) += pressure * shape.value[a] * n;
    if (jacobian) {
      const Mat3 xi_cross = cross_matrix(x_xi);
      const Mat3 eta_cross = cross_matrix(x_eta);
      for (int b = 0; b < 4; ++b) {
        const Mat3 dn = shape.d_eta[b] * xi_cross - shape.d_xi[b] * eta_cross;
        for (int a = 0; a < 4; ++a)
          jacobian->block<3, 3>(3 * a, 3 * b) += pressure * shape.value[a] * dn;
      }
    }
  }
  return volume;
}

PressureTerm::PressureTerm(const Mesh& mesh, const std::vector<int>& shell_indices, double pressure)
    : pressure_(pressure) {
  if (!std::isfinite(pressure)) throw ConfigError("pressure.value", "must be finite [MPa]");
  for (int index : shell_indices) {
    const std::string key = "pressure.shells[" + std::to_string(index) + "]";
    if (index < 0 || index >= static_cast<int>(mesh.shells.size()))
      throw ConfigError(key,
                        "shell index out of range [0, " + std::to_string(mesh.shells.size()) + ")");
    const ShellElement& element = mesh.shells[index];
    for (int a = 0; a < element.node_count(); ++a) {
      if (element.nodes[a] < 0 || element.nodes[a] >= mesh.node_count())
        throw ConfigError(key, "node index " + std::to_string(element.nodes[a]) + " out of range");
      largest_node_ = std::max(largest_node_, element.nodes[a]);
    }
    if (element.is_quad())
      quads_.push_back(element.nodes);
    else
      triangles_.push_back({element.nodes[0], element.nodes[1], element.nodes[2]});
  }
}

double PressureTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the surface");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  return assemble_family<3>(triangles_, x, pressure_, triangle_pressure, grad, hess) +
         assemble_family<4>(quads_, x, pressure_, quad_pressure, grad, hess);
}

double PressureTerm::evaluate_scatter(const VectorXd& x, VectorXd* grad,
                                      const HessianScatter& hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the surface");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  const std::size_t quads_first = triangles_.size() * 81;  // triangles' 9 x 9 triplets first
  return assemble_family<3>(triangles_, x, pressure_, triangle_pressure, grad, hess,
                            std::size_t{0}) +
         assemble_family<4>(quads_, x, pressure_, quad_pressure, grad, hess, quads_first);
}

void PressureTerm::hessian_blocks(HessianBlocks* blocks) const {
  for (const auto& t : triangles_) blocks->add(node_dofs<3>(t));
  for (const auto& q : quads_) blocks->add(node_dofs<4>(q));
}

VectorXd PressureTerm::nodal_forces(const VectorXd& x) const {
  VectorXd residual = VectorXd::Zero(x.size());
  evaluate(x, &residual, nullptr);
  return -residual;
}

double PressureTerm::volume(const VectorXd& x) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the surface");
  double total = 0.0;
  for (const auto& t : triangles_)
    total += triangle_pressure(gather<3>(x, t), 0.0, nullptr, nullptr);
  for (const auto& q : quads_) total += quad_pressure(gather<4>(x, q), 0.0, nullptr, nullptr);
  return total;
}

}  // namespace valveplan::fem
