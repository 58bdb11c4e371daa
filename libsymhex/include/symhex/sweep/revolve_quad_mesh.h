#pragma once
/// @file revolve_quad_mesh.h  Revolving an (r, z) quad mesh through a full turn.
#include <array>
#include <cstdint>
#include <vector>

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

/// Appends the revolution of `profile` through the angle list θ_j = phase_rad + 2πj/M for
/// j = first .. first + count (count == M: the full turn, seam closed; count < M: an open
/// sector with count + 1 node columns, e.g. the master sector of an all-solid EMR). Only
/// nodes used by a quad are revolved; node ids are the appended ones in order
/// (used 2D node · columns + j). Ids as revolve_quad_mesh. Returns the number of hexes appended.
/// @throws GeometryError when M < 3, count is not in [1, M] or a used node has r <= 0.
std::size_t revolve_quad_mesh_phase(const QuadMesh& profile, int angle_divisions, double phase_rad, int first,
                                    int count, const Axis& axis, HexMesh& mesh, std::int32_t cell_id = 0);

/// Appends `copies - 1` rotated copies of the whole of `mesh` (by 2πk/copies about the axis,
/// k = 1 .. copies-1), nodes and ids included. `periodic` lists node pairs {s, e}: s on the
/// sector's start side, e = s rotated by 2π/copies on its end side. Copy k then takes copy
/// k-1's e for its s and the last copy copy 0's s for its e (one conformal full turn, no
/// duplicate node: each copy appends nodes.size() - periodic.size() nodes, the last one
/// nodes.size() - 2·periodic.size()); without pairs
/// the copies are not merged. Returns the number of hexes appended.
/// @throws GeometryError when copies < 1, a pair is out of range or repeats a node, or > 2^32 nodes.
std::size_t pattern_hex_mesh(HexMesh& mesh, int copies, const Axis& axis,
                             const std::vector<std::array<std::uint32_t, 2>>& periodic = {});

/// The periodic pairs of an open sector appended by revolve_quad_mesh_phase (count < M) at
/// node id `first_node` with `node_count` nodes: {first + u·(count+1), first + u·(count+1) + count}
/// per revolved 2D node u. @throws GeometryError when node_count is not a multiple of count + 1.
std::vector<std::array<std::uint32_t, 2>> sector_periodic_nodes(std::uint32_t first_node, std::size_t node_count,
                                                                int count);

/// Appends the mirror image of the whole of `mesh` in the half-plane θ = `mirror_theta_rad`
/// about `axis` (the plane through the axis at that angle): a half sector [θ0, θm] becomes the
/// sector [θ0, 2θm − θ0]. Nodes listed in `on_plane` (on the mirror plane) are shared, not
/// copied (index arithmetic: no spatial search); every other node gets an image. Hexes are
/// mirrored with their corners reordered (0 3 2 1 4 7 6 5) so that positive hexes stay
/// positive; ids are copied. Returns, per node of the input, the id of its image (itself on the
/// plane), so that periodic pairs of the completed sector are {s, image[s]} for s on the θ0 side.
/// @throws GeometryError when a listed node is out of range or repeated, or > 2^32 nodes.
std::vector<std::uint32_t> reflect_hex_mesh(HexMesh& mesh, const Axis& axis, double mirror_theta_rad,
                                            const std::vector<std::uint32_t>& on_plane);

/// The nodes of an open sector appended by revolve_quad_mesh_phase (count < M) at node id
/// `first_node` with `node_count` nodes that lie on its end side (node column `count`):
/// first + u·(count+1) + count per revolved 2D node u (the mirror plane of a half sector).
/// @throws GeometryError when node_count is not a multiple of count + 1.
std::vector<std::uint32_t> sector_end_nodes(std::uint32_t first_node, std::size_t node_count, int count);

}  // namespace symhex
