// The parametric D-shaped saddle annulus (see the header for the formula).
#include "fem/valve/saddle_annulus.hpp"

#include <cmath>
#include <numbers>

#include "fem/core/check.hpp"

namespace valveplan::fem {

Vec3 saddle_annulus_point(double theta, const MitralValveParameters& parameters) {
  const double half_width = 0.5 * parameters.intercommissural_diameter;
  const double sine = std::sin(theta);
  const double depth =
      sine >= 0.0 ? parameters.anterior_depth_fraction : 1.0 - parameters.anterior_depth_fraction;
  const double saddle_height =
      parameters.saddle_height_ratio * parameters.intercommissural_diameter;
  return {half_width * std::cos(theta), depth * parameters.anteroposterior_diameter * sine,
          -0.5 * saddle_height * std::cos(2.0 * theta)};
}

std::vector<Vec3> saddle_annulus_polyline(const MitralValveParameters& parameters, int samples) {
  VP_CHECK(samples >= 8 && samples % 2 == 0, "an even sample count >= 8 expected");
  std::vector<Vec3> loop(samples);
  for (int k = 0; k < samples; ++k)
    loop[k] = saddle_annulus_point(2.0 * std::numbers::pi * k / samples, parameters);
  const Vec3 centroid = fit_plane(loop).centroid;
  for (Vec3& point : loop) point -= centroid;
  return loop;
}

AnnulusCurve saddle_annulus(const MitralValveParameters& parameters, int anterior_divisions,
                            int posterior_divisions) {
  constexpr int samples = 4096;
  return resample_annulus_arcs(saddle_annulus_polyline(parameters, samples), samples / 2,
                               anterior_divisions, posterior_divisions,
                               parameters.commissural_refinement_zone(),
                               parameters.commissural_refinement);
}

}  // namespace valveplan::fem
