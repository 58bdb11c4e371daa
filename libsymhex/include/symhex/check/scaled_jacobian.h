#pragma once
/// @file scaled_jacobian.h  Quality and volume of one hexahedron given its 8 corners in the
/// node order of hex_mesh.h.
#include <array>

#include "symhex/core/vec3.h"

namespace symhex {

/// Scaled Jacobian: the minimum over the 8 corners of det[e1, e2, e3] of the three unit edge
/// vectors leaving the corner, taken in the right-handed order of the node numbering (corner 0:
/// towards 1, 3, 4). 1 for a parallelepiped with right angles, ≤ 0 for an inverted or degenerate
/// corner, within [-1, 1]. No centre point. A zero-length edge at a corner gives 0. Unitless.
double scaled_jacobian(const std::array<Vec3, 8>& corners);

/// Exact volume of the trilinear hexahedron (the integral of its Jacobian determinant, by
/// 2×2×2 Gauss quadrature, which is exact for it). Signed: negative when inside out. Model
/// units cubed.
double hex_volume(const std::array<Vec3, 8>& corners);

/// Area of the bilinear quadrilateral q0-q1-q2-q3 (2×2 Gauss quadrature of |X_u × X_v|; exact
/// for a planar quad). Model units squared.
double bilinear_quad_area(const Vec3& q0, const Vec3& q1, const Vec3& q2, const Vec3& q3);

}  // namespace symhex
