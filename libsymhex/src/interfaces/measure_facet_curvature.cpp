// Per-triangle facet angle and chord sagitta from the dihedral angles to its smooth edge
// neighbours. The interface stage's tolerant test needs them for faceted surfaces whose axis
// is not the global one (a pin in a hole of a flange): there the triangles' angular span
// about the global axis says nothing about how far a facet departs from the true surface.
#include <algorithm>
#include <cmath>
#include <cstdint>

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
  // Neighbours across each edge from the vertex -> triangle incidence (CSR): an edge (u, v)
  // of t is manifold when exactly two triangle edges are {u, v}. Only max() is taken below,
  // so the visiting order does not matter.
  const std::size_t nv = mesh.vertices.size();
  std::vector<std::uint32_t> start(nv + 1, 0), star(3 * n);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[tri[k] + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < n; ++t)
      for (int k = 0; k < 3; ++k) star[fill[mesh.triangles[t][k]]++] = static_cast<std::uint32_t>(t);
  }
  auto has_edge = [&](std::uint32_t t, std::uint32_t u, std::uint32_t v) {
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t p = mesh.triangles[t][k], q = mesh.triangles[t][(k + 1) % 3];
      if (p > q) std::swap(p, q);
      count += p == u && q == v;
    }
    return count;
  };
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t u = mesh.triangles[t][k], v = mesh.triangles[t][(k + 1) % 3];
      if (u > v) std::swap(u, v);
      // Each undirected edge once: from the lowest (triangle, local edge) that has it.
      int uses = 0;
      std::uint32_t a = 0, b = 0;
      bool first = true;
      for (std::uint32_t i = start[u]; i < start[u + 1]; ++i) {
        const std::uint32_t s = star[i];
        if (i > start[u] && star[i - 1] == s) continue;  // a triangle listed twice (repeated vertex)
        const int c = has_edge(s, u, v);
        for (int r = 0; r < c; ++r) {
          if (uses == 0) a = s;
          if (uses == 1) b = s;
          ++uses;
        }
        if (c > 0 && s < t) first = false;
      }
      if (!first || uses != 2) continue;
      if (a == t && b == t) continue;  // both uses in t itself: degenerate
      {
        // first use in t: skip later local edges of t with the same (u, v)
        bool earlier = false;
        for (int j = 0; j < k; ++j) {
          std::uint32_t p = mesh.triangles[t][j], q = mesh.triangles[t][(j + 1) % 3];
          if (p > q) std::swap(p, q);
          earlier = earlier || (p == u && q == v);
        }
        if (earlier) continue;
      }
      const double phi = std::acos(std::clamp(dot(normal[a], normal[b]), -1.0, 1.0));
      if (phi < sharp_rad && area[a] > 0 && area[b] > 0) {
        const double len = distance(mesh.vertices[u], mesh.vertices[v]);
        for (const std::uint32_t x : {a, b}) {
          // The facet's width across this edge is its height over it; a chord of width w
          // subtending φ departs from its arc by (w / 2) tan(φ / 4).
          const double width = len > 0 ? 2 * area[x] / len : 0;
          out.angle_rad[x] = std::max(out.angle_rad[x], phi);
          out.sagitta_abs[x] = std::max(out.sagitta_abs[x], 0.5 * width * std::tan(phi / 4));
        }
      }
    }
  return out;
}

}  // namespace symhex::detail
