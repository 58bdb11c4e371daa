#pragma once
/// @file revolve_quad_mesh.h  Revolving an (r, z) quad mesh through a full turn.
#include <cstdint>

#include "symhex/core/axis.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/core/quad_mesh.h"

namespace symhex {

/// Appends the revolution of `profile` ((r, z) nodes, every r > 0, quads counter-clockwise
/// in (r, z)) through θ_j = 2πj/M, j = 0..M-1, about `axis` to `mesh`: node (i, j) gets id
/// first + i·M + j (the seam j = M is j = 0), hex (q, j) lies between θ_j and θ_{j+1} with
/// its w direction along +θ. Per-hex ids: component = profile.region_ids[q] (0 without),
/// cell = `cell_id`, kind = kRevolve. Returns `first`, the id of node (0, 0).
/// @throws GeometryError when M < 3 or a node lies on or across the axis (r <= 0).
std::uint32_t revolve_quad_mesh(const QuadMesh& profile, int angle_divisions, const Axis& axis, HexMesh& mesh,
                                std::int32_t cell_id = 0);

}  // namespace symhex
