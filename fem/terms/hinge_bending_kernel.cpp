// Hinge angles and hinge bending energy with exact derivatives (formulas in the header).
// Instantiated for 4-, 5- and 6-node stencils.
#include "fem/terms/hinge_bending_kernel.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace valveplan::fem {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

/// [v]x: the matrix with [v]x w = v x w.
Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// A scalar of u = (nA, nB, e) with its derivatives.
struct ScalarInNormals {
  double value = 0.0;
  Vec9 gradient = Vec9::Zero();
  Mat9 hessian = Mat9::Zero();
};

/// theta = atan2((nA x nB) . e^, nA . P_e nB), P_e = I - e^ e^T: the signed angle between
/// the normals' components across the edge. False when undefined (a zero edge, or normals
/// with no component across it).
bool bending_angle(const Vec3& na, const Vec3& nb, const Vec3& edge, bool want_hessian,
                   ScalarInNormals* out) {
  const double length = edge.norm();
  if (!(length > 0.0)) return false;
  const Vec3 unit = edge / length;
  const Vec3 w = na.cross(nb);
  const double s = w.dot(unit);
  const double alpha = na.dot(unit), beta = nb.dot(unit);
  const double c = na.dot(nb) - alpha * beta;
  const double r2 = s * s + c * c;
  if (!(r2 > 0.0)) return false;
  out->value = std::atan2(s, c);

  const Mat3 projector = Mat3::Identity() - unit * unit.transpose();
  const Vec3 q = projector * w;
  const Vec3 pa = projector * na, pb = projector * nb;
  Vec9 ds;
  ds << nb.cross(unit), unit.cross(na), q / length;
  Vec9 dc;
  dc << pb, pa, -(beta * pa + alpha * pb) / length;
  const double theta_s = c / r2;
  const double theta_c = -s / r2;
  out->gradient = theta_s * ds + theta_c * dc;
  if (!want_hessian) return true;

  Mat9 hs = Mat9::Zero();
  const Mat3 e_cross = cross_matrix(unit);
  hs.block<3, 3>(0, 3) = -e_cross;
  hs.block<3, 3>(3, 0) = e_cross;
  const Mat3 a_e = cross_matrix(nb) * projector / length;
  const Mat3 b_e = -cross_matrix(na) * projector / length;
  hs.block<3, 3>(0, 6) = a_e;
  hs.block<3, 3>(6, 0) = a_e.transpose();
  hs.block<3, 3>(3, 6) = b_e;
  hs.block<3, 3>(6, 3) = b_e.transpose();
  hs.block<3, 3>(6, 6) =
      -(unit * q.transpose() + q * unit.transpose() + s * projector) / (length * length);

  // c = nA . nB - alpha beta with alpha = nA . e^, beta = nB . e^; d alpha/de = P_e nA / |e|,
  // d2 alpha/de2 = -(e^ pa^T + pa e^T + alpha P_e) / |e|^2 (pa = P_e nA), likewise beta.
  Mat9 hc = Mat9::Zero();
  hc.block<3, 3>(0, 3) = projector;
  hc.block<3, 3>(3, 0) = projector;
  const Mat3 ca_e = -(beta * projector + unit * pb.transpose()) / length;
  const Mat3 cb_e = -(alpha * projector + unit * pa.transpose()) / length;
  hc.block<3, 3>(0, 6) = ca_e;
  hc.block<3, 3>(6, 0) = ca_e.transpose();
  hc.block<3, 3>(3, 6) = cb_e;
  hc.block<3, 3>(6, 3) = cb_e.transpose();
  const double l2 = length * length;
  const Mat3 alpha_ee = -(unit * pa.transpose() + pa * unit.transpose() + alpha * projector) / l2;
  const Mat3 beta_ee = -(unit * pb.transpose() + pb * unit.transpose() + beta * projector) / l2;
  hc.block<3, 3>(6, 6) =
      -((pa * pb.transpose() + pb * pa.transpose()) / l2 + alpha * beta_ee + beta * alpha_ee);

  const double r4 = r2 * r2;
  const double theta_ss = -2.0 * s * c / r4;
  const double theta_cc = 2.0 * s * c / r4;
  const double theta_sc = (s * s - c * c) / r4;
  Mat9& h = out->hessian;
  h = theta_s * hs + theta_c * hc;
  h += theta_ss * ds * ds.transpose() + theta_cc * dc * dc.transpose() +
       theta_sc * (ds * dc.transpose() + dc * ds.transpose());
  return true;
}

/// Adds sign * g(n, e), g = n^ . e^, with derivatives into *out; `offset` is 0 for nA, 3 for
/// nB. False when n or e vanishes.
bool add_unit_projection(const Vec3& n, const Vec3& edge, int offset, double sign,
                         bool want_hessian, ScalarInNormals* out) {
  const double n_length = n.norm();
  const double e_length = edge.norm();
  if (!(n_length > 0.0 && e_length > 0.0)) return false;
  const Vec3 n_unit = n / n_length;
  const Vec3 e_unit = edge / e_length;
  const double g = n_unit.dot(e_unit);
  const Mat3 n_projector = Mat3::Identity() - n_unit * n_unit.transpose();
  const Mat3 e_projector = Mat3::Identity() - e_unit * e_unit.transpose();
  const Vec3 a = n_projector * e_unit;
  const Vec3 b = e_projector * n_unit;
  out->value += sign * g;
  out->gradient.segment<3>(offset) += sign * a / n_length;
  out->gradient.segment<3>(6) += sign * b / e_length;
  if (!want_hessian) return true;
  const Mat3 cross_block = sign * n_projector * e_projector / (n_length * e_length);
  out->hessian.block<3, 3>(offset, offset) -=
      sign * (n_unit * a.transpose() + a * n_unit.transpose() + g * n_projector) /
      (n_length * n_length);
  out->hessian.block<3, 3>(offset, 6) += cross_block;
  out->hessian.block<3, 3>(6, offset) += cross_block.transpose();
  out->hessian.block<3, 3>(6, 6) -=
      sign * (e_unit * b.transpose() + b * e_unit.transpose() + g * e_projector) /
      (e_length * e_length);
  return true;
}

/// tau = n^B . e^ - n^A . e^.
bool twist_angle(const Vec3& na, const Vec3& nb, const Vec3& edge, bool want_hessian,
                 ScalarInNormals* out) {
  *out = ScalarInNormals();
  return add_unit_projection(nb, edge, 3, 1.0, want_hessian, out) &&
         add_unit_projection(na, edge, 0, -1.0, want_hessian, out);
}

/// J = dn/dx (3 x 3N) for n = (X f) x (X s): dn/dx_i = -f_i [X s]x + s_i [X f]x.
template <int N>
Eigen::Matrix<double, 3, 3 * N> normal_jacobian(const StencilPositions<N>& positions,
                                                const BilinearNormal<N>& normal) {
  const Mat3 first_cross = cross_matrix(positions * normal.first);
  const Mat3 second_cross = cross_matrix(positions * normal.second);
  Eigen::Matrix<double, 3, 3 * N> j;
  for (int i = 0; i < N; ++i)
    j.template block<3, 3>(0, 3 * i) =
        -normal.first[i] * second_cross + normal.second[i] * first_cross;
  return j;
}

/// Adds d2(h . n)/dx_i dx_j = (s_i f_j - f_i s_j) [h]x for every node pair into *hessian.
template <int N>
void add_normal_curvature(const BilinearNormal<N>& normal, const Vec3& h,
                          Eigen::Matrix<double, 3 * N, 3 * N>* hessian) {
  const Mat3 h_cross = cross_matrix(h);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double coefficient =
          normal.second[i] * normal.first[j] - normal.first[i] * normal.second[j];
      if (coefficient != 0.0) hessian->template block<3, 3>(3 * i, 3 * j) += coefficient * h_cross;
    }
}

double wrap_angle(double angle) {
  constexpr double pi = std::numbers::pi;
  if (angle > pi) return angle - 2.0 * pi;
  if (angle <= -pi) return angle + 2.0 * pi;
  return angle;
}

}  // namespace

double unwrapped_bending_change(double theta, const HingeRest& rest) {
  return rest.accepted_change + wrap_angle(theta - rest.bending - rest.accepted_change);
}

template <int N>
HingeAngles hinge_angles(const StencilPositions<N>& positions, const HingeStencil<N>& stencil) {
  const Vec3 na = stencil.normal_a.evaluate(positions);
  const Vec3 nb = stencil.normal_b.evaluate(positions);
  const Vec3 edge = positions.col(1) - positions.col(0);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  HingeAngles angles;
  ScalarInNormals bending, twist;
  angles.bending = bending_angle(na, nb, edge, false, &bending) ? bending.value : nan;
  if (stencil.twist) angles.twist = twist_angle(na, nb, edge, false, &twist) ? twist.value : nan;
  return angles;
}

template <int N>
double hinge_bending_energy(const StencilPositions<N>& positions, const HingeStencil<N>& stencil,
                            const HingeRest& rest, Eigen::Matrix<double, 3 * N, 1>* gradient,
                            Eigen::Matrix<double, 3 * N, 3 * N>* hessian) {
  constexpr int size = 3 * N;
  using Gradient = Eigen::Matrix<double, size, 1>;
  const Vec3 na = stencil.normal_a.evaluate(positions);
  const Vec3 nb = stencil.normal_b.evaluate(positions);
  const Vec3 edge = positions.col(1) - positions.col(0);
  const bool want_hessian = hessian != nullptr;
  ScalarInNormals bending, twist;
  if (!bending_angle(na, nb, edge, want_hessian, &bending))
    return std::numeric_limits<double>::infinity();
  if (stencil.twist && !twist_angle(na, nb, edge, want_hessian, &twist))
    return std::numeric_limits<double>::infinity();
  const double bending_change = unwrapped_bending_change(bending.value, rest);
  const double twist_change = stencil.twist ? twist.value - rest.twist : 0.0;
  const double k = rest.stiffness;
  const double energy = k * (bending_change * bending_change + twist_change * twist_change);
  if (!gradient && !hessian) return energy;

  // J = du/dx (9 x 3N): the two normals, then the edge (-I at node 0, +I at node 1).
  Eigen::Matrix<double, 9, size> j = Eigen::Matrix<double, 9, size>::Zero();
  j.template topRows<3>() = normal_jacobian<N>(positions, stencil.normal_a);
  j.template middleRows<3>(3) = normal_jacobian<N>(positions, stencil.normal_b);
  j.template block<3, 3>(6, 0) = -Mat3::Identity();
  j.template block<3, 3>(6, 3) = Mat3::Identity();
  const Gradient bending_gradient = j.transpose() * bending.gradient;
  const Gradient twist_gradient =
      stencil.twist ? Gradient(j.transpose() * twist.gradient) : Gradient::Zero();
  if (gradient)
    *gradient = 2.0 * k * (bending_change * bending_gradient + twist_change * twist_gradient);
  if (hessian) {
    // Second-order part, collected in u first: sum of (angle change) x (angle Hessian).
    Mat9 weighted = bending_change * bending.hessian;
    Vec9 weighted_gradient = bending_change * bending.gradient;
    if (stencil.twist) {
      weighted += twist_change * twist.hessian;
      weighted_gradient += twist_change * twist.gradient;
    }
    // Coefficient-based products: at these fixed sizes Eigen's blocked GEMM (packing) costs
    // more than the arithmetic.
    const Eigen::Matrix<double, 9, size> weighted_j = weighted.lazyProduct(j);
    Eigen::Matrix<double, size, size> second = j.transpose().lazyProduct(weighted_j);
    add_normal_curvature<N>(stencil.normal_a, weighted_gradient.head<3>(), &second);
    add_normal_curvature<N>(stencil.normal_b, weighted_gradient.segment<3>(3), &second);
    second += bending_gradient * bending_gradient.transpose();
    if (stencil.twist) second += twist_gradient * twist_gradient.transpose();
    *hessian = 2.0 * k * second;
  }
  return energy;
}

template HingeAngles hinge_angles<4>(const StencilPositions<4>&, const HingeStencil<4>&);
template HingeAngles hinge_angles<5>(const StencilPositions<5>&, const HingeStencil<5>&);
template HingeAngles hinge_angles<6>(const StencilPositions<6>&, const HingeStencil<6>&);
template double hinge_bending_energy<4>(const StencilPositions<4>&, const HingeStencil<4>&,
                                        const HingeRest&, Eigen::Matrix<double, 12, 1>*,
                                        Eigen::Matrix<double, 12, 12>*);
template double hinge_bending_energy<5>(const StencilPositions<5>&, const HingeStencil<5>&,
                                        const HingeRest&, Eigen::Matrix<double, 15, 1>*,
                                        Eigen::Matrix<double, 15, 15>*);
template double hinge_bending_energy<6>(const StencilPositions<6>&, const HingeStencil<6>&,
                                        const HingeRest&, Eigen::Matrix<double, 18, 1>*,
                                        Eigen::Matrix<double, 18, 18>*);

}  // namespace valveplan::fem
