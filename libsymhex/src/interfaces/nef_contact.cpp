// The Nef path of the interface stage: the ONE translation unit with Nef_polyhedron_3 and
// the exact kernel (it costs ~40 s and ~1.8 GB to compile; keep everything Nef here).
// Both components are clipped to the zone of the master sector (a convex prism: the sector
// wedge between the zone's radii, the zone's z range) with PMP::clip on Epeck, so the clipped
// solids are closed and their contact faces exact; A ∩ B is then taken as Nef polyhedra and
// its 2D part (facets with no volume on either side) is the contact. Regularisation would
// remove it; a union would merge the shared face away.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

#include "interfaces/interfaces_detail.h"

namespace symhex::detail {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using EMesh = CGAL::Surface_mesh<EK::Point_3>;
using Nef = CGAL::Nef_polyhedron_3<EK>;
using Vertex = EMesh::Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;

EK::Point_3 to_epoint(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 to_vec(const EK::Point_3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
// The double of an exact point from its exact value (CGAL::exact refines the approximation, which
// to_double otherwise takes as it is, up to 1e-5 relative): the same doubles whatever construction
// made the point (the planar path rounds its points the same way).
Vec3 to_vec_rounded(const EK::Point_3& p) {
  CGAL::exact(p);
  return to_vec(p);
}

void to_emesh(const TriangleMesh& m, EMesh& out) {
  std::vector<EMesh::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const Vec3& p : m.vertices) v.push_back(out.add_vertex(to_epoint(p)));
  for (const auto& t : m.triangles) out.add_face(v[t[0]], v[t[1]], v[t[2]]);
}

// The convex prism over the base polygon (CCW about e_z) between z0 and z1 (make_zone_prism_corners,
// shared with the planar path).
void make_prism(const NefZone& zone, EMesh& out) {
  std::vector<Vec3> lo_pts, hi_pts;
  make_zone_prism_corners(zone, lo_pts, hi_pts);
  const std::size_t n = lo_pts.size();
  std::vector<EMesh::Vertex_index> lo, hi;
  for (const Vec3& p : lo_pts) lo.push_back(out.add_vertex(to_epoint(p)));
  for (const Vec3& p : hi_pts) hi.push_back(out.add_vertex(to_epoint(p)));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    out.add_face(lo[0], lo[i + 1], lo[i]);
    out.add_face(hi[0], hi[i], hi[i + 1]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    out.add_face(lo[i], lo[j], hi[j]);
    out.add_face(lo[i], hi[j], hi[i]);
  }
}

bool clip_whole(const TriangleMesh& m, const EMesh& prism, EMesh& out, std::string& problem) {
  to_emesh(m, out);
  if (!CGAL::is_closed(out)) {
    problem = "a side is not a closed manifold surface";
    return false;
  }
  EMesh clipper = prism;  // PMP::clip takes it by reference; do_not_modify keeps it as it is
  try {
    if (!PMP::clip(out, clipper, CGAL::parameters::clip_volume(true), CGAL::parameters::do_not_modify(true))) {
      problem = "PMP::clip failed";
      return false;
    }
  } catch (const std::exception& e) {
    problem = std::string("PMP::clip: ") + e.what();
    return false;
  }
  out.collect_garbage();
  return true;
}

// The closed solid m ∩ prism (m closed) from the triangles of m whose box meets the prism's
// (every triangle meeting the prism is among them) instead of the whole mesh, which clip_whole
// converts to Epeck and corefines whole (and which, with do_not_modify on the prism, keeps only
// m's surface inside the prism: an open surface, not the solid): the submesh s is corefined with the prism;
// s's faces split into regions by the intersection edges (edges both meshes have after
// corefinement: their points are the same exact objects), each region inside or outside the prism
// (Side_of_triangle_mesh, exact, on one face of it); then every boundary halfedge u -> v of the
// inside regions is closed by the prism's halfedge v -> u, whose face is kept and whose twin's face
// is dropped, and the prism's faces take those labels across the other edges. The result is
// checked closed, manifold and outward oriented. Any doubt (a face of s on the prism, a region of
// the prism with no label or two, a boundary of s reached inside the prism) returns false with the
// reason, and the caller clips the whole mesh.
bool clip_zone_locally(const TriangleMesh& m, const EMesh& prism, EMesh& out, std::string& why) {
  CGAL::Bbox_3 pbox;
  for (const auto v : prism.vertices()) pbox += prism.point(v).bbox();
  EMesh s;
  {
    std::vector<std::int32_t> vmap(m.vertices.size(), -1);
    for (const auto& tri : m.triangles) {
      const Vec3& p = m.vertices[tri[0]];
      const Vec3& q = m.vertices[tri[1]];
      const Vec3& r = m.vertices[tri[2]];
      if (std::max({p.x, q.x, r.x}) < pbox.xmin() || std::min({p.x, q.x, r.x}) > pbox.xmax() ||
          std::max({p.y, q.y, r.y}) < pbox.ymin() || std::min({p.y, q.y, r.y}) > pbox.ymax() ||
          std::max({p.z, q.z, r.z}) < pbox.zmin() || std::min({p.z, q.z, r.z}) > pbox.zmax())
        continue;
      Vertex f[3];
      for (int k = 0; k < 3; ++k) {
        std::int32_t& id = vmap[tri[k]];
        if (id < 0) id = static_cast<std::int32_t>(s.add_vertex(to_epoint(m.vertices[tri[k]])));
        f[k] = Vertex(static_cast<EMesh::size_type>(id));
      }
      if (s.add_face(f[0], f[1], f[2]) == EMesh::null_face()) {
        why = "the submesh is not manifold";
        return false;
      }
    }
  }
  if (s.number_of_faces() == 0) {
    why = "no triangle meets the prism's box";
    return false;
  }
  EMesh p = prism;
  try {
    PMP::corefine(s, p);
  } catch (const std::exception& e) {
    why = std::string("PMP::corefine: ") + e.what();
    return false;
  }
  // The prism's vertex of each vertex of s that corefinement shares with it (same exact object).
  std::unordered_map<CGAL::Handle::Id_type, Vertex> p_vertex;  // lookups only, never iterated
  for (const auto v : p.vertices()) p_vertex.emplace(p.point(v).id(), v);
  std::vector<Vertex> s_to_p(s.num_vertices(), EMesh::null_vertex());
  for (const auto v : s.vertices()) {
    const auto it = p_vertex.find(s.point(v).id());
    if (it != p_vertex.end()) s_to_p[static_cast<std::size_t>(v)] = it->second;
  }
  // The prism's halfedge from a to b (vertices of s), or null.
  auto prism_halfedge = [&](Vertex a, Vertex b) {
    const Vertex pa = s_to_p[static_cast<std::size_t>(a)], pb = s_to_p[static_cast<std::size_t>(b)];
    if (pa == EMesh::null_vertex() || pb == EMesh::null_vertex()) return EMesh::null_halfedge();
    const auto found = CGAL::halfedge(pa, pb, p);
    return found.second ? found.first : EMesh::null_halfedge();
  };
  // Regions of s between intersection edges, in face index order; one exact test each.
  CGAL::Side_of_triangle_mesh<EMesh, EK> side_of_prism(prism);
  std::vector<std::int32_t> region(s.num_faces(), -1);
  std::vector<char> region_inside;
  std::vector<EMesh::Face_index> stack;
  for (const auto f : s.faces()) {
    if (region[static_cast<std::size_t>(f)] >= 0) continue;
    const auto h = s.halfedge(f);
    const EK::Point_3 c = CGAL::centroid(s.point(s.source(h)), s.point(s.target(h)), s.point(s.target(s.next(h))));
    const CGAL::Bounded_side bs = side_of_prism(c);
    if (bs == CGAL::ON_BOUNDARY) {
      why = "a face of the submesh lies on the prism";
      return false;
    }
    const std::int32_t id = static_cast<std::int32_t>(region_inside.size());
    region_inside.push_back(bs == CGAL::ON_BOUNDED_SIDE);
    region[static_cast<std::size_t>(f)] = id;
    stack.assign(1, f);
    while (!stack.empty()) {
      const auto g = stack.back();
      stack.pop_back();
      for (const auto e : CGAL::halfedges_around_face(s.halfedge(g), s)) {
        const auto o = s.opposite(e);
        if (s.is_border(o) || prism_halfedge(s.source(e), s.target(e)) != EMesh::null_halfedge() ||
            prism_halfedge(s.target(e), s.source(e)) != EMesh::null_halfedge())
          continue;
        const auto n = s.face(o);
        if (region[static_cast<std::size_t>(n)] >= 0) continue;
        region[static_cast<std::size_t>(n)] = id;
        stack.push_back(n);
      }
    }
  }
  auto inside = [&](EMesh::Face_index f) { return region_inside[region[static_cast<std::size_t>(f)]] != 0; };
  // Seeds on the prism from the boundary of the inside part of s.
  std::vector<signed char> keep(p.num_faces(), -1);  // -1 unknown, 0 dropped, 1 kept
  std::vector<char> separator(p.num_edges(), 0);
  auto label = [&](EMesh::Face_index f, signed char value) {
    signed char& k = keep[static_cast<std::size_t>(f)];
    if (k >= 0 && k != value) return false;
    k = value;
    return true;
  };
  bool any_inside = false;
  for (const auto f : s.faces()) {
    if (!inside(f)) continue;
    any_inside = true;
    for (const auto h : CGAL::halfedges_around_face(s.halfedge(f), s)) {
      const auto o = s.opposite(h);
      if (s.is_border(o)) {
        why = "the submesh's boundary lies inside the prism";
        return false;
      }
      if (inside(s.face(o))) continue;
      const auto ph = prism_halfedge(s.target(h), s.source(h));
      if (ph == EMesh::null_halfedge() || p.is_border(ph) || p.is_border(p.opposite(ph))) {
        why = "an edge of the clipped surface is not on the prism";
        return false;
      }
      if (!label(p.face(ph), 1) || !label(p.face(p.opposite(ph)), 0)) {
        why = "a face of the prism is both inside and outside";
        return false;
      }
      separator[static_cast<std::size_t>(p.edge(ph))] = 1;
    }
  }
  if (!any_inside) {
    why = "no face of the submesh lies inside the prism";
    return false;
  }
  for (const auto f : p.faces()) {
    if (keep[static_cast<std::size_t>(f)] < 0) continue;
    stack.assign(1, f);
    while (!stack.empty()) {
      const auto g = stack.back();
      stack.pop_back();
      for (const auto h : CGAL::halfedges_around_face(p.halfedge(g), p)) {
        if (separator[static_cast<std::size_t>(p.edge(h))]) continue;
        const auto o = p.opposite(h);
        if (p.is_border(o)) continue;
        const auto n = p.face(o);
        const signed char k = keep[static_cast<std::size_t>(g)];
        if (keep[static_cast<std::size_t>(n)] == k) continue;
        if (keep[static_cast<std::size_t>(n)] >= 0) {
          why = "a region of the prism is both inside and outside";
          return false;
        }
        keep[static_cast<std::size_t>(n)] = k;
        stack.push_back(n);
      }
    }
  }
  // The result: inside faces of s, then kept faces of the prism, vertices by exact object.
  std::unordered_map<CGAL::Handle::Id_type, Vertex> out_vertex;  // lookups only, never iterated
  auto add_vertex = [&](const EK::Point_3& pt) {
    const auto ins = out_vertex.emplace(pt.id(), EMesh::null_vertex());
    if (ins.second) ins.first->second = out.add_vertex(pt);
    return ins.first->second;
  };
  auto add_face = [&](const EMesh& mesh, EMesh::Face_index f) {
    std::vector<Vertex> vs;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) vs.push_back(add_vertex(mesh.point(v)));
    return out.add_face(vs) != EMesh::null_face();
  };
  for (const auto f : s.faces())
    if (inside(f) && !add_face(s, f)) {
      why = "the clipped surface is not manifold";
      return false;
    }
  for (const auto f : p.faces()) {
    const signed char k = keep[static_cast<std::size_t>(f)];
    if (k < 0) {
      why = "a region of the prism has no side";
      return false;
    }
    if (k == 1 && !add_face(p, f)) {
      why = "the clipped surface is not manifold";
      return false;
    }
  }
  if (!CGAL::is_closed(out)) {
    why = "the clipped surface is not closed";
    return false;
  }
  if (!PMP::is_outward_oriented(out)) {
    why = "the clipped surface is not outward oriented";
    return false;
  }
  return true;
}

// m ∩ prism. With `local` (the default): the local clip, a closed solid; when it fails a check the
// zone gets no Nef (false, the reason in `problem`, the side counted in stats.clip_fallbacks): the
// caller keeps the predicate result. Never the whole-mesh clip's open surface, which is what
// `local` false asks for (the reference of tests/interfaces/test_zone_clip.cpp; Nef's 2D part of
// A ∩ B, the contact, came out the same from it on every case there).
bool clip_to_zone(const TriangleMesh& m, int closed, const EMesh& prism, bool local, EMesh& out,
                  std::string& problem, NefContact& stats) {
  if (!local) return clip_whole(m, prism, out, problem);
  if (closed == 0 || (closed < 0 && !has_closed_edges(m))) {
    problem = "a side is not a closed manifold surface";
    return false;
  }
  std::string why;
  if (clip_zone_locally(m, prism, out, why)) return true;
  out.clear();
  ++stats.clip_fallbacks;
  if (stats.fallback_reason.empty()) stats.fallback_reason = why;
  problem = "the local zone clip failed: " + why;
  return false;
}

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { while (p[x] != x) x = p[x] = p[p[x]]; return x; }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

// Exactly coplanar faces of the clipped solids, merged before Nef (Nef's cost goes with its
// input facets and vertices; a cylinder's facet strip over many z layers is one plane in
// every CAD tessellation). Faces across an edge are one patch when the far vertex of one lies
// on the other's plane (exact orientation) on the other side of the edge (exact
// coplanar_orientation: the same orientation, not folded). A patch whose boundary is one
// simple loop becomes one polygon (a planar patch with one boundary loop is a disc); others
// keep their triangles. Then a vertex between exactly two faces of ≥ 4 vertices, collinear
// with its two neighbours in both, is dropped from both (the strip's layer vertices). Faces are
// visited in index order: the result depends on the input's indices only.
std::size_t merge_coplanar_faces(const EMesh& in, EMesh& out) {
  const std::size_t nf = in.number_of_faces();
  UnionFind uf(static_cast<int>(nf));
  for (const auto e : in.edges()) {
    const auto h = in.halfedge(e), o = in.opposite(h);
    if (in.is_border(h) || in.is_border(o)) continue;
    const EK::Point_3& p = in.point(in.source(h));
    const EK::Point_3& q = in.point(in.target(h));
    const EK::Point_3& r = in.point(in.target(in.next(h)));
    const EK::Point_3& t = in.point(in.target(in.next(o)));
    if (CGAL::orientation(p, q, r, t) != CGAL::COPLANAR) continue;
    if (CGAL::coplanar_orientation(p, q, r, t) != CGAL::NEGATIVE) continue;
    uf.unite(static_cast<int>(in.face(h)), static_cast<int>(in.face(o)));
  }
  // Patches in the order of their first face; each patch's boundary halfedges.
  std::vector<int> patch_of(nf, -1);
  std::vector<std::vector<EMesh::Face_index>> patch_faces;
  std::vector<int> root_patch(nf, -1);
  for (const auto f : in.faces()) {
    const int r = uf.find(static_cast<int>(f));
    if (root_patch[r] < 0) {
      root_patch[r] = static_cast<int>(patch_faces.size());
      patch_faces.emplace_back();
    }
    patch_of[static_cast<std::size_t>(f)] = root_patch[r];
    patch_faces[root_patch[r]].push_back(f);
  }
  std::vector<std::vector<Vertex>> polygons;
  for (std::size_t k = 0; k < patch_faces.size(); ++k) {
    const auto& fs = patch_faces[k];
    if (fs.size() == 1) {
      std::vector<Vertex> poly;
      for (const auto v : CGAL::vertices_around_face(in.halfedge(fs[0]), in)) poly.push_back(v);
      polygons.push_back(std::move(poly));
      continue;
    }
    // Boundary halfedges of the patch: the next one from each vertex (one loop, or the triangles).
    std::unordered_map<std::size_t, EMesh::Halfedge_index> from;  // lookups only
    std::size_t boundary = 0;
    bool simple = true;
    EMesh::Halfedge_index first;
    for (const auto f : fs)
      for (const auto h : CGAL::halfedges_around_face(in.halfedge(f), in)) {
        const auto o = in.opposite(h);
        if (!in.is_border(o) && patch_of[static_cast<std::size_t>(in.face(o))] == static_cast<int>(k)) continue;
        if (!from.emplace(static_cast<std::size_t>(in.source(h)), h).second) simple = false;
        if (boundary++ == 0) first = h;
      }
    std::vector<Vertex> loop;
    if (simple && boundary >= 3) {
      auto h = first;
      do {
        loop.push_back(in.source(h));
        const auto it = from.find(static_cast<std::size_t>(in.target(h)));
        if (it == from.end()) { simple = false; break; }
        h = it->second;
      } while (h != first && loop.size() <= boundary);
      simple = simple && loop.size() == boundary;
    }
    if (simple && boundary >= 3) {
      polygons.push_back(std::move(loop));
    } else {
      for (const auto f : fs) {
        std::vector<Vertex> poly;
        for (const auto v : CGAL::vertices_around_face(in.halfedge(f), in)) poly.push_back(v);
        polygons.push_back(std::move(poly));
      }
    }
  }
  // Vertices between two collinear edges of exactly two polygons of ≥ 4 vertices.
  const std::size_t nv = in.number_of_vertices();
  std::vector<int> uses(nv, 0);
  for (const auto& poly : polygons)
    for (const Vertex v : poly) ++uses[static_cast<std::size_t>(v)];
  std::vector<char> drop(nv, 0);
  for (const auto& poly : polygons) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t v = static_cast<std::size_t>(poly[i]);
      if (uses[v] != 2) continue;
      const bool here = n >= 4 && CGAL::collinear(in.point(poly[(i + n - 1) % n]), in.point(poly[i]),
                                                  in.point(poly[(i + 1) % n]));
      // drop[v]: 0 unseen, 1 collinear in one polygon so far, 2 in both, 3 not droppable
      if (!here) drop[v] = 3;
      else if (drop[v] < 3) ++drop[v];
    }
  }
  std::vector<Vertex> map(nv);
  std::vector<char> used(nv, 0);
  for (const auto& poly : polygons)
    for (const Vertex v : poly)
      if (drop[static_cast<std::size_t>(v)] != 2) used[static_cast<std::size_t>(v)] = 1;
  for (const auto v : in.vertices())
    if (used[static_cast<std::size_t>(v)]) map[static_cast<std::size_t>(v)] = out.add_vertex(in.point(v));
  for (const auto& poly : polygons) {
    std::vector<Vertex> face;
    for (const Vertex v : poly)
      if (drop[static_cast<std::size_t>(v)] != 2) face.push_back(map[static_cast<std::size_t>(v)]);
    if (face.size() < 3 || out.add_face(face) == EMesh::null_face()) {
      out.clear();
      out = in;  // a patch the polygon mesh cannot take: Nef gets the triangles
      return in.number_of_faces();
    }
  }
  return out.number_of_faces();
}

}  // namespace

NefContact compute_nef_contact(const NefZone& zone) {
  const auto t0 = std::chrono::steady_clock::now();
  NefContact out;
  EMesh ma, mb, prism;
  make_prism(zone, prism);
  if (!clip_to_zone(*zone.a, zone.a_closed, prism, zone.clip_submesh, ma, out.problem, out) ||
      !clip_to_zone(*zone.b, zone.b_closed, prism, zone.clip_submesh, mb, out.problem, out))
    return out;
  out.clipped_facets = static_cast<std::int64_t>(ma.number_of_faces() + mb.number_of_faces());
  out.input_facets = out.clipped_facets;
  if (ma.number_of_faces() == 0 || mb.number_of_faces() == 0) {
    out.ok = true;
    return out;
  }
  try {
    EMesh pa, pb;
    if (zone.merge_coplanar) {
      // (clip_whole collected PMP::clip's removed elements: indices are 0..n-1)
      out.input_facets = static_cast<std::int64_t>(merge_coplanar_faces(ma, pa) + merge_coplanar_faces(mb, pb));
    } else {
      pa = std::move(ma);
      pb = std::move(mb);
    }
    const Nef na(pa), nb(pb);
    const Nef both = na * nb;
    using HF = Nef::Halffacet_const_handle;
    using VH = Nef::Vertex_const_handle;
    // One halffacet of each 2D pair: the one whose plane normal is lexicographically positive
    // (exact signs), so the choice and the cycles' orientation never depend on addresses.
    std::vector<HF> facets;
    for (auto f = both.halffacets_begin(); f != both.halffacets_end(); ++f) {
      if (!f->mark()) continue;
      if (f->incident_volume()->mark() || f->twin()->incident_volume()->mark()) continue;
      const EK::Plane_3& pl = f->plane();
      const CGAL::Sign s = CGAL::sign(pl.a()) != CGAL::ZERO ? CGAL::sign(pl.a())
                           : CGAL::sign(pl.b()) != CGAL::ZERO ? CGAL::sign(pl.b())
                                                              : CGAL::sign(pl.c());
      if (s != CGAL::POSITIVE) continue;
      facets.push_back(f);
    }
    out.facets_2d = static_cast<int>(facets.size());
    // The facets' cycles as vertex handles.
    std::vector<std::vector<std::vector<VH>>> cycles(facets.size());
    std::vector<VH> vertices;
    for (std::size_t k = 0; k < facets.size(); ++k)
      for (auto fc = facets[k]->facet_cycles_begin(); fc != facets[k]->facet_cycles_end(); ++fc) {
        if (!fc.is_shalfedge()) continue;
        Nef::SHalfedge_const_handle h = fc;
        Nef::SHalfedge_around_facet_const_circulator hc(h), he(hc);
        std::vector<VH> cycle;
        CGAL_For_all(hc, he) {
          cycle.push_back(hc->source()->source());
          vertices.push_back(hc->source()->source());
        }
        cycles[k].push_back(std::move(cycle));
      }
    // Vertex ids in exact lexicographic (x, y, z) order: the same on every run.
    std::sort(vertices.begin(), vertices.end(),
              [](VH x, VH y) { return CGAL::compare_xyz(x->point(), y->point()) == CGAL::SMALLER; });
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::unordered_map<const void*, int> vertex_id;  // lookups only, never iterated
    std::vector<Vec3> vertex_pos;
    vertex_id.reserve(vertices.size());
    for (VH v : vertices) {
      vertex_id.emplace(&*v, static_cast<int>(vertex_pos.size()));
      vertex_pos.push_back(to_vec_rounded(v->point()));
    }
    // Per facet: its cycles as ids; summarised (areas in one order, patches, boundary chains) as the
    // planar path does.
    std::vector<std::vector<std::vector<int>>> id_cycles(facets.size());
    for (std::size_t k = 0; k < facets.size(); ++k)
      for (const auto& cycle : cycles[k]) {
        std::vector<int> ids;
        for (VH v : cycle) ids.push_back(vertex_id.at(&*v));
        id_cycles[k].push_back(std::move(ids));
      }
    std::vector<std::array<double, 6>> facet_boxes;
    const std::vector<std::size_t> order = summarise_contact_facets(id_cycles, vertex_pos, out, facet_boxes);
    std::vector<HF> sorted_facets;
    for (const std::size_t k : order) sorted_facets.push_back(facets[k]);
    facets = std::move(sorted_facets);
    // Map the facets back to the input triangles (Nef merged coplanar ones): candidate and
    // facet boxes through box_intersection_d, then exact coplanarity; hits in candidate order.
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
    std::vector<Box> fboxes;
    fboxes.reserve(facets.size());
    for (std::size_t k = 0; k < facets.size(); ++k) {
      const auto& b = facet_boxes[k];
      fboxes.emplace_back(CGAL::Bbox_3(b[0], b[1], b[2], b[3], b[4], b[5]), k);
    }
    auto map_back = [&](const TriangleMesh& m, const std::vector<std::int32_t>& cands, std::vector<std::int32_t>& hits) {
      std::vector<Box> tboxes;
      tboxes.reserve(cands.size());
      for (std::size_t i = 0; i < cands.size(); ++i) {
        const auto& tri = m.triangles[cands[i]];
        CGAL::Bbox_3 b;  // empty
        for (int c = 0; c < 3; ++c) {
          const Vec3& p = m.vertices[tri[c]];
          b += CGAL::Bbox_3(p.x, p.y, p.z, p.x, p.y, p.z);
        }
        tboxes.emplace_back(b, i);
      }
      std::vector<char> hit(cands.size(), 0);
      std::vector<std::pair<std::size_t, std::size_t>> pairs;
      CGAL::box_intersection_d(tboxes.begin(), tboxes.end(), fboxes.begin(), fboxes.end(),
                               [&](const Box& t, const Box& f) { pairs.emplace_back(t.info(), f.info()); });
      std::sort(pairs.begin(), pairs.end());
      for (const auto& [i, k] : pairs) {
        if (hit[i]) continue;
        const auto& tri = m.triangles[cands[i]];
        const EK::Plane_3& plane = facets[k]->plane();
        if (plane.has_on(to_epoint(m.vertices[tri[0]])) && plane.has_on(to_epoint(m.vertices[tri[1]])) &&
            plane.has_on(to_epoint(m.vertices[tri[2]])))
          hit[i] = 1;
      }
      for (std::size_t i = 0; i < cands.size(); ++i)
        if (hit[i]) hits.push_back(cands[i]);
    };
    map_back(*zone.a, zone.candidates_a, out.triangles_a);
    map_back(*zone.b, zone.candidates_b, out.triangles_b);
    out.ok = true;
  } catch (const std::exception& e) {
    out.problem = std::string("Nef_polyhedron_3: ") + e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

ZoneClipComparison compare_zone_clips(const NefZone& zone) {
  ZoneClipComparison out;
  EMesh prism;
  make_prism(zone, prism);
  const TriangleMesh* sides[2] = {zone.a, zone.b};
  for (int k = 0; k < 2; ++k) {
    EMesh local, whole;
    std::string why;
    out.local_ok[k] = has_closed_edges(*sides[k]) && clip_zone_locally(*sides[k], prism, local, why);
    if (!out.local_ok[k] && out.problem.empty()) out.problem = why.empty() ? "a side is not closed" : why;
    if (!clip_whole(*sides[k], prism, whole, why)) {
      out.problem = why;
      continue;
    }
    out.faces_whole[k] = static_cast<std::int64_t>(whole.number_of_faces());
    out.volume_whole[k] = CGAL::to_double(PMP::volume(whole));
    out.area_whole[k] = CGAL::to_double(PMP::area(whole));
    if (!out.local_ok[k]) continue;
    out.faces_local[k] = static_cast<std::int64_t>(local.number_of_faces());
    out.volume_local[k] = CGAL::to_double(PMP::volume(local));
    out.area_local[k] = CGAL::to_double(PMP::area(local));
  }
  return out;
}

}  // namespace symhex::detail
