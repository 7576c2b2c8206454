// Closed-polyline geometry of the annulus (see the header).
#include "fem/valve/annulus_curve.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

int wrap(int index, int count) { return ((index % count) + count) % count; }

}  // namespace

double closed_loop_perimeter(const std::vector<Vec3>& loop) {
  const int n = static_cast<int>(loop.size());
  double length = 0.0;
  for (int i = 0; i < n; ++i) length += (loop[wrap(i + 1, n)] - loop[i]).norm();
  return length;
}

std::vector<double> cumulative_arc_length(const std::vector<Vec3>& loop) {
  std::vector<double> arc(loop.size(), 0.0);
  for (size_t i = 1; i < loop.size(); ++i) arc[i] = arc[i - 1] + (loop[i] - loop[i - 1]).norm();
  return arc;
}

double arc_length_between(const std::vector<Vec3>& loop, int first, int last) {
  const int n = static_cast<int>(loop.size());
  double length = 0.0;
  for (int i = first; wrap(i, n) != wrap(last, n); ++i)
    length += (loop[wrap(i + 1, n)] - loop[wrap(i, n)]).norm();
  return length;
}

namespace {

// The points of the loop's arc from loop[first] forward to loop[last] at the arc lengths
// `targets` from loop[first] (non-decreasing, in [0, the arc's length]), by linear
// interpolation between the loop's points.
std::vector<Vec3> points_at_arc_lengths(const std::vector<Vec3>& loop, int first, int last,
                                        const std::vector<double>& targets) {
  const int n = static_cast<int>(loop.size());
  std::vector<Vec3> points;
  points.reserve(targets.size());
  int segment = first;         // current segment: loop[segment] -> loop[segment + 1]
  double segment_start = 0.0;  // arc length at loop[segment]
  for (const double target : targets) {
    for (;;) {
      const Vec3& a = loop[wrap(segment, n)];
      const Vec3& b = loop[wrap(segment + 1, n)];
      const double length = (b - a).norm();
      if (target <= segment_start + length || wrap(segment + 1, n) == wrap(last, n)) {
        const double t =
            length > 0.0 ? std::clamp((target - segment_start) / length, 0.0, 1.0) : 0.0;
        points.push_back((1.0 - t) * a + t * b);
        break;
      }
      segment_start += length;
      ++segment;
    }
  }
  return points;
}

}  // namespace

std::vector<Vec3> resample_arc_refined_ends(const std::vector<Vec3>& loop, int first, int last,
                                            int count, double end_zone, double factor) {
  const int n = static_cast<int>(loop.size());
  VP_CHECK(n >= 2 && count >= 1, "a loop of >= 2 points and count >= 1 expected");
  VP_CHECK(end_zone >= 0.0 && factor >= 1.0, "end_zone >= 0 and factor >= 1 expected");
  const double total = arc_length_between(loop, first, last);
  // Points at equal steps of the weighted length w(s) = s + (factor - 1) (the part of
  // [0, s] in the end zones): the spacing is `factor` times smaller in the zones.
  const double zone = std::min(end_zone, 0.5 * total);
  const double middle = total - 2.0 * zone;
  const double weighted = total + (factor - 1.0) * 2.0 * zone;
  const int points = factor == 1.0 || zone == 0.0
                         ? count
                         : std::max(1, static_cast<int>(std::lround(count * weighted / total)));
  std::vector<double> targets(points);
  for (int k = 0; k < points; ++k) {
    const double w = weighted * k / points;
    targets[k] = w <= factor * zone            ? w / factor
                 : w <= factor * zone + middle ? w - (factor - 1.0) * zone
                                               : total - (weighted - w) / factor;
  }
  return points_at_arc_lengths(loop, first, last, targets);
}

AnnulusCurve resample_annulus_arcs(const std::vector<Vec3>& loop, int commissure,
                                   int anterior_divisions, int posterior_divisions, double end_zone,
                                   double factor) {
  VP_CHECK(anterior_divisions >= 1 && posterior_divisions >= 1, "positive divisions expected");
  AnnulusCurve curve;
  curve.points =
      resample_arc_refined_ends(loop, 0, commissure, anterior_divisions, end_zone, factor);
  curve.anterolateral_commissure = static_cast<int>(curve.points.size());
  const std::vector<Vec3> posterior =
      resample_arc_refined_ends(loop, commissure, 0, posterior_divisions, end_zone, factor);
  curve.points.insert(curve.points.end(), posterior.begin(), posterior.end());
  return curve;
}

namespace {

// Arc-length centroid and second moment of a closed loop. Each segment is a uniform line
// density: its mass is its length, its centroid its midpoint, and its second moment about
// its midpoint (b - a)(b - a)^T length / 12.
void loop_moments(const std::vector<Vec3>& loop, Vec3* centroid, Mat3* moment) {
  const int n = static_cast<int>(loop.size());
  VP_CHECK(n >= 3, "a loop of >= 3 points expected");
  double total = 0.0;
  *centroid = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[wrap(i + 1, n)];
    const double length = (b - a).norm();
    total += length;
    *centroid += length * 0.5 * (a + b);
  }
  VP_CHECK(total > 0.0, "a loop of non-zero length expected");
  *centroid /= total;
  *moment = Mat3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[wrap(i + 1, n)];
    const double length = (b - a).norm();
    const Vec3 middle = 0.5 * (a + b) - *centroid;
    const Vec3 chord = b - a;
    *moment += length * (middle * middle.transpose() + chord * chord.transpose() / 12.0);
  }
}

}  // namespace

Mat3 principal_axes(const std::vector<Vec3>& loop) {
  Vec3 centroid;
  Mat3 moment;
  loop_moments(loop, &centroid, &moment);
  Eigen::SelfAdjointEigenSolver<Mat3> solver(moment);  // eigenvalues in increasing order
  Mat3 axes;
  for (int k = 0; k < 3; ++k) axes.col(k) = solver.eigenvectors().col(2 - k).normalized();
  return axes;
}

AnnularPlane fit_plane(const std::vector<Vec3>& loop) {
  Vec3 centroid;
  Mat3 moment;
  loop_moments(loop, &centroid, &moment);
  Eigen::SelfAdjointEigenSolver<Mat3> solver(moment);
  Vec3 normal = solver.eigenvectors().col(0).normalized();  // smallest eigenvalue first
  const int n = static_cast<int>(loop.size());
  Vec3 area = Vec3::Zero();  // vector area: 1/2 sum (p_i - c) x (p_i+1 - c)
  for (int i = 0; i < n; ++i)
    area += 0.5 * (loop[i] - centroid).cross(loop[wrap(i + 1, n)] - centroid);
  if (area.dot(normal) < 0.0) normal = -normal;
  return {centroid, normal};
}

double polar_angle(const Vec3& point) { return std::atan2(point.y(), point.x()); }

bool winds_once_about_axis(const std::vector<Vec3>& loop) {
  const int n = static_cast<int>(loop.size());
  if (n < 3) return false;
  double winding = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[wrap(i + 1, n)];
    if (a.head<2>().norm() == 0.0 || b.head<2>().norm() == 0.0) return false;
    // Signed angle from a to b about z, in (-pi, pi].
    const double step = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    if (!(step > 0.0)) return false;
    winding += step;
  }
  return std::abs(winding - 2.0 * std::numbers::pi) < 1e-6;
}

void dilate_in_plane(AnnulusCurve* curve, double factor) {
  for (Vec3& point : curve->points) point.head<2>() *= factor;
}

}  // namespace valveplan::fem
