// Orifice regions: seeds from confirmed cells, growth by sub-triangle rays, merging, sums.
#include "fem/metrics/orifice_regions.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

using Vec2 = Eigen::Vector2d;

/// Disjoint-set forest over region indices.
struct UnionFind {
  std::vector<int> parent;
  int add() {
    parent.push_back(static_cast<int>(parent.size()));
    return parent.back();
  }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int absorbed, int kept) { parent[find(absorbed)] = find(kept); }
};

/// Edge neighbours of each patch triangle.
std::vector<std::vector<int>> triangle_neighbours(const OrificePatch& patch) {
  const int count = static_cast<int>(patch.triangles.size());
  std::unordered_map<std::uint64_t, int> first_owner;
  std::vector<std::vector<int>> neighbours(count);
  for (int t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      int a = patch.triangles[t][k], b = patch.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      const std::uint64_t key =
          (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
      auto [it, inserted] = first_owner.emplace(key, t);
      if (!inserted) {
        neighbours[t].push_back(it->second);
        neighbours[it->second].push_back(t);
      }
    }
  return neighbours;
}

TriangleCorners corners_of(const OrificePatch& patch, int t) {
  const auto& n = patch.triangles[t];
  return {patch.nodes[n[0]], patch.nodes[n[1]], patch.nodes[n[2]]};
}

/// Deterministic jitter in [0, 1) of grid square (i, j), coordinate k (a hash).
double jitter(int i, int j, int k) {
  std::uint64_t h =
      static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) * 0x9E3779B97F4A7C15ull ^
      static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)) * 0xC2B2AE3D27D4EB4Full ^
      static_cast<std::uint64_t>(k + 1) * 0x165667B19E3779F9ull;
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

/// The open shadow of `cells` along the unit `direction` [mm^2]: across the direction a
/// square grid of `spacing` [mm], one line along the direction through a jittered point of
/// each square (so that straight orifice edges do not alias with the grid); a line that
/// crosses one of the cells at a point whose rays +-direction are clear counts its square.
/// Each line counts once, however often the cells (a patch folded over itself) cross it:
/// from every crossing of a line its rays are the same line.
double open_shadow_area(const OrificePatch& patch, const std::vector<int>& cells,
                        const Vec3& direction, const RayBlockers& blockers, double spacing) {
  if (cells.empty()) return 0.0;
  const Vec3 e1 = direction.unitOrthogonal(), e2 = direction.cross(e1);
  struct Flat {
    std::array<Vec2, 3> corners;
    double determinant;
    int cell;
  };
  std::vector<Flat> flats;
  Vec2 low = Vec2::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (int t : cells) {
    const TriangleCorners c = corners_of(patch, t);
    Flat f{{Vec2(c[0].dot(e1), c[0].dot(e2)), Vec2(c[1].dot(e1), c[1].dot(e2)),
            Vec2(c[2].dot(e1), c[2].dot(e2))},
           0.0,
           t};
    const Vec2 u = f.corners[1] - f.corners[0], v = f.corners[2] - f.corners[0];
    f.determinant = u.x() * v.y() - u.y() * v.x();
    if (std::abs(f.determinant) < 1e-12 * spacing * spacing) continue;  // edge-on: no lines
    for (const Vec2& q : f.corners) {
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    }
    flats.push_back(f);
  }
  if (flats.empty()) return 0.0;
  // Grid squares aligned to multiples of the spacing (the same lines for every cell set),
  // and buckets of 4 x 4 squares listing the flats whose box overlaps them.
  const int i_low = static_cast<int>(std::floor(low.x() / spacing));
  const int j_low = static_cast<int>(std::floor(low.y() / spacing));
  const int nx = static_cast<int>(std::floor(high.x() / spacing)) - i_low + 1;
  const int ny = static_cast<int>(std::floor(high.y() / spacing)) - j_low + 1;
  constexpr int kBucket = 4;
  const int bx = nx / kBucket + 1, by = ny / kBucket + 1;
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(bx) * by);
  auto square_x = [&](double x) { return static_cast<int>(std::floor(x / spacing)) - i_low; };
  auto square_y = [&](double y) { return static_cast<int>(std::floor(y / spacing)) - j_low; };
  for (int k = 0; k < static_cast<int>(flats.size()); ++k) {
    Vec2 a = flats[k].corners[0], b = a;
    for (const Vec2& q : flats[k].corners) {
      a = a.cwiseMin(q);
      b = b.cwiseMax(q);
    }
    for (int j = square_y(a.y()) / kBucket; j <= square_y(b.y()) / kBucket; ++j)
      for (int i = square_x(a.x()) / kBucket; i <= square_x(b.x()) / kBucket; ++i)
        buckets[static_cast<std::size_t>(j) * bx + i].push_back(k);
  }
  long open = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 q((i_low + i + jitter(i_low + i, j_low + j, 0)) * spacing,
                   (j_low + j + jitter(i_low + i, j_low + j, 1)) * spacing);
      for (int k : buckets[static_cast<std::size_t>(j / kBucket) * bx + i / kBucket]) {
        const Flat& f = flats[k];
        const Vec2 u = f.corners[1] - f.corners[0], v = f.corners[2] - f.corners[0];
        const Vec2 w = q - f.corners[0];
        const double beta = (w.x() * v.y() - w.y() * v.x()) / f.determinant;
        const double gamma = (u.x() * w.y() - u.y() * w.x()) / f.determinant;
        if (beta < 0.0 || gamma < 0.0 || beta + gamma > 1.0) continue;
        const TriangleCorners t = corners_of(patch, f.cell);
        const Vec3 p = t[0] + beta * (t[1] - t[0]) + gamma * (t[2] - t[0]);
        if (blockers.clear(p, direction) && blockers.clear(p, -direction)) ++open;
        break;  // every crossing of the line gives the same answer
      }
    }
  return static_cast<double>(open) * spacing * spacing;
}

/// The region one seed component grows to along one direction.
struct Growth {
  std::vector<int> cells;         ///< the seeds, then the cells reached (phi > 0 or off-leaflet)
  std::vector<double> fractions;  ///< phi per cell, along the direction
  std::vector<int> touched;       ///< owned cells (earlier regions) next to the growth
  double area = 0.0;              ///< open shadow area along the direction [mm^2]
};

/// Breadth-first growth (file comment) of `seeds` along the unit `direction`, stopping at
/// cells that `owner` gives to an earlier region. `stamp` (one int per cell) and
/// `generation` mark the cells this growth has evaluated.
Growth grow_along(const OrificePatch& patch, const std::vector<std::vector<int>>& neighbours,
                  const std::vector<char>& off_leaflets, const std::vector<int>& seeds,
                  const std::vector<int>& owner, const Vec3& direction, const RayBlockers& blockers,
                  int subdivisions, double spacing, std::vector<int>* stamp, int generation) {
  Growth g;
  auto join = [&](int t, double phi) {
    g.cells.push_back(t);
    g.fractions.push_back(phi);
  };
  for (int t : seeds) {
    (*stamp)[t] = generation;
    join(t, orifice_fraction(blockers, corners_of(patch, t), direction, subdivisions));
  }
  for (std::size_t k = 0; k < g.cells.size(); ++k)
    for (int m : neighbours[g.cells[k]]) {
      if ((*stamp)[m] == generation) continue;
      (*stamp)[m] = generation;
      if (owner[m] >= 0) {
        g.touched.push_back(m);
        continue;
      }
      const double phi = orifice_fraction(blockers, corners_of(patch, m), direction, subdivisions);
      if (phi > 0.0 || off_leaflets[m]) join(m, phi);
    }
  g.area = open_shadow_area(patch, g.cells, direction, blockers, spacing);
  return g;
}

// The search for the direction along which a component's region is largest (file
// comment): a coarse survey of the cap around the seeds' direction with coarse ray
// samples, then a pattern search on the sphere from the best of it with the full ones.
constexpr double kLargestTilt = 60.0 * M_PI / 180.0;  // the cap's radius
constexpr int kSurveyRings = 4;                       // rings of the survey, 15 deg apart
constexpr int kSurveySubdivisions = 1;                // s of the survey's growth samples
constexpr int kPatternSubdivisions = 2;               // s of the pattern search's
constexpr double kSearchLines = 200.0;                // shadow lines across a region
constexpr double kCoarsestSearchSpacing = 0.5;        // x the mean patch edge
constexpr double kFirstStep = 8.0 * M_PI / 180.0;     // the pattern's first radius
constexpr double kLastStep = 2.0 * M_PI / 180.0;      // stop below this radius
constexpr int kPatternDirections = 6;
constexpr int kMostPatternGrowths = 48;

}  // namespace

GrownRegions grow_orifice_regions(const OrificePatch& patch, const std::vector<char>& confirmed,
                                  const std::vector<char>& off_leaflets,
                                  const RayBlockers& blockers, int subdivisions,
                                  double minimum_area, const Vec3& fallback_direction) {
  const int cell_count = static_cast<int>(patch.triangles.size());
  VP_CHECK(static_cast<int>(confirmed.size()) == cell_count, "one flag per patch cell");
  std::vector<Vec3> vector_area(cell_count);  // area x unit normal
  for (int t = 0; t < cell_count; ++t) {
    const TriangleCorners c = corners_of(patch, t);
    vector_area[t] = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]);
  }
  const std::vector<std::vector<int>> neighbours = triangle_neighbours(patch);
  double cell_size = 0.0;  // mean edge length of the patch: the shadow grid is this / s
  for (int t = 0; t < cell_count; ++t) {
    const TriangleCorners c = corners_of(patch, t);
    cell_size += ((c[1] - c[0]).norm() + (c[2] - c[1]).norm() + (c[0] - c[2]).norm()) / 3.0;
  }
  if (cell_count > 0) cell_size /= cell_count;

  // Seed components of confirmed cells, largest vector area first.
  std::vector<std::vector<int>> components;
  std::vector<Vec3> component_area;
  {
    std::vector<char> seen(cell_count, 0);
    for (int seed = 0; seed < cell_count; ++seed) {
      if (!confirmed[seed] || seen[seed]) continue;
      std::vector<int> members{seed};
      seen[seed] = 1;
      Vec3 sum = Vec3::Zero();
      for (std::size_t k = 0; k < members.size(); ++k) {
        sum += vector_area[members[k]];
        for (int m : neighbours[members[k]])
          if (confirmed[m] && !seen[m]) {
            seen[m] = 1;
            members.push_back(m);
          }
      }
      components.push_back(std::move(members));
      component_area.push_back(sum);
    }
  }
  std::vector<int> order(components.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return component_area[a].norm() > component_area[b].norm();
  });

  // Growth, each component along the direction of its largest region.
  std::vector<int> owner(cell_count, -1);
  std::vector<double> fraction(cell_count, 0.0);
  std::vector<int> stamp(cell_count, -1);
  int generation = 0;
  UnionFind regions;
  std::vector<Vec3> direction;
  std::vector<double> shadow;  // per component: its open shadow area along its direction
  for (int k : order) {
    const int region = regions.add();
    const Vec3& v = component_area[k];
    const Vec3 seed_direction = v.norm() > 0.0 ? Vec3(v.normalized()) : fallback_direction;
    direction.push_back(seed_direction);
    shadow.push_back(0.0);
    std::vector<int> seeds;
    for (int t : components[k]) {
      if (owner[t] >= 0)  // already reached by a bigger region: merge into it
        regions.join(region, owner[t]);
      else
        seeds.push_back(t);
    }
    if (seeds.empty()) continue;
    auto grow = [&](const Vec3& d, int s, double spacing) {
      return grow_along(patch, neighbours, off_leaflets, seeds, owner, d, blockers, s, spacing,
                        &stamp, generation++);
    };
    // The search's shadow grid: about kSearchLines lines across the region seen along the
    // seeds' direction, no finer than the final grid, no coarser than half a cell.
    const double final_spacing = cell_size / subdivisions;
    const double seen = grow(seed_direction, subdivisions, final_spacing).area;
    const double spacing = std::clamp(std::sqrt(seen / kSearchLines), final_spacing,
                                      std::max(final_spacing, kCoarsestSearchSpacing * cell_size));
    const int survey_s = std::min(subdivisions, kSurveySubdivisions);
    const int pattern_s = std::min(subdivisions, kPatternSubdivisions);
    const Vec3 e1 = seed_direction.unitOrthogonal(), e2 = seed_direction.cross(e1);
    Vec3 best_direction = seed_direction;
    double survey_best = -1.0;
    for (int ring = 0; ring <= kSurveyRings; ++ring) {
      const double tilt = kLargestTilt * ring / kSurveyRings;
      const int count = ring == 0 ? 1 : 6 * ring;
      for (int j = 0; j < count; ++j) {
        const double azimuth = 2.0 * M_PI * j / count;
        const Vec3 d = std::cos(tilt) * seed_direction +
                       std::sin(tilt) * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2);
        const double area = grow(d, survey_s, spacing).area;
        if (area > survey_best * (1.0 + 1e-9) + 1e-12) {
          survey_best = area;
          best_direction = d;
        }
      }
    }
    double best_area = grow(best_direction, pattern_s, spacing).area;
    int growths = 0;
    for (double step = kFirstStep; step >= kLastStep && growths < kMostPatternGrowths;) {
      const Vec3 f1 = best_direction.unitOrthogonal(), f2 = best_direction.cross(f1);
      Vec3 next_direction = best_direction;
      double next_area = best_area;
      for (int j = 0; j < kPatternDirections && growths < kMostPatternGrowths; ++j) {
        const double azimuth = 2.0 * M_PI * j / kPatternDirections;
        const Vec3 d = (std::cos(step) * best_direction +
                        std::sin(step) * (std::cos(azimuth) * f1 + std::sin(azimuth) * f2))
                           .normalized();
        if (std::acos(std::clamp(d.dot(seed_direction), -1.0, 1.0)) > kLargestTilt) continue;
        const double area = grow(d, pattern_s, spacing).area;
        ++growths;
        if (area > next_area * (1.0 + 1e-9) + 1e-12) {
          next_area = area;
          next_direction = d;
        }
      }
      if (next_direction != best_direction) {
        best_area = next_area;
        best_direction = next_direction;
      } else {
        step *= 0.5;
      }
    }
    const Growth best = grow(best_direction, subdivisions, final_spacing);
    direction[region] = best_direction;
    shadow[region] = best.area;
    for (std::size_t j = 0; j < best.cells.size(); ++j) {
      owner[best.cells[j]] = region;
      fraction[best.cells[j]] = best.fractions[j];
    }
    for (int t : best.touched)
      if (regions.find(owner[t]) != regions.find(region)) regions.join(region, owner[t]);
  }

  // Sums per merged region: the components' shadows, and the cells for the centroid.
  struct Sum {
    double area = 0.0;
    double weight = 0.0;
    Vec3 moment = Vec3::Zero();
    int cells = 0;
  };
  std::unordered_map<int, Sum> sums;
  for (int region = 0; region < static_cast<int>(shadow.size()); ++region)
    sums[regions.find(region)].area += shadow[region];
  for (int t = 0; t < cell_count; ++t) {
    if (owner[t] < 0 || !(fraction[t] > 0.0)) continue;
    Sum& s = sums[regions.find(owner[t])];
    const TriangleCorners c = corners_of(patch, t);
    const double weight = fraction[t] * std::abs(vector_area[t].dot(direction[owner[t]]));
    s.weight += weight;
    s.moment += weight * (c[0] + c[1] + c[2]) / 3.0;
    ++s.cells;
  }
  std::vector<std::pair<int, Sum>> kept;
  for (const auto& [root, s] : sums)
    if (s.area > 0.0 && s.area >= minimum_area) kept.emplace_back(root, s);
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) {
    return a.second.area != b.second.area ? a.second.area > b.second.area : a.first < b.first;
  });
  GrownRegions out;
  out.cell_region.assign(cell_count, -1);
  out.cell_fraction.assign(cell_count, 0.0);
  std::unordered_map<int, int> index;
  for (const auto& [root, s] : kept) {
    index[root] = static_cast<int>(out.regions.size());
    GrownRegion r;
    r.area_mm2 = s.area;
    r.centroid = s.weight > 0.0 ? Vec3(s.moment / s.weight) : Vec3::Zero();
    r.direction = direction[root];
    r.cell_count = s.cells;
    out.regions.push_back(r);
  }
  for (int t = 0; t < cell_count; ++t) {
    if (owner[t] < 0 || !(fraction[t] > 0.0)) continue;
    auto it = index.find(regions.find(owner[t]));
    if (it == index.end()) continue;
    out.cell_region[t] = it->second;
    out.cell_fraction[t] = fraction[t];
  }
  return out;
}

}  // namespace valveplan::fem
