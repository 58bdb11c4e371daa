// The CGAL part of the meridian stage: snapped profiles and footprints in one exact
// Arrangement_2 (Epeck), footprints and overlap checks with Polygon_set_2.
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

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

/// Snaps the loops of different components onto each other within tol: vertices first,
/// then T-junctions, so coinciding pieces become bitwise identical segments.
void snap_profiles(std::vector<ComponentProfile>& profiles, double tol) {
  struct Ref { std::size_t p, l, i; };
  std::vector<Ref> refs;
  for (std::size_t p = 0; p < profiles.size(); ++p)
    for (std::size_t l = 0; l < profiles[p].loops.size(); ++l)
      for (std::size_t i = 0; i < profiles[p].loops[l].size(); ++i) refs.push_back({p, l, i});
  auto at = [&](const Ref& r) -> Vec2& { return profiles[r.p].loops[r.l][r.i]; };
  const double cell = 2 * tol;
  auto key = [&](std::int64_t x, std::int64_t y) { return x * 73856093LL ^ y * 19349663LL; };
  // 1. vertex clusters across components: the first vertex (lowest component) wins.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    Vec2& v = at(refs[k]);
    const std::int64_t cx = static_cast<std::int64_t>(std::floor(v.x / cell)), cy = static_cast<std::int64_t>(std::floor(v.y / cell));
    bool snapped = false;
    for (int dx = -1; dx <= 1 && !snapped; ++dx)
      for (int dy = -1; dy <= 1 && !snapped; ++dy) {
        auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (std::size_t o : it->second)
          if (refs[o].p != refs[k].p && norm(at(refs[o]) - v) <= tol) {
            v = at(refs[o]);
            snapped = true;
            break;
          }
      }
    if (!snapped) grid[key(cx, cy)].push_back(k);
  }
  // 2. T-junctions: a vertex of another component within tol of a segment's interior is inserted.
  std::vector<std::pair<Vec2, std::size_t>> all;  // point, component
  for (const Ref& r : refs) all.push_back({at(r), r.p});
  std::unordered_map<std::int64_t, std::vector<std::size_t>> vgrid;
  for (std::size_t k = 0; k < all.size(); ++k)
    vgrid[key(static_cast<std::int64_t>(std::floor(all[k].first.x / cell)), static_cast<std::int64_t>(std::floor(all[k].first.y / cell)))].push_back(k);
  for (std::size_t p = 0; p < profiles.size(); ++p)
    for (std::size_t l = 0; l < profiles[p].loops.size(); ++l) {
      auto& L = profiles[p].loops[l];
      auto& F = profiles[p].segment_faces[l];
      std::vector<Vec2> nl;
      std::vector<std::int32_t> nf;
      for (std::size_t i = 0; i < L.size(); ++i) {
        const Vec2 a = L[i], b = L[(i + 1) % L.size()];
        nl.push_back(a);
        nf.push_back(F[i]);
        const double len = norm(b - a);
        if (!(len > 0)) continue;
        const Vec2 d = (b - a) * (1.0 / len);
        std::vector<std::pair<double, Vec2>> ins;
        const std::int64_t x0 = static_cast<std::int64_t>(std::floor((std::min(a.x, b.x) - tol) / cell)),
                           x1 = static_cast<std::int64_t>(std::floor((std::max(a.x, b.x) + tol) / cell)),
                           y0 = static_cast<std::int64_t>(std::floor((std::min(a.y, b.y) - tol) / cell)),
                           y1 = static_cast<std::int64_t>(std::floor((std::max(a.y, b.y) + tol) / cell));
        if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4000000) continue;
        for (auto x = x0; x <= x1; ++x)
          for (auto y = y0; y <= y1; ++y) {
            auto it = vgrid.find(key(x, y));
            if (it == vgrid.end()) continue;
            for (std::size_t k : it->second) {
              if (all[k].second == p) continue;
              const Vec2 v = all[k].first;
              const double t = dot(v - a, d);
              if (t <= tol || t >= len - tol) continue;
              if (detail::point_segment_distance(v, a, b) <= tol) ins.push_back({t, v});
            }
          }
        std::sort(ins.begin(), ins.end(), [](const auto& u, const auto& w) { return u.first < w.first; });
        for (const auto& [t, v] : ins)
          if (!(nl.back() == v)) { nl.push_back(v); nf.push_back(F[i]); }
      }
      L = std::move(nl);
      F = std::move(nf);
    }
}

std::vector<Footprint> compute_footprints(const TriangleMesh& mesh, std::int32_t component, const CylindricalFrame& frame,
                                          const MeridianComponentInput& in, const Tolerance& tol) {
  std::vector<Polygon> tris;
  std::vector<std::int32_t> tri_face;
  const double min_area = tol.floor_abs() * tol.floor_abs() * 16;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::int32_t f = in.triangle_face[t];
    if (in.face_role[f] != MeridianFaceRole::kFootprint) continue;
    Vec2 q[3];
    for (int k = 0; k < 3; ++k) {
      Cylindrical c = frame.to_cylindrical(mesh.vertices[mesh.triangles[t][k]]);
      q[k] = {c.r, c.z};
    }
    const double a = 0.5 * cross(q[1] - q[0], q[2] - q[0]);
    if (std::abs(a) <= min_area) continue;
    Polygon poly;
    poly.push_back(to_point(q[0]));
    if (a > 0) { poly.push_back(to_point(q[1])); poly.push_back(to_point(q[2])); }
    else { poly.push_back(to_point(q[2])); poly.push_back(to_point(q[1])); }
    tris.push_back(poly);
    tri_face.push_back(f);
  }
  std::vector<Footprint> out;
  if (tris.empty()) return out;
  PolygonSet ps;
  ps.join(tris.begin(), tris.end());
  std::vector<PolygonWithHoles> pwh;
  ps.polygons_with_holes(std::back_inserter(pwh));
  for (const auto& p : pwh) {
    Footprint fp;
    fp.component = component;
    std::vector<Vec2> outer;
    for (auto v = p.outer_boundary().vertices_begin(); v != p.outer_boundary().vertices_end(); ++v) outer.push_back(to_vec(*v));
    fp.loops.push_back(outer);
    fp.area = CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) {
      std::vector<Vec2> hole;
      for (auto v = h->vertices_begin(); v != h->vertices_end(); ++v) hole.push_back(to_vec(*v));
      fp.loops.push_back(hole);
      fp.area += CGAL::to_double(h->area());
    }
    // Faces whose triangles fall in this footprint, and their orders.
    std::vector<std::int32_t> faces;
    for (std::size_t k = 0; k < tris.size(); ++k) {
      const Point c = CGAL::centroid(tris[k][0], tris[k][1], tris[k][2]);
      if (p.outer_boundary().bounded_side(c) != CGAL::ON_UNBOUNDED_SIDE) faces.push_back(tri_face[k]);
    }
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    fp.faces = faces;
    int order = 0;
    for (auto f : faces) {
      int o = in.face_order.empty() ? 1 : std::max(1, in.face_order[f]);
      order = std::gcd(order, o);
    }
    fp.order = std::max(order, 1);
    out.push_back(std::move(fp));
  }
  return out;
}

}  // namespace

MeridianArrangement build_meridian_arrangement(const Assembly& assembly, const Axis& axis,
                                               const std::vector<MeridianComponentInput>& inputs,
                                               const MeridianOptions& options) {
  if (inputs.size() != assembly.components.size())
    throw InternalError("build_meridian_arrangement: one input per component expected");
  const Tolerance tol(assembly.bbox(), options.tolerance);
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
      auto fps = compute_footprints(mesh, static_cast<std::int32_t>(c), frame, inputs[c], tol);
      out.footprints.insert(out.footprints.end(), fps.begin(), fps.end());
    }
  }
  out.interfaces = detail::find_axisymmetric_interfaces(out.profiles, out.chains, names, tol);

  // Snap coinciding pieces, then check that no two components overlap by more than the tolerance.
  snap_profiles(out.profiles, tol.contact_abs());
  std::vector<PolygonSet> sets(out.profiles.size());
  std::vector<BBox> boxes(out.profiles.size());
  for (std::size_t p = 0; p < out.profiles.size(); ++p) {
    if (out.profiles[p].loops.empty()) continue;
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

  // One exact arrangement of every profile segment and footprint boundary.
  struct Label { std::int32_t component, face; Vec2 a, b; bool on_axis; bool footprint; };
  std::vector<Label> labels;
  std::vector<Traits::Curve_2> curves;
  for (const auto& p : out.profiles)
    for (std::size_t l = 0; l < p.loops.size(); ++l) {
      const auto& L = p.loops[l];
      for (std::size_t i = 0; i < L.size(); ++i) {
        const Vec2 a = L[i], b = L[(i + 1) % L.size()];
        if (a == b) continue;
        const std::int32_t face = p.segment_faces[l][i];
        labels.push_back({p.component, face, a, b, face < 0, false});
        curves.emplace_back(SegTraits::Curve_2(to_point(a), to_point(b)), static_cast<int>(labels.size() - 1));
      }
    }
  for (std::size_t f = 0; f < out.footprints.size(); ++f)
    for (const auto& L : out.footprints[f].loops)
      for (std::size_t i = 0; i < L.size(); ++i) {
        const Vec2 a = L[i], b = L[(i + 1) % L.size()];
        if (a == b) continue;
        labels.push_back({out.footprints[f].component, -2 - static_cast<std::int32_t>(f), a, b, false, true});
        curves.emplace_back(SegTraits::Curve_2(to_point(a), to_point(b)), static_cast<int>(labels.size() - 1));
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
      if (L.footprint) continue;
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
    std::vector<std::int32_t> inside;
    auto visit = [&](Arr::Ccb_halfedge_const_circulator circ) {
      std::vector<std::int32_t> loop;
      auto h = circ;
      do {
        loop.push_back(vid[h->source()]);
        const Vec2 s = to_vec(h->source()->point()), t = to_vec(h->target()->point());
        for (auto it = h->curve().data().begin(); it != h->curve().data().end(); ++it) {
          const Label& L = labels[*it];
          if (!L.footprint && dot(t - s, L.b - L.a) > 0) inside.push_back(L.component);
        }
      } while (++h != circ);
      return loop;
    };
    region.loops.push_back(visit(f->outer_ccb()));
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) region.loops.push_back(visit(*h));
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
  return out;
}

}  // namespace symhex
