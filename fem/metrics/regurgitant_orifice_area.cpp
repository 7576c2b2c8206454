// Regurgitant orifice area: options, the pipeline of the header's steps 1-6, regions.
#include "fem/metrics/regurgitant_orifice_area.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "fem/core/check.hpp"
#include "fem/metrics/leaflet_surface.hpp"
#include "fem/metrics/orifice_rays.hpp"
#include "fem/metrics/orifice_regions.hpp"

namespace valveplan::fem {
namespace {

void require(bool condition, const char* key, const std::string& range) {
  if (!condition) throw ConfigError(key, "must be " + range);
}

TriangleCorners corners_of(const OrificePatch& patch, int t) {
  const auto& n = patch.triangles[t];
  return {patch.nodes[n[0]], patch.nodes[n[1]], patch.nodes[n[2]]};
}

/// Atrial direction u (see the header, step 2).
Vec3 atrial_side(const LeafletSurface& surface, const AnnulusFrame& frame, const Vec3& given) {
  const Vec3& n = frame.normal;
  if (given.squaredNorm() > 0.0) {
    const double along = given.dot(n);
    if (along == 0.0)
      throw ConfigError("roa.atrial_direction", "must not lie in the annulus plane");
    return along > 0.0 ? n : Vec3(-n);
  }
  double moment = 0.0;
  for (const TriangleCorners& t : surface.triangles) {
    const double area = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
    moment += area * (((t[0] + t[1] + t[2]) / 3.0 - frame.centroid).dot(n));
  }
  return moment > 0.0 ? Vec3(-n) : n;
}

}  // namespace

void RoaOptions::validate() const {
  require(resolution >= 0.0 && std::isfinite(resolution), "roa.resolution",
          ">= 0 mm (0 = the thickness)");
  require(max_iterations >= 1, "roa.max_iterations", ">= 1");
  require(tolerance > 0.0, "roa.tolerance", "> 0");
  require(step_fraction > 0.0 && step_fraction <= 1.0, "roa.step_fraction", "in (0, 1]");
  require(smoothing_weight > 0.0 && std::isfinite(smoothing_weight), "roa.smoothing_weight", "> 0");
  require(wrap_distance_factor > 0.0 && wrap_distance_factor < candidate_distance_factor,
          "roa.wrap_distance_factor", "in (0, candidate_distance_factor)");
  require(std::isfinite(candidate_distance_factor), "roa.candidate_distance_factor", "finite");
  require(cone_half_angle >= 0.0 && cone_half_angle < 0.5 * std::numbers::pi, "roa.cone_half_angle",
          "in [0, pi/2) rad");
  require(rays_per_side >= 1, "roa.rays_per_side", ">= 1");
  require(clear_fraction > 0.0 && clear_fraction <= 1.0, "roa.clear_fraction", "in (0, 1]");
  require(ray_length >= 0.0 && std::isfinite(ray_length), "roa.ray_length",
          ">= 0 mm (0 = until the ray leaves the valve)");
  require(subdivisions >= 1 && subdivisions <= 64, "roa.subdivisions", "in [1, 64]");
  require(minimum_region_factor >= 0.0, "roa.minimum_region_factor", ">= 0");
  require(atrial_direction.allFinite(), "roa.atrial_direction", "finite");
}

RoaResult regurgitant_orifice_area(const Mesh& mesh, const VectorXd& x,
                                   const std::vector<int>& shells,
                                   const std::vector<int>& annulus_loop, double thickness,
                                   const RoaOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  require(thickness > 0.0 && std::isfinite(thickness), "roa.thickness", "> 0 mm");
  if (shells.empty()) throw ConfigError("roa.shells", "no leaflet shells given");
  VP_CHECK(x.size() >= 3 * mesh.node_count(), "state shorter than 3 x node count");
  std::vector<Vec3> loop;
  for (int node : annulus_loop) {
    if (node < 0 || node >= mesh.node_count())
      throw ConfigError("roa.annulus", "node " + std::to_string(node) + " out of range");
    loop.push_back(node_position(x, node));
  }
  const AnnulusFrame frame = annulus_frame(loop);
  const double h = thickness;
  const double resolution = options.resolution > 0.0 ? options.resolution : h;

  // 1. Surface and BVH.
  const LeafletSurface surface = leaflet_surface(mesh, x, shells);
  const TriangleBvh leaflets(surface.triangles);
  RoaResult result;

  // 2. Ring patch dropped along -u onto the thickened leaflets.
  const Vec3 u = atrial_side(surface, frame, options.atrial_direction);
  const TriangleBvh solid(thickened_leaflets(surface, h));
  double highest = 0.0, lowest = 0.0;
  for (int t = 0; t < solid.triangle_count(); ++t)
    for (const Vec3& p : solid.triangle(t)) {
      highest = std::max(highest, (p - frame.centroid).dot(u));
      lowest = std::min(lowest, (p - frame.centroid).dot(u));
    }
  OrificePatch patch = initial_orifice_patch(loop, frame, resolution);
  const double lid = highest + resolution;
  const std::vector<char> over_hole =
      drop_onto_leaflets(&patch, frame, solid, u, lid, lid - lowest + resolution);
  result.spanned_nodes = static_cast<int>(std::count(over_hole.begin(), over_hole.end(), 1));

  // 3. Shrink-wrap.
  ShrinkWrapSettings settings;
  settings.thickness = h;
  settings.wrap_distance = options.wrap_distance_factor * h;
  settings.step_fraction = options.step_fraction;
  settings.smoothing_weight = options.smoothing_weight;
  settings.max_iterations = options.max_iterations;
  settings.tolerance = options.tolerance;
  result.shrink = shrink_wrap(&patch, leaflets, over_hole, settings);
  if (!result.shrink.converged)
    result.message = "shrink-wrap stopped after " + std::to_string(result.shrink.iterations) +
                     " iterations (largest normal move " +
                     std::to_string(result.shrink.last_largest_move) + " mm)";

  // 4. Candidates and 5. confirmation.
  const int cell_count = static_cast<int>(patch.triangles.size());
  std::vector<OrificeCell> cells(cell_count);
  RayBlockers blockers;
  blockers.solid = &solid;
  blockers.u = u;
  blockers.centroid = frame.centroid;
  blockers.lowest = lowest - h;
  blockers.highest = highest + h;
  blockers.longest = 2.0 * frame.mean_radius + (highest - lowest);
  blockers.fixed_length = options.ray_length;
  blockers.wall_inset = 0.25 * h;
  const TriangleBvh wall(annulus_wall(loop, u, std::max(blockers.longest, options.ray_length)));
  blockers.wall = &wall;
  const double candidate_distance = options.candidate_distance_factor * h;
#pragma omp parallel for schedule(dynamic, 64)
  for (int t = 0; t < cell_count; ++t) {
    const TriangleCorners c = corners_of(patch, t);
    const Vec3 cross = (c[1] - c[0]).cross(c[2] - c[0]);
    const Vec3 normal = cross.norm() > 0.0 ? Vec3(cross.normalized()) : Vec3(u);
    const Vec3 centroid = (c[0] + c[1] + c[2]) / 3.0;
    cells[t].distance = leaflets.closest_point(centroid).distance;
    cells[t].candidate = cells[t].distance > candidate_distance;
    if (cells[t].candidate)
      cells[t].confirmed = passes_both_ways(blockers, centroid, normal, options.cone_half_angle,
                                            options.rays_per_side, options.clear_fraction);
  }

  // 6. Regions grown from the confirmed cells to the leaflet edges.
  std::vector<char> confirmed(cell_count), off_leaflets(cell_count);
  for (int t = 0; t < cell_count; ++t) {
    confirmed[t] = cells[t].confirmed;
    off_leaflets[t] = cells[t].candidate;
    result.seed_cells += cells[t].confirmed;
  }
  const GrownRegions grown =
      grow_orifice_regions(patch, confirmed, off_leaflets, blockers, options.subdivisions,
                           options.minimum_region_factor * h * h, u);
  for (const GrownRegion& g : grown.regions) {
    OrificeRegion region;
    region.area_cm2 = g.area_mm2 / 100.0;
    region.centroid = g.centroid;
    region.direction = g.direction;
    region.cell_count = g.cell_count;
    result.regions.push_back(region);
    result.area_mm2 += g.area_mm2;
  }
  for (int t = 0; t < cell_count; ++t) {
    cells[t].region = grown.cell_region[t];
    cells[t].orifice_fraction = grown.cell_fraction[t];
  }
  result.area_cm2 = result.area_mm2 / 100.0;
  result.patch = std::move(patch);
  result.cells = std::move(cells);
  result.atrial_direction = u;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace valveplan::fem
