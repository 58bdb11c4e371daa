// The one translation unit of symhex_models that includes CGAL: booleans (corefinement on
// the exact kernel), the constrained triangulation of planar loops and the solid checks.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <set>
#include <string>
#include <unordered_map>

#include "models/detail.h"
#include "models/models.h"
#include "symhex/core/error.h"

namespace PMP = CGAL::Polygon_mesh_processing;

namespace symhex::models {

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EMesh = CGAL::Surface_mesh<EK::Point_3>;
using IMesh = CGAL::Surface_mesh<IK::Point_3>;

template <class Mesh>
Mesh to_surface_mesh(const TriangleMesh& m) {
  using P = typename Mesh::Point;
  Mesh out;
  out.reserve(m.vertices.size(), 3 * m.triangles.size() / 2, m.triangles.size());
  std::vector<typename Mesh::Vertex_index> vs;
  vs.reserve(m.vertices.size());
  for (const Vec3& v : m.vertices) vs.push_back(out.add_vertex(P(v.x, v.y, v.z)));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    if (out.add_face(vs[tri[0]], vs[tri[1]], vs[tri[2]]) == Mesh::null_face())
      throw GeometryError("triangle " + std::to_string(t) + " cannot be added: the mesh is not manifold");
  }
  return out;
}

// Nearest double to an exact number (ties upwards): the interval of an exact value is tight.
double round_to_double(const EK::FT& x) {
  const auto& e = CGAL::exact(x);
  const std::pair<double, double> iv = CGAL::to_interval(e);
  if (iv.first == iv.second) return iv.first;
  using ET = std::decay_t<decltype(e)>;
  const ET lo(iv.first), hi(iv.second);
  return (e - lo) < (hi - e) ? iv.first : iv.second;
}

TriangleMesh to_triangle_mesh(EMesh& m) {
  if (m.has_garbage()) m.collect_garbage();
  TriangleMesh out;
  out.vertices.reserve(m.number_of_vertices());
  for (auto v : m.vertices()) {
    const EK::Point_3& p = m.point(v);
    out.vertices.push_back({round_to_double(p.x()), round_to_double(p.y()), round_to_double(p.z())});
  }
  for (auto f : m.faces()) {
    std::array<std::uint32_t, 3> t{};
    int i = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (i == 3) throw GeometryError("boolean result has a face that is not a triangle");
      t[i++] = static_cast<std::uint32_t>(v.idx());
    }
    if (i != 3) throw GeometryError("boolean result has a face that is not a triangle");
    out.triangles.push_back(t);
  }
  return out;
}

// CGAL's corefinement orders its output by box addresses (ID_FROM_BOX_ADDRESS), i.e. by the
// heap layout of the calling process. Sorting vertices by coordinates and triangles by their
// indices makes the result a function of the geometry alone.
TriangleMesh canonical_order(TriangleMesh m) {
  std::vector<std::uint32_t> order(m.vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = m.vertices[a], &q = m.vertices[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return p.z < q.z;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> rank(order.size());
  TriangleMesh out;
  out.vertices.reserve(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = std::uint32_t(i);
    out.vertices.push_back(m.vertices[order[i]]);
  }
  for (auto t : m.triangles) {
    for (auto& i : t) i = rank[i];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.triangles.push_back(t);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

enum class BooleanOp { kUnion, kDifference, kIntersection };

TriangleMesh run_boolean(const TriangleMesh& a, const TriangleMesh& b, BooleanOp op) {
  const char* name = op == BooleanOp::kUnion ? "unite" : op == BooleanOp::kDifference ? "subtract" : "intersect";
  verify_solid(a, std::string(name) + ": first operand");
  verify_solid(b, std::string(name) + ": second operand");
  EMesh ea = to_surface_mesh<EMesh>(a), eb = to_surface_mesh<EMesh>(b), out;
  bool ok = false;
  switch (op) {
    case BooleanOp::kUnion: ok = PMP::corefine_and_compute_union(ea, eb, out); break;
    case BooleanOp::kDifference: ok = PMP::corefine_and_compute_difference(ea, eb, out); break;
    case BooleanOp::kIntersection: ok = PMP::corefine_and_compute_intersection(ea, eb, out); break;
  }
  if (!ok)
    throw GeometryError(std::string(name) + ": CGAL corefinement could not build the result (it would not be "
                        "a closed 2-manifold)");
  if (out.number_of_faces() == 0) throw GeometryError(std::string(name) + ": the result is empty");
  TriangleMesh r = to_triangle_mesh(out);
  if (!inspect_solid(r).degenerate_free) {
    // Rounding to double can flatten a near-degenerate triangle (an intersection point a
    // hair off a feature edge). Remove those by flips/collapses on the rounded mesh.
    IMesh im = to_surface_mesh<IMesh>(r);
    PMP::remove_degenerate_faces(im);
    im.collect_garbage();
    TriangleMesh fixed;
    for (auto v : im.vertices()) {
      const IK::Point_3& p = im.point(v);
      fixed.vertices.push_back({p.x(), p.y(), p.z()});
    }
    for (auto f : im.faces()) {
      std::array<std::uint32_t, 3> t{};
      int i = 0;
      for (auto v : CGAL::vertices_around_face(im.halfedge(f), im)) t[std::min(i++, 2)] = std::uint32_t(v.idx());
      fixed.triangles.push_back(t);
    }
    r = std::move(fixed);
  }
  verify_solid(r, std::string(name) + ": result after rounding to double");
  return canonical_order(std::move(r));
}

}  // namespace

TriangleMesh unite(const TriangleMesh& a, const TriangleMesh& b) { return run_boolean(a, b, BooleanOp::kUnion); }
TriangleMesh subtract(const TriangleMesh& a, const TriangleMesh& b) {
  return run_boolean(a, b, BooleanOp::kDifference);
}
TriangleMesh intersect(const TriangleMesh& a, const TriangleMesh& b) {
  return run_boolean(a, b, BooleanOp::kIntersection);
}

SolidCheck inspect_solid(const TriangleMesh& m) {
  SolidCheck c;
  const std::size_t nv = m.vertices.size();
  auto fail = [&](const std::string& what) {
    if (c.problem.empty()) c.problem = what;
  };
  if (m.triangles.empty()) {
    fail("no triangles");
    return c;
  }
  c.degenerate_free = true;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    if (tri[0] >= nv || tri[1] >= nv || tri[2] >= nv) {
      c.degenerate_free = false;
      fail("triangle " + std::to_string(t) + " references a vertex out of range");
      return c;
    }
    const Vec3 &p = m.vertices[tri[0]], &q = m.vertices[tri[1]], &r = m.vertices[tri[2]];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
        CGAL::collinear(IK::Point_3(p.x, p.y, p.z), IK::Point_3(q.x, q.y, q.z), IK::Point_3(r.x, r.y, r.z))) {
      c.degenerate_free = false;
      fail("triangle " + std::to_string(t) + " is degenerate (zero area)");
    }
  }
  // Directed edges: closed and oriented means each directed edge once and its reverse once.
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(3 * m.triangles.size());
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; };
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) ++directed[key(t[i], t[(i + 1) % 3])];
  c.closed = c.edge_manifold = c.oriented = true;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[i], b = tri[(i + 1) % 3];
      const int same = directed[key(a, b)];
      const auto it = directed.find(key(b, a));
      const int opposite = it == directed.end() ? 0 : it->second;
      const std::string edge = "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") of triangle " +
                               std::to_string(t);
      if (same + opposite > 2) {
        c.edge_manifold = false;
        fail(edge + " is shared by more than two triangles (non-manifold)");
      } else if (opposite == 0 && same == 1) {
        c.closed = false;
        fail(edge + " is a boundary edge (the mesh is open)");
      } else if (same != 1 || opposite != 1) {
        c.oriented = false;
        fail(edge + " is used twice in the same direction (inconsistent orientation)");
      }
    }
  }
  if (c.closed && c.edge_manifold && c.oriented) {
    // Pinched vertices: the triangles around a vertex must form a single fan.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> links(nv);
    for (const auto& t : m.triangles)
      for (int i = 0; i < 3; ++i) links[t[i]].push_back({t[(i + 1) % 3], t[(i + 2) % 3]});
    for (std::size_t v = 0; v < nv; ++v) {
      auto& l = links[v];
      if (l.empty()) continue;
      std::sort(l.begin(), l.end());
      std::uint32_t cur = l.front().first;
      std::size_t steps = 0;
      do {
        const auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(cur, 0u));
        cur = it->second;
        ++steps;
      } while (cur != l.front().first && steps <= l.size());
      if (steps != l.size()) {
        c.edge_manifold = false;
        fail("vertex " + std::to_string(v) + " is pinched (its triangles form more than one fan)");
        break;
      }
    }
  }
  c.volume = m.volume();
  c.outward = c.volume > 0;
  if (c.problem.empty() && !c.outward) fail("the volume is not positive (inside-out or flat)");
  if (c.problem.empty()) {
    const IMesh im = to_surface_mesh<IMesh>(m);
    c.self_intersecting = PMP::does_self_intersect(im);
    if (c.self_intersecting) fail("the mesh intersects itself");
  }
  return c;
}

void verify_solid(const TriangleMesh& mesh, const std::string& name) {
  const SolidCheck c = inspect_solid(mesh);
  if (!c.valid()) throw GeometryError(name + ": " + c.problem);
}

// ------------------------------------------------------------------------------------------
// Constrained Delaunay triangulation of planar loops
// ------------------------------------------------------------------------------------------

namespace {
std::vector<std::array<std::uint32_t, 3>> triangulate_impl(const std::vector<std::vector<Vec2>>& region_loops,
                                                           const std::vector<std::vector<Vec2>>& imprint_loops,
                                                           bool keep_all);
}

std::vector<std::array<std::uint32_t, 3>> detail::triangulate_region(
    const std::vector<std::vector<Vec2>>& region_loops, const std::vector<std::vector<Vec2>>& imprint_loops) {
  return triangulate_impl(region_loops, imprint_loops, false);
}

std::vector<std::array<std::uint32_t, 3>> detail::triangulate_loops(const std::vector<std::vector<Vec2>>& loops) {
  return triangulate_impl({}, loops, true);
}

namespace {
std::vector<std::array<std::uint32_t, 3>> triangulate_impl(const std::vector<std::vector<Vec2>>& region_loops,
                                                           const std::vector<std::vector<Vec2>>& imprint_loops,
                                                           bool keep_all) {
  using detail::twice_signed_area;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, IK>;
  using Fb0 = CGAL::Constrained_triangulation_face_base_2<IK>;
  using Fb = CGAL::Triangulation_face_base_with_info_2<int, IK, Fb0>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<IK, Tds, CGAL::Exact_predicates_tag>;

  struct Loop {
    const std::vector<Vec2>* points;
    std::uint32_t base;
    bool region;
  };
  std::vector<Loop> loops;
  std::uint32_t total = 0;
  for (const auto& l : region_loops) loops.push_back({&l, total, true}), total += std::uint32_t(l.size());
  for (const auto& l : imprint_loops) loops.push_back({&l, total, false}), total += std::uint32_t(l.size());
  for (const Loop& l : loops)
    if (l.points->size() < 3) throw GeometryError("triangulate: a loop has fewer than 3 points");
  // Canonical insertion order: loops by their lexicographically smallest point; each loop
  // from that point on, counter-clockwise.
  auto smallest = [](const std::vector<Vec2>& p) {
    return std::min_element(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
             return a.x < b.x || (a.x == b.x && a.y < b.y);
           }) - p.begin();
  };
  std::vector<std::size_t> order(loops.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Vec2 pa = (*loops[a].points)[smallest(*loops[a].points)];
    const Vec2 pb = (*loops[b].points)[smallest(*loops[b].points)];
    if (pa.x != pb.x) return pa.x < pb.x;
    if (pa.y != pb.y) return pa.y < pb.y;
    return loops[a].points->size() < loops[b].points->size();
  });
  CDT cdt;
  std::set<std::pair<std::uint32_t, std::uint32_t>> region_edges;
  for (std::size_t o : order) {
    const Loop& l = loops[o];
    const std::vector<Vec2>& p = *l.points;
    const std::size_t n = p.size(), s = smallest(p);
    const bool ccw = twice_signed_area(p) > 0;
    std::vector<CDT::Vertex_handle> vh(n);
    for (std::size_t step = 0; step < n; ++step) {
      const std::size_t i = ccw ? (s + step) % n : (s + n - step) % n;
      const std::size_t before = cdt.number_of_vertices();
      vh[i] = cdt.insert(IK::Point_2(p[i].x, p[i].y));
      if (cdt.number_of_vertices() == before)
        throw GeometryError("triangulate: loops repeat the point (" + std::to_string(p[i].x) + ", " +
                            std::to_string(p[i].y) + ")");
      vh[i]->info() = l.base + std::uint32_t(i);
    }
    for (std::size_t step = 0; step < n; ++step) {
      const std::size_t i = ccw ? (s + step) % n : (s + n - step) % n;
      const std::size_t j = ccw ? (i + 1) % n : (i + n - 1) % n;
      cdt.insert_constraint(vh[i], vh[j]);
      if (l.region) {
        const std::uint32_t a = l.base + std::uint32_t(i), b = l.base + std::uint32_t(j);
        region_edges.insert({std::min(a, b), std::max(a, b)});
      }
    }
  }
  if (cdt.number_of_vertices() != total) throw GeometryError("triangulate: loops cross each other");
  // Nesting depth over region loops only (0-1 BFS from the infinite face); odd = inside.
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::deque<CDT::Face_handle> queue;
  cdt.infinite_face()->info() = 0;
  queue.push_back(cdt.infinite_face());
  while (!queue.empty()) {
    const CDT::Face_handle f = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i) {
      const CDT::Face_handle n = f->neighbor(i);
      int step = 0;
      if (cdt.is_constrained({f, i})) {
        const std::uint32_t a = f->vertex(CDT::cw(i))->info(), b = f->vertex(CDT::ccw(i))->info();
        step = region_edges.count({std::min(a, b), std::max(a, b)}) ? 1 : 0;
      }
      const int level = f->info() + step;
      if (n->info() == -1 || level < n->info()) {
        n->info() = level;
        if (step == 0) queue.push_front(n);
        else queue.push_back(n);
      }
    }
  }
  std::vector<std::array<std::uint32_t, 3>> out;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (keep_all || f->info() % 2 == 1) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}
}  // namespace

}  // namespace symhex::models
