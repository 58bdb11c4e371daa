#pragma once
/// @file quad_mesh.h  A 2D all-quad mesh: an (r, z) profile, a sector cross-section or a (θ, z) section.
#include <array>
#include <cstdint>
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex {

/// Quad corners are counter-clockwise in the plane's (x, y) = (r, z) or (u, v) coordinates:
///
///     3 ------ 2
///     |        |
///     0 ------ 1
using Quad = std::array<std::uint32_t, 4>;

struct QuadMesh {
  std::vector<Vec2> nodes;
  std::vector<Quad> quads;
  /// Per-quad region label (the constraint sub-region it lies in); empty or quads.size() long.
  std::vector<std::int32_t> region_ids;

  std::size_t node_count() const { return nodes.size(); }
  std::size_t quad_count() const { return quads.size(); }
};

}  // namespace symhex
