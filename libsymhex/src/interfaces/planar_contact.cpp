// The exact master-sector contact without Nef_polyhedron_3 (InterfaceOptions::planar_contact).
// An exact contact is planar: two closed solids that touch without overlapping meet where a face
// of one lies in the plane of a face of the other with the opposite normal, so the 2D part of
// A ∩ B (what the Nef path computes) is, plane by plane, the intersection of A's and B's surface
// regions in that plane with the prism. Each side's region in a plane is a patch of its mesh
// (triangles joined across edges whose far vertices are exactly coplanar, not folded), whose
// boundary loops come from the mesh's adjacency; only the intersection is geometric (CGAL
// Polygon_set_2 on the exact kernel, points projected by dropping the dominant coordinate, which
// keeps them exact, and lifted back through the plane's exact equation). Collinear boundary
// vertices are dropped, then a vertex that is a corner of any facet splits the edges of the others
// it lies on: the vertex set Nef keeps after its simplification. The summary (ids, areas, patches,
// chains) is the Nef path's own (summarise_contact_facets).
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "interfaces/interfaces_detail.h"

namespace symhex::detail {

void make_zone_prism_corners(const NefZone& zone, std::vector<Vec3>& lo, std::vector<Vec3>& hi) {
  std::vector<Vec2> base;
  const double R = zone.r1;
  if (zone.alpha >= 2 * M_PI - 1e-12) {
    const double s = R * 1.01;
    base = {{-s, -s}, {s, -s}, {s, s}, {-s, s}};
  } else if (zone.alpha >= M_PI - 1e-12) {
    const double s = R * 1.01, c = std::cos(zone.theta0), d = std::sin(zone.theta0);
    // Half plane θ ∈ [θ0, θ0 + π]: the rectangle [-s, s] × [0, s] turned by θ0.
    const Vec2 pts[4] = {{s, 0}, {s, s}, {-s, s}, {-s, 0}};
    for (const Vec2& p : pts) base.push_back({c * p.x - d * p.y, d * p.x + c * p.y});
  } else {
    const double t0 = zone.theta0, t1 = zone.theta0 + zone.alpha;
    const double ro = R / std::cos(zone.alpha / 2);
    const double ri = zone.r0 > 0 ? zone.r0 : 0;
    if (ri > 0) base.push_back({ri * std::cos(t0), ri * std::sin(t0)});
    else base.push_back({0, 0});
    base.push_back({ro * std::cos(t0), ro * std::sin(t0)});
    base.push_back({ro * std::cos(t1), ro * std::sin(t1)});
    if (ri > 0) base.push_back({ri * std::cos(t1), ri * std::sin(t1)});
  }
  auto at = [&](const Vec2& p, double z) { return zone.origin + zone.e_x * p.x + zone.e_y * p.y + zone.e_z * z; };
  lo.clear();
  hi.clear();
  for (const Vec2& p : base) lo.push_back(at(p, zone.z0));
  for (const Vec2& p : base) hi.push_back(at(p, zone.z1));
}

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polygon = CGAL::Polygon_2<EK>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<EK>;
using PolygonSet = CGAL::Polygon_set_2<EK>;

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { while (p[x] != x) x = p[x] = p[p[x]]; return x; }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

IK::Point_3 to_ipoint(const Vec3& v) { return {v.x, v.y, v.z}; }

// An exactly planar, edge-connected region of one side's surface among the triangles meeting the
// prism's box: its boundary loops (mesh vertex ids, the region on the left seen from the normal,
// collinear vertices dropped), its first triangle (its plane) and its box.
struct Patch {
  std::int32_t first = -1;
  std::vector<std::vector<std::int32_t>> loops;
  std::array<double, 6> box{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  Vec3 normal;
};

// The patches of m among the triangles whose box meets `pbox` (in index order of their first
// triangle). false with `why` when a triangle is degenerate or a boundary cannot be walked.
bool find_planar_patches(const TriangleMesh& m, const std::array<double, 6>& pbox, std::vector<Patch>& patches,
                         std::string& why) {
  std::vector<std::int32_t> sel;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Vec3& p = m.vertices[tri[0]];
    const Vec3& q = m.vertices[tri[1]];
    const Vec3& r = m.vertices[tri[2]];
    if (std::max({p.x, q.x, r.x}) < pbox[0] || std::min({p.x, q.x, r.x}) > pbox[3] ||
        std::max({p.y, q.y, r.y}) < pbox[1] || std::min({p.y, q.y, r.y}) > pbox[4] ||
        std::max({p.z, q.z, r.z}) < pbox[2] || std::min({p.z, q.z, r.z}) > pbox[5])
      continue;
    sel.push_back(static_cast<std::int32_t>(t));
  }
  const std::size_t n = sel.size();
  auto key = [](std::int32_t u, std::int32_t v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) | static_cast<std::uint32_t>(v);
  };
  std::unordered_map<std::uint64_t, std::int32_t> edge;  // directed edge -> local triangle; lookups only
  edge.reserve(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& tri = m.triangles[sel[i]];
    if (IK::Collinear_3()(to_ipoint(m.vertices[tri[0]]), to_ipoint(m.vertices[tri[1]]), to_ipoint(m.vertices[tri[2]]))) {
      why = "a degenerate triangle";
      return false;
    }
    for (int k = 0; k < 3; ++k)
      if (!edge.emplace(key(tri[k], tri[(k + 1) % 3]), static_cast<std::int32_t>(i)).second) {
        why = "an edge used twice in one direction";
        return false;
      }
  }
  auto twin = [&](std::int32_t u, std::int32_t v) {
    const auto it = edge.find(key(v, u));
    return it == edge.end() ? -1 : it->second;
  };
  auto third = [&](std::int32_t i, std::int32_t u, std::int32_t v) {
    for (const std::int32_t w : m.triangles[sel[i]])
      if (w != u && w != v) return w;
    return u;
  };
  UnionFind uf(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& tri = m.triangles[sel[i]];
    for (int k = 0; k < 3; ++k) {
      const std::int32_t u = tri[k], v = tri[(k + 1) % 3];
      const std::int32_t j = twin(u, v);
      if (j <= static_cast<std::int32_t>(i)) continue;
      const IK::Point_3 p = to_ipoint(m.vertices[u]), q = to_ipoint(m.vertices[v]),
                        r = to_ipoint(m.vertices[third(static_cast<std::int32_t>(i), u, v)]),
                        s = to_ipoint(m.vertices[third(j, u, v)]);
      if (CGAL::orientation(p, q, r, s) != CGAL::COPLANAR) continue;
      if (CGAL::coplanar_orientation(p, q, r, s) != CGAL::NEGATIVE) continue;
      uf.unite(static_cast<int>(i), j);
    }
  }
  std::vector<int> patch_of(n, -1), root_patch(n, -1);
  std::vector<std::vector<std::int32_t>> members;
  for (std::size_t i = 0; i < n; ++i) {
    const int r = uf.find(static_cast<int>(i));
    if (root_patch[r] < 0) {
      root_patch[r] = static_cast<int>(members.size());
      members.emplace_back();
    }
    patch_of[i] = root_patch[r];
    members[root_patch[r]].push_back(static_cast<std::int32_t>(i));
  }
  patches.assign(members.size(), Patch{});
  std::unordered_map<std::uint64_t, char> walked;  // boundary halfedges already in a loop; lookups only
  for (std::size_t k = 0; k < members.size(); ++k) {
    Patch& patch = patches[k];
    patch.first = sel[members[k][0]];
    {
      const auto& tri = m.triangles[patch.first];
      const Vec3& a = m.vertices[tri[0]];
      patch.normal = cross(m.vertices[tri[1]] - a, m.vertices[tri[2]] - a);
    }
    auto is_boundary = [&](std::int32_t u, std::int32_t v) {
      const std::int32_t j = twin(u, v);
      return j < 0 || patch_of[j] != static_cast<int>(k);
    };
    // The boundary halfedge after u -> v (v's next around the patch): turn about v through the
    // patch's triangles until an edge leaving v is on the boundary (pinched vertices included).
    auto next_boundary = [&](std::int32_t u, std::int32_t v, std::int32_t& w) {
      std::int32_t i = edge.at(key(u, v));
      for (std::size_t guard = 0; guard <= n; ++guard) {
        w = third(i, u, v);  // the triangle's edge leaving v is v -> w
        if (is_boundary(v, w)) return true;
        i = twin(v, w);  // the neighbour holds w -> v; its edge leaving v follows
        u = w;
      }
      return false;
    };
    for (const std::int32_t i : members[k]) {
      const auto& tri = m.triangles[sel[i]];
      for (int c = 0; c < 3; ++c) {
        std::int32_t u = tri[c], v = tri[(c + 1) % 3];
        if (!is_boundary(u, v) || walked.count(key(u, v))) continue;
        std::vector<std::int32_t> loop;
        const std::int32_t u0 = u, v0 = v;
        do {
          walked.emplace(key(u, v), 1);
          loop.push_back(u);
          std::int32_t w = -1;
          if (!next_boundary(u, v, w) || loop.size() > 3 * n) {
            why = "a patch boundary that does not close";
            return false;
          }
          u = v;
          v = w;
        } while (u != u0 || v != v0);
        // Collinear vertices dropped (a strip's layer vertices): start at a corner.
        const std::size_t len = loop.size();
        auto corner = [&](std::int32_t a, std::int32_t b, std::int32_t c2) {
          return !IK::Collinear_3()(to_ipoint(m.vertices[a]), to_ipoint(m.vertices[b]), to_ipoint(m.vertices[c2]));
        };
        std::size_t start = len;
        for (std::size_t s = 0; s < len && start == len; ++s)
          if (corner(loop[(s + len - 1) % len], loop[s], loop[(s + 1) % len])) start = s;
        if (start == len) {
          why = "a degenerate patch boundary";
          return false;
        }
        std::vector<std::int32_t> kept{loop[start]};
        for (std::size_t s = 1; s < len; ++s) {
          const std::size_t at = (start + s) % len;
          if (corner(kept.back(), loop[at], loop[(at + 1) % len])) kept.push_back(loop[at]);
        }
        for (const std::int32_t id : kept)
          for (int d = 0; d < 3; ++d) {
            patch.box[d] = std::min(patch.box[d], m.vertices[id][d]);
            patch.box[d + 3] = std::max(patch.box[d + 3], m.vertices[id][d]);
          }
        patch.loops.push_back(std::move(kept));
      }
    }
  }
  return true;
}

// The 2D frame of a plane: the coordinates other than the dominant one k of the normal, in cyclic
// order (k + 1, k + 2), so a loop counter-clockwise about a normal with n_k > 0 stays so.
struct PlaneFrame {
  int k = 2;
  EK::Plane_3 plane;
  EK::Point_2 project(const Vec3& p) const { return {p[(k + 1) % 3], p[(k + 2) % 3]}; }
  // The plane's point over (u, v), exact.
  EK::Point_3 lift(const EK::Point_2& q) const {
    const EK::FT c[4] = {plane.a(), plane.b(), plane.c(), plane.d()};
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const EK::FT w = -(c[i] * q.x() + c[j] * q.y() + c[3]) / c[k];
    EK::FT xyz[3];
    xyz[i] = q.x();
    xyz[j] = q.y();
    xyz[k] = w;
    return {xyz[0], xyz[1], xyz[2]};
  }
};

// A patch's region in the plane frame; false when its loops are not one outer loop and holes.
bool to_polygon(const TriangleMesh& m, const Patch& patch, const PlaneFrame& f, PolygonWithHoles& out) {
  const bool flip = patch.normal[f.k] < 0;
  Polygon outer;
  std::vector<Polygon> holes;
  int outers = 0;
  for (const auto& loop : patch.loops) {
    Polygon poly;
    for (const std::int32_t id : loop) poly.push_back(f.project(m.vertices[id]));
    if (flip) poly.reverse_orientation();
    if (!poly.is_simple()) return false;
    if (poly.orientation() == CGAL::COUNTERCLOCKWISE) {
      outer = std::move(poly);
      ++outers;
    } else {
      holes.push_back(std::move(poly));
    }
  }
  if (outers != 1) return false;
  out = PolygonWithHoles(outer, holes.begin(), holes.end());
  return true;
}

// The prism's section of the plane, as a convex polygon of the frame: a box around `near`
// clipped by the half-plane of each prism face (exact).
Polygon prism_section(const PlaneFrame& f, const std::vector<EK::Plane_3>& walls, const std::vector<int>& inside,
                      const std::array<double, 6>& near) {
  const int i = (f.k + 1) % 3, j = (f.k + 2) % 3;
  const double pad = 1 + (near[i + 3] - near[i]) + (near[j + 3] - near[j]);
  std::vector<EK::Point_2> poly = {{near[i] - pad, near[j] - pad}, {near[i + 3] + pad, near[j] - pad},
                                   {near[i + 3] + pad, near[j + 3] + pad}, {near[i] - pad, near[j + 3] + pad}};
  const EK::FT pc[4] = {f.plane.a(), f.plane.b(), f.plane.c(), f.plane.d()};
  for (std::size_t w = 0; w < walls.size() && poly.size() >= 3; ++w) {
    const EK::FT c[4] = {walls[w].a(), walls[w].b(), walls[w].c(), walls[w].d()};
    // The wall's function on the lifted point: α u + β v + γ (signed so that inside is ≥ 0).
    const EK::FT r = c[f.k] / pc[f.k];
    EK::FT alpha = c[i] - r * pc[i], beta = c[j] - r * pc[j], gamma = c[3] - r * pc[3];
    if (inside[w] < 0) {
      alpha = -alpha;
      beta = -beta;
      gamma = -gamma;
    }
    std::vector<EK::FT> s;
    s.reserve(poly.size());
    for (const auto& p : poly) s.push_back(alpha * p.x() + beta * p.y() + gamma);
    std::vector<EK::Point_2> out;
    for (std::size_t a = 0; a < poly.size(); ++a) {
      const std::size_t b = (a + 1) % poly.size();
      const CGAL::Sign sa = CGAL::sign(s[a]), sb = CGAL::sign(s[b]);
      if (sa != CGAL::NEGATIVE) out.push_back(poly[a]);
      if ((sa == CGAL::POSITIVE && sb == CGAL::NEGATIVE) || (sa == CGAL::NEGATIVE && sb == CGAL::POSITIVE)) {
        const EK::FT t = s[a] / (s[a] - s[b]);
        out.push_back({poly[a].x() + (poly[b].x() - poly[a].x()) * t, poly[a].y() + (poly[b].y() - poly[a].y()) * t});
      }
    }
    poly = std::move(out);
  }
  return Polygon(poly.begin(), poly.end());
}

// A cycle's corners: vertices not collinear with their neighbours (exact).
std::vector<EK::Point_2> drop_collinear(const Polygon& poly) {
  const std::vector<EK::Point_2> v(poly.vertices_begin(), poly.vertices_end());
  const std::size_t n = v.size();
  std::size_t start = n;
  for (std::size_t s = 0; s < n && start == n; ++s)
    if (!CGAL::collinear(v[(s + n - 1) % n], v[s], v[(s + 1) % n])) start = s;
  if (start == n) return {};
  std::vector<EK::Point_2> kept{v[start]};
  for (std::size_t s = 1; s < n; ++s) {
    const std::size_t at = (start + s) % n;
    if (!CGAL::collinear(kept.back(), v[at], v[(at + 1) % n])) kept.push_back(v[at]);
  }
  return kept;
}

}  // namespace

NefContact compute_planar_contact(const NefZone& zone) {
  const auto t_start = std::chrono::steady_clock::now();
  NefContact out;
  std::vector<Vec3> lo, hi;
  make_zone_prism_corners(zone, lo, hi);
  std::array<double, 6> pbox{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  Vec3 centre{0, 0, 0};
  for (const auto* ring : {&lo, &hi})
    for (const Vec3& p : *ring) {
      for (int d = 0; d < 3; ++d) {
        pbox[d] = std::min(pbox[d], p[d]);
        pbox[d + 3] = std::max(pbox[d + 3], p[d]);
      }
      centre += p * (1.0 / static_cast<double>(lo.size() + hi.size()));
    }
  // The prism's face planes (as make_prism builds its faces: the caps' first triangles, the sides'
  // first triangles) and on which side of each its inside lies.
  auto ep = [](const Vec3& v) { return EK::Point_3(v.x, v.y, v.z); };
  const std::size_t nb = lo.size();
  std::vector<EK::Plane_3> walls;
  walls.emplace_back(ep(lo[0]), ep(lo[2]), ep(lo[1]));
  walls.emplace_back(ep(hi[0]), ep(hi[1]), ep(hi[2]));
  for (std::size_t i = 0; i < nb; ++i) walls.emplace_back(ep(lo[i]), ep(lo[(i + 1) % nb]), ep(hi[(i + 1) % nb]));
  std::vector<int> inside;
  for (const auto& w : walls) {
    const CGAL::Oriented_side s = w.oriented_side(ep(centre));
    if (s == CGAL::ON_ORIENTED_BOUNDARY) {
      out.problem = "a degenerate prism";
      return out;
    }
    inside.push_back(s == CGAL::ON_POSITIVE_SIDE ? 1 : -1);
  }
  std::vector<Patch> patches[2];
  const TriangleMesh* mesh[2] = {zone.a, zone.b};
  for (int s = 0; s < 2; ++s)
    if (!find_planar_patches(*mesh[s], pbox, patches[s], out.problem)) return out;
  // Facets: per pair of patches on one plane with opposite normals, the components of A ∩ B ∩ prism.
  struct Facet {
    std::int32_t plane_triangle = -1;  // a triangle of side a in the facet's plane
    std::vector<std::vector<EK::Point_3>> cycles;
  };
  std::vector<Facet> facets;
  for (const Patch& pa : patches[0]) {
    const auto& ta = zone.a->triangles[pa.first];
    const IK::Point_3 a0 = to_ipoint(zone.a->vertices[ta[0]]), a1 = to_ipoint(zone.a->vertices[ta[1]]),
                      a2 = to_ipoint(zone.a->vertices[ta[2]]);
    PlaneFrame frame;
    bool framed = false;
    PolygonWithHoles region_a;
    for (const Patch& pb : patches[1]) {
      bool meet = true;
      for (int d = 0; d < 3 && meet; ++d) meet = pa.box[d] <= pb.box[d + 3] && pb.box[d] <= pa.box[d + 3];
      if (!meet || dot(pa.normal, pb.normal) >= 0) continue;
      const auto& tb = zone.b->triangles[pb.first];
      bool coplanar = true;
      for (int c = 0; c < 3 && coplanar; ++c)
        coplanar = CGAL::orientation(a0, a1, a2, to_ipoint(zone.b->vertices[tb[c]])) == CGAL::COPLANAR;
      if (!coplanar) continue;
      if (!framed) {
        const Vec3& n = pa.normal;
        frame.k = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0
                  : std::fabs(n.y) >= std::fabs(n.z)                                     ? 1
                                                                                         : 2;
        frame.plane = EK::Plane_3(ep(zone.a->vertices[ta[0]]), ep(zone.a->vertices[ta[1]]), ep(zone.a->vertices[ta[2]]));
        if (!to_polygon(*zone.a, pa, frame, region_a)) {
          out.problem = "a patch of side a is no polygon with holes";
          return out;
        }
        framed = true;
      }
      PolygonWithHoles region_b;
      if (!to_polygon(*zone.b, pb, frame, region_b)) {
        out.problem = "a patch of side b is no polygon with holes";
        return out;
      }
      std::array<double, 6> near = pa.box;
      for (int d = 0; d < 3; ++d) {
        near[d] = std::max(near[d], pb.box[d]);
        near[d + 3] = std::min(near[d + 3], pb.box[d + 3]);
      }
      const Polygon section = prism_section(frame, walls, inside, near);
      if (section.size() < 3) continue;
      PolygonSet set(section);
      set.intersection(region_a);
      if (set.is_empty()) continue;
      set.intersection(region_b);
      std::vector<PolygonWithHoles> parts;
      set.polygons_with_holes(std::back_inserter(parts));
      for (const PolygonWithHoles& part : parts) {
        Facet f;
        f.plane_triangle = pa.first;
        auto add = [&](const Polygon& cycle) {
          std::vector<EK::Point_3> lifted;
          for (const EK::Point_2& q : drop_collinear(cycle)) lifted.push_back(frame.lift(q));
          if (lifted.size() >= 3) f.cycles.push_back(std::move(lifted));
        };
        add(part.outer_boundary());
        for (auto h = part.holes_begin(); h != part.holes_end(); ++h) add(*h);
        if (!f.cycles.empty()) facets.push_back(std::move(f));
      }
    }
  }
  // The vertex set: every corner, in exact lexicographic order; the edges of each facet split at
  // the corners of the others lying on them (a vertex Nef keeps on both facets' cycles).
  std::vector<EK::Point_3> corners;
  for (const Facet& f : facets)
    for (const auto& c : f.cycles) corners.insert(corners.end(), c.begin(), c.end());
  std::sort(corners.begin(), corners.end(),
            [](const EK::Point_3& x, const EK::Point_3& y) { return CGAL::compare_xyz(x, y) == CGAL::SMALLER; });
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<Vec3> pos;
  pos.reserve(corners.size());
  for (const EK::Point_3& p : corners) {
    CGAL::exact(p);  // the doubles from the exact value, as the Nef path rounds its vertices
    pos.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  auto id_of = [&](const EK::Point_3& p) {
    const auto it = std::lower_bound(corners.begin(), corners.end(), p, [](const EK::Point_3& x, const EK::Point_3& y) {
      return CGAL::compare_xyz(x, y) == CGAL::SMALLER;
    });
    return static_cast<int>(it - corners.begin());
  };
  double scale = 0;
  for (const Vec3& p : pos) scale = std::max({scale, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  const double pad = 1e-9 * (1 + scale);  // double boxes around exact points, for the filter only
  std::vector<int> by_x(pos.size());
  std::iota(by_x.begin(), by_x.end(), 0);
  std::sort(by_x.begin(), by_x.end(), [&](int x, int y) { return pos[x].x < pos[y].x || (pos[x].x == pos[y].x && x < y); });
  std::vector<std::vector<std::vector<int>>> cycles(facets.size());
  for (std::size_t k = 0; k < facets.size(); ++k)
    for (const auto& c : facets[k].cycles) {
      std::vector<int> ids;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const int u = id_of(c[i]), v = id_of(c[(i + 1) % c.size()]);
        ids.push_back(u);
        // Corners strictly inside the edge u v, ordered from u.
        const Vec3 &pu = pos[u], &pv = pos[v];
        const double x0 = std::min(pu.x, pv.x) - pad, x1 = std::max(pu.x, pv.x) + pad;
        std::vector<int> on;
        const auto first = std::lower_bound(by_x.begin(), by_x.end(), x0, [&](int w, double x) { return pos[w].x < x; });
        for (auto at = first; at != by_x.end() && pos[*at].x <= x1; ++at) {
          const int w = *at;
          const Vec3* it = &pos[w];
          if (w == u || w == v || it->y < std::min(pu.y, pv.y) - pad || it->y > std::max(pu.y, pv.y) + pad ||
              it->z < std::min(pu.z, pv.z) - pad || it->z > std::max(pu.z, pv.z) + pad)
            continue;
          if (CGAL::collinear(c[i], corners[w], c[(i + 1) % c.size()]) &&
              CGAL::collinear_are_strictly_ordered_along_line(c[i], corners[w], c[(i + 1) % c.size()]))
            on.push_back(w);
        }
        std::sort(on.begin(), on.end(), [&](int x, int y) {
          return CGAL::compare_distance_to_point(c[i], corners[x], corners[y]) == CGAL::SMALLER;
        });
        ids.insert(ids.end(), on.begin(), on.end());
      }
      cycles[k].push_back(std::move(ids));
    }
  std::vector<std::array<double, 6>> boxes;
  const std::vector<std::size_t> order = summarise_contact_facets(cycles, pos, out, boxes);
  // The candidates lying on a facet: box overlap, then exactly in its plane (as the Nef path maps back).
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Box> fboxes;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const auto& b = boxes[rank];
    fboxes.emplace_back(CGAL::Bbox_3(b[0], b[1], b[2], b[3], b[4], b[5]), rank);
  }
  auto map_back = [&](const TriangleMesh& m, const std::vector<std::int32_t>& cands, std::vector<std::int32_t>& hits) {
    std::vector<Box> tboxes;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      const auto& tri = m.triangles[cands[i]];
      CGAL::Bbox_3 b;
      for (int c = 0; c < 3; ++c) {
        const Vec3& p = m.vertices[tri[c]];
        b += CGAL::Bbox_3(p.x, p.y, p.z, p.x, p.y, p.z);
      }
      tboxes.emplace_back(b, i);
    }
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    CGAL::box_intersection_d(tboxes.begin(), tboxes.end(), fboxes.begin(), fboxes.end(),
                             [&](const Box& t, const Box& f) { pairs.emplace_back(t.info(), f.info()); });
    std::sort(pairs.begin(), pairs.end());
    std::vector<char> hit(cands.size(), 0);
    for (const auto& [i, rank] : pairs) {
      if (hit[i]) continue;
      const auto& pt = zone.a->triangles[facets[order[rank]].plane_triangle];
      const IK::Point_3 p = to_ipoint(zone.a->vertices[pt[0]]), q = to_ipoint(zone.a->vertices[pt[1]]),
                        r = to_ipoint(zone.a->vertices[pt[2]]);
      const auto& tri = m.triangles[cands[i]];
      bool on = true;
      for (int c = 0; c < 3 && on; ++c) on = CGAL::orientation(p, q, r, to_ipoint(m.vertices[tri[c]])) == CGAL::COPLANAR;
      hit[i] = on;
    }
    for (std::size_t i = 0; i < cands.size(); ++i)
      if (hit[i]) hits.push_back(cands[i]);
  };
  map_back(*zone.a, zone.candidates_a, out.triangles_a);
  map_back(*zone.b, zone.candidates_b, out.triangles_b);
  out.ok = true;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

}  // namespace symhex::detail
