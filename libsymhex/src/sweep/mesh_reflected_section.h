#pragma once
// The cross-section of a reflected swept column (docs/emr.md "Reflection"): the half
// [θ0, θm] meshed on its own (the mirror line V = Vm a boundary, feature loops cut by it
// halved), then mirrored node for node into the whole sector's cross-section.
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/quadmesh/mesh_quad_regions.h"

namespace symhex::detail {

/// The whole sector's cross-section input as the column mesher lays it out without traced
/// lines: points 0-3 the corners (U0, V0), (UC, V0), (UC, V1), (U0, V1); curves 0-3 the
/// sides (0: V = V0, kNodes; 1: the arc U = UC from V0 to V1, kNodes on the list nodes; 2: V = V1;
/// 3: the arc U = U0 from V1 to V0), curves loop_first + l the closed feature loops
/// (counter-clockwise, start == end), regions[0] the outside of every loop, regions[1 + l]
/// the inside of loop l. `parent[l]` is the loop immediately containing loop l (-1: none).
struct ReflectedSectionInput {
  const QuadMeshInput* whole = nullptr;
  int loop_first = 4;
  std::vector<int> parent;
  int arc_intervals = 0;   ///< K: intervals of each arc (even); the mirror node is arc node K/2
  double mirror_v = 0;     ///< V of the mirror line: exactly the arcs' node K/2
  double margin = 0;       ///< a loop point within this of the line is on it
  double match_tol = 0;    ///< a loop and its mirror image match within this (Hausdorff)
  /// Scales the half's interior target sizes (global and per region; the loops' and the
  /// mirror pieces' own sizes are kept, the mirror pieces then follow the global size).
  double size_factor = 1;
  std::string name;
};

struct ReflectedSection {
  /// The whole cross-section in the layout of the input: curve_nodes[c] for every curve of
  /// `whole` (sides and loops), nodes [0, half_nodes) the half's, quads [0, half_quads) the
  /// half's; quad half_quads + q is the mirror image of quad q.
  QuadMeshResult qm;
  std::size_t half_nodes = 0, half_quads = 0;
  std::vector<std::uint32_t> image;  ///< per node its mirror image (itself on the mirror line)
  std::vector<char> on_mirror;       ///< per node: on the mirror line (V = mirror_v exactly)
};

/// Meshes the half cross-section V <= mirror_v and mirrors it.
/// @throws GeometryError naming `name` when the half cannot be built (a loop cut by the line
///         more than twice, touching it, or not mirror-symmetric; a loop without a mirror
///         partner) or cannot be quad-meshed.
ReflectedSection mesh_reflected_section(const ReflectedSectionInput& input, const QuadMeshOptions& options = {});

}  // namespace symhex::detail
