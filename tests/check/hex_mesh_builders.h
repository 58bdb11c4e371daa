#pragma once
// Hand-built hex meshes for the check and writer tests.
#include <array>

#include "symhex/core/hex_mesh.h"

namespace symhex::test {

/// A structured nx × ny × nz block of the box [lo, hi], nodes i + (nx+1)(j + (ny+1)k).
HexMesh make_block_mesh(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi);

/// A ring r ∈ [r0, r1], θ ∈ [0, 2π), z ∈ [0, height] about the z axis, revolved with nt
/// divisions (the seam closed by index), nr radial and nz axial divisions. Faces are planar.
HexMesh make_ring_mesh(int nr, int nt, int nz, double r0, double r1, double height);

/// Appends `b` to `a` (node indices shifted; no merging); component ids kept if both have them.
void append_mesh(HexMesh& a, const HexMesh& b);

/// One hex: the unit cube twisted by `angle_rad` about z between its bottom and top faces and
/// bent (revolved) so its faces are not planar.
std::array<Vec3, 8> make_twisted_hex(double angle_rad);

}  // namespace symhex::test
