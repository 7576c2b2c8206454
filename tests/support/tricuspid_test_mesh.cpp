// The three-leaflet test mesh (see the header).
#include "tests/support/tricuspid_test_mesh.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace valveplan::test {

fem::Mesh tricuspid_test_mesh(int circumferential, int radial) {
  const int n = circumferential;
  const int m = radial;
  if (n < 9 || n % 3 != 0 || m < 1) throw std::invalid_argument("tricuspid_test_mesh: bad size");
  fem::Mesh mesh;
  for (int j = 0; j <= m; ++j) {
    const double s = static_cast<double>(j) / m;
    const double radius = 20.0 - 6.0 * s;
    for (int i = 0; i < n; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / n;
      mesh.nodes.emplace_back(radius * std::cos(angle), radius * std::sin(angle), -12.0 * s);
    }
  }
  auto node = [&](int i, int j) { return j * n + (i % n); };
  const char* const leaflets[3] = {"anterior", "posterior", "septal"};
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int shell = static_cast<int>(mesh.shells.size());
      mesh.shells.push_back({{node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}});
      mesh.shell_sets[leaflets[3 * i / n]].push_back(shell);
      mesh.shell_sets["leaflets"].push_back(shell);
    }
  for (int i = 0; i < n; ++i) mesh.node_sets["annulus"].push_back(node(i, 0));
  for (int leaflet = 0; leaflet < 3; ++leaflet) {
    const double angle = 2.0 * std::numbers::pi * (leaflet + 0.5) / 3.0;
    const int tip = mesh.node_count();
    mesh.nodes.emplace_back(10.0 * std::cos(angle), 10.0 * std::sin(angle), -25.0);
    mesh.node_sets["papillary_tips"].push_back(tip);
    for (int i = leaflet * n / 3; i < (leaflet + 1) * n / 3; i += 2) {
      mesh.spring_sets["chordae"].push_back(static_cast<int>(mesh.springs.size()));
      mesh.springs.push_back({tip, node(i, m)});
    }
  }
  return mesh;
}

}  // namespace valveplan::test
