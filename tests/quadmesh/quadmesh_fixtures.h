#pragma once
// Procedural fixtures and shared checks for the quad mesher tests.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "symhex/quadmesh/mesh_quad_regions.h"

namespace symhex::test {

constexpr double kPi = 3.14159265358979323846;

inline double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += cross(p[k], p[(k + 1) % p.size()]);
  return 0.5 * a;
}

/// Points of an arc about `c` from angle a0 to a1 (radians), `segments` segments, both ends included.
inline std::vector<Vec2> arc(Vec2 c, double r, double a0, double a1, int segments) {
  std::vector<Vec2> p;
  for (int k = 0; k <= segments; ++k) {
    double a = a0 + (a1 - a0) * k / segments;
    p.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return p;
}

/// A circle as a clockwise hole polygon.
inline std::vector<Vec2> circle_hole(Vec2 c, double r, int segments) {
  std::vector<Vec2> p = arc(c, r, 0, -2 * kPi, segments);
  p.pop_back();
  return p;
}

/// Replaces the polygon's corners listed in `which` by circular fillets of radius `radius`.
inline std::vector<Vec2> fillet_corners(const std::vector<Vec2>& poly, const std::vector<int>& which, double radius,
                                        int segments) {
  std::vector<Vec2> out;
  const int n = static_cast<int>(poly.size());
  for (int k = 0; k < n; ++k) {
    bool round = false;
    for (int w : which) round |= w == k;
    const Vec2 p = poly[static_cast<std::size_t>(k)];
    if (!round) { out.push_back(p); continue; }
    const Vec2 a = poly[static_cast<std::size_t>((k + n - 1) % n)], c = poly[static_cast<std::size_t>((k + 1) % n)];
    Vec2 u = (a - p) * (1.0 / norm(a - p)), v = (c - p) * (1.0 / norm(c - p));
    double theta = std::acos(std::clamp(dot(u, v), -1.0, 1.0));
    double t = radius / std::tan(theta / 2);
    Vec2 bis = (u + v) * (1.0 / norm(u + v));
    Vec2 centre = p + bis * (radius / std::sin(theta / 2));
    Vec2 t1 = p + u * t, t2 = p + v * t;
    double a0 = std::atan2(t1.y - centre.y, t1.x - centre.x), a1 = std::atan2(t2.y - centre.y, t2.x - centre.x);
    double d = a1 - a0;
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    for (int s = 0; s <= segments; ++s) {
      double ang = a0 + d * s / segments;
      out.push_back({centre.x + radius * std::cos(ang), centre.y + radius * std::sin(ang)});
    }
  }
  return out;
}

/// A turbine-disc half profile in (r, z): hub, thin web, rim, with concave fillets where
/// the web meets hub and rim.
inline std::vector<Vec2> turbine_disc_profile() {
  std::vector<Vec2> p = {{0.2, -0.3}, {0.5, -0.3}, {0.5, -0.05}, {1.0, -0.05}, {1.0, -0.2}, {1.2, -0.2},
                         {1.2, 0.2},  {1.0, 0.2},  {1.0, 0.05},  {0.5, 0.05},  {0.5, 0.3},  {0.2, 0.3}};
  return fillet_corners(p, {2, 3, 8, 9}, 0.06, 6);
}

/// Every quad counter-clockwise with a positive scaled Jacobian, and the quality bound of
/// the issue: min SJ >= min(0.3, 0.9 sin α_min) and >= 95 % of quads at SJ >= 0.5.
inline void check_quality(const QuadMeshResult& r, double alpha_min_rad) {
  CHECK(r.quality.inverted == 0);
  CHECK(r.quality.min_scaled_jacobian > 0);
  CHECK(r.quality.min_scaled_jacobian >= std::min(0.3, 0.9 * std::sin(alpha_min_rad)));
  CHECK(r.quality.share_ge_0_5 >= 0.95);
  std::size_t hist = 0;
  for (auto h : r.quality.histogram) hist += h;
  CHECK(hist == r.mesh.quad_count());
}

inline double relative_error(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace symhex::test
