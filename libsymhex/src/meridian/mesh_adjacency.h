#pragma once
// Edge adjacency of an indexed triangle mesh, for the meridian stage (plain arrays, no CGAL).
#include <array>
#include <cstdint>
#include <vector>

#include "symhex/core/assembly.h"

namespace symhex::detail {

/// For triangle t and its edge k (vertices tri[k] -> tri[(k+1)%3]), the triangle across it
/// (-1 on an open edge). Non-manifold edges pair the first two triangles found.
std::vector<std::array<std::int32_t, 3>> build_triangle_neighbours(const TriangleMesh& mesh);

/// Dihedral angle (radians, 0 = flat) between triangles a and b.
double dihedral_angle(const TriangleMesh& mesh, std::int32_t a, std::int32_t b);

}  // namespace symhex::detail
