// The CGAL part of the decompose stage: the meridian arrangement refined by the columns'
// cuts and the core rim in one exact Arrangement_2 (Epeck), faces keyed and merged.
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "decompose/decompose_detail.h"
#include "symhex/core/error.h"

namespace symhex::detail {

namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using SegTraits = CGAL::Arr_segment_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegTraits, int>;
using Arr = CGAL::Arrangement_2<Traits>;

Vec2 to_vec(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

std::vector<Vec2> ccb_points(Arr::Ccb_halfedge_const_circulator circ) {
  std::vector<Vec2> pts;
  auto h = circ;
  do pts.push_back(to_vec(h->source()->point()));
  while (++h != circ);
  return pts;
}

/// A point strictly inside a bounded face (its outer ccb minus its holes).
bool interior_point(Arr::Face_const_handle f, Vec2& out) {
  std::vector<std::vector<Vec2>> loops{ccb_points(f->outer_ccb())};
  for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) loops.push_back(ccb_points(*h));
  const auto& outer = loops[0];
  // Candidate edges, longest first.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < outer.size(); ++i) order.push_back({-norm(outer[(i + 1) % outer.size()] - outer[i]), i});
  std::sort(order.begin(), order.end());
  for (std::size_t c = 0; c < order.size() && c < 16; ++c) {
    const std::size_t i = order[c].second;
    const Vec2 a = outer[i], b = outer[(i + 1) % outer.size()];
    const double len = norm(b - a);
    if (!(len > 0)) continue;
    const Vec2 m = (a + b) * 0.5, n{-(b.y - a.y) / len, (b.x - a.x) / len};  // left normal
    for (double d = 0.05 * len; d > 1e-7 * len; d *= 0.5) {
      const Vec2 p = m + n * d;
      if (point_in_loops(loops, p)) { out = p; return true; }
    }
  }
  return false;
}

}  // namespace

bool point_in_loops(const std::vector<std::vector<Vec2>>& loops, const Vec2& p) {
  bool in = false;
  for (const auto& L : loops)
    for (std::size_t i = 0, j = L.size() - 1; i < L.size(); j = i++) {
      const Vec2 a = L[i], b = L[j];
      if ((a.y > p.y) != (b.y > p.y)) {
        const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (p.x < x) in = !in;
      }
    }
  return in;
}

double loop_area(const std::vector<Vec2>& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) a += 0.5 * cross(loop[i], loop[(i + 1) % loop.size()]);
  return a;
}

std::vector<Vec2> edge_use_points(const CellGraph& g, const EdgeUse& use) {
  const CellEdge& e = g.edges[use.edge];
  std::vector<Vec2> pts{g.vertices[e.vertices[0]]};
  pts.insert(pts.end(), e.shape.begin(), e.shape.end());
  pts.push_back(g.vertices[e.vertices[1]]);
  if (use.reversed) std::reverse(pts.begin(), pts.end());
  return pts;
}

std::vector<Vec2> loop_points(const CellGraph& g, const std::vector<EdgeUse>& loop) {
  std::vector<Vec2> pts;
  for (const EdgeUse& u : loop) {
    auto p = edge_use_points(g, u);
    pts.insert(pts.end(), p.begin(), p.end() - 1);
  }
  return pts;
}

CellGraphBuild build_cell_graph(const MeridianArrangement& m, const std::vector<CutSegment>& cuts,
                                const std::function<FaceKey(const Vec2&)>& key_of, double feature_angle_rad,
                                double sliver_width) {
  const int E = static_cast<int>(m.edges.size());
  std::vector<Traits::Curve_2> curves;
  for (int i = 0; i < E; ++i) {
    const Vec2 a = m.vertices[m.edges[i].vertices[0]], b = m.vertices[m.edges[i].vertices[1]];
    if (a == b) continue;
    curves.emplace_back(SegTraits::Curve_2(Point(a.x, a.y), Point(b.x, b.y)), i);
  }
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    if (cuts[k].a == cuts[k].b) continue;
    curves.emplace_back(SegTraits::Curve_2(Point(cuts[k].a.x, cuts[k].a.y), Point(cuts[k].b.x, cuts[k].b.y)),
                        E + static_cast<int>(k));
  }
  Arr arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  auto labelled = [&](Arr::Halfedge_const_handle e) {
    for (auto it = e->curve().data().begin(); it != e->curve().data().end(); ++it)
      if (*it < E ? !m.edges[*it].labels.empty() || m.edges[*it].on_axis : !cuts[*it - E].labels.empty()) return true;
    return false;
  };
  auto face_keys = [&]() {
    std::map<Arr::Face_const_handle, FaceKey> keys;
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
      FaceKey k;
      Vec2 p;
      if (!f->is_unbounded() && interior_point(f, p)) k = key_of(p);
      keys[f] = k;
    }
    return keys;
  };
  // Remove unlabelled edges between faces of equal key (repeat: merging can expose more).
  for (int pass = 0; pass < 8; ++pass) {
    auto keys = face_keys();
    std::vector<Arr::Halfedge_handle> doomed;
    for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
      const FaceKey &k1 = keys[e->face()], &k2 = keys[e->twin()->face()];
      if (labelled(e) && !(k1.absorbs_labels && k2.absorbs_labels)) continue;
      if (k1 == k2) doomed.push_back(e);
    }
    if (doomed.empty()) break;
    for (auto e : doomed) arr.remove_edge(e);
  }
  auto keys = face_keys();
  for (auto& [f, k] : keys) {
    if (f->is_unbounded() || !k.may_be_sliver || k.component < 0) continue;
    std::vector<Vec2> outer = ccb_points(f->outer_ccb());
    double area = std::abs(loop_area(outer)), perimeter = 0;
    for (std::size_t i = 0; i < outer.size(); ++i) perimeter += norm(outer[(i + 1) % outer.size()] - outer[i]);
    if (area < sliver_width * 0.5 * perimeter) k.component = -1;
  }

  // Per arrangement edge: labels and role.
  struct EdgeInfo {
    std::vector<std::array<std::int32_t, 2>> labels;
    CellEdgeRole role = CellEdgeRole::kCut;
  };
  std::map<Arr::Halfedge_const_handle, EdgeInfo> info;  // keyed by the edge's canonical halfedge
  auto canon = [](Arr::Halfedge_const_handle h) { return std::min(h, Arr::Halfedge_const_handle(h->twin())); };
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    EdgeInfo in;
    bool axis = false, has_cut = false;
    CellEdgeRole cut_role = CellEdgeRole::kCut;
    for (auto it = e->curve().data().begin(); it != e->curve().data().end(); ++it) {
      if (*it < E) {
        for (const auto& l : m.edges[*it].labels) in.labels.push_back(l);
        axis = axis || m.edges[*it].on_axis;
      } else {
        const CellEdgeRole r = cuts[*it - E].role;
        for (const auto& l : cuts[*it - E].labels) in.labels.push_back(l);
        if (!has_cut || static_cast<int>(r) < static_cast<int>(cut_role)) cut_role = r;
        has_cut = true;
      }
    }
    std::sort(in.labels.begin(), in.labels.end());
    in.labels.erase(std::unique(in.labels.begin(), in.labels.end()), in.labels.end());
    std::set<std::int32_t> comps;
    for (const auto& l : in.labels) comps.insert(l[0]);
    if (axis) in.role = CellEdgeRole::kAxis;
    else if (comps.size() >= 2) in.role = CellEdgeRole::kInterface;
    else if (!comps.empty()) in.role = CellEdgeRole::kBoundary;
    else in.role = has_cut ? cut_role : CellEdgeRole::kCut;
    info[canon(e)] = in;
  }
  auto info_of = [&](Arr::Halfedge_const_handle h) -> const EdgeInfo& { return info.at(canon(h)); };

  // Only edges next to an emitted face matter.
  auto emitted = [&](Arr::Face_const_handle f) { return !f->is_unbounded() && keys[f].component >= 0; };
  auto used = [&](Arr::Halfedge_const_handle h) { return emitted(h->face()) || emitted(h->twin()->face()); };
  std::map<Arr::Vertex_const_handle, std::vector<Arr::Halfedge_const_handle>> out_edges;  // outgoing used halfedges
  for (auto e = arr.halfedges_begin(); e != arr.halfedges_end(); ++e)
    if (used(e)) out_edges[e->source()].push_back(e);
  // Deterministic order (the maps above are keyed by handles, i.e. by addresses): vertices
  // lexicographically by their point on a grid of q, then exactly; each vertex's halfedges by
  // their target's. The grid (far below the sliver width, far above rounding noise) keeps the
  // order when the input is turned or tilted: r = 90 and r = 90.00000000000001 are one column
  // of vertices, so the vertex, edge and region numbers, and every tie broken by them later,
  // do not depend on where the part lies.
  const double q = std::max(1e-3 * sliver_width, 1e-12);
  auto grid_key = [q](const Vec2& v) { return std::make_pair(std::llround(v.x / q), std::llround(v.y / q)); };
  auto point_less = [&](Arr::Vertex_const_handle a, Arr::Vertex_const_handle b) {
    const auto ka = grid_key(to_vec(a->point())), kb = grid_key(to_vec(b->point()));
    if (ka != kb) return ka < kb;
    return CGAL::compare_xy(a->point(), b->point()) == CGAL::SMALLER;
  };
  std::vector<Arr::Vertex_const_handle> vorder;
  for (auto& [v, hs] : out_edges) {
    vorder.push_back(v);
    std::sort(hs.begin(), hs.end(), [&](Arr::Halfedge_const_handle a, Arr::Halfedge_const_handle b) {
      return point_less(a->target(), b->target());
    });
  }
  std::sort(vorder.begin(), vorder.end(), point_less);
  auto is_break = [&](Arr::Vertex_const_handle v) {
    const auto& hs = out_edges[v];
    if (hs.size() != 2) return true;
    const EdgeInfo &a = info_of(hs[0]), &b = info_of(hs[1]);
    if (a.labels != b.labels || a.role != b.role) return true;
    const Vec2 p = to_vec(v->point());
    const Vec2 d1 = p - to_vec(hs[0]->target()->point()), d2 = to_vec(hs[1]->target()->point()) - p;
    const double turn = std::abs(std::atan2(cross(d1, d2), dot(d1, d2)));
    return turn > feature_angle_rad;
  };
  CellGraphBuild out;
  CellGraph& g = out.graph;
  std::map<Arr::Vertex_const_handle, std::int32_t> vid;
  std::map<Arr::Vertex_const_handle, bool> brk;
  for (auto v : vorder) brk[v] = is_break(v);
  auto vertex_id = [&](Arr::Vertex_const_handle v) {
    auto it = vid.find(v);
    if (it != vid.end()) return it->second;
    const auto id = static_cast<std::int32_t>(g.vertices.size());
    g.vertices.push_back(to_vec(v->point()));
    vid[v] = id;
    return id;
  };
  std::map<Arr::Halfedge_const_handle, EdgeUse> use_of;  // halfedge -> (cell edge, reversed)
  auto next_in_chain = [&](Arr::Halfedge_const_handle h) {  // continue past h's target (degree 2)
    const auto& hs = out_edges[h->target()];
    return hs[0]->twin() == h ? hs[1] : hs[0];
  };
  auto trace = [&](Arr::Halfedge_const_handle first) {
    std::vector<Arr::Halfedge_const_handle> path{first};
    while (!brk[path.back()->target()] && path.back()->target() != first->source()) path.push_back(next_in_chain(path.back()));
    CellEdge ce;
    ce.vertices = {vertex_id(first->source()), vertex_id(path.back()->target())};
    for (std::size_t i = 0; i + 1 < path.size(); ++i) ce.shape.push_back(to_vec(path[i]->target()->point()));
    ce.labels = info_of(first).labels;
    ce.role = info_of(first).role;
    const auto id = static_cast<std::int32_t>(g.edges.size());
    g.edges.push_back(ce);
    for (auto h : path) {
      use_of[h] = {id, false};
      use_of[h->twin()] = {id, true};
    }
  };
  for (auto v : vorder)
    if (brk[v])
      for (auto h : out_edges[v])
        if (!use_of.count(h)) trace(h);
  for (auto v : vorder)  // closed chains without a break vertex
    for (auto h : out_edges[v])
      if (!use_of.count(h)) {
        brk[v] = true;
        trace(h);
      }

  auto walk = [&](Arr::Ccb_halfedge_const_circulator circ) {
    // Start at a halfedge whose source is a chain end.
    auto start = circ;
    do {
      if (brk[start->source()]) break;
    } while (++start != circ);
    std::vector<EdgeUse> loop;
    auto h = start;
    do {
      const EdgeUse u = use_of.at(h);
      if (loop.empty() || loop.back().edge != u.edge || loop.back().reversed != u.reversed || brk[h->source()])
        loop.push_back(u);
    } while (++h != start);
    return loop;
  };
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (!emitted(f)) continue;
    CellRegion r;
    r.component = keys[f].component;
    r.loops.push_back(walk(f->outer_ccb()));
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) r.loops.push_back(walk(*h));
    for (const auto& L : r.loops) r.area += loop_area(loop_points(g, L));
    g.regions.push_back(std::move(r));
    out.region_keys.push_back(keys[f]);
  }
  // Regions in an order of their own (the faces' order is the arrangement's): each loop rotated
  // to start at its smallest edge use (every use starts at a break vertex), holes sorted, regions
  // by their outer loop's edge ids.
  auto use_less = [](const EdgeUse& a, const EdgeUse& b) { return std::make_pair(a.edge, a.reversed) < std::make_pair(b.edge, b.reversed); };
  for (CellRegion& r : g.regions) {
    for (auto& L : r.loops)
      if (!L.empty()) std::rotate(L.begin(), std::min_element(L.begin(), L.end(), use_less), L.end());
    if (r.loops.size() > 2)
      std::sort(r.loops.begin() + 1, r.loops.end(), [&](const auto& a, const auto& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), use_less);
      });
  }
  std::vector<std::size_t> perm(g.regions.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  auto outer_ids = [&](std::size_t i) {
    std::vector<std::int32_t> ids;
    for (const EdgeUse& u : g.regions[i].loops[0]) ids.push_back(u.edge);
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  std::vector<std::vector<std::int32_t>> ids(perm.size());
  for (std::size_t i = 0; i < perm.size(); ++i) ids[i] = outer_ids(i);
  std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  std::vector<CellRegion> regions;
  std::vector<FaceKey> region_keys;
  for (std::size_t i : perm) {
    regions.push_back(std::move(g.regions[i]));
    region_keys.push_back(out.region_keys[i]);
  }
  g.regions = std::move(regions);
  out.region_keys = std::move(region_keys);
  return out;
}

}  // namespace symhex::detail
