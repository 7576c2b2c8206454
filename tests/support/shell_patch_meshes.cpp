// Mesh builders and position maps for the term tests (see the header).
#include "tests/support/shell_patch_meshes.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace valveplan::test {
namespace {

fem::Mesh grid_nodes(int nx, int ny, double length, double width) {
  fem::Mesh mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.nodes.emplace_back(length * i / nx, width * j / ny, 0.0);
  return mesh;
}

int grid_node(int nx, int i, int j) { return j * (nx + 1) + i; }

void add_quad(fem::Mesh* mesh, int a, int b, int c, int d) {
  fem::ShellElement e;
  e.nodes = {a, b, c, d};
  mesh->shells.push_back(e);
}

void add_triangle(fem::Mesh* mesh, int a, int b, int c) {
  fem::ShellElement e;
  e.nodes = {a, b, c, -1};
  mesh->shells.push_back(e);
}

/// Splits the counter-clockwise cell (a b c d) along a-c (rising) or b-d (falling).
void add_split_cell(fem::Mesh* mesh, int a, int b, int c, int d, bool rising) {
  if (rising) {
    add_triangle(mesh, a, b, c);
    add_triangle(mesh, a, c, d);
  } else {
    add_triangle(mesh, a, b, d);
    add_triangle(mesh, b, c, d);
  }
}

}  // namespace

fem::Mesh rectangle_quad_mesh(int nx, int ny, double length, double width) {
  fem::Mesh mesh = grid_nodes(nx, ny, length, width);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      add_quad(&mesh, grid_node(nx, i, j), grid_node(nx, i + 1, j), grid_node(nx, i + 1, j + 1),
               grid_node(nx, i, j + 1));
  return mesh;
}

fem::Mesh rectangle_triangle_mesh(int nx, int ny, double length, double width, Diagonal diagonal) {
  fem::Mesh mesh = grid_nodes(nx, ny, length, width);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool rising = diagonal == Diagonal::rising || (i + j) % 2 == 0;
      add_split_cell(&mesh, grid_node(nx, i, j), grid_node(nx, i + 1, j),
                     grid_node(nx, i + 1, j + 1), grid_node(nx, i, j + 1), rising);
    }
  return mesh;
}

fem::Mesh rectangle_mixed_mesh(int nx, int ny, double length, double width) {
  fem::Mesh mesh = grid_nodes(nx, ny, length, width);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = grid_node(nx, i, j), b = grid_node(nx, i + 1, j);
      const int c = grid_node(nx, i + 1, j + 1), d = grid_node(nx, i, j + 1);
      if ((i + j) % 2 == 0)
        add_quad(&mesh, a, b, c, d);
      else
        add_split_cell(&mesh, a, b, c, d, true);
    }
  return mesh;
}

fem::Mesh equilateral_triangle_mesh(int n, double length, double jitter) {
  fem::Mesh mesh;
  const double side = length / n;
  const double height = side * std::sqrt(3.0) / 2.0;
  const int rows = static_cast<int>(length / height);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-jitter * side, jitter * side);
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= n; ++i) {
      fem::Vec3 p(i * side + (j % 2 ? 0.5 * side : 0.0), j * height, 0.0);
      if (i > 0 && i < n && j > 0 && j < rows) {
        p.x() += noise(rng);
        p.y() += noise(rng);
      }
      mesh.nodes.push_back(p);
    }
  const auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i) {
      if (j % 2 == 0) {
        add_triangle(&mesh, id(i, j), id(i + 1, j), id(i, j + 1));
        add_triangle(&mesh, id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        add_triangle(&mesh, id(i, j), id(i + 1, j), id(i + 1, j + 1));
        add_triangle(&mesh, id(i, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
  return mesh;
}

fem::Mesh cube_surface_mesh(int n, double side, bool triangles) {
  fem::Mesh mesh;
  // Nodes on a (n+1)^3 lattice, surface points only, indexed through a lookup table.
  const int m = n + 1;
  std::vector<int> index(m * m * m, -1);
  auto id = [&](int i, int j, int k) -> int {
    int& slot = index[(k * m + j) * m + i];
    if (slot < 0) {
      slot = static_cast<int>(mesh.nodes.size());
      mesh.nodes.emplace_back(side * i / n, side * j / n, side * k / n);
    }
    return slot;
  };
  // Each face: a fixed axis at 0 or n, two running axes (u, v) with u x v = outward.
  struct Face {
    int fixed_axis, fixed_value, u_axis, v_axis;
  };
  const Face faces[6] = {{2, 0, 1, 0}, {2, n, 0, 1}, {1, 0, 0, 2},
                         {1, n, 2, 0}, {0, 0, 2, 1}, {0, n, 1, 2}};
  for (const Face& face : faces) {
    for (int v = 0; v < n; ++v)
      for (int u = 0; u < n; ++u) {
        auto node = [&](int du, int dv) {
          int ijk[3];
          ijk[face.fixed_axis] = face.fixed_value;
          ijk[face.u_axis] = u + du;
          ijk[face.v_axis] = v + dv;
          return id(ijk[0], ijk[1], ijk[2]);
        };
        const int a = node(0, 0), b = node(1, 0), c = node(1, 1), d = node(0, 1);
        if (triangles)
          add_split_cell(&mesh, a, b, c, d, (u + v) % 2 == 0);
        else
          add_quad(&mesh, a, b, c, d);
      }
  }
  return mesh;
}

HairpinStrip hairpin_strip(double arm, double radius, double width, int arm_cells,
                           int bend_cells) {
  const double bend = std::numbers::pi * radius;
  std::vector<double> arc;  // arc length of each cross-section of nodes
  for (int k = 0; k <= arm_cells; ++k) arc.push_back(arm * k / arm_cells);
  for (int k = 1; k <= bend_cells; ++k) arc.push_back(arm + bend * k / bend_cells);
  for (int k = 1; k <= arm_cells; ++k) arc.push_back(arm + bend + arm * k / arm_cells);
  auto folded = [&](double s) -> fem::Vec3 {  // (x, z) of the hairpin at arc length s
    if (s <= arm) return {s, 0.0, -radius};
    if (s <= arm + bend) {
      const double angle = (s - arm) / radius;
      return {arm + radius * std::sin(angle), 0.0, -radius * std::cos(angle)};
    }
    return {arm - (s - arm - bend), 0.0, radius};
  };
  HairpinStrip strip;
  strip.state.resize(3 * 2 * static_cast<Eigen::Index>(arc.size()));
  for (std::size_t k = 0; k < arc.size(); ++k)
    for (int side = 0; side < 2; ++side) {
      const int node = strip.mesh.node_count();
      strip.mesh.nodes.emplace_back(arc[k], side * width, 0.0);
      strip.state.segment<3>(3 * node) = folded(arc[k]) + fem::Vec3(0.0, side * width, 0.0);
    }
  for (int k = 0; k + 1 < static_cast<int>(arc.size()); ++k) {
    strip.shells.push_back(static_cast<int>(strip.mesh.shells.size()));
    strip.mesh.shells.push_back({{2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1}});
  }
  return strip;
}

std::vector<int> append_sheet(fem::Mesh* mesh, const fem::Vec3& origin, const fem::Vec3& u,
                              const fem::Vec3& v, int nu, int nv, bool triangles) {
  const int first = mesh->node_count();
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) mesh->nodes.push_back(origin + i * u + j * v);
  auto node = [&](int i, int j) { return first + j * (nu + 1) + i; };
  std::vector<int> shells;
  auto add = [&](const fem::ShellElement& e) {
    shells.push_back(static_cast<int>(mesh->shells.size()));
    mesh->shells.push_back(e);
  };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (triangles) {
        add({{a, b, c, -1}});
        add({{a, c, d, -1}});
      } else {
        add({{a, b, c, d}});
      }
    }
  return shells;
}

std::vector<int> all_shells(const fem::Mesh& mesh) {
  std::vector<int> indices(mesh.shells.size());
  for (size_t e = 0; e < indices.size(); ++e) indices[e] = static_cast<int>(e);
  return indices;
}

fem::Mesh with_mapped_nodes(fem::Mesh mesh, const std::function<fem::Vec3(const fem::Vec3&)>& f) {
  for (fem::Vec3& p : mesh.nodes) p = f(p);
  return mesh;
}

fem::VectorXd map_positions(const fem::VectorXd& x,
                            const std::function<fem::Vec3(const fem::Vec3&)>& f) {
  fem::VectorXd y(x.size());
  for (int a = 0; a < x.size() / 3; ++a) y.segment<3>(3 * a) = f(x.segment<3>(3 * a));
  return y;
}

fem::Vec3 wrap_onto_cylinder(const fem::Vec3& p, double radius) {
  const double phi = p.x() / radius;
  return {radius * std::sin(phi), p.y(), radius * (1.0 - std::cos(phi)) + p.z()};
}

fem::VectorXd rigidly_moved(const fem::VectorXd& x, const fem::Vec3& axis, double angle,
                            const fem::Vec3& translation) {
  const fem::Mat3 rotation = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return map_positions(x,
                       [&](const fem::Vec3& p) -> fem::Vec3 { return rotation * p + translation; });
}

fem::VectorXd perturbed(const fem::VectorXd& x, double amplitude, std::mt19937& rng) {
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  fem::VectorXd y = x;
  for (int i = 0; i < y.size(); ++i) y[i] += noise(rng);
  return y;
}

TwoSheets::TwoSheets(int cells, double length, bool triangles) {
  const double h = length / cells;
  const fem::Vec3 u(h, 0.0, 0.0), v(0.0, h, 0.0);
  lower = append_sheet(&mesh, fem::Vec3(-0.5 * length, -0.5 * length, 0.0), u, v, cells, cells,
                       triangles);
  upper_first_node = mesh.node_count();
  upper = append_sheet(&mesh, fem::Vec3(-0.5 * length, -0.5 * length, 5.0), u, v, cells, cells,
                       triangles);
}

fem::VectorXd TwoSheets::state(double gap, const fem::Vec3& shift) const {
  fem::VectorXd x = mesh.reference_positions();
  for (int node = upper_first_node; node < mesh.node_count(); ++node) {
    x[3 * node + 2] = gap;
    x.segment<3>(3 * node) += shift;
  }
  return x;
}

}  // namespace valveplan::test
