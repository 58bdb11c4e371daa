#pragma once
// The distance from the origin to a triangle in the plane (0 when the origin is inside it):
// the nearest radius on a triangle projected along the axis, not only at its vertices.
// Used by the interface stage (r_min of each triangle) and decompose (a face through the axis).
#include <algorithm>
#include <cmath>

#include "symhex/core/vec3.h"

namespace symhex::detail {

/// The origin is inside only when the sign test says so AND it is no farther from the edges
/// than the triangle's inradius: a point inside a triangle is never farther from its boundary.
/// That guards the projected walls, whose plane holds the axis direction: they project to
/// slivers of rounding-noise area along a line through the origin (a slot's side wall on a
/// tilted axis), for which the three signs are noise and agree one time in four, although
/// the sliver (r 40-50 along a ray, say) is far from the origin.
inline double distance_to_origin(const Vec2 (&p)[3]) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const Vec2 u = p[i], v = p[(i + 1) % 3], e = v - u;
    const double l2 = dot(e, e);
    const double t = l2 > 0 ? std::clamp(-dot(u, e) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(u + e * t));
  }
  const double a = cross(p[1] - p[0], p[2] - p[0]);  // twice the signed area
  if (a == 0) return best;
  const double w0 = cross(p[1], p[2]), w1 = cross(p[2], p[0]), w2 = cross(p[0], p[1]);
  const bool inside = (w0 >= 0 && w1 >= 0 && w2 >= 0 && a > 0) || (w0 <= 0 && w1 <= 0 && w2 <= 0 && a < 0);
  if (!inside) return best;
  const double perimeter = norm(p[1] - p[0]) + norm(p[2] - p[1]) + norm(p[0] - p[2]);
  const double inradius = std::abs(a) / perimeter;  // area / semiperimeter
  return best <= inradius ? 0.0 : best;
}

}  // namespace symhex::detail
