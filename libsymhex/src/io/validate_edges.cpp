#include <algorithm>

#include "io/validate_support.h"

namespace symhex::detail {

std::vector<EdgeUse> collect_edge_uses(const TriangleMesh& mesh) {
  // Counting sort by the smaller vertex, then a tiny insertion sort per vertex: linear time
  // (a general sort of 3n records was the bottleneck of validation).
  const std::size_t nv = mesh.vertices.size();
  std::vector<std::uint32_t> start(nv + 2, 0);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = tri[k], v = tri[(k + 1) % 3];
      if (u != v) ++start[std::min(u, v) + 2];
    }
  for (std::size_t i = 2; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<EdgeUse> e(start.back());
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = tri[k], v = tri[(k + 1) % 3];
      if (u == v) continue;
      e[start[std::min(u, v) + 1]++] = u < v ? EdgeUse{u, v, t, true} : EdgeUse{v, u, t, false};
    }
  }
  // start[a + 1] is now the end of vertex a's run, start[a] its beginning.
  for (std::size_t a = 0; a < nv; ++a) {
    const std::size_t b = start[a], end = start[a + 1];
    for (std::size_t i = b + 1; i < end; ++i) {
      const EdgeUse x = e[i];
      std::size_t j = i;
      while (j > b && (e[j - 1].b > x.b || (e[j - 1].b == x.b && e[j - 1].tri > x.tri))) {
        e[j] = e[j - 1];
        --j;
      }
      e[j] = x;
    }
  }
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
