// Parallel gather -> kernel -> scatter loop shared by the stencil-based energy terms
// (bending hinges, pressure elements, springs). Each stencil's local value, gradient and
// Hessian are computed in an OpenMP loop into per-stencil slots (Hessian triplets go
// straight into their final place in the output vector), then gradients and values are
// summed serially in stencil order. The result is therefore bitwise independent of the
// thread count, and no scratch state outlives the call (terms stay const and reentrant).
// The HessianScatter overload is the assembly fast path: the same loop, sending Hessian
// values to their slots in the compressed tangent instead of building triplets.
#pragma once

#include <omp.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "fem/core/energy_term.hpp"
#include "fem/core/types.hpp"

namespace valveplan::fem {

/// Local derivatives of one stencil of `NodeCount` nodes (3 DOFs per node, node-major).
template <int NodeCount>
struct StencilDerivatives {
  static constexpr int size = 3 * NodeCount;
  Eigen::Matrix<double, size, 1> gradient;
  Eigen::Matrix<double, size, size> hessian;
};

/// Sums `stencil_count` stencil contributions of `NodeCount` nodes each.
///
/// `nodes_of(i)` returns the std::array<int, NodeCount> of global node indices of stencil i;
/// `kernel(i, gradient*, hessian*)` returns its local value and, when the pointers are
/// non-null, overwrites the local gradient (3 NodeCount) and Hessian (3 NodeCount square,
/// row = residual DOF, column = varied DOF; need not be symmetric). The value sum is
/// returned (+inf if any stencil is inadmissible); gradients are added into *grad and
/// Hessian entries are appended to *hess (3 NodeCount x 3 NodeCount triplets per stencil)
/// when the pointers are non-null.
template <int NodeCount, class NodesOf, class Kernel>
double assemble_stencils(int stencil_count, const NodesOf& nodes_of, const Kernel& kernel,
                         VectorXd* grad, Triplets* hess) {
  constexpr int size = 3 * NodeCount;
  using Gradient = Eigen::Matrix<double, size, 1>;
  using Hessian = Eigen::Matrix<double, size, size>;
  if (stencil_count <= 0) return 0.0;

  std::vector<double> values(stencil_count, 0.0);
  std::vector<Gradient, Eigen::aligned_allocator<Gradient>> gradients(grad ? stencil_count : 0);
  const size_t triplet_offset = hess ? hess->size() : 0;
  if (hess) hess->resize(triplet_offset + static_cast<size_t>(stencil_count) * size * size);

#pragma omp parallel for schedule(static) if (stencil_count > 64)
  for (int i = 0; i < stencil_count; ++i) {
    Hessian local_hessian;
    Gradient local_gradient;
    values[i] = kernel(i, grad ? &local_gradient : nullptr, hess ? &local_hessian : nullptr);
    if (grad) gradients[i] = local_gradient;
    if (hess) {
      const std::array<int, size> dofs = node_dofs<NodeCount>(nodes_of(i));
      Triplet* out = hess->data() + triplet_offset + static_cast<size_t>(i) * size * size;
      for (int c = 0; c < size; ++c)
        for (int r = 0; r < size; ++r) *out++ = Triplet(dofs[r], dofs[c], local_hessian(r, c));
    }
  }

  double total = 0.0;
  for (int i = 0; i < stencil_count; ++i) total += values[i];
  if (grad) {
    for (int i = 0; i < stencil_count; ++i) {
      const std::array<int, NodeCount> nodes = nodes_of(i);
      for (int a = 0; a < NodeCount; ++a)
        grad->segment<3>(3 * nodes[a]) += gradients[i].template segment<3>(3 * a);
    }
  }
  return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
}

/// As above, but the Hessian values go to `hess`: entry (r, c) of stencil i is triplet
/// first + (i (3 NodeCount) + c) (3 NodeCount) + r, the order in which the Triplets overload
/// appends them. Values, gradients and Hessian values are summed in the same order as
/// there. Single-threaded (one OpenMP thread, or few stencils) it sends each stencil's
/// values as soon as they are computed; otherwise the local Hessians are computed in
/// parallel into a buffer and sent in stencil order.
template <int NodeCount, class NodesOf, class Kernel>
double assemble_stencils(int stencil_count, const NodesOf& nodes_of, const Kernel& kernel,
                         VectorXd* grad, const HessianScatter& hess, std::size_t first) {
  constexpr int size = 3 * NodeCount;
  constexpr std::size_t block = static_cast<std::size_t>(size) * size;
  using Gradient = Eigen::Matrix<double, size, 1>;
  using Hessian = Eigen::Matrix<double, size, size>;
  if (stencil_count <= 0) return 0.0;
  const auto add_gradient = [&](int i, const Gradient& local_gradient) {
    const std::array<int, NodeCount> nodes = nodes_of(i);
    for (int a = 0; a < NodeCount; ++a)
      grad->segment<3>(3 * nodes[a]) += local_gradient.template segment<3>(3 * a);
  };

  double total = 0.0;
  if (stencil_count <= 64 || omp_get_max_threads() == 1) {
    Hessian local_hessian;
    Gradient local_gradient;
    for (int i = 0; i < stencil_count; ++i) {
      total += kernel(i, grad ? &local_gradient : nullptr, &local_hessian);
      if (grad) add_gradient(i, local_gradient);
      const double* values = local_hessian.data();  // column-major: k = c size + r
      const std::size_t offset = first + static_cast<std::size_t>(i) * block;
      for (std::size_t k = 0; k < block; ++k) hess.add(offset + k, values[k]);
    }
  } else {
    std::vector<double> values(stencil_count, 0.0);
    std::vector<Gradient, Eigen::aligned_allocator<Gradient>> gradients(grad ? stencil_count : 0);
    std::vector<double> hessians(static_cast<std::size_t>(stencil_count) * block);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < stencil_count; ++i) {
      Eigen::Map<Hessian> local_hessian(hessians.data() + static_cast<std::size_t>(i) * block);
      Hessian computed;
      Gradient local_gradient;
      values[i] = kernel(i, grad ? &local_gradient : nullptr, &computed);
      local_hessian = computed;
      if (grad) gradients[i] = local_gradient;
    }
    for (int i = 0; i < stencil_count; ++i) total += values[i];
    if (grad)
      for (int i = 0; i < stencil_count; ++i) add_gradient(i, gradients[i]);
    for (std::size_t k = 0; k < hessians.size(); ++k) hess.add(first + k, hessians[k]);
  }
  return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
}

}  // namespace valveplan::fem
