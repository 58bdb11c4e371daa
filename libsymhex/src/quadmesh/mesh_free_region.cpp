// The guaranteed all-quad method: a constrained Delaunay triangulation on every other
// boundary node (no boundary node is ever added: interior points only), then
// each triangle split into three quads through its centroid and edge midpoints, where the
// "midpoint" of a boundary edge is the fine node that was skipped.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "quadmesh_detail.h"
#include "symhex/core/error.h"

namespace symhex::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VInfo {
  std::int64_t id = -1;  // global node index; -1 for a point the mesher inserted
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VInfo, K, CGAL::Delaunay_mesh_vertex_base_2<K>>;
using Fb = CGAL::Triangulation_face_base_with_info_2<
    int, K, CGAL::Delaunay_mesh_face_base_2<K, CGAL::Constrained_triangulation_face_base_2<K>>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

std::uint64_t edge_key(std::uint64_t a, std::uint64_t b) {
  if (a > b) std::swap(a, b);
  return (a << 32) | b;
}

// How much a node wants to be a triangle vertex: its turn, counted thrice when reflex
// (a skipped reflex node lies inside its coarse triangle and tangles the split).
double reflex_weighted_turn(const Vec2& a, const Vec2& b, const Vec2& c) {
  Vec2 u = b - a, v = c - b;
  double t = std::atan2(cross(u, v), dot(u, v));
  return t < 0 ? -3 * t : t;
}

// Faces inside the region: odd nesting depth, counted in constrained-edge crossings from
// the infinite face (the CGAL polygon-triangulation example's marking).
void mark_domain(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::vector<Cdt::Face_handle> front{cdt.infinite_face()};
  int level = 0;
  while (!front.empty()) {
    std::vector<Cdt::Face_handle> next;
    for (auto start : front) {
      if (start->info() != -1) continue;
      std::vector<Cdt::Face_handle> stack{start};
      start->info() = level;
      while (!stack.empty()) {
        auto f = stack.back();
        stack.pop_back();
        for (int i = 0; i < 3; ++i) {
          auto n = f->neighbor(i);
          if (n->info() != -1) continue;
          if (f->is_constrained(i)) {
            next.push_back(n);
          } else {
            n->info() = level;
            stack.push_back(n);
          }
        }
      }
    }
    front.swap(next);
    ++level;
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
    f->set_in_domain(!cdt.is_infinite(f) && f->info() % 2 == 1);
}

// Interior points on a triangular lattice of spacing `s` (the coarse size: each triangle
// becomes quads of half its size), kept only inside the domain and at least s/2 from the
// coarse boundary. No point is ever put on a boundary edge, so the boundary stays frozen.
// (CGAL's no-edge-refinement mesher may put circumcentres across a constraint, outside
// the domain; a lattice cannot.)
void insert_interior_points(Cdt& cdt, double s) {
  std::vector<std::pair<K::Point_2, K::Point_2>> segs;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    if (!cdt.is_constrained(*e)) continue;
    auto a = e->first->vertex(cdt.cw(e->second))->point(), b = e->first->vertex(cdt.ccw(e->second))->point();
    segs.push_back({a, b});
    x0 = std::min({x0, a.x(), b.x()}); x1 = std::max({x1, a.x(), b.x()});
    y0 = std::min({y0, a.y(), b.y()}); y1 = std::max({y1, a.y(), b.y()});
  }
  if (segs.empty() || !(s > 0)) return;
  const double cell = s;
  const long nx = static_cast<long>((x1 - x0) / cell) + 1, ny = static_cast<long>((y1 - y0) / cell) + 1;
  if (nx * ny > 200000000L) throw GeometryError("free quad mesher: size too small for the region");
  std::vector<std::vector<std::uint32_t>> bucket(static_cast<std::size_t>(nx * ny));
  auto cx = [&](double x) { return std::clamp(static_cast<long>((x - x0) / cell), 0L, nx - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<long>((y - y0) / cell), 0L, ny - 1); };
  for (std::uint32_t k = 0; k < segs.size(); ++k) {
    const auto& [a, b] = segs[k];
    for (long j = cy(std::min(a.y(), b.y())); j <= cy(std::max(a.y(), b.y())); ++j)
      for (long i = cx(std::min(a.x(), b.x())); i <= cx(std::max(a.x(), b.x())); ++i)
        bucket[static_cast<std::size_t>(j * nx + i)].push_back(k);
  }
  auto far_from_boundary = [&](double px, double py, double d) {
    for (long j = cy(py - d); j <= cy(py + d); ++j)
      for (long i = cx(px - d); i <= cx(px + d); ++i)
        for (std::uint32_t k : bucket[static_cast<std::size_t>(j * nx + i)]) {
          const auto& [a, b] = segs[k];
          double ux = b.x() - a.x(), uy = b.y() - a.y(), wx = px - a.x(), wy = py - a.y();
          double l2 = ux * ux + uy * uy;
          double t = l2 > 0 ? std::clamp((wx * ux + wy * uy) / l2, 0.0, 1.0) : 0.0;
          double dx = wx - t * ux, dy = wy - t * uy;
          if (dx * dx + dy * dy < d * d) return false;
        }
    return true;
  };
  std::vector<K::Point_2> pts;
  const double dy = s * 0.8660254037844386;
  Cdt::Face_handle hint;
  for (long j = 0; y0 + (j + 0.5) * dy < y1; ++j) {
    double py = y0 + (j + 0.5) * dy;
    for (long i = 0;; ++i) {
      double px = x0 + (i + (j % 2 ? 0.5 : 0.0)) * s;
      if (px > x1) break;
      if (!far_from_boundary(px, py, 0.5 * s)) continue;
      K::Point_2 p(px, py);
      hint = cdt.locate(p, hint);
      if (hint == Cdt::Face_handle() || cdt.is_infinite(hint) || !hint->is_in_domain()) continue;
      pts.push_back(p);
    }
  }
  cdt.insert(pts.begin(), pts.end());
}

}  // namespace

std::vector<Quad> mesh_free_region(std::vector<Vec2>& nodes, const RegionBoundary& boundary, double size) {
  Cdt cdt;
  std::unordered_map<std::uint64_t, std::uint32_t> skipped;  // coarse boundary edge -> fine node
  std::size_t coarse_total = 0, coarse_edges = 0;
  for (const auto& loop : boundary.loops) {
    const std::size_t n = loop.size();
    if (n % 2 != 0) throw InternalError("free quad mesher: a loop with an odd node count");
    if (n < 6) throw GeometryError("free quad mesher: a loop has only " + std::to_string(n) +
                                   " nodes; the triangle split needs at least 6");
    // Keep the sharper corners as triangle vertices: a skipped node becomes a split point.
    double score[2] = {0, 0};
    for (std::size_t k = 0; k < n; ++k)
      score[k % 2] += reflex_weighted_turn(nodes[loop[(k + n - 1) % n]], nodes[loop[k]], nodes[loop[(k + 1) % n]]);
    const std::size_t offset = score[1] > score[0] ? 1 : 0;
    std::vector<Cdt::Vertex_handle> vh;
    for (std::size_t k = offset; k < n; k += 2) {
      const Vec2& p = nodes[loop[k]];
      auto v = cdt.insert(K::Point_2(p.x, p.y));
      v->info().id = loop[k];
      vh.push_back(v);
      ++coarse_total;
    }
    for (std::size_t c = 0; c < vh.size(); ++c) {
      std::size_t k = offset + 2 * c;
      cdt.insert_constraint(vh[c], vh[(c + 1) % vh.size()]);
      skipped[edge_key(loop[k], loop[(k + 2) % n])] = loop[(k + 1) % n];
      ++coarse_edges;
    }
  }
  if (cdt.number_of_vertices() != coarse_total)
    throw GeometryError("free quad mesher: the boundary on every other node crosses itself; "
                        "use a finer boundary near thin parts");
  mark_domain(cdt);
  insert_interior_points(cdt, 2.0 * size);
  mark_domain(cdt);
  std::size_t constrained = 0;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
    if (cdt.is_constrained(*e)) ++constrained;
  if (constrained != coarse_edges)
    throw InternalError("free quad mesher: the triangulation split a boundary edge");
  // Number the mesher's own points after the existing nodes (only those used inside).
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    for (int i = 0; i < 3; ++i) {
      auto v = f->vertex(i);
      if (v->info().id < 0) {
        v->info().id = static_cast<std::int64_t>(nodes.size());
        nodes.push_back({v->point().x(), v->point().y()});
      }
    }
  }
  std::unordered_map<std::uint64_t, std::uint32_t> mid;
  std::vector<Quad> quads;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::uint32_t v[3], m[3];
    for (int i = 0; i < 3; ++i) v[i] = static_cast<std::uint32_t>(f->vertex(i)->info().id);
    for (int i = 0; i < 3; ++i) {
      // m[i] lies on the edge v[i] -> v[i+1], opposite vertex i+2.
      std::uint32_t a = v[i], b = v[(i + 1) % 3];
      std::uint64_t key = edge_key(a, b);
      if (f->is_constrained((i + 2) % 3)) {
        auto it = skipped.find(key);
        if (it == skipped.end()) throw InternalError("free quad mesher: constrained edge without its skipped node");
        m[i] = it->second;
      } else {
        auto it = mid.find(key);
        if (it == mid.end()) {
          it = mid.emplace(key, static_cast<std::uint32_t>(nodes.size())).first;
          nodes.push_back((nodes[a] + nodes[b]) * 0.5);
        }
        m[i] = it->second;
      }
    }
    const std::uint32_t c = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back((nodes[v[0]] + nodes[v[1]] + nodes[v[2]]) * (1.0 / 3.0));
    for (int i = 0; i < 3; ++i) quads.push_back({v[i], m[i], c, m[(i + 2) % 3]});
  }
  return quads;
}

}  // namespace symhex::detail
