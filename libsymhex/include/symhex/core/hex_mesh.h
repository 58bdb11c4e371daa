#pragma once
/// @file hex_mesh.h  The all-hex mesh every symhex stage produces, and its node order.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex {

/// Node order of a hexahedron: the linear order of VTK (VTK_HEXAHEDRON = 12), Gmsh
/// (element type 5) and Abaqus (C3D8) alike, so writers copy it unchanged.
///
///            7 ----------- 6
///           /|            /|
///          / |           / |          w
///         4 ----------- 5  |          ^   v
///         |  |          |  |          |  /
///         |  3 ---------|- 2          | /
///         | /           | /           |/
///         |/            |/            +-----> u
///         0 ----------- 1
///
/// Corners in (u, v, w): 0 (0,0,0), 1 (1,0,0),
/// 2 (1,1,0), 3 (0,1,0), 4 (0,0,1), 5 (1,0,1), 6 (1,1,1), 7 (0,1,1). A valid (positive)
/// hex has (p1 − p0) × (p3 − p0) pointing towards p4: face 0-1-2-3 is counter-clockwise
/// seen from inside towards 4-5-6-7.
using Hex = std::array<std::uint32_t, 8>;

/// The six faces of a hex, each listed counter-clockwise seen from outside the hex.
inline constexpr std::array<std::array<int, 4>, 6> kHexFaces = {{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

/// The twelve edges of a hex as corner pairs.
inline constexpr std::array<std::array<int, 2>, 12> kHexEdges = {{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

/// Class of the cell a hex was generated from (report `cells[].kind`).
enum class CellKind : std::int32_t { kRevolve = 0, kSector = 1, kCore = 2, kTransition = 3, kResidual = 4 };

/// A hex mesh: 24 B per node, 32 B per hex, plus optional 4 B ids per hex.
struct HexMesh {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  /// Per-hex ids; each either empty or hexes.size() long.
  std::vector<std::int32_t> component_ids;  ///< index into component_names
  std::vector<std::int32_t> cell_ids;       ///< the EMR cell the hex came from
  std::vector<std::int32_t> kind_ids;       ///< CellKind of that cell
  std::vector<std::string> component_names;

  std::size_t node_count() const { return nodes.size(); }
  std::size_t hex_count() const { return hexes.size(); }
};

/// Merges nodes closer than `tolerance_abs` with a spatial hash (for the few places that
/// need one: faces between cells, meshes read from files), renumbering the hexes
/// (every node is kept or merged; none is dropped for being unused). Returns the number of nodes removed. Deterministic: the kept
/// node of a cluster is the one with the lowest index.
std::size_t merge_coincident_nodes(HexMesh& mesh, double tolerance_abs);

}  // namespace symhex
