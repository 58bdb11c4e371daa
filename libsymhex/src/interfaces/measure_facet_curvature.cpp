// Per-triangle facet angle and chord sagitta from the dihedral angles to its smooth edge
// neighbours. The interface stage's tolerant test needs them for faceted surfaces whose axis
// is not the global one (a pin in a hole of a flange): there the triangles' angular span
// about the global axis says nothing about how far a facet departs from the true surface.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

#include "interfaces/interfaces_detail.h"

namespace symhex::detail {

FacetCurvature measure_facet_curvature(const TriangleMesh& mesh, double sharp_rad) {
  const std::size_t n = mesh.triangles.size();
  FacetCurvature out;
  out.angle_rad.assign(n, 0.0);
  out.sagitta_abs.assign(n, 0.0);
  std::vector<Vec3> normal(n), corner(3 * n);
  std::vector<double> area(n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 nr = cross(mesh.vertices[tri[1]] - mesh.vertices[tri[0]], mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    area[t] = 0.5 * norm(nr);
    normal[t] = area[t] > 0 ? nr / (2 * area[t]) : Vec3{0, 0, 0};
  }
  // Edges as (low vertex, high vertex, triangle, local edge), sorted: neighbours are adjacent.
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, int>> edges;
  edges.reserve(3 * n);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t u = mesh.triangles[t][k], v = mesh.triangles[t][(k + 1) % 3];
      if (u > v) std::swap(u, v);
      edges.emplace_back(u, v, static_cast<std::uint32_t>(t), k);
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      ++j;
    if (j - i == 2) {  // a manifold edge; others say nothing about smoothness
      const std::uint32_t a = std::get<2>(edges[i]), b = std::get<2>(edges[i + 1]);
      const double phi = std::acos(std::clamp(dot(normal[a], normal[b]), -1.0, 1.0));
      if (phi < sharp_rad && area[a] > 0 && area[b] > 0) {
        const double len = distance(mesh.vertices[std::get<0>(edges[i])], mesh.vertices[std::get<1>(edges[i])]);
        for (const std::uint32_t t : {a, b}) {
          // The facet's width across this edge is its height over it; a chord of width w
          // subtending φ departs from its arc by (w / 2) tan(φ / 4).
          const double width = len > 0 ? 2 * area[t] / len : 0;
          out.angle_rad[t] = std::max(out.angle_rad[t], phi);
          out.sagitta_abs[t] = std::max(out.sagitta_abs[t], 0.5 * width * std::tan(phi / 4));
        }
      }
    }
    i = j;
  }
  return out;
}

}  // namespace symhex::detail
