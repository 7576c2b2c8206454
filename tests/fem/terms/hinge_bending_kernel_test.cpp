// The hinge kernel on stencils whose element normals have components along the shared
// edge (warped quads: the diagonal normal of a quad need not be perpendicular to its
// edges): the bending angle is the dihedral angle of the normals' components across the
// edge, and the energy's gradient and Hessian match finite differences there.
#include "fem/terms/hinge_bending_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace valveplan::fem {
namespace {

// Six nodes: the edge 0 -> 1 along x, nA = p2 x p3, nB = p4 x p5 (each normal's two factors
// taken straight from one pair of free nodes, so a test can set the normals it wants).
HingeStencil<6> free_normal_stencil(bool twist) {
  HingeStencil<6> stencil;
  stencil.normal_a.first[2] = 1.0;
  stencil.normal_a.second[3] = 1.0;
  stencil.normal_b.first[4] = 1.0;
  stencil.normal_b.second[5] = 1.0;
  stencil.twist = twist;
  return stencil;
}

// Positions with edge (0,0,0) -> (length,0,0) and the given normals: p2 x p3 = na, p4 x p5 = nb.
StencilPositions<6> with_normals(const Vec3& na, const Vec3& nb, double length = 1.0) {
  StencilPositions<6> p = StencilPositions<6>::Zero();
  p.col(1) = Vec3(length, 0.0, 0.0);
  const auto factors = [](const Vec3& n, Vec3* a, Vec3* b) {
    // Any a perpendicular to n, then b = (n x a) / |a|^2 gives a x b = n.
    const Vec3 helper = std::abs(n.x()) < 0.9 * n.norm() ? Vec3::UnitX() : Vec3::UnitY();
    *a = n.cross(helper).normalized();
    *b = n.cross(*a);
  };
  Vec3 a, b;
  factors(na, &a, &b);
  p.col(2) = a;
  p.col(3) = b;
  factors(nb, &a, &b);
  p.col(4) = a;
  p.col(5) = b;
  return p;
}

TEST(HingeKernel, StencilFixtureHasTheRequestedNormals) {
  const Vec3 na(0.3, -0.2, 1.1), nb(-0.7, 0.4, 0.5);
  const StencilPositions<6> p = with_normals(na, nb);
  const HingeStencil<6> stencil = free_normal_stencil(false);
  EXPECT_LT((stencil.normal_a.evaluate(p) - na).norm(), 1e-14);
  EXPECT_LT((stencil.normal_b.evaluate(p) - nb).norm(), 1e-14);
}

// nA = (alpha, 0, 1), nB = (beta, -sin t, cos t): the components across the edge (the x axis)
// are at angle t whatever alpha and beta. With alpha = beta = 1 and t near pi, the angle of
// the full normals (atan2(s, nA . nB), nA . nB = 1 + cos t ~ 0) reads ~ pi/2 and turns by
// ~pi for a millionth of a radian; the dihedral angle stays t.
TEST(HingeKernel, BendingAngleIsTheDihedralAcrossTheEdge) {
  const HingeStencil<6> stencil = free_normal_stencil(false);
  for (const double t : {0.4, 1.2, std::numbers::pi / 2.0, 2.9, std::numbers::pi - 0.01}) {
    for (const auto& [alpha, beta] : {std::pair{0.0, 0.0}, {1.0, 1.0}, {0.8, -1.5}, {2.0, 0.5}}) {
      const Vec3 na(alpha, 0.0, 1.0), nb(beta, -std::sin(t), std::cos(t));
      const HingeAngles angles = hinge_angles<6>(with_normals(na, nb), stencil);
      EXPECT_NEAR(angles.bending, t, 1e-12) << "t " << t << " alpha " << alpha << " beta " << beta;
    }
  }
  // Continuity where the old angle of the full normals was undefined (s = nA . nB = 0).
  const double t = std::numbers::pi - 1e-9;
  const HingeAngles near_singular = hinge_angles<6>(
      with_normals(Vec3(1.0, 0.0, 1.0), Vec3(1.0, -std::sin(t), std::cos(t))), stencil);
  const HingeAngles moved = hinge_angles<6>(
      with_normals(Vec3(1.0, 0.0, 1.0), Vec3(1.0 + 1e-7, -std::sin(t), std::cos(t))), stencil);
  EXPECT_NEAR(near_singular.bending, t, 1e-12);
  EXPECT_NEAR(moved.bending, near_singular.bending, 1e-12);
}

// Richardson-extrapolated central difference of f along direction d.
template <typename F>
double directional(const F& f, const Eigen::Matrix<double, 18, 1>& x,
                   const Eigen::Matrix<double, 18, 1>& d, double h) {
  const auto central = [&](double step) {
    return (f(x + step * d) - f(x - step * d)) / (2 * step);
  };
  return (4.0 * central(h / 2.0) - central(h)) / 3.0;
}

// Gradient and Hessian of the hinge energy against finite differences on random stencils
// whose normals have large components along the edge (|alpha|, |beta| up to ~1 |n|).
TEST(HingeKernel, EnergyDerivativesMatchFiniteDifferencesOnWarpedStencils) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  using Vec18 = Eigen::Matrix<double, 18, 1>;
  using Mat18 = Eigen::Matrix<double, 18, 18>;
  for (const bool twist : {false, true}) {
    const HingeStencil<6> stencil = free_normal_stencil(twist);
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 na(uniform(rng), uniform(rng), 1.0 + 0.5 * uniform(rng));
      const Vec3 nb(uniform(rng), uniform(rng) - 1.0, uniform(rng));
      StencilPositions<6> p = with_normals(na, nb, 0.8 + 0.3 * uniform(rng));
      for (int c = 0; c < 6; ++c) p.col(c) += 0.05 * Vec3(uniform(rng), uniform(rng), uniform(rng));
      HingeRest rest;
      rest.stiffness = 1.3;
      rest.bending = 0.2;
      rest.twist = 0.1;
      const auto energy = [&](const Vec18& x) {
        return hinge_bending_energy<6>(
            StencilPositions<6>(Eigen::Map<const StencilPositions<6>>(x.data())), stencil, rest,
            nullptr, nullptr);
      };
      const auto gradient = [&](const Vec18& x) {
        Vec18 g;
        hinge_bending_energy<6>(
            StencilPositions<6>(Eigen::Map<const StencilPositions<6>>(x.data())), stencil, rest, &g,
            nullptr);
        return g;
      };
      const Vec18 x = Eigen::Map<const Vec18>(p.data());
      Vec18 g;
      Mat18 h;
      ASSERT_TRUE(std::isfinite(hinge_bending_energy<6>(p, stencil, rest, &g, &h)));
      for (int k = 0; k < 18; ++k) {
        const Vec18 d = Vec18::Unit(k);
        const double fd = directional(energy, x, d, 1e-4);
        EXPECT_NEAR(g[k], fd, 1e-7 * (1.0 + g.norm())) << "gradient " << k << " trial " << trial;
        const Vec18 column = (gradient(x + 5e-5 * d) - gradient(x - 5e-5 * d)) / 1e-4;
        const Vec18 column_half = (gradient(x + 2.5e-5 * d) - gradient(x - 2.5e-5 * d)) / 5e-5;
        const Vec18 fd_column = (4.0 * column_half - column) / 3.0;
        EXPECT_LT((h.col(k) - fd_column).norm(), 1e-6 * (1.0 + h.norm()))
            << "hessian column " << k << " trial " << trial << " twist " << twist;
      }
      EXPECT_LT((h - h.transpose()).norm(), 1e-12 * (1.0 + h.norm()));
    }
  }
}

}  // namespace
}  // namespace valveplan::fem
