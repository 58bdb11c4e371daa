#include "symhex/quadmesh/measure_quad_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace symhex {

double compute_scaled_jacobian(const QuadMesh& mesh, std::size_t q) {
  const Quad& c = mesh.quads[q];
  double worst = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Vec2& p = mesh.nodes[c[k]];
    Vec2 a = mesh.nodes[c[(k + 1) % 4]] - p;
    Vec2 b = mesh.nodes[c[(k + 3) % 4]] - p;
    double la = norm(a), lb = norm(b);
    if (!(la > 0) || !(lb > 0)) return -1.0;
    worst = std::min(worst, cross(a, b) / (la * lb));
  }
  return worst;
}

QuadQuality measure_quad_quality(const QuadMesh& mesh, bool only_label, int region_label) {
  QuadQuality r;
  double sum = 0, area = 0;
  double lo = std::numeric_limits<double>::infinity();
  std::size_t good = 0;
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    if (only_label && (q >= mesh.region_ids.size() || mesh.region_ids[q] != region_label)) continue;
    double sj = compute_scaled_jacobian(mesh, q);
    ++r.quads;
    sum += sj;
    lo = std::min(lo, sj);
    if (sj <= 0) ++r.inverted;
    if (sj >= 0.5) ++good;
    int bin = static_cast<int>(std::floor(sj * 10));
    r.histogram[static_cast<std::size_t>(std::clamp(bin, 0, 9))]++;
    const Quad& c = mesh.quads[q];
    double a2 = 0;
    for (int k = 0; k < 4; ++k) a2 += cross(mesh.nodes[c[k]], mesh.nodes[c[(k + 1) % 4]]);
    area += 0.5 * a2;
  }
  if (r.quads > 0) {
    r.min_scaled_jacobian = lo;
    r.mean_scaled_jacobian = sum / static_cast<double>(r.quads);
    r.share_ge_0_5 = static_cast<double>(good) / static_cast<double>(r.quads);
  }
  r.area = area;
  return r;
}

}  // namespace symhex
