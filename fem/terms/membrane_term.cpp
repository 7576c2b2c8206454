// Membrane term: reference geometry, the per-element kernel and the parallel global sum
// (see the header for the formulation).
#include "fem/terms/membrane_term.hpp"

#include <omp.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Below this many elements the OpenMP team costs more than it saves.
constexpr int kParallelElementThreshold = 64;

/// [∂N_a/∂ξ, ∂N_a/∂η] of the bilinear quad, nodes at (−1,−1), (1,−1), (1,1), (−1,1).
Eigen::Matrix<double, 4, 2> quad_parent_gradients(double xi, double eta) {
  constexpr double node_xi[4] = {-1.0, 1.0, 1.0, -1.0};
  constexpr double node_eta[4] = {-1.0, -1.0, 1.0, 1.0};
  Eigen::Matrix<double, 4, 2> gradients;
  for (int a = 0; a < 4; ++a) {
    gradients(a, 0) = 0.25 * node_xi[a] * (1.0 + node_eta[a] * eta);
    gradients(a, 1) = 0.25 * node_eta[a] * (1.0 + node_xi[a] * xi);
  }
  return gradients;
}

/// [∂N_a/∂ξ, ∂N_a/∂η] of the linear triangle N = (1 − ξ − η, ξ, η).
Eigen::Matrix<double, 3, 2> triangle_parent_gradients() {
  Eigen::Matrix<double, 3, 2> gradients;
  gradients << -1.0, -1.0, 1.0, 0.0, 0.0, 1.0;
  return gradients;
}

template <int NodeCount>
MembraneGaussPoint<NodeCount> gauss_point(const ElementPositions<NodeCount>& reference,
                                          const Eigen::Matrix<double, NodeCount, 2>& parent,
                                          double gauss_weight) {
  MembraneGaussPoint<NodeCount> point;
  const Vec3 tangent_xi = reference * parent.col(0);
  const Vec3 tangent_eta = reference * parent.col(1);
  const Vec3 normal = tangent_xi.cross(tangent_eta);
  const double area = normal.norm();
  const double scale = tangent_xi.squaredNorm() + tangent_eta.squaredNorm();
  if (!(area > 1e-12 * scale)) return point;  // collapsed: zero weight, caller rejects
  const Vec3 e1 = tangent_xi.normalized();
  const Vec3 e2 = (normal / area).cross(e1);
  Mat2 jacobian;
  jacobian << e1.dot(tangent_xi), e1.dot(tangent_eta), e2.dot(tangent_xi), e2.dot(tangent_eta);
  point.shape_gradients = parent * jacobian.inverse();
  point.weight = gauss_weight * jacobian.determinant();
  return point;
}

/// One thread's share of the global sum.
struct ThreadAccumulator {
  double energy = 0.0;
  bool admissible = true;
  VectorXd gradient;
  Triplets hessian;
};

/// Adds one element's contribution into a thread's buffers; false if inadmissible.
template <int NodeCount>
bool accumulate_element(const MembraneElement& element,
                        const MembraneElementGeometry<NodeCount>& geometry, const MembraneLaw& law,
                        double thickness, const VectorXd& x, bool want_gradient, bool want_hessian,
                        ThreadAccumulator* out) {
  const ElementPositions<NodeCount> positions = gather_positions<NodeCount>(x, element.nodes);
  ElementGradient<NodeCount> gradient;
  ElementHessian<NodeCount> hessian;
  const double energy = membrane_element_energy<NodeCount>(positions, geometry, law, thickness,
                                                           want_gradient ? &gradient : nullptr,
                                                           want_hessian ? &hessian : nullptr);
  if (!std::isfinite(energy)) return false;
  out->energy += energy;
  std::array<int, NodeCount> nodes;
  std::copy_n(element.nodes.begin(), NodeCount, nodes.begin());
  const std::array<int, 3 * NodeCount> dofs = node_dofs<NodeCount>(nodes);
  if (want_gradient)
    for (int k = 0; k < 3 * NodeCount; ++k) out->gradient[dofs[k]] += gradient[k];
  if (want_hessian) scatter_hessian<3 * NodeCount>(hessian, dofs, &out->hessian);
  return true;
}

template <int NodeCount>
MembraneElementGeometry<NodeCount> reference_geometry_of(const Mesh& mesh,
                                                         const ShellElement& shell) {
  ElementPositions<NodeCount> reference;
  for (int a = 0; a < NodeCount; ++a) reference.col(a) = mesh.nodes[shell.nodes[a]];
  return membrane_reference_geometry<NodeCount>(reference);
}

}  // namespace

template <int NodeCount>
MembraneElementGeometry<NodeCount> membrane_reference_geometry(
    const ElementPositions<NodeCount>& reference) {
  MembraneElementGeometry<NodeCount> geometry;
  if constexpr (NodeCount == 4) {
    const double g = 1.0 / std::sqrt(3.0);
    const double xi[4] = {-g, g, g, -g};
    const double eta[4] = {-g, -g, g, g};
    for (int q = 0; q < 4; ++q)
      geometry.points[q] = gauss_point<4>(reference, quad_parent_gradients(xi[q], eta[q]), 1.0);
  } else {
    geometry.points[0] = gauss_point<3>(reference, triangle_parent_gradients(), 0.5);
  }
  return geometry;
}

template <int NodeCount>
Vec3 membrane_in_plane_strain(const ElementPositions<NodeCount>& positions,
                              const MembraneGaussPoint<NodeCount>& point) {
  const Eigen::Matrix<double, 3, 2> tangents = positions * point.shape_gradients;
  return {tangents.col(0).squaredNorm(), tangents.col(1).squaredNorm(),
          tangents.col(0).dot(tangents.col(1))};
}

template <int NodeCount>
double membrane_element_energy(const ElementPositions<NodeCount>& positions,
                               const MembraneElementGeometry<NodeCount>& geometry,
                               const MembraneLaw& law, double thickness,
                               ElementGradient<NodeCount>* gradient,
                               ElementHessian<NodeCount>* hessian) {
  if (gradient) gradient->setZero();
  if (hessian) hessian->setZero();
  double energy = 0.0;
  for (const MembraneGaussPoint<NodeCount>& point : geometry.points) {
    const Eigen::Matrix<double, 3, 2> tangents = positions * point.shape_gradients;
    const Vec3 g1 = tangents.col(0);
    const Vec3 g2 = tangents.col(1);
    const MembranePointResponse response =
        law.evaluate(Vec3(g1.squaredNorm(), g2.squaredNorm(), g1.dot(g2)));
    if (!response.admissible) return kInfinity;
    const double scale = thickness * point.weight;
    energy += scale * response.energy_density;
    if (!gradient && !hessian) continue;
    // B = ∂c/∂x (3 x 3n), rows C11, C22, C12.
    Eigen::Matrix<double, 3, 3 * NodeCount> strain_derivative;
    for (int a = 0; a < NodeCount; ++a) {
      const double d1 = point.shape_gradients(a, 0);
      const double d2 = point.shape_gradients(a, 1);
      strain_derivative.template block<1, 3>(0, 3 * a) = 2.0 * d1 * g1.transpose();
      strain_derivative.template block<1, 3>(1, 3 * a) = 2.0 * d2 * g2.transpose();
      strain_derivative.template block<1, 3>(2, 3 * a) = (d1 * g2 + d2 * g1).transpose();
    }
    if (gradient) *gradient += scale * strain_derivative.transpose() * response.gradient;
    if (hessian) {
      // Coefficient-based product: at this fixed size blocked GEMM costs more than it saves.
      const Eigen::Matrix<double, 3, 3 * NodeCount> weighted_derivative =
          scale * response.hessian * strain_derivative;
      hessian->noalias() += strain_derivative.transpose().lazyProduct(weighted_derivative);
      const Eigen::Matrix<double, NodeCount, NodeCount> geometric =
          point.shape_gradients * second_piola_kirchhoff_stress(response) *
          point.shape_gradients.transpose();
      for (int a = 0; a < NodeCount; ++a)
        for (int b = 0; b < NodeCount; ++b)
          hessian->template block<3, 3>(3 * a, 3 * b).diagonal().array() += scale * geometric(a, b);
    }
  }
  return energy;
}

template MembraneElementGeometry<3> membrane_reference_geometry<3>(const ElementPositions<3>&);
template MembraneElementGeometry<4> membrane_reference_geometry<4>(const ElementPositions<4>&);
template Vec3 membrane_in_plane_strain<3>(const ElementPositions<3>&, const MembraneGaussPoint<3>&);
template Vec3 membrane_in_plane_strain<4>(const ElementPositions<4>&, const MembraneGaussPoint<4>&);
template double membrane_element_energy<3>(const ElementPositions<3>&,
                                           const MembraneElementGeometry<3>&, const MembraneLaw&,
                                           double, ElementGradient<3>*, ElementHessian<3>*);
template double membrane_element_energy<4>(const ElementPositions<4>&,
                                           const MembraneElementGeometry<4>&, const MembraneLaw&,
                                           double, ElementGradient<4>*, ElementHessian<4>*);

MembraneTerm::MembraneTerm(const Mesh& mesh, const std::vector<int>& shell_indices,
                           double thickness, MembraneLaw law)
    : thickness_(thickness), law_(std::move(law)) {
  if (!(std::isfinite(thickness) && thickness > 0.0))
    throw ConfigError("thickness", "must be > 0 mm, got " + std::to_string(thickness));
  int largest_node = -1;
  elements_.reserve(shell_indices.size());
  for (int shell : shell_indices) {
    VP_CHECK(shell >= 0 && shell < static_cast<int>(mesh.shells.size()),
             "shell index " + std::to_string(shell) + " out of range");
    const ShellElement& source = mesh.shells[shell];
    for (int a = 0; a < source.node_count(); ++a) {
      VP_CHECK(source.nodes[a] >= 0 && source.nodes[a] < mesh.node_count(),
               "shell " + std::to_string(shell) + " has node index out of range");
      largest_node = std::max(largest_node, source.nodes[a]);
    }
    MembraneElement& element = elements_.emplace_back();
    element.shell_index = shell;
    element.nodes = source.nodes;
    if (source.is_quad())
      element.geometry = reference_geometry_of<4>(mesh, source);
    else
      element.geometry = reference_geometry_of<3>(mesh, source);
    const double smallest_weight = std::visit(
        [](const auto& geometry) {
          double smallest = kInfinity;
          for (const auto& point : geometry.points) smallest = std::min(smallest, point.weight);
          return smallest;
        },
        element.geometry);
    if (!(smallest_weight > 0.0))
      throw InputError("mesh", 0,
                       "shell element " + std::to_string(shell) +
                           " is degenerate (zero reference area at a Gauss point)");
  }
  minimum_dof_count_ = 3 * (largest_node + 1);
}

double MembraneTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  VP_CHECK(x.size() >= minimum_dof_count_, "DOF vector shorter than the membrane's nodes");
  VP_CHECK(grad == nullptr || grad->size() == x.size(), "gradient not sized like x");
  const int element_count = static_cast<int>(elements_.size());
  const bool parallel = element_count >= kParallelElementThreshold;
  const int thread_count = parallel ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<ThreadAccumulator> accumulators(thread_count);

#pragma omp parallel num_threads(thread_count) if (parallel)
  {
    ThreadAccumulator& local = accumulators[omp_get_thread_num()];
    if (grad) local.gradient = VectorXd::Zero(x.size());
#pragma omp for schedule(static)
    for (int e = 0; e < element_count; ++e) {
      if (!local.admissible) continue;
      const MembraneElement& element = elements_[e];
      local.admissible = std::visit(
          [&](const auto& geometry) {
            constexpr int node_count = std::decay_t<decltype(geometry)>::node_count;
            return accumulate_element<node_count>(element, geometry, law_, thickness_, x,
                                                  grad != nullptr, hess != nullptr, &local);
          },
          element.geometry);
    }
  }

  double energy = 0.0;
  for (const ThreadAccumulator& local : accumulators)
    if (!local.admissible) return kInfinity;
  size_t triplet_count = 0;
  for (const ThreadAccumulator& local : accumulators) triplet_count += local.hessian.size();
  if (hess) hess->reserve(hess->size() + triplet_count);
  for (const ThreadAccumulator& local : accumulators) {  // fixed order: deterministic sums
    energy += local.energy;
    if (grad && local.gradient.size() == x.size()) *grad += local.gradient;
    if (hess) hess->insert(hess->end(), local.hessian.begin(), local.hessian.end());
  }
  return energy;
}

void MembraneTerm::hessian_blocks(HessianBlocks* blocks) const {
  for (const MembraneElement& element : elements_) {
    if (std::holds_alternative<QuadGeometry>(element.geometry)) {
      blocks->add(node_dofs<4>(element.nodes));
    } else {
      blocks->add(node_dofs<3>({element.nodes[0], element.nodes[1], element.nodes[2]}));
    }
  }
}

double MembraneTerm::evaluate_scatter(const VectorXd& x, VectorXd* grad,
                                      const HessianScatter& hess) const {
  const int element_count = static_cast<int>(elements_.size());
  if (element_count >= kParallelElementThreshold && omp_get_max_threads() > 1)
    return EnergyTerm::evaluate_scatter(x, grad, hess);  // threads: through triplets
  VP_CHECK(x.size() >= minimum_dof_count_, "DOF vector shorter than the membrane's nodes");
  VP_CHECK(grad == nullptr || grad->size() == x.size(), "gradient not sized like x");
  // One thread: evaluate()'s sums in its order, Hessian values sent as computed.
  VectorXd gradient = grad ? VectorXd::Zero(x.size()) : VectorXd();
  double energy = 0.0;
  std::size_t first = 0;  // evaluate()'s triplet order: elements in order, (3n)^2 each
  for (const MembraneElement& element : elements_) {
    const bool admissible = std::visit(
        [&](const auto& geometry) {
          constexpr int node_count = std::decay_t<decltype(geometry)>::node_count;
          constexpr int size = 3 * node_count;
          const ElementPositions<node_count> positions =
              gather_positions<node_count>(x, element.nodes);
          ElementGradient<node_count> local_gradient;
          ElementHessian<node_count> local_hessian;
          const double value =
              membrane_element_energy<node_count>(positions, geometry, law_, thickness_,
                                                  grad ? &local_gradient : nullptr, &local_hessian);
          if (!std::isfinite(value)) return false;
          energy += value;
          if (grad)
            for (int a = 0; a < node_count; ++a)
              gradient.segment<3>(3 * element.nodes[a]) +=
                  local_gradient.template segment<3>(3 * a);
          const double* values = local_hessian.data();  // column-major, as scatter_hessian
          for (int k = 0; k < size * size; ++k) hess.add(first + k, values[k]);
          first += static_cast<std::size_t>(size) * size;
          return true;
        },
        element.geometry);
    if (!admissible) return kInfinity;
  }
  if (grad) *grad += gradient;
  return energy;
}

}  // namespace valveplan::fem
