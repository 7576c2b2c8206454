// The surface barrier law (see the header).
#include "fem/terms/surface_barrier.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "fem/core/check.hpp"

namespace valveplan::fem {

void SurfaceBarrierParameters::validate() const {
  auto require = [](bool ok, const std::string& key, const std::string& range, double value) {
    if (ok) return;
    std::ostringstream message;
    message << "must be " << range << ", got " << value;
    throw ConfigError(key, message.str());
  };
  require(std::isfinite(distance) && distance > 0.0, "contact.barrier_distance",
          "a finite distance > 0 [mm]", distance);
  require(std::isfinite(stiffness) && stiffness > 0.0, "contact.barrier_stiffness",
          "a finite stiffness > 0 [N/mm]", stiffness);
}

BarrierValue surface_barrier(const SurfaceBarrierParameters& parameters, double squared) {
  const double dhat = parameters.distance, kappa = parameters.stiffness;
  BarrierValue b;
  if (squared >= dhat * dhat) return b;
  if (!(squared > 0.0)) {
    b.value = std::numeric_limits<double>::infinity();
    return b;
  }
  const double d = std::sqrt(squared), gap = d - dhat, log_ratio = std::log(d / dhat);
  const double psi = -kappa * gap * gap * log_ratio;
  const double psi1 = -kappa * (2.0 * gap * log_ratio + gap * gap / d);
  const double psi2 = -kappa * (2.0 * log_ratio + 4.0 * gap / d - gap * gap / squared);
  b.value = psi;
  b.first = psi1 / (2.0 * d);
  b.second = (psi2 - psi1 / d) / (4.0 * squared);
  return b;
}

}  // namespace valveplan::fem
