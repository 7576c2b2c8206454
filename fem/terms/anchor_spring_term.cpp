// Anchor springs (see the header).
#include "fem/terms/anchor_spring_term.hpp"

#include <algorithm>
#include <cmath>

#include "fem/core/check.hpp"

namespace valveplan::fem {

AnchorSpringTerm::AnchorSpringTerm(std::vector<Anchor> anchors) : anchors_(std::move(anchors)) {
  for (const Anchor& anchor : anchors_) {
    if (!(std::isfinite(anchor.stiffness) && anchor.stiffness >= 0.0))
      throw ConfigError("anchor.stiffness", "must be >= 0 [N/mm]");
    VP_CHECK(anchor.node >= 0, "negative anchor node");
    largest_node_ = std::max(largest_node_, anchor.node);
  }
}

double AnchorSpringTerm::evaluate(const VectorXd& x, VectorXd* grad, Triplets* hess) const {
  VP_CHECK(x.size() >= 3 * (largest_node_ + 1), "DOF vector too short for the anchors");
  VP_CHECK(!grad || grad->size() == x.size(), "gradient size differs from x");
  double energy = 0.0;
  for (const Anchor& anchor : anchors_) {
    const Vec3 offset = x.segment<3>(3 * anchor.node) - anchor.point;
    energy += 0.5 * anchor.stiffness * offset.squaredNorm();
    if (grad) grad->segment<3>(3 * anchor.node) += anchor.stiffness * offset;
    if (hess)
      for (int d = 0; d < 3; ++d)
        hess->emplace_back(3 * anchor.node + d, 3 * anchor.node + d, anchor.stiffness);
  }
  return energy;
}

}  // namespace valveplan::fem
