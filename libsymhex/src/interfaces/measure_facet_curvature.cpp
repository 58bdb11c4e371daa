// Per-triangle facet angle and chord sagitta from the dihedral angles to its smooth edge
// neighbours. The interface stage's tolerant test needs them for faceted surfaces whose axis
// is not the global one (a pin in a hole of a flange): there the triangles' angular span
// about the global axis says nothing about how far a facet departs from the true surface.
// The stage asks for the zone and crossing triangles only (a third of the lug models), so the
// values are measured per triangle on first request, from a vertex -> triangle star (CSR), which
// also answers whether the mesh is closed (has_closed_edges: the Nef and planar paths need it).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "interfaces/interfaces_detail.h"

namespace symhex::detail {

FacetCurvatureCache::FacetCurvatureCache(const TriangleMesh& mesh, double sharp_rad)
    : mesh_(&mesh), sharp_rad_(sharp_rad) {
  const std::size_t n = mesh.triangles.size(), nv = mesh.vertices.size();
  angle_.assign(n, 0.0);
  sagitta_.assign(n, 0.0);
  known_.assign(n, 0);
  start_.assign(nv + 1, 0);
  star_.resize(3 * n);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start_[tri[k] + 1];
  for (std::size_t v = 0; v < nv; ++v) start_[v + 1] += start_[v];
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) star_[fill[mesh.triangles[t][k]]++] = static_cast<std::uint32_t>(t);
}

void FacetCurvatureCache::measure(std::int32_t t) {
  const TriangleMesh& mesh = *mesh_;
  known_[t] = 1;
  auto facet = [&](std::uint32_t s, Vec3& normal) {
    const auto& tri = mesh.triangles[s];
    const Vec3 nr = cross(mesh.vertices[tri[1]] - mesh.vertices[tri[0]], mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    const double area = 0.5 * norm(nr);
    normal = area > 0 ? nr / (2 * area) : Vec3{0, 0, 0};
    return area;
  };
  auto has_edge = [&](std::uint32_t s, std::uint32_t u, std::uint32_t v) {
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t p = mesh.triangles[s][k], q = mesh.triangles[s][(k + 1) % 3];
      if (p > q) std::swap(p, q);
      count += p == u && q == v;
    }
    return count;
  };
  Vec3 normal_t;
  const double area_t = facet(static_cast<std::uint32_t>(t), normal_t);
  if (!(area_t > 0)) return;  // a degenerate facet has no smooth edge (as the whole-mesh pass had it)
  for (int k = 0; k < 3; ++k) {
    std::uint32_t u = mesh.triangles[t][k], v = mesh.triangles[t][(k + 1) % 3];
    if (u > v) std::swap(u, v);
    // An edge is manifold when exactly two triangle edges are {u, v}; a and b are its two
    // triangles in star order (ascending index), as the whole-mesh pass took them.
    int uses = 0;
    std::uint32_t a = 0, b = 0;
    for (std::uint32_t i = start_[u]; i < start_[u + 1]; ++i) {
      const std::uint32_t s = star_[i];
      if (i > start_[u] && star_[i - 1] == s) continue;  // a triangle listed twice (repeated vertex)
      const int c = has_edge(s, u, v);
      for (int r = 0; r < c; ++r) {
        if (uses == 0) a = s;
        if (uses == 1) b = s;
        ++uses;
      }
    }
    if (uses != 2 || a == b) continue;
    Vec3 na, nb;
    const double area_a = facet(a, na), area_b = facet(b, nb);
    const double phi = std::acos(std::clamp(dot(na, nb), -1.0, 1.0));
    if (phi < sharp_rad_ && area_a > 0 && area_b > 0) {
      // The facet's width across this edge is its height over it; a chord of width w
      // subtending φ departs from its arc by (w / 2) tan(φ / 4).
      const double len = distance(mesh.vertices[u], mesh.vertices[v]);
      const double width = len > 0 ? 2 * area_t / len : 0;
      angle_[t] = std::max(angle_[t], phi);
      sagitta_[t] = std::max(sagitta_[t], 0.5 * width * std::tan(phi / 4));
    }
  }
}

bool FacetCurvatureCache::has_closed_edges() {
  if (closed_ >= 0) return closed_ != 0;
  const TriangleMesh& mesh = *mesh_;
  closed_ = mesh.triangles.empty() ? 0 : 1;
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3 && closed_; ++k) {
      const auto u = tri[k], v = tri[(k + 1) % 3];
      if (u == v) {
        closed_ = 0;
        break;
      }
      int forward = 0, backward = 0;
      for (std::uint32_t i = start_[u]; i < start_[u + 1]; ++i) {
        if (i > start_[u] && star_[i - 1] == star_[i]) continue;
        const auto& o = mesh.triangles[star_[i]];
        for (int j = 0; j < 3; ++j) {
          forward += o[j] == u && o[(j + 1) % 3] == v;
          backward += o[j] == v && o[(j + 1) % 3] == u;
        }
      }
      if (forward != 1 || backward != 1) closed_ = 0;
    }
  return closed_ != 0;
}

bool has_closed_edges(const TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertices.size();
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (static_cast<std::size_t>(tri[k]) >= nv) return false;
  return FacetCurvatureCache(mesh, 0).has_closed_edges();
}

FacetCurvature measure_facet_curvature(const TriangleMesh& mesh, double sharp_rad) {
  FacetCurvatureCache cache(mesh, sharp_rad);
  FacetCurvature out;
  const std::size_t n = mesh.triangles.size();
  out.angle_rad.resize(n);
  out.sagitta_abs.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    out.angle_rad[t] = cache.angle_rad(static_cast<std::int32_t>(t));
    out.sagitta_abs[t] = cache.sagitta_abs(static_cast<std::int32_t>(t));
  }
  return out;
}

}  // namespace symhex::detail
