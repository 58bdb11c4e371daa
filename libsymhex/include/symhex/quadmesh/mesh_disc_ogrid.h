#pragma once
/// @file mesh_disc_ogrid.h  O-grid (butterfly) quad mesh of a full disc: the core cell's
/// cross-section (DESIGN.md §2 "Near the axis").
///
///        rim (rim_nodes, CCW, node 0 at angle 0 = +x)
///       .-------.
///      / \     / \        a central square block of (rim_nodes/4)² quads,
///     |   +---+   |       four blocks between it and the rim,
///     |   |   |   |       `rings` quads deep radially;
///     |   +---+   |       no quad is degenerate at the centre.
///      \ /     \ /
///       '-------'
#include <vector>

#include "symhex/core/quad_mesh.h"

namespace symhex {

struct DiscOgridOptions {
  /// Radial layers between the central square and the rim (0 = chosen so the radial
  /// spacing matches the rim spacing).
  int rings = 0;
  /// Half-width of the central square as a fraction of the radius (corner at
  /// inner_fraction·√2·R from the centre). 0.45 keeps every corner angle near 90°.
  double inner_fraction = 0.45;
  Vec2 centre{0, 0};
};

/// O-grid of the disc of `radius` about options.centre with `rim_nodes` equally spaced
/// rim nodes; the rim nodes are nodes[0 .. rim_nodes-1], counter-clockwise, node 0 at +x.
/// Throws GeometryError unless rim_nodes >= 4 and rim_nodes % 4 == 0, or radius <= 0.
QuadMesh mesh_disc_ogrid(int rim_nodes, double radius, const DiscOgridOptions& options = {});

/// O-grid of the star-shaped region bounded by `rim` (counter-clockwise, closed, not
/// repeated, size divisible by 4), e.g. the group's M_g angle-list nodes on the core
/// radius. The rim points are copied bitwise into nodes[0 .. rim.size()-1].
/// Throws GeometryError on a bad count or when the result would have an inverted quad.
QuadMesh mesh_disc_ogrid(const std::vector<Vec2>& rim, const DiscOgridOptions& options = {});

}  // namespace symhex
