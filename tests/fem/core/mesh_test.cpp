// Mesh helpers: the median shell edge.
#include "fem/core/mesh.hpp"

#include <gtest/gtest.h>

namespace valveplan::fem {
namespace {

// A 2 x 1 mm quad and a triangle with legs 1 and 3 mm: edges 2, 1, 2, 1 and 1, 3, sqrt(10).
TEST(Mesh, MedianShellEdgeCountsEachShellsEdges) {
  Mesh mesh;
  mesh.nodes = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0),
                Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(5, 3, 0)};
  EXPECT_EQ(median_shell_edge(mesh), 0.0);  // no shells
  mesh.shells.push_back(ShellElement{{0, 1, 2, 3}});
  EXPECT_DOUBLE_EQ(median_shell_edge(mesh), 2.0);  // 1, 1, 2, 2: the upper middle
  mesh.shells.push_back(ShellElement{{4, 5, 6, -1}});
  EXPECT_DOUBLE_EQ(median_shell_edge(mesh), 2.0);  // 1, 1, 1, 2, 2, 3, 3.16
}

}  // namespace
}  // namespace valveplan::fem
