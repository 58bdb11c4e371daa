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
void insert_interior_points(Cdt& cdt, double s, bool shift) {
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
  const double sx = shift ? 0.25 : 0.0, sy = shift ? 0.5 : 0.0;
  for (long j = 0; y0 + (j + 0.5 + sy) * dy < y1; ++j) {
    double py = y0 + (j + 0.5 + sy) * dy;
    for (long i = 0;; ++i) {
      double px = x0 + (i + sx + (j % 2 ? 0.5 : 0.0)) * s;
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

std::vector<Quad> mesh_free_region(std::vector<Vec2>& nodes, const RegionBoundary& boundary, double size,
                                   const FreeMeshVariant& variant) {
  Cdt cdt;
  std::unordered_map<std::uint64_t, std::uint32_t> skipped;  // coarse boundary edge -> fine node
  std::size_t coarse_total = 0, coarse_edges = 0;
  for (std::size_t l = 0; l < boundary.loops.size(); ++l) {
    const auto& loop = boundary.loops[l];
    const std::size_t n = loop.size();
    if (n % 2 != 0) throw InternalError("free quad mesher: a loop with an odd node count");
    if (n < 6) throw GeometryError("free quad mesher: a loop has only " + std::to_string(n) +
                                   " nodes; the triangle split needs at least 6");
    // Keep the sharper corners as triangle vertices: a skipped node becomes a split point.
    double score[2] = {0, 0};
    for (std::size_t k = 0; k < n; ++k)
      score[k % 2] += reflex_weighted_turn(nodes[loop[(k + n - 1) % n]], nodes[loop[k]], nodes[loop[(k + 1) % n]]);
    std::size_t offset = score[1] > score[0] ? 1 : 0;
    if (l < 32 && (variant.flip_loops >> l) & 1u) offset = 1 - offset;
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
  insert_interior_points(cdt, 2.0 * size * variant.lattice_scale, variant.lattice_shift);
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
  // The faces inside, in the triangulation's (deterministic) order.
  std::vector<Cdt::Face_handle> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) {
      f->info() = static_cast<int>(faces.size());
      faces.push_back(f);
    }
  auto id_of = [](const Cdt::Vertex_handle& v) { return static_cast<std::uint32_t>(v->info().id); };
  // Recombination (variant): adjacent triangles merged into quads, best merged quad first,
  // so most of the mesh comes from splitting quads into 4 (angles kept) instead of
  // triangles into 3 (every corner of a triangle split is 60-120 degrees off square).
  std::vector<int> partner(faces.size(), -1), partner_edge(faces.size(), -1);
  if (variant.recombine) {
    struct Pair {
      double quality;
      int f, e;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto f = faces[i];
      for (int j = 0; j < 3; ++j) {
        const auto n = f->neighbor(j);
        if (f->is_constrained(j) || cdt.is_infinite(n) || !n->is_in_domain() || n->info() <= static_cast<int>(i)) continue;
        const Quad q{id_of(f->vertex(j)), id_of(f->vertex((j + 1) % 3)), id_of(n->vertex(n->index(f))),
                     id_of(f->vertex((j + 2) % 3))};
        const double sj = quad_scaled_jacobian(nodes, q);
        if (sj >= variant.recombine_min_sj) pairs.push_back({sj, static_cast<int>(i), j});
      }
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.quality > b.quality; });
    for (const Pair& pr : pairs) {
      const int g = faces[static_cast<std::size_t>(pr.f)]->neighbor(pr.e)->info();
      if (partner[static_cast<std::size_t>(pr.f)] >= 0 || partner[static_cast<std::size_t>(g)] >= 0) continue;
      partner[static_cast<std::size_t>(pr.f)] = g;
      partner[static_cast<std::size_t>(g)] = pr.f;
      partner_edge[static_cast<std::size_t>(pr.f)] = pr.e;
    }
  }
  std::unordered_map<std::uint64_t, std::uint32_t> mid;
  // The split point of edge a-b: the skipped fine node of a boundary edge, else its midpoint.
  auto split_point = [&](std::uint32_t a, std::uint32_t b, bool constrained) {
    const std::uint64_t key = edge_key(a, b);
    if (constrained) {
      auto it = skipped.find(key);
      if (it == skipped.end()) throw InternalError("free quad mesher: constrained edge without its skipped node");
      return it->second;
    }
    auto it = mid.find(key);
    if (it == mid.end()) {
      it = mid.emplace(key, static_cast<std::uint32_t>(nodes.size())).first;
      nodes.push_back((nodes[a] + nodes[b]) * 0.5);
    }
    return it->second;
  };
  std::vector<Quad> quads;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const auto f = faces[i];
    if (partner[i] >= 0) {
      if (partner_edge[i] < 0) continue;  // the second triangle of a pair: done with the first
      const int j = partner_edge[i];
      const auto n = f->neighbor(j);
      const int k = n->index(f);
      // Quad v0 v1 v2 v3 (counter-clockwise) and whether each edge v_i v_{i+1} is a constraint.
      const std::uint32_t v[4] = {id_of(f->vertex(j)), id_of(f->vertex((j + 1) % 3)), id_of(n->vertex(k)),
                                  id_of(f->vertex((j + 2) % 3))};
      const bool con[4] = {f->is_constrained((j + 2) % 3), n->is_constrained(n->index(f->vertex((j + 2) % 3))),
                           n->is_constrained(n->index(f->vertex((j + 1) % 3))), f->is_constrained((j + 1) % 3)};
      std::uint32_t m[4];
      for (int e = 0; e < 4; ++e) m[e] = split_point(v[e], v[(e + 1) % 4], con[e]);
      const std::uint32_t c = static_cast<std::uint32_t>(nodes.size());
      nodes.push_back((nodes[v[0]] + nodes[v[1]] + nodes[v[2]] + nodes[v[3]]) * 0.25);
      for (int e = 0; e < 4; ++e) quads.push_back({v[e], m[e], c, m[(e + 3) % 4]});
      continue;
    }
    std::uint32_t v[3], m[3];
    for (int e = 0; e < 3; ++e) v[e] = id_of(f->vertex(e));
    // m[e] lies on the edge v[e] -> v[e+1], opposite vertex e+2.
    for (int e = 0; e < 3; ++e) m[e] = split_point(v[e], v[(e + 1) % 3], f->is_constrained((e + 2) % 3));
    const std::uint32_t c = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back((nodes[v[0]] + nodes[v[1]] + nodes[v[2]]) * (1.0 / 3.0));
    for (int e = 0; e < 3; ++e) quads.push_back({v[e], m[e], c, m[(e + 2) % 3]});
  }
  return quads;
}

namespace {

struct Scored {
  double min = -2, share = 0;
  bool better_than(const Scored& o) const { return min > o.min || (min == o.min && share > o.share); }
};

Scored score_quads(const std::vector<Vec2>& nodes, const std::vector<Quad>& quads) {
  Scored s;
  if (quads.empty()) return s;
  s.min = 1.0;
  std::size_t good = 0;
  for (const Quad& q : quads) {
    const double v = quad_scaled_jacobian(nodes, q);
    s.min = std::min(s.min, v);
    good += v >= 0.5;
  }
  s.share = static_cast<double>(good) / static_cast<double>(quads.size());
  return s;
}

}  // namespace

std::vector<Quad> mesh_free_region_best(std::vector<Vec2>& nodes, const RegionBoundary& boundary, double size,
                                        int iterations, std::size_t max_search_quads) {
  const std::size_t mark = nodes.size();
  std::vector<Quad> best_quads = mesh_free_region(nodes, boundary, size);
  smooth_quads(nodes, best_quads, static_cast<std::uint32_t>(mark), iterations);
  Scored best = score_quads(nodes, best_quads);
  // Good enough, or too big to search: the first mesh (unchanged from the plain mesher).
  if (best.min >= 0.5 || best_quads.size() > max_search_quads) return best_quads;
  std::vector<Vec2> best_nodes(nodes.begin() + static_cast<std::ptrdiff_t>(mark), nodes.end());
  FreeMeshVariant best_variant;
  auto attempt = [&](const FreeMeshVariant& v) {
    nodes.resize(mark);
    std::vector<Quad> q;
    try {
      q = mesh_free_region(nodes, boundary, size, v);
    } catch (const GeometryError&) {
      return;
    }
    smooth_quads(nodes, q, static_cast<std::uint32_t>(mark), iterations);
    const Scored s = score_quads(nodes, q);
    if (s.better_than(best)) {
      best = s;
      best_quads = std::move(q);
      best_nodes.assign(nodes.begin() + static_cast<std::ptrdiff_t>(mark), nodes.end());
      best_variant = v;
    }
  };
  // Parity offsets: the outer loop, the holes, all loops.
  const std::size_t nl = std::min<std::size_t>(boundary.loops.size(), 32);
  const std::uint32_t all = nl >= 32 ? ~0u : (1u << nl) - 1u;
  std::vector<std::uint32_t> masks{1u};
  if (nl > 1) {
    masks.push_back(all & ~1u);
    masks.push_back(all);
  }
  // (FreeMeshVariant::recombine is not tried: on discs_c10_c4 its column section made the
  // swept mesh non-conformal, 6 interface quads, cause not found yet.)
  for (std::uint32_t m : masks) {
    if (best.min >= 0.5) break;
    FreeMeshVariant v;
    v.flip_loops = m;
    attempt(v);
  }
  // Interior lattice: matched to the boundary's own coarse spacing, then denser / sparser.
  double perimeter = 0;
  std::size_t edges = 0;
  for (const auto& loop : boundary.loops)
    for (std::size_t k = 0; k < loop.size(); ++k) {
      perimeter += norm(nodes[loop[(k + 1) % loop.size()]] - nodes[loop[k]]);
      ++edges;
    }
  const double matched = edges ? (perimeter / static_cast<double>(edges)) / size : 1.0;
  const FreeMeshVariant base = best_variant;
  for (double scale : {matched, 0.7, 1.4, 0.5}) {
    if (best.min >= 0.5) break;
    if (!(scale > 0.2 && scale < 5) || std::abs(scale - 1.0) < 0.05) continue;
    FreeMeshVariant v = base;
    v.lattice_scale = scale;
    attempt(v);
  }
  if (best.min < 0.5) {
    FreeMeshVariant v = best_variant;
    v.lattice_shift = true;
    attempt(v);
  }
  nodes.resize(mark);
  nodes.insert(nodes.end(), best_nodes.begin(), best_nodes.end());
  return best_quads;
}

}  // namespace symhex::detail
