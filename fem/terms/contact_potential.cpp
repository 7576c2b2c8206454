// The Kamensky contact force law, its pair energy and the pair kernel (see the header).
#include "fem/terms/contact_potential.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

void require(bool ok, const std::string& key, const std::string& range, double value) {
  if (ok) return;
  std::ostringstream message;
  message << "must be " << range << ", got " << value;
  throw ConfigError(key, message.str());
}

}  // namespace

void ContactParameters::validate() const {
  require(std::isfinite(k_c) && k_c > 0.0, "contact.k_c", "a finite force > 0 [N]", k_c);
  require(std::isfinite(p) && p > 1.0, "contact.p", "a finite exponent > 1", p);
  require(std::isfinite(r_in) && r_in > 0.0, "contact.r_in", "a finite distance > 0 [mm]", r_in);
  require(std::isfinite(r_out) && r_out > r_in, "contact.r_out", "a finite distance > r_in [mm]",
          r_out);
  require(w_tol >= 0.0 && w_tol <= 1.0, "contact.w_tol", "in [0, 1]", w_tol);
  require(quadrature == 0 || (quadrature >= 2 && quadrature <= 4), "contact.quadrature",
          "0 (automatic), 2, 3 or 4", quadrature);
}

ContactPotential::ContactPotential(const ContactParameters& parameters) : parameters_(parameters) {
  parameters_.validate();
  const double k_c = parameters_.k_c;
  const double p = parameters_.p;
  const double r_in = parameters_.r_in;
  const double r_out = parameters_.r_out;
  c1_ = 0.5 * p * k_c / ((r_out - r_in) * std::pow(r_in, p + 1.0));
  c2_ = k_c / std::pow(r_in, p) - c1_ * (r_in - r_out) * (r_in - r_out);
  value_at_r_in_ = c1_ * std::pow(r_out - r_in, 3) / 3.0;
}

double ContactPotential::force(double r) const {
  const ContactParameters& c = parameters_;
  if (r < c.r_in) return c.k_c / std::pow(r, c.p) - c2_;
  if (r < c.r_out) return c1_ * (r - c.r_out) * (r - c.r_out);
  return 0.0;
}

double ContactPotential::force_derivative(double r) const {
  const ContactParameters& c = parameters_;
  if (r < c.r_in) return -c.p * c.k_c / std::pow(r, c.p + 1.0);
  if (r < c.r_out) return 2.0 * c1_ * (r - c.r_out);
  return 0.0;
}

RadialPotential ContactPotential::radial(double r) const {
  const ContactParameters& c = parameters_;
  RadialPotential out;
  if (r >= c.r_out) return out;
  if (r >= c.r_in) {
    const double gap = c.r_out - r;
    out.value = c1_ * gap * gap * gap / 3.0;
  } else if (r > 0.0) {
    out.value = value_at_r_in_ +
                c.k_c * (std::pow(r, 1.0 - c.p) - std::pow(c.r_in, 1.0 - c.p)) / (c.p - 1.0) -
                c2_ * (c.r_in - r);
  } else {
    out.value = std::numeric_limits<double>::infinity();
    return out;
  }
  out.first = -force(r);
  out.second = -force_derivative(r);
  return out;
}

double ContactPotential::parallel_sheet_traction(double d) const {
  return 2.0 * std::numbers::pi * d * radial(d).value;
}

PairEnergy contact_pair_energy(const Vec3& d, const ContactPotential& potential) {
  PairEnergy out;
  const double r = d.norm();
  if (r >= potential.parameters().r_out) return out;
  const RadialPotential phi = potential.radial(r);
  out.value = phi.value;
  if (!(r > 0.0)) return out;
  const Vec3 direction = d / r;
  const Mat3 along = direction * direction.transpose();
  out.gradient = phi.first * direction;
  out.hessian = phi.second * along + (phi.first / r) * (Mat3::Identity() - along);
  return out;
}

}  // namespace valveplan::fem
