// The barrier that keeps triangulated leaflet surfaces apart (fem/terms/
// surface_barrier_term.hpp): its parameters and the scalar law. NOT part of the published
// method: the Kamensky contact between Gauss points (fem/terms/contact_term.hpp) lets a
// free edge or a fold pass through a leaflet where its pairs are excluded by the normal
// test or fall between Gauss points (docs/closure_history.md, "Leaflets through each
// other"). This barrier acts only where two mid-surfaces come closer than d^ = 0.1 mm, a
// quarter of the leaflet thickness (0.396 mm, DESIGN.md §2) and half of R_in, so two
// leaflets in ordinary contact (settled at ~0.3 mm by the contact potential) never feel it.
//
// The law is the log barrier of Incremental Potential Contact (Li et al. 2020, SIGGRAPH,
// eq. 6) on the unsigned distance d between two primitives:
//   psi(d) = -kappa (d - d^)^2 ln(d / d^)  for 0 < d < d^,  0 for d >= d^,  +inf at d <= 0,
// C^2 at d^ (psi, psi', psi'' all vanish there) and unbounded as d -> 0, so a path that
// keeps the energy finite never lets two primitives touch.
//   psi'(d)  = -kappa [2 (d - d^) ln(d / d^) + (d - d^)^2 / d],
//   psi''(d) = -kappa [2 ln(d / d^) + 4 (d - d^) / d - (d - d^)^2 / d^2].
// kappa [N/mm]: the force -psi'(d^/2) = 1.19 kappa d^ of one pair at half the barrier
// distance; the default 0.1 N/mm gives 0.012 N there, about 100 mmHg (0.0133 MPa) on the
// ~1 mm^2 that one node of the default 1 mm mesh carries, and grows without bound closer in.
#pragma once

namespace valveplan::fem {

struct SurfaceBarrierParameters {
  double distance = 0.1;   ///< d^ [mm]: the barrier acts below this primitive distance
  double stiffness = 0.1;  ///< kappa [N/mm]
  /// Throws ConfigError ("contact.barrier_distance", "contact.barrier_stiffness").
  void validate() const;
};

/// psi and its first two derivatives in the squared distance s = d^2 (the primitives'
/// distances come squared): E(s) = psi(sqrt(s)), E' = psi' / (2 d),
/// E'' = (psi'' - psi' / d) / (4 d^2).
struct BarrierValue {
  double value = 0.0;   ///< [N mm]
  double first = 0.0;   ///< dE/ds [N / mm]
  double second = 0.0;  ///< d2E/ds2 [N / mm^3]
};

/// The barrier at squared distance s [mm^2]: zeros for s >= d^2, +inf value for s <= 0.
BarrierValue surface_barrier(const SurfaceBarrierParameters& parameters, double squared);

}  // namespace valveplan::fem
