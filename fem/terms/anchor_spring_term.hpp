// Anchor springs: each listed node tied to a fixed anchor point by linear springs of
// stiffness k in x, y and z (a zero-rest-length spring to the ground), e.g. the compliant
// annulus of DESIGN.md §2 (k = 0.3 N/mm per annulus node, anchors at the reference
// positions). For node i with anchor a_i:
//     E = sum_i k_i/2 |x_i - a_i|^2,   dE/dx_i = k_i (x_i - a_i),   d2E/dx_i2 = k_i I.
// The radial component of this force is the radial spring of the compliant annulus; the
// same k also holds the node along the annulus and the valve axis (the heart wall behind it).
#pragma once

#include <string_view>
#include <vector>

#include "fem/core/energy_term.hpp"

namespace valveplan::fem {

/// One node on a spring to a fixed point.
struct Anchor {
  int node = 0;
  Vec3 point = Vec3::Zero();  ///< anchor position [mm]
  double stiffness = 0.0;     ///< k [N/mm], >= 0
};

class AnchorSpringTerm final : public EnergyTerm {
 public:
  /// Throws ConfigError ("anchor.stiffness") for a negative or non-finite k.
  explicit AnchorSpringTerm(std::vector<Anchor> anchors);

  std::string_view name() const override { return "anchors"; }
  double evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const override;

  const std::vector<Anchor>& anchors() const { return anchors_; }

 private:
  std::vector<Anchor> anchors_;
  int largest_node_ = -1;
};

}  // namespace valveplan::fem
