// Distances between the primitives of a triangulated surface, with exact first and second
// derivatives: a point against a triangle and a segment against a segment, the two
// stencils through which one triangulated sheet first touches another (fem/terms/
// surface_barrier_term.hpp). Kernels on fixed-size types, no mesh access.
//
// Both are the minimum over a convex parameter domain U of a squared residual
//   s(x) = min_{u in U} |r(x, u)|^2,   r(x, u) = sum_k c_k(u) x_k,   c_k(u) = c_k0 + g_k . u,
// over four stencil points x_k (x = [x_0 x_1 x_2 x_3], 12 entries):
//   point-triangle (p, a, b, c): r = p - (1 - u - v) a - u b - v c, U = {u, v >= 0, u + v <= 1};
//   edge-edge (a0, a1, b0, b1):  r = (1 - s) a0 + s a1 - (1 - t) b0 - t b1, U = [0, 1]^2.
// r is affine in x at fixed u and affine in u at fixed x, so with f(x, u) = |r|^2 and the
// minimizer u* (found by comparing the interior minimizer with the minimizers on each side
// of U, the function being a convex quadratic in u):
//   ds/dx = f_x = 2 J_x^T r                         (envelope theorem),
//   d2s/dx2 = f_xx - f_xw f_ww^-1 f_wx               (implicit function theorem),
// where w are the coordinates of u in the directions along which u* is free (both in the
// interior of U, one on a side, none at a corner) and
//   f_xx = 2 J_x^T J_x,   f_ww = 2 J_w^T J_w,   f_xw[k, m] = 2 (c_k J_w[:, m] + g_k . P_m r),
// J_x = [c_k I3], J_w = sum_k x_k (g_k . P) (P the free directions as columns of 2 x n_w).
// The Hessian is exact wherever the active set of u* is locally constant, i.e. away from
// the switch between closest features (where s is C^1 with a jump of its Hessian) and from
// parallel edges: there the interior minimizer is skipped (f_ww singular) and a side's is
// used, which gives the same distance (the minimum of a convex function over U) with a
// one-sided Hessian. IPC (Li et al. 2020, SIGGRAPH, §4) mollifies the edge-edge barrier near
// parallel edges instead; we do not (see the README's notes on the surface barrier).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include "fem/core/types.hpp"

namespace valveplan::fem {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

/// The squared distance between two primitives and its derivatives in the 12 stencil
/// coordinates (stencil points in the order of the function's arguments, x then y then z).
struct PrimitiveDistance {
  double squared = 0.0;                 ///< s = |r(x, u*)|^2 [mm^2]
  Vec12 gradient = Vec12::Zero();       ///< ds/dx [mm]
  Mat12 hessian = Mat12::Zero();        ///< d2s/dx2 [-] (exact, see the file comment)
  Eigen::Vector2d parameters{0.0, 0.0};  ///< u* = (u, v) or (s, t)
  int free_directions = 0;              ///< 2 interior, 1 on a side of U, 0 at a corner
};

/// Squared distance from point p to triangle (a, b, c) [mm^2], closest point
/// (1 - u - v) a + u b + v c. Derivatives only when `derivatives`.
PrimitiveDistance point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b,
                                          const Vec3& c, bool derivatives = true);

/// Squared distance between segments a0-a1 and b0-b1 [mm^2], closest points
/// (1 - s) a0 + s a1 and (1 - t) b0 + t b1.
PrimitiveDistance edge_edge_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                     const Vec3& b1, bool derivatives = true);

}  // namespace valveplan::fem
