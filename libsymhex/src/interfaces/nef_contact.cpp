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
namespace PMP = CGAL::Polygon_mesh_processing;

EK::Point_3 to_epoint(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 to_vec(const EK::Point_3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

void to_emesh(const TriangleMesh& m, EMesh& out) {
  std::vector<EMesh::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const Vec3& p : m.vertices) v.push_back(out.add_vertex(to_epoint(p)));
  for (const auto& t : m.triangles) out.add_face(v[t[0]], v[t[1]], v[t[2]]);
}

// The convex prism over the base polygon (CCW about e_z) between z0 and z1.
void make_prism(const NefZone& zone, EMesh& out) {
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
  const std::size_t n = base.size();
  std::vector<EMesh::Vertex_index> lo, hi;
  for (const Vec2& p : base) lo.push_back(out.add_vertex(to_epoint(at(p, zone.z0))));
  for (const Vec2& p : base) hi.push_back(out.add_vertex(to_epoint(at(p, zone.z1))));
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

bool clip_to_zone(const TriangleMesh& m, const NefZone& zone, EMesh& out, std::string& problem) {
  to_emesh(m, out);
  if (!CGAL::is_closed(out)) {
    problem = "a side is not a closed manifold surface";
    return false;
  }
  EMesh prism;
  make_prism(zone, prism);
  try {
    if (!PMP::clip(out, prism, CGAL::parameters::clip_volume(true), CGAL::parameters::do_not_modify(true))) {
      problem = "PMP::clip failed";
      return false;
    }
  } catch (const std::exception& e) {
    problem = std::string("PMP::clip: ") + e.what();
    return false;
  }
  return true;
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
using Vertex = EMesh::Vertex_index;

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
  EMesh ma, mb;
  if (!clip_to_zone(*zone.a, zone, ma, out.problem) || !clip_to_zone(*zone.b, zone, mb, out.problem)) return out;
  out.clipped_facets = static_cast<std::int64_t>(ma.number_of_faces() + mb.number_of_faces());
  out.input_facets = out.clipped_facets;
  if (ma.number_of_faces() == 0 || mb.number_of_faces() == 0) {
    out.ok = true;
    return out;
  }
  try {
    EMesh pa, pb;
    if (zone.merge_coplanar) {
      ma.collect_garbage();  // PMP::clip leaves removed elements: indices must be 0..n-1
      mb.collect_garbage();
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
      vertex_pos.push_back(to_vec(v->point()));
    }
    // Per facet: its cycles as ids, each started at its smallest id (orientation kept), and the
    // facets sorted by their cycles, so areas are summed in one order.
    std::vector<std::vector<std::vector<int>>> id_cycles(facets.size());
    for (std::size_t k = 0; k < facets.size(); ++k) {
      for (const auto& cycle : cycles[k]) {
        std::vector<int> ids;
        for (VH v : cycle) ids.push_back(vertex_id.at(&*v));
        std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
        id_cycles[k].push_back(std::move(ids));
      }
      std::sort(id_cycles[k].begin(), id_cycles[k].end());
    }
    std::vector<std::size_t> order(facets.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return id_cycles[x] < id_cycles[y]; });
    // Edges of the 2D part (as sorted id pairs): how many facets use each, and which.
    std::map<std::pair<int, int>, std::vector<int>> edge_facets;
    std::vector<std::array<double, 6>> facet_boxes(facets.size());
    std::vector<HF> sorted_facets;
    for (std::size_t rank = 0; rank < order.size(); ++rank) {
      const std::size_t k = order[rank];
      sorted_facets.push_back(facets[k]);
      Vec3 area_vec{0, 0, 0};
      std::array<double, 6> box{1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      for (const auto& ids : id_cycles[k]) {
        for (std::size_t i = 0; i < ids.size(); ++i) {
          const int u = ids[i], v = ids[(i + 1) % ids.size()];
          edge_facets[std::minmax(u, v)].push_back(static_cast<int>(rank));
          const Vec3& p = vertex_pos[u];
          area_vec += cross(p, vertex_pos[v]);
          for (int c = 0; c < 3; ++c) {
            box[c] = std::min(box[c], p[c]);
            box[c + 3] = std::max(box[c + 3], p[c]);
          }
        }
      }
      out.area += 0.5 * norm(area_vec);
      facet_boxes[rank] = box;
    }
    facets = std::move(sorted_facets);
    UnionFind patches(static_cast<int>(facets.size()));
    std::vector<std::pair<int, int>> boundary;  // edges used by one facet, in id order
    for (const auto& [e, fs] : edge_facets) {
      for (std::size_t i = 1; i < fs.size(); ++i) patches.unite(fs[0], fs[i]);
      if (fs.size() == 1) boundary.push_back(e);
    }
    std::vector<int> roots;
    for (std::size_t k = 0; k < facets.size(); ++k) roots.push_back(patches.find(static_cast<int>(k)));
    std::sort(roots.begin(), roots.end());
    out.patches = static_cast<int>(std::unique(roots.begin(), roots.end()) - roots.begin());
    for (const SegmentChain& c : chain_segments(boundary)) {
      std::vector<Vec3> line;
      for (int v : c.vertices) line.push_back(vertex_pos[v]);
      out.polylines.push_back(std::move(line));
      out.closed.push_back(c.closed);
    }
    out.loops = static_cast<int>(out.polylines.size());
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

}  // namespace symhex::detail
