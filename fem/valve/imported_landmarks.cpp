// Landmarks of an imported valve (see the header).
#include "fem/valve/imported_landmarks.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "fem/core/check.hpp"
#include "fem/valve/annulus_curve.hpp"
#include "fem/valve/leaflet_topology.hpp"

namespace valveplan::fem {
namespace {

std::vector<Vec3> positions(const Mesh& mesh, const std::vector<int>& nodes) {
  std::vector<Vec3> out;
  for (int node : nodes) out.push_back(mesh.nodes[node]);
  return out;
}

Vec3 mean(const std::vector<Vec3>& points) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

/// Unit normal of the unweighted least-squares plane of the points (for orientation only).
Vec3 point_cloud_normal(const std::vector<Vec3>& points) {
  const Vec3 centre = mean(points);
  Mat3 moment = Mat3::Zero();
  for (const Vec3& p : points) moment += (p - centre) * (p - centre).transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> solver(moment);
  return solver.eigenvectors().col(0).normalized();
}

/// Sum of the shells' vector areas [mm^2] (quads split on the 0-2 diagonal).
Vec3 vector_area(const Mesh& mesh, const std::vector<int>& shells) {
  Vec3 area = Vec3::Zero();
  for (int e : shells) {
    const ShellElement& shell = mesh.shells[e];
    const Vec3& x0 = mesh.nodes[shell.nodes[0]];
    area += 0.5 * (mesh.nodes[shell.nodes[1]] - x0).cross(mesh.nodes[shell.nodes[2]] - x0);
    if (shell.is_quad())
      area += 0.5 * (mesh.nodes[shell.nodes[2]] - x0).cross(mesh.nodes[shell.nodes[3]] - x0);
  }
  return area;
}

void flip(ShellElement* shell) {
  if (shell->is_quad())
    std::swap(shell->nodes[1], shell->nodes[3]);
  else
    std::swap(shell->nodes[1], shell->nodes[2]);
}

/// The loop rotated so that `start` comes first.
std::vector<int> rotated(std::vector<int> loop, int start) {
  const auto at = std::find(loop.begin(), loop.end(), start);
  VP_CHECK(at != loop.end(), "the start node must be on the loop");
  std::rotate(loop.begin(), at, loop.end());
  return loop;
}

/// The loop run backwards from the same first node.
std::vector<int> reversed(std::vector<int> loop) {
  std::reverse(loop.begin() + 1, loop.end());
  return loop;
}

/// Orients a loop counter-clockwise about `atrial` (keeping its first node).
std::vector<int> counter_clockwise(const Mesh& mesh, std::vector<int> loop, const Vec3& atrial) {
  const AnnularPlane plane = fit_plane(positions(mesh, loop));
  return plane.normal.dot(atrial) < 0.0 ? reversed(std::move(loop)) : loop;
}

/// Orders a set as a loop: as listed, along the boundary, or "auto" (listed when it is
/// already an edge loop).
std::vector<int> ordered_loop(const MeshSource& source, const std::vector<int>& shells,
                              const std::vector<int>& members, const std::string& order, int start,
                              const std::string& what) {
  if (order == "listed" || (order == "auto" && is_edge_loop(source.mesh, shells, members)))
    return rotated(members, start);
  return boundary_loop(source, shells, members, start, what);
}

int index_in(const std::vector<int>& loop, int node) {
  return static_cast<int>(std::find(loop.begin(), loop.end(), node) - loop.begin());
}

/// Arc length from loop[from] forward to loop[to] [mm].
double forward_arc(const Mesh& mesh, const std::vector<int>& loop, int from, int to) {
  return arc_length_between(positions(mesh, loop), from, to);
}

/// Loop index nearest (in arc length, as the generator's LeafletGrid::nearest_column) to
/// `position` [mm] along the loop from loop[0].
int nearest_by_arc(const std::vector<double>& arc, double perimeter, double position) {
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(arc.size()); ++i) {
    double distance = std::fmod(std::abs(arc[i] - position), perimeter);
    distance = std::min(distance, perimeter - distance);
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

/// The node of `group` nearest to the group's centroid, and the centroid.
std::pair<int, Vec3> group_tip(const Mesh& mesh, const std::vector<int>& group) {
  const Vec3 centre = mean(positions(mesh, group));
  int best = group.front();
  for (int node : group)
    if ((mesh.nodes[node] - centre).norm() < (mesh.nodes[best] - centre).norm()) best = node;
  return {best, centre};
}

}  // namespace

ValveLandmarks imported_landmarks(MeshSource* working, const LandmarkInputs& inputs,
                                  bool* flipped) {
  Mesh& mesh = working->mesh;
  const std::string file = working->file.string();
  VP_CHECK(inputs.annulus_members.size() >= 3, "the loader checks the annulus size");

  // Atrial direction; leaflet normals made to point to it.
  const std::vector<Vec3> annulus_points = positions(mesh, inputs.annulus_members);
  const Vec3 centre = mean(annulus_points);
  Vec3 atrial = point_cloud_normal(annulus_points);
  const Vec3 leaflet_area = vector_area(mesh, inputs.leaflet_shells);
  *flipped = false;
  if (inputs.frame) {
    atrial = inputs.frame->z_axis();
    if (leaflet_area.dot(atrial) < 0.0) {
      for (int e : inputs.leaflet_shells) flip(&mesh.shells[e]);
      *flipped = true;
    }
  } else if (!inputs.papillary_nodes.empty()) {
    const Vec3 tips = mean(positions(mesh, inputs.papillary_nodes));
    if ((tips - centre).dot(atrial) > 0.0) atrial = -atrial;
    if (leaflet_area.dot(atrial) < 0.0) {
      for (int e : inputs.leaflet_shells) flip(&mesh.shells[e]);
      *flipped = true;
    }
  } else if (leaflet_area.dot(atrial) < 0.0) {
    atrial = -atrial;
  }

  // Annulus loop, counter-clockwise about the atrial direction.
  const int first = inputs.annulus_start.value_or(inputs.annulus_members.front());
  std::vector<int> loop = ordered_loop(*working, inputs.leaflet_shells, inputs.annulus_members,
                                       inputs.annulus_order, first, inputs.annulus_what);
  loop = counter_clockwise(mesh, std::move(loop), atrial);
  {
    const Mat3 axes = principal_axes(positions(mesh, loop));
    const std::vector<Vec3> points = positions(mesh, loop);
    double spread = 0.0;
    for (const Vec3& p : points) spread = std::max(spread, (p - centre).norm());
    double width = 0.0;
    for (const Vec3& p : points) width = std::max(width, std::abs((p - centre).dot(axes.col(1))));
    if (!(width > 1e-9 * spread))
      throw InputError(
          file, working->nodes[loop.front()].line,
          inputs.annulus_what + ": the annulus nodes are collinear (no annular plane)");
  }

  ValveLandmarks landmarks;
  // z: the annular plane's (arc-length weighted) normal, toward the atrium.
  AnnularPlane plane = fit_plane(positions(mesh, loop));
  if (plane.normal.dot(atrial) < 0.0) plane.normal = -plane.normal;
  const Vec3 z = inputs.frame ? inputs.frame->z_axis() : plane.normal;
  Vec3 x;
  auto in_plane = [&](const Vec3& v) { return Vec3(v - v.dot(z) * z); };

  if (inputs.kind == ValveKind::mitral) {
    int posteromedial = -1, anterolateral = -1;
    std::vector<int> ends;
    if (inputs.commissures) {
      ends = *inputs.commissures;
    } else {
      const Vec3 major = in_plane(principal_axes(positions(mesh, loop)).col(0)).normalized();
      int low = loop.front(), high = loop.front();
      for (int node : loop) {
        if ((mesh.nodes[node] - centre).dot(major) < (mesh.nodes[low] - centre).dot(major))
          low = node;
        if ((mesh.nodes[node] - centre).dot(major) > (mesh.nodes[high] - centre).dot(major))
          high = node;
      }
      ends = {low, high};
    }
    if (inputs.frame) {
      // The given frame decides: the commissure at larger x is the posteromedial one.
      const Vec3 axis = inputs.frame->x_axis();
      // The loop runs counter-clockwise from it over the anterior arc.
      if ((mesh.nodes[ends[0]] - mesh.nodes[ends[1]]).dot(axis) < 0.0) std::swap(ends[0], ends[1]);
    }
    const int i1 = index_in(loop, ends[0]);
    const int i2 = index_in(loop, ends[1]);
    // Arc 1 runs forward from ends[0] to ends[1], arc 2 from ends[1] to ends[0].
    std::set<int> anterior_nodes;
    for (int e : inputs.anterior_shells)
      for (int a = 0; a < mesh.shells[e].node_count(); ++a)
        anterior_nodes.insert(mesh.shells[e].nodes[a]);
    const int n = static_cast<int>(loop.size());
    auto anterior_count = [&](int from, int to) {
      int count = 0;
      for (int k = (from + 1) % n; k != to; k = (k + 1) % n)
        count += anterior_nodes.count(loop[k]) ? 1 : 0;
      return count;
    };
    const int count1 = anterior_count(i1, i2);
    const int count2 = anterior_count(i2, i1);
    const bool arc1_anterior =
        inputs.frame       ? true
        : count1 != count2 ? count1 > count2
                           : forward_arc(mesh, loop, i1, i2) <= forward_arc(mesh, loop, i2, i1);
    posteromedial = arc1_anterior ? ends[0] : ends[1];
    anterolateral = arc1_anterior ? ends[1] : ends[0];
    if (!inputs.annulus_start) loop = rotated(loop, posteromedial);
    x = inputs.frame ? inputs.frame->x_axis()
                     : in_plane(mesh.nodes[posteromedial] - mesh.nodes[anterolateral]);
    if (!(x.norm() > 0.0))
      throw InputError(file, working->nodes[posteromedial].line,
                       "the two commissures coincide in the annular plane");
    x.normalize();
    landmarks.commissure_posteromedial = posteromedial;
    landmarks.commissure_anterolateral = anterolateral;
  } else if (inputs.frame) {
    x = inputs.frame->x_axis();
  } else {
    x = in_plane(principal_axes(positions(mesh, loop)).col(0)).normalized();
    if ((mesh.nodes[loop.front()] - centre).dot(x) < 0.0) x = -x;
  }
  const Vec3 y = z.cross(x).normalized();
  x = y.cross(z);

  landmarks.annulus_loop = loop;
  landmarks.annular_plane = plane;
  if (inputs.frame) {
    landmarks.frame = *inputs.frame;
  } else {
    landmarks.frame.origin = landmarks.annular_plane.centroid;
    landmarks.frame.axes.col(0) = x;
    landmarks.frame.axes.col(1) = y;
    landmarks.frame.axes.col(2) = z;
  }
  const ValveFrame& frame = landmarks.frame;
  auto local_x = [&](int node) { return frame.to_local(mesh.nodes[node]).x(); };

  if (inputs.kind == ValveKind::mitral) {
    // Arc midpoints, measured from the posteromedial commissure.
    const std::vector<int> from_commissure = rotated(loop, landmarks.commissure_posteromedial);
    const std::vector<Vec3> points = positions(mesh, from_commissure);
    const std::vector<double> arc = cumulative_arc_length(points);
    const double perimeter = closed_loop_perimeter(points);
    const double anterior_arc = arc[index_in(from_commissure, landmarks.commissure_anterolateral)];
    landmarks.anterior_midpoint =
        from_commissure[nearest_by_arc(arc, perimeter, 0.5 * anterior_arc)];
    landmarks.posterior_midpoint = from_commissure[nearest_by_arc(
        arc, perimeter, anterior_arc + 0.5 * (perimeter - anterior_arc))];
    if (inputs.trigones) {
      const std::vector<int>& trigones = *inputs.trigones;
      const bool first_left = local_x(trigones[0]) < local_x(trigones[1]);
      landmarks.trigone_anterolateral = first_left ? trigones[0] : trigones[1];
      landmarks.trigone_posteromedial = first_left ? trigones[1] : trigones[0];
    }
    // Papillary tips: the named groups, else the tip nodes split by the side of x.
    std::vector<int> left = inputs.papillary_anterolateral;
    std::vector<int> right = inputs.papillary_posteromedial;
    if (left.empty() && right.empty())
      for (int node : inputs.papillary_nodes) (local_x(node) < 0.0 ? left : right).push_back(node);
    if (!left.empty() && !right.empty()) {
      const auto [left_node, left_position] = group_tip(mesh, left);
      const auto [right_node, right_position] = group_tip(mesh, right);
      landmarks.papillary_anterolateral = left_node;
      landmarks.papillary_anterolateral_position = left_position;
      landmarks.papillary_posteromedial = right_node;
      landmarks.papillary_posteromedial_position = right_position;
    }
  }

  // Free edge: ordered like the annulus, starting near the annulus' first node.
  if (inputs.free_edge && inputs.free_edge->size() >= 3) {
    const std::vector<int>& members = *inputs.free_edge;
    const Vec3& anchor = mesh.nodes[loop.front()];
    int nearest = members.front();
    for (int node : members)
      if ((mesh.nodes[node] - anchor).norm() < (mesh.nodes[nearest] - anchor).norm())
        nearest = node;
    const bool listed = is_edge_loop(mesh, inputs.leaflet_shells, members);
    std::vector<int> edge = listed ? members
                                   : boundary_loop(*working, inputs.leaflet_shells, members,
                                                   nearest, inputs.free_edge_what);
    landmarks.free_edge_loop = counter_clockwise(mesh, std::move(edge), z);
  }
  return landmarks;
}

}  // namespace valveplan::fem
