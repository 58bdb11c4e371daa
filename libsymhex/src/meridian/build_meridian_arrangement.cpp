// The CGAL part of the meridian stage: snapped profiles and footprints in one exact
// Arrangement_2 (Epeck) and overlap checks with Polygon_set_2 (footprints: compute_footprints.cpp).
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <tuple>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "meridian/compute_footprints.h"
#include "meridian/mesh_adjacency.h"
#include "meridian/profile_chains.h"
#include "symhex/core/error.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using SegTraits = CGAL::Arr_segment_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegTraits, int>;
using Arr = CGAL::Arrangement_2<Traits>;
using PolygonSet = CGAL::Polygon_set_2<K>;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;

const char* to_string(InterfaceMatch m) {
  switch (m) {
    case InterfaceMatch::kExactMatch: return "exact-match";
    case InterfaceMatch::kEngulfed: return "engulfed";
    case InterfaceMatch::kOverlap: return "overlap";
  }
  return "?";
}

const char* to_string(CornerType t) {
  switch (t) {
    case CornerType::kEnd: return "end";
    case CornerType::kSide: return "side";
    case CornerType::kCorner: return "corner";
    case CornerType::kReversal: return "reversal";
  }
  return "?";
}

MeridianComponentInput make_revolution_input(const TriangleMesh& mesh, double sharp_angle_rad) {
  MeridianComponentInput in;
  const auto nb = detail::build_triangle_neighbours(mesh);
  in.triangle_face.assign(mesh.triangles.size(), -1);
  std::int32_t faces = 0;
  for (std::size_t s = 0; s < mesh.triangles.size(); ++s) {
    if (in.triangle_face[s] >= 0) continue;
    std::vector<std::int32_t> stack{static_cast<std::int32_t>(s)};
    in.triangle_face[s] = faces;
    while (!stack.empty()) {
      std::int32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        std::int32_t o = nb[t][k];
        if (o >= 0 && in.triangle_face[o] < 0 && detail::dihedral_angle(mesh, t, o) <= sharp_angle_rad) {
          in.triangle_face[o] = faces;
          stack.push_back(o);
        }
      }
    }
    ++faces;
  }
  in.face_role.assign(faces, MeridianFaceRole::kRevolution);
  in.face_order.assign(faces, 0);
  return in;
}

namespace {

Point to_point(const Vec2& p) { return Point(p.x, p.y); }
Vec2 to_vec(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

double polygon_set_area(const PolygonSet& ps) {
  std::vector<PolygonWithHoles> pwh;
  ps.polygons_with_holes(std::back_inserter(pwh));
  double a = 0;
  for (const auto& p : pwh) {
    a += CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a += CGAL::to_double(h->area());
  }
  return a;
}

PolygonSet profile_polygon_set(const ComponentProfile& p) {
  PolygonSet outer, holes;
  for (const auto& L : p.loops) {
    Polygon poly;
    for (const Vec2& v : L) poly.push_back(to_point(v));
    if (!poly.is_simple()) continue;
    if (poly.orientation() == CGAL::COUNTERCLOCKWISE) outer.join(poly);
    else {
      poly.reverse_orientation();
      holes.join(poly);
    }
  }
  outer.difference(holes);
  return outer;
}

/// A polyline of the arrangement: a closed profile loop, an open chain of a component whose
/// profile is incomplete, or a footprint loop. Snapping works across different groups.
struct Polyline {
  std::vector<Vec2> pts;
  std::vector<std::int32_t> seg_face;  // face per segment (-1 on the axis)
  bool closed = true;
  std::int32_t group = 0;
  std::int32_t component = -1;
  std::int32_t footprint = -1;  // footprint index, -1 for profiles and chains
};

/// Snaps polylines of different groups onto each other within tol: vertices first, then
/// T-junctions, so coinciding pieces become bitwise identical segments.
void snap_polylines(std::vector<Polyline>& lines, double tol) {
  struct Ref { std::size_t l, i; };
  std::vector<Ref> refs;
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t i = 0; i < lines[l].pts.size(); ++i) refs.push_back({l, i});
  auto at = [&](const Ref& r) -> Vec2& { return lines[r.l].pts[r.i]; };
  // Ends of open chains also join chains of their own component (they meet at a circle).
  auto is_end = [&](const Ref& r) { return !lines[r.l].closed && (r.i == 0 || r.i + 1 == lines[r.l].pts.size()); };
  const double cell = 2 * tol;
  auto key = [&](std::int64_t x, std::int64_t y) { return x * 73856093LL ^ y * 19349663LL; };
  auto cx_of = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
  // 1. vertex clusters across groups: the first vertex (lowest polyline) wins.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    Vec2& v = at(refs[k]);
    const std::int64_t cx = cx_of(v.x), cy = cx_of(v.y);
    bool snapped = false;
    for (int dx = -1; dx <= 1 && !snapped; ++dx)
      for (int dy = -1; dy <= 1 && !snapped; ++dy) {
        auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (std::size_t o : it->second)
          if ((lines[refs[o].l].group != lines[refs[k].l].group || (is_end(refs[o]) && is_end(refs[k]))) &&
              norm(at(refs[o]) - v) <= tol) {
            v = at(refs[o]);
            snapped = true;
            break;
          }
      }
    if (!snapped) grid[key(cx, cy)].push_back(k);
  }
  // 2. T-junctions: a vertex of another group within tol of a segment's interior is inserted.
  std::vector<std::pair<Vec2, std::int32_t>> all;  // point, group
  for (const Ref& r : refs) all.push_back({at(r), lines[r.l].group});
  std::unordered_map<std::int64_t, std::vector<std::size_t>> vgrid;
  for (std::size_t k = 0; k < all.size(); ++k) vgrid[key(cx_of(all[k].first.x), cx_of(all[k].first.y))].push_back(k);
  for (auto& line : lines) {
    const auto& L = line.pts;
    const std::size_t nseg = line.closed ? L.size() : (L.empty() ? 0 : L.size() - 1);
    std::vector<Vec2> nl;
    std::vector<std::int32_t> nf;
    for (std::size_t i = 0; i < nseg; ++i) {
      const Vec2 a = L[i], b = L[(i + 1) % L.size()];
      nl.push_back(a);
      nf.push_back(line.seg_face[i]);
      const double len = norm(b - a);
      if (!(len > 0)) continue;
      const Vec2 d = (b - a) * (1.0 / len);
      std::vector<std::pair<double, Vec2>> ins;
      const std::int64_t x0 = cx_of(std::min(a.x, b.x) - tol), x1 = cx_of(std::max(a.x, b.x) + tol),
                         y0 = cx_of(std::min(a.y, b.y) - tol), y1 = cx_of(std::max(a.y, b.y) + tol);
      if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4000000) continue;
      for (auto x = x0; x <= x1; ++x)
        for (auto y = y0; y <= y1; ++y) {
          auto it = vgrid.find(key(x, y));
          if (it == vgrid.end()) continue;
          for (std::size_t k : it->second) {
            if (all[k].second == line.group) continue;
            const Vec2 v = all[k].first;
            const double t = dot(v - a, d);
            if (t <= tol || t >= len - tol) continue;
            if (detail::point_segment_distance(v, a, b) <= tol) ins.push_back({t, v});
          }
        }
      std::sort(ins.begin(), ins.end(), [](const auto& u, const auto& w) { return u.first < w.first; });
      for (const auto& [t, v] : ins)
        if (!(nl.back() == v)) { nl.push_back(v); nf.push_back(line.seg_face[i]); }
    }
    if (!line.closed && !L.empty()) nl.push_back(L.back());
    line.pts = std::move(nl);
    line.seg_face = std::move(nf);
  }
}

// Vertices, edges and regions in an order that depends on where they are, not on the
// arrangement's construction (CGAL's sweep orders its events by exact coordinates, so rounding
// noise of 1e-14 in r, z, as a turned or tilted copy of the same input has, swaps vertices of
// equal z and with them region and cell numbers, and every later choice that breaks ties by
// index: interval assignment, the mesh). Vertices by (z, r) on a grid of `q` (far below the
// snapping tolerance, far above rounding noise), then exactly; edges by their vertex pair;
// each loop rotated to start at its smallest vertex (orientation kept), holes by that vertex,
// regions by their outer loop.
void order_canonically(MeridianArrangement& out, double q) {
  const std::size_t nv = out.vertices.size();
  std::vector<std::int32_t> order(nv);
  for (std::size_t i = 0; i < nv; ++i) order[i] = static_cast<std::int32_t>(i);
  auto key = [&](std::int32_t i) {
    const Vec2 v = out.vertices[i];
    return std::make_tuple(std::llround(v.y / q), std::llround(v.x / q), v.y, v.x, i);
  };
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
  std::vector<std::int32_t> new_id(nv);
  std::vector<Vec2> vertices(nv);
  for (std::size_t k = 0; k < nv; ++k) {
    new_id[order[k]] = static_cast<std::int32_t>(k);
    vertices[k] = out.vertices[order[k]];
  }
  out.vertices = std::move(vertices);
  for (auto& e : out.edges)
    for (auto& v : e.vertices) v = new_id[v];
  std::stable_sort(out.edges.begin(), out.edges.end(), [](const MeridianEdge& a, const MeridianEdge& b) {
    return std::minmax(a.vertices[0], a.vertices[1]) < std::minmax(b.vertices[0], b.vertices[1]);
  });
  for (auto& r : out.regions) {
    for (auto& loop : r.loops) {
      for (auto& v : loop) v = new_id[v];
      if (!loop.empty()) std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
    }
    if (r.loops.size() > 2)
      std::sort(r.loops.begin() + 1, r.loops.end(), [](const auto& a, const auto& b) { return a < b; });
  }
  std::stable_sort(out.regions.begin(), out.regions.end(), [](const MeridianRegion& a, const MeridianRegion& b) {
    return a.loops < b.loops;
  });
}

}  // namespace

MeridianArrangement build_meridian_arrangement(const Assembly& assembly, const Axis& axis,
                                               const std::vector<MeridianComponentInput>& inputs,
                                               const MeridianOptions& options) {
  if (inputs.size() != assembly.components.size())
    throw InternalError("build_meridian_arrangement: one input per component expected");
  const Tolerance tol = make_axis_tolerance(assembly, axis, options.tolerance);
  const CylindricalFrame frame(axis);
  MeridianArrangement out;
  out.tolerance_abs = tol.contact_abs();
  std::vector<std::string> names;
  for (const auto& c : assembly.components) names.push_back(c.name);

  for (std::size_t c = 0; c < assembly.components.size(); ++c) {
    const auto& mesh = assembly.components[c].mesh;
    auto chains = detail::extract_profile_chains(mesh, static_cast<std::int32_t>(c), frame, inputs[c], tol,
                                                 options.simplify_factor);
    const bool all_rev = std::all_of(inputs[c].face_role.begin(), inputs[c].face_role.end(),
                                     [](MeridianFaceRole r) { return r == MeridianFaceRole::kRevolution; });
    out.profiles.push_back(detail::assemble_component_profile(chains, static_cast<std::int32_t>(c), all_rev, tol));
    out.chains.insert(out.chains.end(), chains.begin(), chains.end());
    if (options.compute_footprints && !all_rev) {
      auto fps = options.footprint_method == FootprintMethod::kJoin
                     ? detail::compute_footprints_by_join(mesh, static_cast<std::int32_t>(c), frame, inputs[c], tol)
                     : detail::compute_footprints(mesh, static_cast<std::int32_t>(c), frame, inputs[c], tol);
      // Cyclic faces on a surface of revolution (a gear's web and rim faces) close the
      // component's material region with the footprints: their images outside the footprints.
      const auto envelope = options.envelope_chains
                                ? detail::extract_envelope_chains(mesh, static_cast<std::int32_t>(c), frame, inputs[c],
                                                                  fps, chains, tol, options.simplify_factor)
                                : std::vector<ProfileChain>{};
      out.chains.insert(out.chains.end(), envelope.begin(), envelope.end());
      out.footprints.insert(out.footprints.end(), fps.begin(), fps.end());
    }
  }
  std::vector<ProfileChain> revolution_chains;
  for (const auto& c : out.chains)
    if (!c.envelope) revolution_chains.push_back(c);
  out.interfaces =
      detail::find_axisymmetric_interfaces(out.profiles, revolution_chains, names, tol, &out.near_contacts);

  // Snap coinciding pieces (profiles, chains of incomplete profiles, footprints), then check
  // that no two components overlap by more than the tolerance.
  std::vector<Polyline> lines;
  for (const auto& p : out.profiles) {
    if (!p.loops.empty() && p.problem.empty()) {
      for (std::size_t l = 0; l < p.loops.size(); ++l)
        lines.push_back({p.loops[l], p.segment_faces[l], true, p.component, p.component, -1});
    } else {
      for (const auto& c : out.chains)
        if (c.component == p.component && c.points.size() >= 2)
          lines.push_back({c.points, std::vector<std::int32_t>(c.points.size() - 1, c.face), false, p.component,
                           p.component, -1});
      // The chains' closing segments on the axis (loops traced, but the component has cyclic or
      // non-axisymmetric faces): without them a shaft with a keyway or a cross hole has no
      // region but its footprints'.
      for (std::size_t l = 0; l < p.loops.size() && l < p.segment_faces.size(); ++l)
        for (std::size_t i = 0; i < p.loops[l].size() && i < p.segment_faces[l].size(); ++i) {
          const Vec2 a = p.loops[l][i], b = p.loops[l][(i + 1) % p.loops[l].size()];
          if (p.segment_faces[l][i] == -1 && a.x == 0 && b.x == 0 && a.y != b.y)
            lines.push_back({{a, b}, {-1}, false, p.component, p.component, -1});
        }
    }
  }
  for (std::size_t f = 0; f < out.footprints.size(); ++f)
    for (const auto& L : out.footprints[f].loops)
      lines.push_back({L, std::vector<std::int32_t>(L.size(), -2), true, -1 - static_cast<std::int32_t>(f),
                       out.footprints[f].component, static_cast<std::int32_t>(f)});
  snap_polylines(lines, tol.contact_abs());
  // Write the snapped loops back into the complete profiles.
  for (auto& p : out.profiles) {
    if (p.loops.empty() || !p.problem.empty()) continue;
    std::size_t l = 0;
    for (const auto& line : lines)
      if (line.closed && line.footprint < 0 && line.component == p.component && l < p.loops.size()) {
        p.loops[l] = line.pts;
        p.segment_faces[l] = line.seg_face;
        ++l;
      }
  }
  std::vector<PolygonSet> sets(out.profiles.size());
  std::vector<BBox> boxes(out.profiles.size());
  for (std::size_t p = 0; p < out.profiles.size(); ++p) {
    if (out.profiles[p].loops.empty() || !out.profiles[p].problem.empty()) continue;
    sets[p] = profile_polygon_set(out.profiles[p]);
    for (const auto& L : out.profiles[p].loops)
      for (const Vec2& v : L) boxes[p].extend({v.x, v.y, 0});
  }
  for (std::size_t i = 0; i < sets.size(); ++i)
    for (std::size_t j = i + 1; j < sets.size(); ++j) {
      if (boxes[i].empty() || boxes[j].empty()) continue;
      if (boxes[i].max.x < boxes[j].min.x || boxes[j].max.x < boxes[i].min.x || boxes[i].max.y < boxes[j].min.y ||
          boxes[j].max.y < boxes[i].min.y)
        continue;
      PolygonSet inter = sets[i];
      inter.intersection(sets[j]);
      const double area = polygon_set_area(inter);
      double perimeter = 0;
      for (const auto& L : out.profiles[i].loops)
        for (std::size_t k = 0; k < L.size(); ++k) perimeter += norm(L[(k + 1) % L.size()] - L[k]);
      if (area > tol.contact_abs() * perimeter) {
        std::vector<PolygonWithHoles> pwh;
        inter.polygons_with_holes(std::back_inserter(pwh));
        Vec2 w = to_vec(*pwh.front().outer_boundary().vertices_begin());
        double depth = std::sqrt(area);
        std::ostringstream msg;
        msg << "components '" << names[i] << "' and '" << names[j] << "' interpenetrate: overlap of (r, z) area "
            << area << " (about " << depth << " deep, contact tolerance " << tol.contact_abs()
            << ") with a witness point at (r, z) = (" << w.x << ", " << w.y << ")";
        throw GeometryError(msg.str());
      }
    }

  // One exact arrangement of every profile segment, chain and footprint boundary.
  struct Label { std::int32_t component, face; Vec2 a, b; bool on_axis; std::int32_t footprint; };
  std::vector<Label> labels;
  std::vector<Traits::Curve_2> curves;
  for (const auto& line : lines) {
    const auto& L = line.pts;
    const std::size_t nseg = line.closed ? L.size() : L.size() - 1;
    for (std::size_t i = 0; i < nseg; ++i) {
      const Vec2 a = L[i], b = L[(i + 1) % L.size()];
      if (a == b) continue;
      const std::int32_t face = line.seg_face[i];
      labels.push_back({line.component, face, a, b, line.footprint < 0 && face < 0, line.footprint});
      curves.emplace_back(SegTraits::Curve_2(to_point(a), to_point(b)), static_cast<int>(labels.size() - 1));
    }
  }
  Arr arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  std::map<Arr::Vertex_const_handle, std::int32_t> vid;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    vid[v] = static_cast<std::int32_t>(out.vertices.size());
    out.vertices.push_back(to_vec(v->point()));
  }
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    MeridianEdge me;
    me.vertices = {vid[e->source()], vid[e->target()]};
    bool axis = true;
    for (auto it = e->curve().data().begin(); it != e->curve().data().end(); ++it) {
      const Label& L = labels[*it];
      if (L.footprint >= 0) continue;
      me.labels.push_back({L.component, L.face});
      axis = axis && L.on_axis;
    }
    me.on_axis = axis && !me.labels.empty();
    std::sort(me.labels.begin(), me.labels.end());
    me.labels.erase(std::unique(me.labels.begin(), me.labels.end()), me.labels.end());
    out.edges.push_back(std::move(me));
  }
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->is_unbounded()) continue;
    MeridianRegion region;
    std::vector<std::int32_t> inside, in_footprint;
    auto visit = [&](Arr::Ccb_halfedge_const_circulator circ) {
      std::vector<std::int32_t> loop;
      auto h = circ;
      do {
        loop.push_back(vid[h->source()]);
        const Vec2 s = to_vec(h->source()->point()), t = to_vec(h->target()->point());
        for (auto it = h->curve().data().begin(); it != h->curve().data().end(); ++it) {
          const Label& L = labels[*it];
          if (dot(t - s, L.b - L.a) <= 0) continue;
          if (L.footprint < 0) inside.push_back(L.component);
          else in_footprint.push_back(L.footprint);
        }
      } while (++h != circ);
      return loop;
    };
    region.loops.push_back(visit(f->outer_ccb()));
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) region.loops.push_back(visit(*h));
    std::sort(inside.begin(), inside.end());
    inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
    std::sort(in_footprint.begin(), in_footprint.end());
    in_footprint.erase(std::unique(in_footprint.begin(), in_footprint.end()), in_footprint.end());
    region.footprints = in_footprint;
    if (inside.empty())
      for (std::int32_t f : in_footprint) inside.push_back(out.footprints[f].component);
    std::sort(inside.begin(), inside.end());
    inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
    region.component = inside.size() == 1 ? inside[0] : -1;
    double a = 0;
    for (const auto& loop : region.loops)
      for (std::size_t i = 0; i < loop.size(); ++i)
        a += 0.5 * cross(out.vertices[loop[i]], out.vertices[loop[(i + 1) % loop.size()]]);
    region.area = a;
    out.regions.push_back(std::move(region));
  }
  order_canonically(out, 1e-3 * std::max(out.tolerance_abs, tol.floor_abs()));
  return out;
}

}  // namespace symhex
