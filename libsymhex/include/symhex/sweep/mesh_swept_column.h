#pragma once
/// @file mesh_swept_column.h  One swept column (DESIGN.md §2 swept sector): its master
/// sector's cross-section quad-meshed with identical nodes on both periodic sides and the
/// angular group's nodes on every arc, swept through the layers of the column's mapped
/// (r, z) mesh, masked per (quad, layer, component), then patterned by rotation (and
/// reflection) into all `order` sectors.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/decompose/emr.h"

namespace symhex {

struct ColumnMeshInput {
  /// The layers from the first cap to the last: layer k is the k-th transverse line of the
  /// column's mapped (r, z) mesh, its nodes from the sides[3] end (s = 0) to the sides[1]
  /// end (s = 1), EXACTLY the nodes of the meridian quad mesh (so the faces shared with
  /// revolve cells match bitwise). All layers have the same node count.
  std::vector<std::vector<Vec2>> layers;
  /// For each layer band k (between layers k and k+1): the column segment it lies in.
  std::vector<std::int32_t> layer_segment;
  /// The angular group's list: θ_j = phase_rad + 2πj/group_divisions. The master sector
  /// [theta0, theta0 + 2π/order] starts on a list node and holds group_divisions/order
  /// intervals on each arc.
  std::int32_t group_divisions = 0;
  double phase_rad = 0;
  double size_abs = 0;              ///< target edge length for the cross-section interior
  bool pattern = true;              ///< false: only the master sector (EMR direct hexes)
  /// Side-by-side columns (Column::substrip_lines not empty): per layer band its level
  /// (ColumnSegment::level), and the layer node index of every sub-strip line (ascending; the
  /// same on every layer). The cross-section then carries these lines as curves from θ0 to
  /// θ1, and open section curves between two of them (pad walls, slot walls) as curves too.
  std::vector<std::int32_t> layer_level;
  std::vector<std::int32_t> substrip_nodes;
  /// Linking sides that are free surface of the column's components on every layer (no cell
  /// across them): [0] the s = 0 end (sides[3]), [1] the s = 1 end (sides[1]). Open section
  /// curves ending on such a side are walls (rim slots open at the free side): its arc is
  /// then split at the walls' ends and its nodes are free (list nodes only at the corners).
  std::array<bool, 2> free_sides{false, false};
};

struct ColumnMeshResult {
  HexMesh mesh;                     ///< all sectors (or the master only), ids set (component, cell, kKind sector)
  std::size_t direct_hexahedra = 0;     ///< hexes of the master sector (or half sector when reflected)
  std::size_t direct_quadrilaterals = 0;  ///< quads of the master cross-section
  double min_scaled_jacobian = 0;
  double share_scaled_jacobian_ge_0_5 = 0;  ///< of the master's hexes, in [0, 1]
  std::size_t masked_out = 0;       ///< (quad, layer) pairs left void by the masks
  /// Column::reflected and meshed so: the half cross-section [θ0, θm] meshed, the other half
  /// its mirror image node for node (direct counts are the half's).
  bool reflected = false;
  /// Column::reflected but meshed as a whole sector: why (empty otherwise).
  std::string reflection_note;
};

/// Meshes one column. Node positions on the column's outer faces are computed exactly as
/// revolve_quad_mesh computes them (axis.point + e_z·z + r(cos θ e_x + sin θ e_y)), so a
/// spatial hash with the floor tolerance merges them with the neighbouring cells.
///
/// How (so callers know what is exact):
///   * Transverse coordinate: t ∈ [0, C] with t = i exactly layer node i (linear by arc
///     length in between), so a cross-section node maps to every layer's own nodes; the
///     periodic sides carry the layer nodes (t = 0..C) at θ0 and θ0 + 2π/n, the arcs the
///     list nodes θ_j (computed as phase + 2πj/M, j in [0, M)) at t = 0 and t = C.
///   * Cross-section plane: (U, V) = conformal coordinates of the middle layer's surface of
///     revolution (U = R_ref ∫ da/r along the layer, V = R_ref (θ − θ_mid)), meshed once by
///     mesh_quad_regions: outer rectangle (4 prescribed curves) + every feature loop found by
///     slicing each segment's component at the segment's middle layer (loops of all segments
///     united; a loop within 0.05·size_abs of another is the same loop); region label 0 =
///     outside all loops, 1 + l inside loop l. Column::section is not read (recomputed).
///   * Per layer k: each loop is re-sliced on layer k (seen from the loop's segment side; a
///     cap layer that only touches a faceted surface is nudged into its band by up to half a
///     band); its nodes go to the template's 3D arc-length fractions from a consistent start;
///     interior nodes get each loop's least-squares similarity times the loop's harmonic
///     weight plus the harmonic (uniform graph Laplacian) extension of the residual, the outer
///     boundary fixed; then the free nodes of hexes below scaled Jacobian 0.5 on such layers
///     are moved node by node while that raises the minimum around them. Layers where nothing
///     moves by more than the floor tolerance reuse the template exactly: straight axial walls
///     keep (r, θ) bitwise. A template node lands on each layer at the same conformal arc-length
///     fraction between the anchor nodes (ends, sub-strip lines) as on the middle layer, not at
///     the same node index (layers spaced alike: bitwise the node index).
///   * Masks: a (quad, band) hex is kept when its centroid is strictly inside the band's
///     segment component, else the first other column component containing it; dropped
///     (masked_out) otherwise. Ids: component index in the assembly, the segment's cell of
///     that component, CellKind::kSector; component_names = all assembly components.
///   * Pattern: sector s has θ + 2πs/n (list nodes by index j + s·M/n); its θ1 side nodes are
///     sector s+1's θ0 side nodes by index (n = 1: the sector's own θ0 side). Nodes unused by
///     kept hexes are not emitted. Orientation is fixed once so the master's hexes have
///     positive volume.
///   * Reflection (Column::reflected, mirror_theta = θ0 + π/n the list node K/2): the half
///     cross-section V <= V(θm) is meshed (loops cut by the mirror line become part of the
///     half's boundary, loops beyond it must be mirror images of loops before it) and mirrored
///     node for node; the mirror line's nodes keep θ = θm on every layer, every layer's nodes
///     and every mask decision on the far half are the mirror images of the near half's, so
///     the column mesh is mirror-symmetric in θm to rounding. Sections with sub-strip lines or
///     walls, odd K, or a half that cannot be built are meshed whole (reflection_note says why);
///     so is a column whose mirrored half has more material quads (quads × bands in which their
///     region is material) than the whole sector's section, or whose half-sector hexes fall
///     below min scaled Jacobian 0.3 or 95 % >= 0.5.
/// @throws GeometryError naming the column (and component) when the input is inconsistent
///         (order, divisions not a multiple of it, θ0 off the list, layer counts, r <= 0),
///         a feature leaves the master sector or touches its boundary, the cross-section
///         cannot be quad-meshed, or moving a layer's loops would invert a cross-section quad.
ColumnMeshResult mesh_swept_column(const Assembly& assembly, const Axis& axis, const Column& column,
                                   const ColumnMeshInput& input);

}  // namespace symhex
