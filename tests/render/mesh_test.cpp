#include "polyform/render/mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace polyform::render {
namespace {

// Every triangle is wound counter-clockwise seen from outside: its geometric normal agrees
// with the stored normals and points away from the origin.
void expect_outward(const Mesh& m) {
  ASSERT_EQ(m.vertices.size() % 18U, 0U);
  for (std::size_t i = 0; i < m.vertices.size(); i += 18) {
    Eigen::Vector3d p[3];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const std::size_t j = i + 6U * static_cast<std::size_t>(k);
      p[k] = Eigen::Vector3d(m.vertices[j], m.vertices[j + 1], m.vertices[j + 2]);
      n += Eigen::Vector3d(m.vertices[j + 3], m.vertices[j + 4], m.vertices[j + 5]);
      EXPECT_NEAR(Eigen::Vector3d(m.vertices[j + 3], m.vertices[j + 4], m.vertices[j + 5]).norm(), 1.0, 1e-5);
    }
    const Eigen::Vector3d face = (p[1] - p[0]).cross(p[2] - p[0]);
    const Eigen::Vector3d centroid = (p[0] + p[1] + p[2]) / 3.0;
    EXPECT_GT(face.dot(n), 0.0) << "triangle " << i / 18;
    EXPECT_GT(face.dot(centroid), 0.0) << "triangle " << i / 18;
  }
}

TEST(Mesh, BoxIsClosedAndOutward) {
  const Mesh box = unit_box();
  EXPECT_EQ(box.vertex_count(), 36);
  expect_outward(box);
}

TEST(Mesh, CylinderIsOutward) {
  const Mesh c = unit_cylinder(16);
  EXPECT_EQ(c.vertex_count(), 16 * 12);
  expect_outward(c);
}

TEST(Mesh, OctahedronIsOutward) { expect_outward(unit_octahedron()); }

}  // namespace
}  // namespace polyform::render
