#include <algorithm>

#include "io/validate_support.h"

namespace symhex::detail {

std::vector<EdgeUse> collect_edge_uses(const TriangleMesh& mesh) {
  std::vector<EdgeUse> e;
  e.reserve(3 * mesh.triangles.size());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = tri[k], v = tri[(k + 1) % 3];
      if (u == v) continue;
      e.push_back(u < v ? EdgeUse{u, v, t, true} : EdgeUse{v, u, t, false});
    }
  }
  std::sort(e.begin(), e.end(), [](const EdgeUse& x, const EdgeUse& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.tri < y.tri;
  });
  return e;
}

EdgeReport analyze_edges(const TriangleMesh& mesh) {
  const std::vector<EdgeUse> e = collect_edge_uses(mesh);
  EdgeReport r;
  const std::uint32_t kNone = 0xFFFFFFFFu;
  std::uint32_t best_b = kNone, best_n = kNone, best_m = kNone;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i + 1;
    while (j < e.size() && e[j].a == e[i].a && e[j].b == e[i].b) ++j;
    const std::size_t n = j - i;
    if (n == 1) {
      ++r.boundary;
      if (e[i].tri < best_b) { best_b = e[i].tri; r.first_boundary = e[i]; }
    } else if (n > 2) {
      ++r.non_manifold;
      if (e[i].tri < best_n) {
        best_n = e[i].tri;
        r.first_non_manifold = e[i];
        r.non_manifold_count = static_cast<std::uint32_t>(n);
      }
    } else if (e[i].forward == e[i + 1].forward) {
      ++r.misoriented;
      if (e[i].tri < best_m) {
        best_m = e[i].tri;
        r.first_misoriented = e[i];
        r.misoriented_other = e[i + 1].tri;
      }
    }
    i = j;
  }
  return r;
}

}  // namespace symhex::detail
