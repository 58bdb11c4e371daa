#include "symhex/check/scaled_jacobian.h"

#include <algorithm>
#include <cmath>

namespace symhex {

namespace {
// The three neighbours of each corner, ordered so that a valid hex gives a positive triple product.
constexpr int kCornerNeighbours[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                         {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
}  // namespace

double scaled_jacobian(const std::array<Vec3, 8>& c) {
  double worst = 1.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 a = c[kCornerNeighbours[i][0]] - c[i];
    const Vec3 b = c[kCornerNeighbours[i][1]] - c[i];
    const Vec3 d = c[kCornerNeighbours[i][2]] - c[i];
    const double la = norm(a), lb = norm(b), ld = norm(d);
    const double scale = la * lb * ld;
    // A collapsed edge (or non-finite corner) is a degenerate corner: Jacobian 0.
    const double sj = (scale > 0 && std::isfinite(scale)) ? dot(a, cross(b, d)) / scale : 0.0;
    worst = std::min(worst, std::isfinite(sj) ? sj : 0.0);
  }
  return std::clamp(worst, -1.0, 1.0);
}

double hex_volume(const std::array<Vec3, 8>& c) {
  // x(u,v,w) = Σ N_i x_i with trilinear N_i; det J has degree ≤ 2 in each variable, so the
  // 2-point Gauss rule per direction integrates it exactly.
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double volume = 0;
  for (double u : g)
    for (double v : g)
      for (double w : g) {
        const double um = 1 - u, vm = 1 - v, wm = 1 - w;
        const Vec3 du = (c[1] - c[0]) * (vm * wm) + (c[2] - c[3]) * (v * wm) + (c[5] - c[4]) * (vm * w) + (c[6] - c[7]) * (v * w);
        const Vec3 dv = (c[3] - c[0]) * (um * wm) + (c[2] - c[1]) * (u * wm) + (c[7] - c[4]) * (um * w) + (c[6] - c[5]) * (u * w);
        const Vec3 dw = (c[4] - c[0]) * (um * vm) + (c[5] - c[1]) * (u * vm) + (c[6] - c[2]) * (u * v) + (c[7] - c[3]) * (um * v);
        volume += dot(du, cross(dv, dw));
      }
  return volume / 8.0;
}

double bilinear_quad_area(const Vec3& q0, const Vec3& q1, const Vec3& q2, const Vec3& q3) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double area = 0;
  for (double u : g)
    for (double v : g) {
      const Vec3 du = (q1 - q0) * (1 - v) + (q2 - q3) * v;
      const Vec3 dv = (q3 - q0) * (1 - u) + (q2 - q1) * u;
      area += norm(cross(du, dv));
    }
  return area / 4.0;
}

}  // namespace symhex
