#pragma once
/// @file tet_mesh.h  A linear tetrahedral mesh: what the TetGen baseline keeps for writing.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex {

/// Node order of a tetrahedron: VTK_TETRA (10) and Gmsh type 4 alike. A positive tet has
/// (p1 − p0) × (p2 − p0) pointing towards p3, i.e. dot(cross(p1 − p0, p2 − p0), p3 − p0) > 0.
using Tet = std::array<std::uint32_t, 4>;

/// Several components' tet meshes side by side (not conformal with each other: each
/// component has its own nodes). 24 B per node, 16 B per tet, 4 B per tet id.
struct TetMesh {
  std::vector<Vec3> nodes;
  std::vector<Tet> tets;
  std::vector<std::int32_t> component_ids;  ///< per tet, index into component_names
  std::vector<std::string> component_names;

  std::size_t node_count() const { return nodes.size(); }
  std::size_t tet_count() const { return tets.size(); }
};

/// Signed volume of tet t (positive for the node order above), model units cubed.
double tet_volume(const TetMesh& mesh, std::size_t t);

}  // namespace symhex
