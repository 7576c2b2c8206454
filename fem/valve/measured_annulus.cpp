// Valve frame of a measured annulus and papillary tip clustering (see the header).
#include "fem/valve/measured_annulus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

// Largest distance from the line through `origin` along unit `direction` (both in the
// plane normal to `normal`) of the in-plane projections of loop points first .. last
// (forward, wrapping, ends excluded); *deepest receives the index of the farthest point.
double arc_depth(const std::vector<Vec3>& loop, int first, int last, const Vec3& origin,
                 const Vec3& direction, const Vec3& normal, int* deepest) {
  const int n = static_cast<int>(loop.size());
  double depth = -1.0;
  *deepest = (first + 1) % n;
  for (int i = (first + 1) % n; i != last; i = (i + 1) % n) {
    Vec3 offset = loop[i] - origin;
    offset -= offset.dot(normal) * normal;
    const double distance = (offset - offset.dot(direction) * direction).norm();
    if (distance > depth) {
      depth = distance;
      *deepest = i;
    }
  }
  return depth;
}

// True when index i lies on the loop's arc from `first` forward to `last` (inclusive).
bool on_arc(int i, int first, int last, int n) {
  return ((i - first) % n + n) % n <= ((last - first) % n + n) % n;
}

}  // namespace

MeasuredAnnulus orient_measured_annulus(const MeasuredValveSkeleton& skeleton) {
  const std::vector<Vec3>& loop = skeleton.annulus;
  const int n = static_cast<int>(loop.size());
  const std::string& source = skeleton.annulus_source;
  if (n < 8)
    throw InputError(source, 0,
                     "an annulus loop needs at least 8 points, got " + std::to_string(n));
  const double perimeter = closed_loop_perimeter(loop);
  if (!(perimeter > 0.0)) throw InputError(source, 0, "the annulus loop has zero length");
  const AnnularPlane plane = fit_plane(loop);
  const Mat3 principal = principal_axes(loop);
  Vec3 area = Vec3::Zero();
  for (int i = 0; i < n; ++i)
    area += 0.5 * (loop[i] - plane.centroid).cross(loop[(i + 1) % n] - plane.centroid);
  if (area.norm() < 1e-6 * perimeter * perimeter)
    throw InputError(source, 0, "the annulus loop encloses no area (collinear points?)");

  // 1. The axis, toward the atrium.
  Vec3 z = plane.normal;
  if (!skeleton.papillary_points.empty()) {
    Vec3 mean = Vec3::Zero();
    for (const Vec3& point : skeleton.papillary_points) mean += point;
    mean /= static_cast<double>(skeleton.papillary_points.size());
    if ((mean - plane.centroid).dot(z) > 0.0) z = -z;
  }
  // 2. The commissures: extreme points along the major in-plane axis.
  Vec3 major = principal.col(0) - principal.col(0).dot(z) * z;
  major.normalize();
  int low = 0, high = 0;
  for (int i = 0; i < n; ++i) {
    const double along = (loop[i] - plane.centroid).dot(major);
    if (along < (loop[low] - plane.centroid).dot(major)) low = i;
    if (along > (loop[high] - plane.centroid).dot(major)) high = i;
  }
  // 3. The anterior arc.
  Vec3 chord = loop[high] - loop[low];
  chord -= chord.dot(z) * z;
  chord.normalize();
  int deepest_first = 0, deepest_second = 0;
  const double depth_first = arc_depth(loop, low, high, loop[low], chord, z, &deepest_first);
  const double depth_second = arc_depth(loop, high, low, loop[low], chord, z, &deepest_second);
  bool anterior_is_first = depth_first <= depth_second;
  if (skeleton.anterior_hint) {
    int nearest = 0;
    for (int i = 1; i < n; ++i)
      if ((loop[i] - *skeleton.anterior_hint).squaredNorm() <
          (loop[nearest] - *skeleton.anterior_hint).squaredNorm())
        nearest = i;
    anterior_is_first = on_arc(nearest, low, high, n);
  }
  // 4. The in-plane axes.
  const int deepest_anterior = anterior_is_first ? deepest_first : deepest_second;
  Vec3 y = z.cross(chord);
  if ((loop[deepest_anterior] - loop[low]).dot(y) < 0.0) y = -y;
  const Vec3 x = y.cross(z);

  MeasuredAnnulus result;
  result.frame.origin = plane.centroid;
  result.frame.axes.col(0) = x;
  result.frame.axes.col(1) = y;
  result.frame.axes.col(2) = z;
  std::vector<Vec3> local(n);
  for (int i = 0; i < n; ++i) local[i] = result.frame.to_local(loop[i]);
  int posteromedial = local[low].x() > local[high].x() ? low : high;
  int anterolateral = posteromedial == low ? high : low;
  double signed_area = 0.0;  // about +z, in the frame
  for (int i = 0; i < n; ++i)
    signed_area += local[i].x() * local[(i + 1) % n].y() - local[(i + 1) % n].x() * local[i].y();
  if (signed_area < 0.0) {
    std::reverse(local.begin(), local.end());
    posteromedial = n - 1 - posteromedial;
    anterolateral = n - 1 - anterolateral;
  }
  std::rotate(local.begin(), local.begin() + posteromedial, local.end());
  result.loop = std::move(local);
  result.anterolateral_commissure = ((anterolateral - posteromedial) % n + n) % n;
  return result;
}

AnnulusCurve resample_measured_annulus(const MeasuredAnnulus& annulus, int anterior_divisions,
                                       int posterior_divisions, double end_zone, double factor) {
  return resample_annulus_arcs(annulus.loop, annulus.anterolateral_commissure, anterior_divisions,
                               posterior_divisions, end_zone, factor);
}

std::pair<Vec3, Vec3> cluster_papillary_tips(const std::vector<Vec3>& points,
                                             const std::string& source) {
  const int n = static_cast<int>(points.size());
  if (n < 2)
    throw InputError(source, 0, "at least 2 papillary points are needed, got " + std::to_string(n));
  auto by_x = [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); };
  Vec3 centers[2] = {*std::min_element(points.begin(), points.end(), by_x),
                     *std::max_element(points.begin(), points.end(), by_x)};
  if (!(centers[1].x() - centers[0].x() > 0.0))
    throw InputError(source, 0,
                     "the papillary points do not split into two clusters along "
                     "the commissural axis");
  std::vector<int> label(n, -1);
  for (int iteration = 0; iteration < 100; ++iteration) {
    bool changed = false;
    for (int p = 0; p < n; ++p) {
      const int nearest =
          (points[p] - centers[0]).squaredNorm() <= (points[p] - centers[1]).squaredNorm() ? 0 : 1;
      changed |= nearest != label[p];
      label[p] = nearest;
    }
    Vec3 sums[2] = {Vec3::Zero(), Vec3::Zero()};
    int counts[2] = {0, 0};
    for (int p = 0; p < n; ++p) {
      sums[label[p]] += points[p];
      ++counts[label[p]];
    }
    if (counts[0] == 0 || counts[1] == 0)
      throw InputError(source, 0, "the papillary points do not form two clusters");
    for (int c = 0; c < 2; ++c) centers[c] = sums[c] / counts[c];
    if (!changed) break;
  }
  if (centers[0].x() > centers[1].x()) std::swap(centers[0], centers[1]);
  return {centers[0], centers[1]};
}

}  // namespace valveplan::fem
