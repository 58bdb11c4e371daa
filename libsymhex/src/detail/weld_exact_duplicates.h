#pragma once
// Merging vertices: exact (bit-identical coordinates, the STL soup case) and, for --repair,
// within a distance (grid hashing + union-find).
#include <cstddef>

#include "symhex/core/assembly.h"

namespace symhex::detail {

/// Merges vertices with identical coordinates (−0 == +0), keeps the first occurrence's
/// position in the order of first use, drops unreferenced vertices. Returns how many
/// vertices were merged away.
std::size_t weld_exact_duplicates(TriangleMesh& mesh);

/// Merges vertices closer than `distance_abs` (transitively, a union-find over a grid of
/// cell size distance_abs); each class takes the position of its lowest-index member.
/// Returns how many vertices were merged away (unreferenced vertices are dropped too, not
/// counted).
std::size_t weld_near_vertices(TriangleMesh& mesh, double distance_abs);

}  // namespace symhex::detail
