// Point-triangle and edge-edge squared distances with their exact derivatives (the math is
// in the header).
#include "fem/terms/primitive_distance.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace valveplan::fem {
namespace {

using Vec2 = Eigen::Vector2d;

/// The residual r(x, u) = sum_k (c0_k + g_k . u) x_k of one stencil over its domain U.
struct Stencil {
  std::array<Vec3, 4> points;
  std::array<double, 4> c0{};
  std::array<Vec2, 4> g{};
  bool triangle_domain = true;  ///< U the unit triangle, else the unit square
};

/// The minimizer of |A u + r0|^2 over U and the directions along which it is free.
struct Minimizer {
  Vec2 u = Vec2::Zero();
  double squared = std::numeric_limits<double>::infinity();
  int free_directions = 0;
  Vec2 direction = Vec2::Zero();  ///< the free direction on a side (free_directions == 1)
};

Minimizer minimize(const Stencil& stencil) {
  Eigen::Matrix<double, 3, 2> a = Eigen::Matrix<double, 3, 2>::Zero();
  Vec3 r0 = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    r0 += stencil.c0[k] * stencil.points[k];
    a.col(0) += stencil.g[k][0] * stencil.points[k];
    a.col(1) += stencil.g[k][1] * stencil.points[k];
  }
  // The interior minimizer, when f_ww = 2 A^T A is safely invertible and it lies in U
  // (then it is the minimum: f is convex in u).
  const Eigen::Matrix2d h = a.transpose() * a;
  const double det = h.determinant();
  if (det > 1e-10 * h(0, 0) * h(1, 1) && det > 0.0) {
    const Vec2 u = h.inverse() * (-a.transpose() * r0);
    const bool inside = stencil.triangle_domain
                            ? (u[0] > 0.0 && u[1] > 0.0 && u[0] + u[1] < 1.0)
                            : (u[0] > 0.0 && u[1] > 0.0 && u[0] < 1.0 && u[1] < 1.0);
    if (inside) {
      Minimizer m;
      m.u = u;
      m.squared = (a * u + r0).squaredNorm();
      m.free_directions = 2;
      return m;
    }
  }
  // Otherwise the minimum lies on a side of U: compare each side's clamped 1-D minimizer.
  static constexpr std::array<std::array<double, 2>, 3> triangle_corners{
      {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}};
  static constexpr std::array<std::array<double, 2>, 4> square_corners{
      {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}};
  const int sides = stencil.triangle_domain ? 3 : 4;
  auto corner = [&](int i) {
    const auto& c = stencil.triangle_domain ? triangle_corners[i % 3] : square_corners[i % 4];
    return Vec2(c[0], c[1]);
  };
  Minimizer best;
  for (int side = 0; side < sides; ++side) {
    const Vec2 start = corner(side), direction = corner(side + 1) - start;
    const Vec3 q = a * start + r0, along = a * direction;
    const double length_squared = along.squaredNorm();
    double tau = 0.0;
    if (length_squared > 0.0) tau = std::clamp(-q.dot(along) / length_squared, 0.0, 1.0);
    const double squared = (q + tau * along).squaredNorm();
    if (squared < best.squared) {
      best.u = start + tau * direction;
      best.squared = squared;
      best.free_directions = (tau > 0.0 && tau < 1.0) ? 1 : 0;
      best.direction = direction;
    }
  }
  return best;
}

/// hessian -= f_xw f_ww^-1 f_wx for W free directions P (columns), J_w = A P,
/// f_ww = 2 J_w^T J_w, f_xw as in the header (fixed sizes: no heap, no GEMM).
template <int W>
void condense(const Stencil& stencil, const std::array<double, 4>& c, const Vec3& r,
              const Eigen::Matrix<double, 2, W>& p, Mat12* hessian) {
  Eigen::Matrix<double, 3, W> jw = Eigen::Matrix<double, 3, W>::Zero();
  for (int k = 0; k < 4; ++k) jw.noalias() += stencil.points[k] * (stencil.g[k].transpose() * p);
  const Eigen::Matrix<double, W, W> fww = 2.0 * jw.transpose() * jw;
  Eigen::Matrix<double, 12, W> fxw;
  for (int k = 0; k < 4; ++k)
    for (int w = 0; w < W; ++w)
      fxw.template block<3, 1>(3 * k, w) =
          2.0 * (c[k] * jw.col(w) + stencil.g[k].dot(p.col(w)) * r);
  const Eigen::Matrix<double, W, W> inverse = fww.inverse();
  hessian->noalias() -= fxw * inverse * fxw.transpose();
}

PrimitiveDistance distance(const Stencil& stencil, bool derivatives) {
  const Minimizer m = minimize(stencil);
  PrimitiveDistance result;
  result.squared = m.squared;
  result.parameters = m.u;
  result.free_directions = m.free_directions;
  if (!derivatives) return result;

  std::array<double, 4> c{};
  Vec3 r = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    c[k] = stencil.c0[k] + stencil.g[k].dot(m.u);
    r += c[k] * stencil.points[k];
  }
  for (int k = 0; k < 4; ++k) {
    result.gradient.segment<3>(3 * k) = 2.0 * c[k] * r;
    for (int l = 0; l < 4; ++l)
      result.hessian.block<3, 3>(3 * k, 3 * l) = 2.0 * c[k] * c[l] * Mat3::Identity();
  }
  if (m.free_directions == 0) return result;

  // Free directions P (2 x n_w): the identity inside U, the side's direction on a side.
  if (m.free_directions == 2)
    condense<2>(stencil, c, r, Eigen::Matrix2d::Identity(), &result.hessian);
  else
    condense<1>(stencil, c, r, m.direction, &result.hessian);
  return result;
}

}  // namespace

PrimitiveDistance point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b,
                                          const Vec3& c, bool derivatives) {
  Stencil stencil;
  stencil.points = {p, a, b, c};
  stencil.c0 = {1.0, -1.0, 0.0, 0.0};
  stencil.g = {Vec2(0.0, 0.0), Vec2(1.0, 1.0), Vec2(-1.0, 0.0), Vec2(0.0, -1.0)};
  stencil.triangle_domain = true;
  return distance(stencil, derivatives);
}

PrimitiveDistance edge_edge_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0,
                                     const Vec3& b1, bool derivatives) {
  Stencil stencil;
  stencil.points = {a0, a1, b0, b1};
  stencil.c0 = {1.0, 0.0, -1.0, 0.0};
  stencil.g = {Vec2(-1.0, 0.0), Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(0.0, -1.0)};
  stencil.triangle_domain = false;
  return distance(stencil, derivatives);
}

}  // namespace valveplan::fem
