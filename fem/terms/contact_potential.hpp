// The Kamensky contact potential as FEBio's "contact potential" interface implements it
// (DESIGN.md §3): a radial force law between two Gauss points of shell surfaces, its
// closed-form pair energy, and the per-pair kernel (energy, gradient and Hessian with
// respect to the pair vector d = x_i - x_j) that ContactTerm sums over pairs.
//
// Force law along the pair direction, r = |d| [mm]:
//   f(r) = k_c / r^p - C2            for r < R_in
//   f(r) = C1 (r - R_out)^2          for R_in <= r < R_out
//   f(r) = 0                         for r >= R_out
//   C1 = p k_c / (2 (R_out - R_in) R_in^(p+1)),   C2 = k_c / R_in^p - C1 (R_in - R_out)^2.
// f is C^1 at R_in and at R_out (f and f' match there) and f'' jumps at both, so Phi is
// C^2: the pair Hessian is continuous but its derivative jumps at those two radii, which
// finite-difference checks of the Hessian must keep away from.
// f is a force per area squared [N/mm^4]: the force between two surface patches dA_i, dA_j
// is f dA_i dA_j, so summing f w_j over the other surface's Gauss points gives a traction.
//
// Pair energy Phi(r) = integral_r^R_out f(s) ds, so Phi' = -f (repulsive) and Phi'' = -f':
//   Phi(r) = 0                                                        r >= R_out
//   Phi(r) = C1 (R_out - r)^3 / 3                                     R_in <= r < R_out
//   Phi(r) = C1 (R_out - R_in)^3 / 3
//            + k_c (r^(1-p) - R_in^(1-p)) / (p - 1) - C2 (R_in - r)   r < R_in
// Phi grows like r^(1-p) as r -> 0: a barrier for p > 1.
//
// Choice of k_c. The paper sets FEBio's k_c = 2, a multiplier of a scale its FEBio build
// applies and does not print. For two parallel infinite sheets at separation d, summing
// the pair force over the other sheet gives the normal traction
//   T(d) = integral_plane f(r) (d / r) dA = 2 pi d integral_d^R_out f(r) dr = 2 pi d Phi(d),
// i.e. T(d) = 2 pi d C1 (R_out - d)^3 / 3 for d >= R_in. We take the scale 6.5e-5 N, so
// k_c = 2 x 6.5e-5 = 1.3e-4 N: with p = 4, R_in = 0.2 mm, R_out = 0.5 mm, T(0.3 mm) =
// 104.72 k_c = 0.01361 MPa, i.e. two leaflets pressed at 100 mmHg (0.013332 MPa) settle at
// d = 0.302 mm, between R_in and R_out as the workflow requires.
#pragma once

#include "fem/core/types.hpp"

namespace valveplan::fem {

/// How contact pairs are selected (rule 4 of ContactTerm): each pair of Gauss points by
/// itself, or per element pair as FEBio's FEContactPotential does.
enum class ContactPairSelection { points, elements };

/// Parameters of the contact potential (DESIGN.md §2 defaults). Units: mm, N.
struct ContactParameters {
  double k_c = 1.3e-4;  ///< potential scale [N] (paper's k_c = 2 times the scale 6.5e-5 N)
  double p = 4.0;       ///< exponent of the near-field barrier [-], > 1
  double r_in = 0.2;    ///< R_in: end of the barrier branch [mm], > 0
  double r_out = 0.5;   ///< R_out: cut-off distance [mm], > R_in
  /// Normal tolerance [-] in [0, 1]: a pair interacts only when its direction d^ satisfies
  /// |d^ . n| >= w_tol against the unit normals of both Gauss points (FEBio compares against
  /// the primary point's normal; see ContactTerm for where the normals are taken).
  double w_tol = 0.6;
  /// Gauss points per direction of the contact quadrature on quads [-]: 2, 3 or 4
  /// (Gauss-Legendre n x n); triangles get the 3-point rule for 2 and the 6-point
  /// (degree 4, Strang-Fix) rule for 3 and 4. 0 = per element from its size h (sqrt of
  /// the reference area, of twice it for triangles): n = clamp(ceil(2 h / R_out), 2, 4),
  /// so the points are at most ~R_out / 2 apart and the force law's range is resolved
  /// (ContactTerm; on 1 mm elements the 2 x 2 rule gets the traction between parallel
  /// sheets wrong by up to ~100 %). Default 0.
  int quadrature = 0;
  /// Pair selection (see ContactTerm, rule 4). Default points: elements takes ~20 % fewer
  /// closure steps but moves the dilated valve's CA by +12 % from the 1 mm to the 0.75 mm
  /// mesh (README, "Contact pairs by element").
  ContactPairSelection selection = ContactPairSelection::points;

  /// Throws ConfigError naming the key ("contact.k_c", ...) and the allowed range.
  void validate() const;
};

/// Radial pair energy and its first two derivatives at one distance.
struct RadialPotential {
  double value = 0.0;   ///< Phi(r) [N/mm^3] (energy per area squared: N mm / mm^4)
  double first = 0.0;   ///< Phi'(r) = -f(r) [N/mm^4]
  double second = 0.0;  ///< Phi''(r) = -f'(r) [N/mm^5]
};

/// Pair energy and its derivatives with respect to the pair vector d = x_i - x_j.
struct PairEnergy {
  double value = 0.0;            ///< Phi(|d|)
  Vec3 gradient = Vec3::Zero();  ///< dPhi/dd = Phi' d^
  Mat3 hessian = Mat3::Zero();   ///< Phi'' d^ d^T + (Phi' / r) (I - d^ d^T)
};

/// The force law and pair energy for one parameter set, with C1, C2 precomputed.
class ContactPotential {
 public:
  /// Validates `parameters` (ConfigError when out of range).
  explicit ContactPotential(const ContactParameters& parameters);

  const ContactParameters& parameters() const { return parameters_; }
  double c1() const { return c1_; }  ///< C1 [N/mm^6]
  double c2() const { return c2_; }  ///< C2 [N/mm^4]

  /// Force per area squared f(r) [N/mm^4]; r > 0 [mm]. Positive = repulsive.
  double force(double r) const;
  /// f'(r) [N/mm^5].
  double force_derivative(double r) const;
  /// Phi(r), Phi'(r), Phi''(r); value = +inf at r = 0.
  RadialPotential radial(double r) const;
  /// Normal traction between two parallel infinite sheets at separation d [mm]:
  /// T(d) = 2 pi d Phi(d) [MPa] (no w_tol cut; see the file comment).
  double parallel_sheet_traction(double d) const;

 private:
  ContactParameters parameters_;
  double c1_ = 0.0;
  double c2_ = 0.0;
  double value_at_r_in_ = 0.0;  ///< Phi(R_in) = C1 (R_out - R_in)^3 / 3
};

/// Kernel: pair energy Phi(|d|) with gradient and Hessian with respect to d [mm].
/// For |d| >= R_out everything is zero; for d = 0 the value is +inf and derivatives zero.
PairEnergy contact_pair_energy(const Vec3& d, const ContactPotential& potential);

}  // namespace valveplan::fem
