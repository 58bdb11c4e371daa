#include "meridian/mesh_adjacency.h"

#include <algorithm>
#include <cmath>

namespace symhex::detail {

std::vector<std::array<std::int32_t, 3>> build_triangle_neighbours(const TriangleMesh& mesh) {
  struct HalfEdge {
    std::uint32_t lo, hi;
    std::int32_t tri;
    std::int32_t k;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<std::int32_t>(t), k});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri);
  });
  std::vector<std::array<std::int32_t, 3>> nb(mesh.triangles.size(), {-1, -1, -1});
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    if (j - i >= 2) {
      nb[edges[i].tri][edges[i].k] = edges[i + 1].tri;
      nb[edges[i + 1].tri][edges[i + 1].k] = edges[i].tri;
    }
    i = j;
  }
  return nb;
}

double dihedral_angle(const TriangleMesh& mesh, std::int32_t a, std::int32_t b) {
  const Vec3 na = mesh.triangle_normal(a), nb = mesh.triangle_normal(b);
  const double la = norm(na), lb = norm(nb);
  if (!(la > 0) || !(lb > 0)) return M_PI;
  const double c = std::clamp(dot(na, nb) / (la * lb), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace symhex::detail
