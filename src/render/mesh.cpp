#include "polyform/render/mesh.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>

namespace polyform::render {
namespace {

void add_vertex(Mesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  for (int i = 0; i < 3; ++i) {
    m.vertices.push_back(static_cast<float>(p[i]));
  }
  for (int i = 0; i < 3; ++i) {
    m.vertices.push_back(static_cast<float>(n[i]));
  }
}

void add_triangle(Mesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& n) {
  add_vertex(m, a, n);
  add_vertex(m, b, n);
  add_vertex(m, c, n);
}

}  // namespace

Mesh unit_box() {
  Mesh m;
  // For each axis and sign, a face of two triangles wound counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      u[(axis + 1) % 3] = 0.5;
      v[(axis + 2) % 3] = 0.5;
      if (sign < 0.0) {
        std::swap(u, v);
      }
      const Eigen::Vector3d c = 0.5 * n;
      add_triangle(m, c - u - v, c + u - v, c + u + v, n);
      add_triangle(m, c - u - v, c + u + v, c - u + v, n);
    }
  }
  return m;
}

Mesh unit_cylinder(int segments) {
  Mesh m;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(segments);
    const double a1 = 2.0 * std::numbers::pi * static_cast<double>(i + 1) / static_cast<double>(segments);
    const Eigen::Vector3d r0(std::cos(a0), std::sin(a0), 0.0);
    const Eigen::Vector3d r1(std::cos(a1), std::sin(a1), 0.0);
    const Eigen::Vector3d lo(0.0, 0.0, -0.5);
    const Eigen::Vector3d hi(0.0, 0.0, 0.5);
    // Side, smooth normals.
    add_vertex(m, r0 + lo, r0);
    add_vertex(m, r1 + lo, r1);
    add_vertex(m, r1 + hi, r1);
    add_vertex(m, r0 + lo, r0);
    add_vertex(m, r1 + hi, r1);
    add_vertex(m, r0 + hi, r0);
    // Caps.
    add_triangle(m, hi, r0 + hi, r1 + hi, up);
    add_triangle(m, lo, r1 + lo, r0 + lo, -up);
  }
  return m;
}

Mesh unit_disc(int segments) {
  Mesh m;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(segments);
    const double a1 = 2.0 * std::numbers::pi * static_cast<double>(i + 1) / static_cast<double>(segments);
    add_triangle(m, Eigen::Vector3d::Zero(), {std::cos(a0), std::sin(a0), 0.0}, {std::cos(a1), std::sin(a1), 0.0},
                 Eigen::Vector3d::UnitZ());
  }
  return m;
}

Mesh unit_octahedron() {
  Mesh m;
  const std::array<Eigen::Vector3d, 4> ring{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                            -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY()};
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector3d& a = ring[i];
    const Eigen::Vector3d& b = ring[(i + 1) % ring.size()];
    const Eigen::Vector3d top = Eigen::Vector3d::UnitZ();
    add_triangle(m, a, b, top, (a + b + top).normalized());
    add_triangle(m, b, a, -top, (a + b - top).normalized());
  }
  return m;
}

}  // namespace polyform::render
