// Kernel of the rotation-free (discrete-shell) bending model: the angles of one hinge (two
// shell elements sharing an edge) and the hinge energy, with exact gradient and Hessian
// by a hand-derived chain rule. No mesh access: BendingTerm gathers and scatters.
//
// Stencil. N nodes (4 for two triangles, 5 for a triangle and a quad, 6 for two quads);
// stencil nodes 0 and 1 are the shared edge, e = x1 - x0 (the direction in which element
// A traverses it). Each element normal is a bilinear form of the positions,
//     n = (X f) x (X s),   X = [x_0 ... x_{N-1}] (3 x N),
// with constant coefficient vectors f, s (BilinearNormal): a triangle (p0 p1 p2) has
// n = (p1 - p0) x (p2 - p0), a quad (p0 p1 p2 p3) n = (p2 - p0) x (p3 - p1) (diagonals).
// An element listed with the opposite orientation is handled by negating f.
//
// Angles.
//  - bending: theta = atan2(s, c), s = (nA x nB) . e^, c = nA . P_e nB, e^ = e/|e|,
//    P_e = I - e^ e^T: the signed rotation about the edge from nA's component across the
//    edge to nB's, 0 when flat, in (-pi, pi]. It does not depend on which element is called
//    A (for consistently oriented elements). The projection matters for quads, whose
//    diagonal normal need not be perpendicular to the edge: with c = nA . nB a warped pair
//    could reach s = c = 0 (normals at right angles, their cross product across the edge)
//    while the dihedral angle was ~pi, and theta turned by ~pi for a 1e-4 mm move there
//    (a valve closure stalled on such a hinge at the pinned annulus near a commissure).
//  - twist: tau = (n^B - n^A) . e^ with n^ = n/|n|: the rotation of the normal about the
//    in-plane direction perpendicular to the edge (small-angle). Identically 0 for two
//    triangles (both normals are perpendicular to e), so it is evaluated only when
//    HingeStencil::twist is set (hinges with a quad, whose diagonal normal need not be
//    perpendicular to the edge). Without it a quad grid would only see the curvatures
//    along its own grid lines and its stiffness would depend on the bending direction.
// Energy E = k [phi^2 + (tau - tau0)^2] (the twist part only with twist), with the bending
// change phi = phi_a + wrap(theta - theta0 - phi_a) unwrapped about the change phi_a at the
// last accepted state (HingeRest::accepted_change): a hinge folding past pi keeps stiffening
// instead of jumping to -pi (a wrapped angle made the gradient jump by 4 pi k there).
//
// Derivatives, in u = (nA, nB, e) in R^9 with r^2 = s^2 + c^2, P_v = I - v^ v^T:
//   dtheta = (c ds - s dc) / r^2,
//   ds/dnA = nB x e^,  ds/dnB = e^ x nA,  ds/de = P_e (nA x nB) / |e|,
//   dc/dnA = P_e nB,   dc/dnB = P_e nA,   dc/de = -(beta P_e nA + alpha P_e nB)/|e|
//   (alpha = nA . e^, beta = nB . e^),
//   d2s/dnA dnB = -[e^]x,  d2s/dnA de = [nB]x P_e/|e|,  d2s/dnB de = -[nA]x P_e/|e|,
//   d2s/de2 = -(e^ q^T + q e^T + s P_e)/|e|^2,  q = P_e (nA x nB),   d2c/dnA dnB = P_e,
//   d2c/dnA de = -(beta P_e + e^ (P_e nB)^T)/|e| (likewise nB with alpha, P_e nA),
//   d2c/de2 = -[(P_e nA)(P_e nB)^T + (P_e nB)(P_e nA)^T]/|e|^2 - alpha B'' - beta A''
//   with A'' = d2 alpha/de2 = -(e^ a^T + a e^T + alpha P_e)/|e|^2, a = P_e nA (B'' alike),
//   theta_ss = -2sc/r^4, theta_cc = 2sc/r^4, theta_sc = (s^2 - c^2)/r^4;
// and for g(n, e) = n^ . e^ (tau = g(nB, e) - g(nA, e)):
//   dg/dn = P_n e^/|n|,  dg/de = P_e n^/|e|,  d2g/dn de = P_n P_e/(|n| |e|),
//   d2g/dn2 = -(n^ a^T + a n^T + g P_n)/|n|^2 (a = P_n e^), d2g/de2 likewise with n <-> e.
// Through the positions: dn/dx_i = -f_i [X s]x + s_i [X f]x (J, 9 x 3N) and, since n is
// bilinear, d2(h . n)/dx_i dx_j = (s_i f_j - f_i s_j) [h]x for the constant h = dE/dn.
// Hence d2E/dx2 = 2k [g_theta g_theta^T + g_tau g_tau^T + J^T H_u J] + the bilinear term,
// with g = J^T du-gradient and H_u = dtheta-weighted second derivatives in u.
// Cost ~ 9 (3N)^2 flops per hinge, no automatic differentiation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fem/core/types.hpp"

namespace valveplan::fem {

/// Positions of the N stencil nodes, one column per node [mm].
template <int N>
using StencilPositions = Eigen::Matrix<double, 3, N>;

/// Element normal n = (X first) x (X second) over the N stencil nodes (see file comment).
template <int N>
struct BilinearNormal {
  Eigen::Matrix<double, N, 1> first = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, 1> second = Eigen::Matrix<double, N, 1>::Zero();
  /// n at X [mm^2]: |n| = 2 * area for a triangle and for a planar quad.
  Vec3 evaluate(const StencilPositions<N>& positions) const {
    return (positions * first).cross(positions * second);
  }
};

/// One hinge: the normals of elements A and B; the edge runs from stencil node 0 to 1.
template <int N>
struct HingeStencil {
  BilinearNormal<N> normal_a;
  BilinearNormal<N> normal_b;
  bool twist = false;  ///< also penalize the twist angle (hinges with a quad)
};

/// The two angles of a hinge [rad]; NaN when a normal or the edge vanishes.
struct HingeAngles {
  double bending = 0.0;  ///< theta = atan2((nA x nB) . e^, nA . P_e nB), in (-pi, pi]
  double twist = 0.0;    ///< tau = (n^B - n^A) . e^ (0 unless HingeStencil::twist)
};

/// The weight and rest state of one hinge.
struct HingeRest {
  double stiffness = 0.0;  ///< k [N mm]
  double bending = 0.0;    ///< theta0 [rad]
  double twist = 0.0;      ///< tau0 [rad]
  /// theta - theta0 at the last accepted state, unwrapped (may exceed pi) [rad]; 0 at the
  /// reference. Set by BendingTerm::update_state.
  double accepted_change = 0.0;
};

/// The bending change theta - theta0 unwrapped about rest.accepted_change (see above).
double unwrapped_bending_change(double theta, const HingeRest& rest);

/// theta and tau at X.
template <int N>
HingeAngles hinge_angles(const StencilPositions<N>& positions, const HingeStencil<N>& stencil);

/// Hinge energy E = k [phi^2 + (tau - tau0)^2] [N mm] (the twist part only when
/// stencil.twist; phi = unwrapped_bending_change). When non-null, *gradient (3N,
/// node-major) and *hessian (3N x 3N) are overwritten with dE/dx and d2E/dx2. Returns
/// +inf (derivatives untouched) for a degenerate element or edge.
template <int N>
double hinge_bending_energy(const StencilPositions<N>& positions, const HingeStencil<N>& stencil,
                            const HingeRest& rest, Eigen::Matrix<double, 3 * N, 1>* gradient,
                            Eigen::Matrix<double, 3 * N, 3 * N>* hessian);

extern template HingeAngles hinge_angles<4>(const StencilPositions<4>&, const HingeStencil<4>&);
extern template HingeAngles hinge_angles<5>(const StencilPositions<5>&, const HingeStencil<5>&);
extern template HingeAngles hinge_angles<6>(const StencilPositions<6>&, const HingeStencil<6>&);
extern template double hinge_bending_energy<4>(const StencilPositions<4>&, const HingeStencil<4>&,
                                               const HingeRest&, Eigen::Matrix<double, 12, 1>*,
                                               Eigen::Matrix<double, 12, 12>*);
extern template double hinge_bending_energy<5>(const StencilPositions<5>&, const HingeStencil<5>&,
                                               const HingeRest&, Eigen::Matrix<double, 15, 1>*,
                                               Eigen::Matrix<double, 15, 15>*);
extern template double hinge_bending_energy<6>(const StencilPositions<6>&, const HingeStencil<6>&,
                                               const HingeRest&, Eigen::Matrix<double, 18, 1>*,
                                               Eigen::Matrix<double, 18, 18>*);

}  // namespace valveplan::fem
