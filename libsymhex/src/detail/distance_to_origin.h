#pragma once
// The distance from the origin to a triangle in the plane (0 when the origin is inside it):
// the nearest radius on a triangle projected along the axis, not only at its vertices.
// Used by the interface stage (r_min of each triangle) and decompose (a face through the axis).
#include <algorithm>

#include "symhex/core/vec3.h"

namespace symhex::detail {

inline double distance_to_origin(const Vec2 (&p)[3]) {
  const double s0 = cross(p[1] - p[0], Vec2{0, 0} - p[0]), s1 = cross(p[2] - p[1], Vec2{0, 0} - p[1]),
               s2 = cross(p[0] - p[2], Vec2{0, 0} - p[2]);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0;
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % 3], d = b - a;
    const double l2 = dot(d, d);
    const double t = l2 > 0 ? std::clamp(-dot(a, d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(a + d * t));
  }
  return best;
}

}  // namespace symhex::detail
