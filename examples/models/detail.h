#pragma once
// Internals shared by the model builders (not for tests or other stages).
#include <array>
#include <cstdint>
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex::models::detail {

/// Constrained Delaunay triangulation of planar loops. Region loops bound the region (a point
/// is inside when it is enclosed by an odd number of them); imprint loops only add edges.
/// Returns counter-clockwise triangles inside the region, indexed into the concatenation of
/// region_loops then imprint_loops (each loop's points in the given order). The loops are
/// inserted in a canonical order, so the same set of loops always gives the same triangles.
/// @throws GeometryError when loops cross, repeat a point, or have fewer than 3 points.
std::vector<std::array<std::uint32_t, 3>> triangulate_region(const std::vector<std::vector<Vec2>>& region_loops,
                                                             const std::vector<std::vector<Vec2>>& imprint_loops);

/// All finite triangles (counter-clockwise) of the constrained Delaunay triangulation of the
/// loops, indexed into their concatenation; the caller classifies them.
std::vector<std::array<std::uint32_t, 3>> triangulate_loops(const std::vector<std::vector<Vec2>>& loops);

/// Twice the signed area of a closed loop (positive when counter-clockwise).
double twice_signed_area(const std::vector<Vec2>& loop);

}  // namespace symhex::models::detail
