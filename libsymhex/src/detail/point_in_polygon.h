#pragma once
// Even-odd point-in-polygon test in the plane (a point on an edge is either side).
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex::detail {

inline bool point_in_polygon(const Vec2& q, const std::vector<Vec2>& p) {
  bool in = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y > q.y) != (p[j].y > q.y)) {
      const double x = p[j].x + (q.y - p[j].y) * (p[i].x - p[j].x) / (p[i].y - p[j].y);
      if (q.x < x) in = !in;
    }
  }
  return in;
}

}  // namespace symhex::detail
