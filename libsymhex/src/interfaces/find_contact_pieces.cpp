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

using Poly2 = std::vector<Vec2>;

// Keeps the part of `poly` left of the directed line a -> b.
Poly2 clip_left(const Poly2& poly, Vec2 a, Vec2 b) {
  Poly2 out;
  const Vec2 d = b - a;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = poly[i], q = poly[(i + 1) % n];
    const double sp = cross(d, p - a), sq = cross(d, q - a);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double t = sp / (sp - sq);
      out.push_back(p + (q - p) * t);
    }
  }
  return out;
}

double area2(const Poly2& p) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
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
  struct Tri {
    std::array<Vec3, 3> p;
    Vec3 n;
    bool degenerate = false;
    double sagitta = 0, angle = 0;
  };
  auto prepare = [&](const ContactSide& s) {
    std::vector<Tri> out(s.triangles.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].p = corners(*s.mesh, s.triangles[i]);
      const Vec3 raw = cross(out[i].p[1] - out[i].p[0], out[i].p[2] - out[i].p[0]);
      out[i].degenerate = squared_norm(raw) == 0;
      if (!out[i].degenerate) out[i].n = normalized(raw);
      out[i].sagitta = sagitta(s, i);
      out[i].angle = facet_angle(s, i);
    }
    return out;
  };
  const std::vector<Tri> tris_a = prepare(a), tris_b = prepare(b);
  auto test_pair = [&](std::size_t ia, std::size_t ib) {
    const std::int32_t ta = a.triangles[ia], tb = b.triangles[ib];
    if (tris_a[ia].degenerate || tris_b[ib].degenerate) return;
    const auto& pa = tris_a[ia].p;
    const auto& pb = tris_b[ib].p;
    const Vec3 na = tris_a[ia].n, nb = tris_b[ib].n;
    const double d = dot(na, nb);
    const double ntol =
        std::clamp(0.5 * (tris_a[ia].angle + tris_b[ib].angle), params.min_normal_rad, params.max_normal_rad);
    const double tol = params.contact_abs + tris_a[ia].sagitta + tris_b[ib].sagitta;
    // Pairs that are no contact are left to find_crossings (interpenetration, whole meshes).
    if (d >= 0 || std::acos(std::clamp(-d, -1.0, 1.0)) > ntol) return;
    Frame2 f;
    f.o = pa[0];
    f.n = na;
    f.u = normalized(pa[1] - pa[0]);
    f.v = cross(na, f.u);
    Poly2 poly = {f.to2(pb[0]), f.to2(pb[2]), f.to2(pb[1])};  // reversed: tB faces the other way
    if (area2(poly) < 0) std::reverse(poly.begin(), poly.end());
    const Vec2 q0 = f.to2(pa[0]), q1 = f.to2(pa[1]), q2 = f.to2(pa[2]);
    poly = clip_left(poly, q0, q1);
    if (poly.size() >= 3) poly = clip_left(poly, q1, q2);
    if (poly.size() >= 3) poly = clip_left(poly, q2, q0);
    if (poly.size() < 3) return;
    const double area = area2(poly);
    if (area <= params.min_piece_area) return;
    RawPiece piece;
    piece.ta = ta;
    piece.tb = tb;
    piece.area = area;
    piece.polygon.reserve(poly.size());
    piece.polygon_b.reserve(poly.size());
    for (const Vec2& q : poly) piece.polygon.push_back(f.to3(q));
    double dev = 0;
    for (const Vec3& p : piece.polygon) {
      // Distance to tB's plane measured along tA's normal (tolerant contacts are near-parallel).
      const double s = dot(p - pb[0], nb);
      const double along = -d;  // cos of the angle between na and -nb
      const double t = s / along;
      dev = std::max(dev, std::fabs(t));
      piece.polygon_b.push_back(p + na * t);
    }
    // An exactly coplanar pair has dev at rounding level (far below tol): a pair beyond tol
    // is no contact whether or not it is exact.
    if (dev > tol) return;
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

std::vector<std::pair<std::int32_t, std::int32_t>> find_crossings(const TriangleMesh& a, const TriangleMesh& b,
                                                                  double contact_abs) {
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  if (a.triangles.empty() || b.triangles.empty()) return out;
  std::vector<Box> boxes_a, boxes_b;
  boxes_a.reserve(a.triangles.size());
  boxes_b.reserve(b.triangles.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t) boxes_a.push_back(make_box(corners(a, static_cast<std::int32_t>(t)), 0, t));
  for (std::size_t t = 0; t < b.triangles.size(); ++t) boxes_b.push_back(make_box(corners(b, static_cast<std::int32_t>(t)), 0, t));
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
