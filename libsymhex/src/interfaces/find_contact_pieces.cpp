// The predicate path of the interface stage: candidate triangle pairs from
// CGAL::box_intersection_d, exact coplanarity (Epick orientation) or the tolerant test,
// then tA ∩ tB by convex clipping in tA's plane.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "detail/to_surface_mesh.h"
#include "interfaces/interfaces_detail.h"

namespace symhex::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

K::Point_3 to_point(const Vec3& v) { return {v.x, v.y, v.z}; }

std::array<Vec3, 3> corners(const TriangleMesh& m, std::int32_t t) {
  const auto& tri = m.triangles[t];
  return {m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]};
}

Box make_box(const std::array<Vec3, 3>& p, double grow, std::size_t id) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min({p[0][k], p[1][k], p[2][k]}) - grow;
    hi[k] = std::max({p[0][k], p[1][k], p[2][k]}) + grow;
  }
  return Box(CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]), id);
}

// A small convex polygon on the stack (no allocation per candidate pair): a triangle clipped
// by three lines has at most 6 vertices; each clip at most doubles the count, so 24 holds
// any rounding case.
struct Poly2 {
  Vec2 p[24];
  int n = 0;
  void push_back(const Vec2& q) { p[n++] = q; }
};

// Keeps the part of `poly` left of the directed line a -> b.
void clip_left(const Poly2& poly, Vec2 a, Vec2 b, Poly2& out) {
  out.n = 0;
  const Vec2 d = b - a;
  const int n = poly.n;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = poly.p[i], q = poly.p[(i + 1) % n];
    const double sp = cross(d, p - a), sq = cross(d, q - a);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double t = sp / (sp - sq);
      out.push_back(p + (q - p) * t);
    }
  }
}

double area2(const Poly2& p) {
  double s = 0;
  for (int i = 0; i < p.n; ++i) s += cross(p.p[i], p.p[(i + 1) % p.n]);
  return 0.5 * s;
}

struct Frame2 {
  Vec3 o, u, v, n;
  Vec2 to2(const Vec3& p) const { return {dot(p - o, u), dot(p - o, v)}; }
  Vec3 to3(const Vec2& q) const { return o + u * q.x + v * q.y; }
};

}  // namespace

PredicateResult find_contact_pieces(const ContactSide& a, const ContactSide& b, const PredicateParams& params) {
  PredicateResult result;
  if (a.triangles.empty() || b.triangles.empty()) return result;
  // A facet's chord sagitta: about the global axis from its angular span, and about its own
  // surface from the dihedral angles to its smooth neighbours (off-axis cylinders).
  auto sagitta = [](const ContactSide& s, std::size_t i) {
    const double axial = s.r_max[i] * (1 - std::cos(std::min(s.span_rad[i], M_PI / 2) / 2));
    return i < s.facet_sagitta.size() ? std::max(axial, s.facet_sagitta[i]) : axial;
  };
  auto facet_angle = [](const ContactSide& s, std::size_t i) {
    return i < s.facet_rad.size() ? std::max(s.span_rad[i], s.facet_rad[i]) : s.span_rad[i];
  };
  std::vector<Box> boxes_a, boxes_b;
  boxes_a.reserve(a.triangles.size());
  boxes_b.reserve(b.triangles.size());
  for (std::size_t i = 0; i < a.triangles.size(); ++i)
    boxes_a.push_back(make_box(corners(*a.mesh, a.triangles[i]), 0.5 * params.contact_abs + sagitta(a, i), i));
  for (std::size_t i = 0; i < b.triangles.size(); ++i)
    boxes_b.push_back(make_box(corners(*b.mesh, b.triangles[i]), 0.5 * params.contact_abs + sagitta(b, i), i));
  // Each candidate pair is tested in the box_intersection_d callback (no pair list, no pair
  // sort); the few pieces are sorted by (ia, ib) at the end, so the order is that of the sorted
  // pairs (the candidate lists are ascending triangle indices).
  // Exact coplanarity (Epick orientation: the static filter cannot decide an exactly
  // coplanar quadruple, which then goes to exact arithmetic) is the expensive test: it runs
  // last, once the cheap double tests (normals, clipping, distance, area) have passed, and
  // once per (tA, vertex of tB): neighbouring tB share vertices.
  const K::Orientation_3 orientation;
  std::unordered_map<std::uint64_t, bool> coplanar;
  auto vertex_on_plane = [&](std::int32_t ta, const std::array<Vec3, 3>& pa, std::uint32_t vb, const Vec3& p) {
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ta)) << 32) | vb;
    const auto it = coplanar.find(key);
    if (it != coplanar.end()) return it->second;
    const bool on = orientation(to_point(pa[0]), to_point(pa[1]), to_point(pa[2]), to_point(p)) == CGAL::COPLANAR;
    coplanar.emplace(key, on);
    return on;
  };
  std::vector<std::pair<std::size_t, std::size_t>> order;
  // Per candidate, once: corners and unit normal (each triangle meets many boxes).
  // Per candidate, once: corners, unit normal, sagitta, facet angle, and for side A the
  // frame of its plane with its corners in it (each triangle meets many boxes).
  struct Tri {
    std::array<Vec3, 3> p;
    Vec3 n;
    bool degenerate = false;
    double sagitta = 0, angle = 0;
    Frame2 f;
    Vec2 q[3];
  };
  auto prepare = [&](const ContactSide& s, bool frame) {
    std::vector<Tri> out(s.triangles.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      Tri& t = out[i];
      t.p = corners(*s.mesh, s.triangles[i]);
      const Vec3 raw = cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
      t.degenerate = squared_norm(raw) == 0;
      if (!t.degenerate) t.n = normalized(raw);
      t.sagitta = sagitta(s, i);
      t.angle = facet_angle(s, i);
      if (frame && !t.degenerate) {
        t.f.o = t.p[0];
        t.f.n = t.n;
        t.f.u = normalized(t.p[1] - t.p[0]);
        t.f.v = cross(t.n, t.f.u);
        for (int k = 0; k < 3; ++k) t.q[k] = t.f.to2(t.p[k]);
      }
    }
    return out;
  };
  const std::vector<Tri> tris_a = prepare(a, true), tris_b = prepare(b, false);
  double last_ntol = -1, last_cos = 2;
  auto test_pair = [&](std::size_t ia, std::size_t ib) {
    const Tri& A = tris_a[ia];
    const Tri& B = tris_b[ib];
    if (A.degenerate || B.degenerate) return;
    const std::int32_t ta = a.triangles[ia], tb = b.triangles[ib];
    const auto& pa = A.p;
    const auto& pb = B.p;
    const Vec3 na = A.n, nb = B.n;
    const double d = dot(na, nb);
    // Pairs that are no contact are left to find_crossings (interpenetration, whole meshes).
    if (d >= 0) return;
    const double ntol = std::clamp(0.5 * (A.angle + B.angle), params.min_normal_rad, params.max_normal_rad);
    // acos(-d) > ntol, decided without acos when -d is clearly on one side of cos(ntol) (a
    // 1e-9 margin, far beyond the rounding of either); cos(ntol) is memoised, since
    // neighbouring pairs mostly share their tolerance.
    if (ntol != last_ntol) {
      last_ntol = ntol;
      last_cos = std::cos(ntol);
    }
    if (-d < last_cos - 1e-9) return;
    if (-d <= last_cos + 1e-9 && std::acos(std::clamp(-d, -1.0, 1.0)) > ntol) return;
    const double tol = params.contact_abs + A.sagitta + B.sagitta;
    const Frame2& f = A.f;
    Poly2 poly, clipped;
    poly.push_back(f.to2(pb[0]));  // reversed: tB faces the other way
    poly.push_back(f.to2(pb[2]));
    poly.push_back(f.to2(pb[1]));
    if (area2(poly) < 0) std::swap(poly.p[0], poly.p[2]);
    clip_left(poly, A.q[0], A.q[1], clipped);
    if (clipped.n < 3) return;
    clip_left(clipped, A.q[1], A.q[2], poly);
    if (poly.n < 3) return;
    clip_left(poly, A.q[2], A.q[0], clipped);
    if (clipped.n < 3) return;
    const double area = area2(clipped);
    if (area <= params.min_piece_area) return;
    // Distance to tB's plane measured along tA's normal (tolerant contacts are near-parallel);
    // a pair beyond tol is no contact whether or not it is exact (an exactly coplanar pair has
    // it at rounding level), so it is rejected before any allocation.
    const double along = -d;  // cos of the angle between na and -nb
    Vec3 pts[24];
    double ts[24];
    double dev = 0;
    for (int k = 0; k < clipped.n; ++k) {
      pts[k] = f.to3(clipped.p[k]);
      ts[k] = dot(pts[k] - pb[0], nb) / along;
      dev = std::max(dev, std::fabs(ts[k]));
    }
    if (dev > tol) return;
    RawPiece piece;
    piece.ta = ta;
    piece.tb = tb;
    piece.area = area;
    piece.polygon.assign(pts, pts + clipped.n);
    piece.polygon_b.reserve(clipped.n);
    for (int k = 0; k < clipped.n; ++k) piece.polygon_b.push_back(pts[k] + na * ts[k]);
    const auto& trib = b.mesh->triangles[tb];
    bool exact = true;
    for (int k = 0; k < 3 && exact; ++k) exact = vertex_on_plane(ta, pa, trib[k], pb[k]);
    piece.exact = exact;
    piece.deviation = exact ? 0 : dev;
    order.emplace_back(ia, ib);
    result.pieces.push_back(std::move(piece));
  };
  CGAL::box_intersection_d(boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(),
                           [&](const Box& x, const Box& y) { test_pair(x.info(), y.info()); });
  std::vector<std::size_t> perm(order.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = k;
  std::sort(perm.begin(), perm.end(), [&](std::size_t x, std::size_t y) { return order[x] < order[y]; });
  std::vector<RawPiece> sorted;
  sorted.reserve(perm.size());
  for (std::size_t k : perm) sorted.push_back(std::move(result.pieces[k]));
  result.pieces = std::move(sorted);
  return result;
}

std::vector<std::pair<std::int32_t, std::int32_t>> find_crossings(const TriangleMesh& a,
                                                                  const std::vector<std::int32_t>& candidates_a,
                                                                  const TriangleMesh& b,
                                                                  const std::vector<std::int32_t>& candidates_b,
                                                                  double contact_abs) {
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  if (candidates_a.empty() || candidates_b.empty()) return out;
  std::vector<Box> boxes_a, boxes_b;
  boxes_a.reserve(candidates_a.size());
  boxes_b.reserve(candidates_b.size());
  for (const std::int32_t t : candidates_a) boxes_a.push_back(make_box(corners(a, t), 0, static_cast<std::size_t>(t)));
  for (const std::int32_t t : candidates_b) boxes_b.push_back(make_box(corners(b, t), 0, static_cast<std::size_t>(t)));
  const K::Do_intersect_3 do_intersect;
  // Two triangles cross only if each has vertices strictly on both sides of the other's
  // plane, and only one reaching through deeper than the tolerance can witness a
  // penetration; touching pairs (the common case: coplanar, or an edge on a face) skip the
  // exact test.
  auto extent = [&](const std::array<Vec3, 3>& q, const std::array<Vec3, 3>& p, double& lo, double& hi) {
    const Vec3 nr = cross(p[1] - p[0], p[2] - p[0]);
    const double len = norm(nr);
    lo = hi = 0;
    if (len == 0) return false;
    for (const Vec3& v : q) {
      const double s = dot(v - p[0], nr) / len;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    return true;
  };
  const double touch = 1e-3 * contact_abs;
  // Tested in the box_intersection_d callback; the crossings are sorted at the end.
  auto test_pair = [&](std::size_t ia, std::size_t ib) {
    const auto pa = corners(a, static_cast<std::int32_t>(ia)), pb = corners(b, static_cast<std::int32_t>(ib));
    double lo_b, hi_b, lo_a, hi_a;  // pb about pa's plane, pa about pb's plane
    if (!extent(pb, pa, lo_b, hi_b) || !extent(pa, pb, lo_a, hi_a)) return;
    if (!(lo_b < -touch && hi_b > touch && lo_a < -touch && hi_a > touch)) return;
    if (std::max(hi_b, -lo_b) <= contact_abs && std::max(hi_a, -lo_a) <= contact_abs) return;
    const K::Triangle_3 x(to_point(pa[0]), to_point(pa[1]), to_point(pa[2]));
    const K::Triangle_3 y(to_point(pb[0]), to_point(pb[1]), to_point(pb[2]));
    if (x.is_degenerate() || y.is_degenerate()) return;
    if (do_intersect(x, y)) out.emplace_back(static_cast<std::int32_t>(ia), static_cast<std::int32_t>(ib));
  };
  CGAL::box_intersection_d(boxes_a.begin(), boxes_a.end(), boxes_b.begin(), boxes_b.end(),
                           [&](const Box& x, const Box& y) { test_pair(x.info(), y.info()); });
  std::sort(out.begin(), out.end());
  return out;
}

Penetration measure_penetration(const TriangleMesh& a, const TriangleMesh& b,
                                const std::vector<std::pair<std::int32_t, std::int32_t>>& crossings,
                                const std::vector<double>& allowance, std::string* problem) {
  Penetration best;
  if (crossings.empty()) return best;
  SurfaceMesh sa, sb;
  if (!to_surface_mesh(a, sa) || !to_surface_mesh(b, sb)) {
    if (problem) *problem = "penetration depth not measured: a side is not an edge-manifold surface";
    return best;
  }
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree_a(faces(sa).first, faces(sa).second, sa), tree_b(faces(sb).first, faces(sb).second, sb);
  tree_a.accelerate_distance_queries();
  tree_b.accelerate_distance_queries();
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, K> inside_a(tree_a), inside_b(tree_b);
  // Per vertex of a crossing triangle: the largest allowance among its crossings.
  std::map<std::uint32_t, double> verts_a, verts_b;
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    const double tol = k < allowance.size() ? allowance[k] : 0;
    for (auto v : a.triangles[crossings[k].first]) verts_a[v] = std::max(verts_a[v], tol);
    for (auto v : b.triangles[crossings[k].second]) verts_b[v] = std::max(verts_b[v], tol);
  }
  auto probe = [&](const Vec3& v, double tol, const CGAL::Side_of_triangle_mesh<SurfaceMesh, K>& inside,
                   const Tree& tree, bool of_a) {
    const K::Point_3 p = to_point(v);
    if (inside(p) != CGAL::ON_BOUNDED_SIDE) return;
    const double depth = std::sqrt(tree.squared_distance(p));
    if (depth > tol && depth > best.depth) {
      best.found = true;
      best.depth = depth;
      best.point = v;
      best.point_of_a = of_a;
    }
  };
  for (const auto& [v, tol] : verts_a) probe(a.vertices[v], tol, inside_b, tree_b, true);
  for (const auto& [v, tol] : verts_b) probe(b.vertices[v], tol, inside_a, tree_a, false);
  return best;
}

}  // namespace symhex::detail
