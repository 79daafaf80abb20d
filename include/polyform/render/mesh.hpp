#pragma once
// Unit shapes as triangle lists, GL-free so they can be tested: each vertex is
// x, y, z, nx, ny, nz (floats), outward normals, counter-clockwise front faces.
#include <vector>

namespace polyform::render {

struct Mesh {
  std::vector<float> vertices;  ///< 6 floats per vertex, 3 vertices per triangle
  [[nodiscard]] int vertex_count() const { return static_cast<int>(vertices.size() / 6U); }
};

/// Axis-aligned box of side 1 centred on the origin.
[[nodiscard]] Mesh unit_box();
/// Cylinder of radius 1 about the z axis, z from -0.5 to 0.5, with both caps.
[[nodiscard]] Mesh unit_cylinder(int segments);
/// Disc of radius 1 in the z = 0 plane, facing +z.
[[nodiscard]] Mesh unit_disc(int segments);
/// Octahedron with vertices at distance 1 on each axis.
[[nodiscard]] Mesh unit_octahedron();

}  // namespace polyform::render
