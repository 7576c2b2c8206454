// Comparison of two ValveModels for the import and round-trip tests: the same mesh (nodes
// to a relative tolerance, shells, springs, every node/shell/spring set in order), the same
// landmarks (loops in order, commissures, trigones, midpoints, papillary tips, plane and
// frame to a tolerance), chord groups, kind and grid. Header-only gtest assertions.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "fem/io/mesh_source.hpp"
#include "fem/valve/valve_import.hpp"
#include "fem/valve/valve_model.hpp"

namespace valveplan::test {

/// A MeshSource for a mesh built in code: ids index + 1, lines unknown.
inline fem::MeshSource source_of(const fem::Mesh& mesh, const std::string& file = "valve.inp") {
  fem::MeshSource source;
  source.file = file;
  source.mesh = mesh;
  for (int i = 0; i < mesh.node_count(); ++i) source.nodes.push_back({i + 1, 0});
  for (std::size_t e = 0; e < mesh.shells.size(); ++e)
    source.shells.push_back({static_cast<long long>(e) + 1, 0});
  for (std::size_t s = 0; s < mesh.springs.size(); ++s)
    source.springs.push_back({static_cast<long long>(mesh.shells.size() + s) + 1, 0});
  return source;
}

/// The non-empty sets of a set map (writers do not write empty sets).
inline std::map<std::string, std::vector<int>> non_empty(
    const std::map<std::string, std::vector<int>>& sets) {
  std::map<std::string, std::vector<int>> out;
  for (const auto& [name, members] : sets)
    if (!members.empty()) out[name] = members;
  return out;
}

inline void expect_same_mesh(const fem::Mesh& actual, const fem::Mesh& expected,
                             double relative_tolerance) {
  ASSERT_EQ(actual.node_count(), expected.node_count());
  double scale = 0.0;
  for (const fem::Vec3& x : expected.nodes) scale = std::max(scale, x.norm());
  double worst = 0.0;
  for (int i = 0; i < expected.node_count(); ++i)
    worst = std::max(worst, (actual.nodes[i] - expected.nodes[i]).norm());
  EXPECT_LE(worst, relative_tolerance * scale) << "largest node offset " << worst;
  ASSERT_EQ(actual.shells.size(), expected.shells.size());
  for (std::size_t e = 0; e < expected.shells.size(); ++e)
    ASSERT_EQ(actual.shells[e].nodes, expected.shells[e].nodes) << "shell " << e;
  ASSERT_EQ(actual.springs, expected.springs);
  EXPECT_EQ(non_empty(actual.node_sets), non_empty(expected.node_sets));
  EXPECT_EQ(non_empty(actual.shell_sets), non_empty(expected.shell_sets));
  EXPECT_EQ(non_empty(actual.spring_sets), non_empty(expected.spring_sets));
}

/// `frame_tolerance` bounds |axes - axes'| (Frobenius): the frame computed from a mesh
/// (z = the annulus' best-fit normal) is not the generator's construction frame unless a
/// side file carries it.
inline void expect_same_valve(const fem::ValveModel& actual, const fem::ValveModel& expected,
                              double relative_tolerance, double frame_tolerance = 1e-9) {
  EXPECT_EQ(actual.kind, expected.kind);
  expect_same_mesh(actual.mesh, expected.mesh, relative_tolerance);
  const fem::ValveLandmarks& a = actual.landmarks;
  const fem::ValveLandmarks& b = expected.landmarks;
  EXPECT_EQ(a.annulus_loop, b.annulus_loop);
  EXPECT_EQ(a.free_edge_loop, b.free_edge_loop);
  EXPECT_EQ(a.commissure_anterolateral, b.commissure_anterolateral);
  EXPECT_EQ(a.commissure_posteromedial, b.commissure_posteromedial);
  EXPECT_EQ(a.trigone_anterolateral, b.trigone_anterolateral);
  EXPECT_EQ(a.trigone_posteromedial, b.trigone_posteromedial);
  EXPECT_EQ(a.anterior_midpoint, b.anterior_midpoint);
  EXPECT_EQ(a.posterior_midpoint, b.posterior_midpoint);
  EXPECT_EQ(a.papillary_anterolateral, b.papillary_anterolateral);
  EXPECT_EQ(a.papillary_posteromedial, b.papillary_posteromedial);
  EXPECT_LE((a.papillary_anterolateral_position - b.papillary_anterolateral_position).norm(), 1e-9);
  EXPECT_LE((a.papillary_posteromedial_position - b.papillary_posteromedial_position).norm(), 1e-9);
  EXPECT_LE((a.annular_plane.centroid - b.annular_plane.centroid).norm(), 1e-9);
  EXPECT_LE((a.annular_plane.normal - b.annular_plane.normal).norm(), 1e-9);
  EXPECT_LE((a.frame.axes - b.frame.axes).norm(), frame_tolerance);
  if (frame_tolerance <= 1e-9) {
    EXPECT_LE((a.frame.origin - b.frame.origin).norm(), 1e-9);
  }
  EXPECT_EQ(actual.chord_stiffness, expected.chord_stiffness);
  EXPECT_EQ(actual.chord_slack, expected.chord_slack);
  EXPECT_EQ(actual.circumferential_divisions, expected.circumferential_divisions);
  EXPECT_EQ(actual.radial_divisions, expected.radial_divisions);
}

/// `valve` as an import without chord laws sees it: every group at DESIGN's slack.
inline fem::ValveModel with_design_chord_slack(fem::ValveModel valve) {
  for (auto& [group, slack] : valve.chord_slack) slack = fem::design_chord_slack;
  return valve;
}

/// A fresh folder under the system temporary folder, removed by the destructor.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              (name + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
               "-" + std::to_string(reinterpret_cast<std::uintptr_t>(this)))) {
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace valveplan::test
