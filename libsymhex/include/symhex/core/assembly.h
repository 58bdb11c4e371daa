#pragma once
/// @file assembly.h  The input: components, each a closed triangle mesh, sharing one axis.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/bbox.h"
#include "symhex/core/vec3.h"

namespace symhex {

/// An indexed triangle mesh (the I/O type; algorithms convert it internally).
/// Triangles are counter-clockwise seen from outside (outward normals).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  BBox bbox() const;
  /// Signed enclosed volume (positive for a closed outward mesh).
  double volume() const;
  double area() const;
  /// Unnormalised normal (twice the area) of triangle t.
  Vec3 triangle_normal(std::size_t t) const;
};

/// One solid of the assembly.
struct Component {
  std::string name;    ///< OBJ group name, STL solid name, or file stem
  std::string source;  ///< the file it was read from
  int first_line = 0;  ///< 1-based line where it starts in `source` (0 when not line based)
  TriangleMesh mesh;
  /// 1-based source line of each triangle (OBJ face, OFF face, ASCII STL facet); empty when
  /// the format has no lines (binary STL) or the mesh was made in memory.
  std::vector<int> triangle_lines;
};

struct Assembly {
  std::vector<Component> components;

  BBox bbox() const;
  std::size_t triangle_count() const;
};

}  // namespace symhex
