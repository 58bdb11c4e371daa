// The cell graph quad-meshed once: graph -> QuadMeshInput (merged curves, forced mapped
// segments and bands), the quality fallback of the axisymmetric slice, maps back.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "sweep_detail_profile.h"
#include "sweep/place_band_cap_nodes.h"
#include "symhex/core/error.h"
#include "symhex/quadmesh/measure_quad_quality.h"

namespace symhex::detail {

std::vector<std::uint32_t> ProfileMesh::run_nodes(const CellGraph& g, const std::vector<EdgeUse>& run,
                                                  const std::string& what) const {
  std::vector<std::uint32_t> out;
  std::size_t k = 0;
  while (k < run.size()) {
    const EdgeUse& u = run[k];
    const int c = edge_curve[u.edge];
    if (c < 0) throw GeometryError(what + ": an edge of it is not meshed");
    const bool fwd = (edge_forward[u.edge] != 0) != u.reversed;
    const Curve& cv = input.curves[c];
    const std::int32_t v0 = use_start(g, u);
    const int p0 = point_of_vertex[v0];
    if (p0 != (fwd ? cv.start : cv.end))
      throw GeometryError(what + ": a side starts inside a curve of the profile mesh");
    std::vector<std::uint32_t> nodes = result.curve_nodes[c];
    if (!fwd) std::reverse(nodes.begin(), nodes.end());
    if (out.empty()) out = nodes;
    else out.insert(out.end(), nodes.begin() + 1, nodes.end());
    // Skip the uses of the same curve.
    const int p_end = fwd ? cv.end : cv.start;
    ++k;
    std::size_t guard = 0;
    while (k < run.size() && point_of_vertex[use_start(g, run[k])] != p_end && ++guard < run.size()) {
      if (edge_curve[run[k].edge] != c) throw GeometryError(what + ": a side ends inside a curve of the profile mesh");
      ++k;
    }
    if (k == run.size() && point_of_vertex[use_end(g, run.back())] != p_end)
      throw GeometryError(what + ": a side ends inside a curve of the profile mesh");
  }
  return out;
}

std::array<bool, 2> find_free_linking_sides(const CellGraph& g, const Column& col) {
  // Per edge: the material regions using it.
  std::vector<int> users(g.edges.size(), 0);
  for (const CellRegion& r : g.regions) {
    if (r.component < 0) continue;
    for (const auto& loop : r.loops)
      for (const EdgeUse& u : loop)
        if (u.edge >= 0 && u.edge < static_cast<std::int32_t>(users.size())) ++users[u.edge];
  }
  const int ns = static_cast<int>(col.substrip_lines.size()) + 1;
  std::array<bool, 2> out{false, false};
  for (int end = 0; end < 2; ++end) {
    // The sub-strip at that end (axial: sub-strip 0 at s = 0; radial: sub-strips run against s).
    const int sub = (end == 0) != col.radial_strip ? 0 : ns - 1;
    const int side = end == 0 ? 3 : 1;
    bool any = false, free = true;
    for (const ColumnSegment& s : col.segments) {
      if (s.substrip != sub) continue;
      for (const EdgeUse& u : s.sides[side]) {
        any = true;
        if (u.edge < 0 || u.edge >= static_cast<std::int32_t>(users.size()) || users[u.edge] != 1) free = false;
      }
    }
    out[end] = any && free;
  }
  return out;
}

namespace {

bool cell_is_profiled(const Emr& emr, const CellRegion& r) {
  if (r.component < 0 || r.cell < 0 || r.cell >= static_cast<std::int32_t>(emr.cells.size())) return false;
  const CellKind k = emr.cells[r.cell].kind;
  return k == CellKind::kRevolve || k == CellKind::kSector || k == CellKind::kTransition;
}

// Direction of an edge at one of its ends, pointing away from that end.
Vec2 edge_direction(const CellGraph& g, std::int32_t e, bool at_start) {
  const CellEdge& E = g.edges[e];
  const Vec2 a = g.vertices[E.vertices[0]], b = g.vertices[E.vertices[1]];
  if (at_start) return (E.shape.empty() ? b : E.shape.front()) - a;
  return (E.shape.empty() ? a : E.shape.back()) - b;
}

}  // namespace

ProfileMesh mesh_cell_graph(const Assembly& assembly, const Emr& emr, const ProfileMeshOptions& options) {
  const CellGraph& g = emr.graph;
  ProfileMesh pm;
  const std::size_t nv = g.vertices.size(), ne = g.edges.size(), nr = g.regions.size();
  pm.region_meshed.assign(nr, 0);
  pm.edge_curve.assign(ne, -1);
  pm.edge_forward.assign(ne, 1);
  pm.point_of_vertex.assign(nv, -1);
  pm.region_quads.assign(nr, {});
  for (std::size_t r = 0; r < nr; ++r) pm.region_meshed[r] = cell_is_profiled(emr, g.regions[r]);

  // Edges used by meshed regions, and vertices that must stay curve ends.
  std::vector<char> used(ne, 0), protect(nv, 0);
  for (std::size_t r = 0; r < nr; ++r)
    if (pm.region_meshed[r])
      for (const auto& loop : g.regions[r].loops)
        for (const EdgeUse& u : loop) used[u.edge] = 1;
  auto protect_sides = [&](const std::array<std::vector<EdgeUse>, 4>& sides) {
    for (const auto& s : sides)
      if (!s.empty()) {
        protect[use_start(g, s.front())] = 1;
        protect[use_end(g, s.back())] = 1;
      }
  };
  for (const Column& c : emr.columns)
    for (const ColumnSegment& s : c.segments) protect_sides(s.sides);
  for (const TransitionBand& b : emr.transitions) protect_sides(b.sides);
  // Core rims: their ends stay curve ends (the core's layers are the rim's nodes).
  for (std::size_t r = 0; r < nr; ++r) {
    const CellRegion& R = g.regions[r];
    if (R.cell < 0 || R.cell >= static_cast<std::int32_t>(emr.cells.size()) || emr.cells[R.cell].kind != CellKind::kCore)
      continue;
    for (const auto& loop : R.loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const bool rim = g.edges[loop[i].edge].role == CellEdgeRole::kCoreRim;
        const bool next_rim = g.edges[loop[(i + 1) % loop.size()].edge].role == CellEdgeRole::kCoreRim;
        if (rim != next_rim) protect[use_end(g, loop[i])] = 1;
      }
  }
  std::vector<std::vector<std::int32_t>> incident(nv);
  for (std::size_t e = 0; e < ne; ++e)
    if (used[e]) {
      incident[g.edges[e].vertices[0]].push_back(static_cast<std::int32_t>(e));
      if (g.edges[e].vertices[1] != g.edges[e].vertices[0]) incident[g.edges[e].vertices[1]].push_back(static_cast<std::int32_t>(e));
    }
  std::vector<char> is_break(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    if (incident[v].empty()) continue;
    if (protect[v] || incident[v].size() != 2) { is_break[v] = 1; continue; }
    const CellEdge& a = g.edges[incident[v][0]];
    const CellEdge& b = g.edges[incident[v][1]];
    // Cuts through material (linking, transverse, other cuts) without labels are one curve
    // through a straight vertex between them (a level line pieced by a footprint's vertices:
    // the counterbore's step), so the nodes along it are spaced by the curve, not the pieces.
    auto cut_like = [](CellEdgeRole r) {
      return r == CellEdgeRole::kLinking || r == CellEdgeRole::kTransverse || r == CellEdgeRole::kCut;
    };
    const bool same_role = a.role == b.role || (a.labels.empty() && cut_like(a.role) && cut_like(b.role));
    if (a.labels != b.labels || !same_role) { is_break[v] = 1; continue; }
    // Turn angle: incoming direction of a (towards v) against outgoing direction of b.
    const Vec2 da = edge_direction(g, incident[v][0], a.vertices[0] == static_cast<std::int32_t>(v));
    const Vec2 db = edge_direction(g, incident[v][1], b.vertices[0] == static_cast<std::int32_t>(v));
    const Vec2 din = da * -1.0;
    const double turn = std::abs(std::atan2(cross(din, db), dot(din, db)));
    if (turn > options.feature_angle_rad) is_break[v] = 1;
  }
  QuadMeshInput& in = pm.input;
  in.size = options.size_abs;
  auto point = [&](std::int32_t v) {
    if (pm.point_of_vertex[v] < 0) {
      pm.point_of_vertex[v] = static_cast<int>(in.points.size());
      in.points.push_back(g.vertices[v]);
    }
    return pm.point_of_vertex[v];
  };
  // Curves: maximal chains of used edges through non-break vertices.
  auto trace = [&](std::int32_t start, std::int32_t first_edge) {
    Curve c;
    c.start = point(start);
    std::int32_t v = start, e = first_edge;
    const int id = static_cast<int>(in.curves.size());
    while (true) {
      const CellEdge& E = g.edges[e];
      const bool fwd = E.vertices[0] == v;
      pm.edge_curve[e] = id;
      pm.edge_forward[e] = fwd;
      if (fwd) c.shape.insert(c.shape.end(), E.shape.begin(), E.shape.end());
      else c.shape.insert(c.shape.end(), E.shape.rbegin(), E.shape.rend());
      const std::int32_t w = fwd ? E.vertices[1] : E.vertices[0];
      if (is_break[w] || w == start) {
        c.end = point(w);
        break;
      }
      c.shape.push_back(g.vertices[w]);
      const std::int32_t next = incident[w][0] == e ? incident[w][1] : incident[w][0];
      v = w;
      e = next;
    }
    std::ostringstream name;
    name << "curve " << id << " from (r, z) (" << g.vertices[start].x << ", " << g.vertices[start].y << ")";
    c.name = name.str();
    in.curves.push_back(std::move(c));
  };
  for (std::size_t v = 0; v < nv; ++v)
    if (is_break[v])
      for (std::int32_t e : incident[v])
        if (pm.edge_curve[e] < 0) trace(static_cast<std::int32_t>(v), e);
  for (std::size_t v = 0; v < nv; ++v)  // closed chains without a break vertex
    for (std::int32_t e : incident[v])
      if (pm.edge_curve[e] < 0) {
        is_break[v] = 1;
        trace(static_cast<std::int32_t>(v), e);
      }

  // Regions.
  std::vector<int> region_of_input;
  std::vector<int> input_of_region(nr, -1);
  for (std::size_t r = 0; r < nr; ++r) {
    if (!pm.region_meshed[r]) continue;
    const CellRegion& R = g.regions[r];
    Region reg;
    reg.label = static_cast<std::int32_t>(r);
    reg.name = "component '" + assembly.components[R.component].name + "' cell " + std::to_string(R.cell) + " region " +
               std::to_string(r);
    for (const auto& loop : R.loops) {
      std::vector<CurveRef> refs;
      std::size_t s = 0;
      while (s < loop.size() && !is_break[use_start(g, loop[s])]) ++s;
      if (s == loop.size()) throw InternalError(reg.name + ": a loop without a curve end");
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const EdgeUse& u = loop[(s + k) % loop.size()];
        if (!is_break[use_start(g, u)] && !refs.empty()) continue;  // inside the same curve
        const int c = pm.edge_curve[u.edge];
        const bool fwd = (pm.edge_forward[u.edge] != 0) != u.reversed;
        refs.push_back({c, !fwd});
      }
      reg.loops.push_back(std::move(refs));
    }
    input_of_region[r] = static_cast<int>(in.regions.size());
    region_of_input.push_back(static_cast<int>(r));
    in.regions.push_back(std::move(reg));
  }
  auto side_single_curve = [&](const std::vector<EdgeUse>& side) {
    int c = -1;
    for (const EdgeUse& u : side) {
      if (c >= 0 && pm.edge_curve[u.edge] != c) return -1;
      c = pm.edge_curve[u.edge];
    }
    return c;
  };
  auto force_mapped = [&](std::int32_t region, const std::array<std::vector<EdgeUse>, 4>& sides) {
    if (region < 0 || region >= static_cast<std::int32_t>(nr) || input_of_region[region] < 0) return;
    Region& reg = in.regions[input_of_region[region]];
    if (reg.loops.size() != 1) return;
    reg.corners.clear();
    for (const auto& s : sides) {
      if (s.empty()) { reg.corners.clear(); return; }
      reg.corners.push_back(pm.point_of_vertex[use_start(g, s.front())]);
    }
    // Redundant with the forced mapping, but exact when each side is one curve.
    for (int k = 0; k < 2; ++k) {
      const int a = side_single_curve(sides[k]), b = side_single_curve(sides[k + 2]);
      if (a >= 0 && b >= 0 && a != b) in.links.push_back({CurveCountLink::Kind::kEqual, {a, b}, 0});
    }
  };
  for (const Column& c : emr.columns)
    for (const ColumnSegment& s : c.segments) force_mapped(s.region, s.sides);
  // Side-by-side segments: every segment of a level has the same layer count, every segment
  // of a sub-strip the same transverse count, also across void (neighbours share the curve).
  for (const Column& c : emr.columns) {
    if (c.substrip_lines.empty()) continue;
    auto link = [&](const std::vector<EdgeUse>& x, const std::vector<EdgeUse>& y, const std::string& what) {
      const int a = side_single_curve(x), b = side_single_curve(y);
      if (a < 0 || b < 0)
        pm.warnings.push_back("column " + std::to_string(c.id) + ": " + what + " is not one curve; its count is not linked across void");
      else if (a != b)
        in.links.push_back({CurveCountLink::Kind::kEqual, {a, b}, 0});
    };
    for (std::size_t i = 0; i < c.segments.size(); ++i)
      for (std::size_t j = i + 1; j < c.segments.size(); ++j) {
        const ColumnSegment &x = c.segments[i], &y = c.segments[j];
        if (x.level == y.level) link(x.sides[1], y.sides[1], "a linking side");
        else if (x.substrip == y.substrip) link(x.sides[0], y.sides[0], "a transverse side");
      }
  }
  for (std::size_t b = 0; b < emr.transitions.size(); ++b) {
    const TransitionBand& band = emr.transitions[b];
    force_mapped(band.region, band.sides);
    const int rows = b < options.band_rows.size() ? options.band_rows[b] : 0;
    if (rows <= 0) continue;
    for (int k : {1, 3}) {
      const int c = side_single_curve(band.sides[k]);
      if (c < 0) {
        pm.warnings.push_back("transition band " + std::to_string(b) + ": side " + std::to_string(k) +
                              " is not one curve; its row count is not fixed");
        continue;
      }
      in.curves[c].mode = CurveMode::kIntervals;
      in.curves[c].intervals = rows;
      if (b < options.band_row_fractions.size() && options.band_row_fractions[b].size() == static_cast<std::size_t>(rows) + 1) {
        std::vector<Vec2> line{in.points[in.curves[c].start]};
        line.insert(line.end(), in.curves[c].shape.begin(), in.curves[c].shape.end());
        line.push_back(in.points[in.curves[c].end]);
        const EdgeUse& u = band.sides[k].front();
        const bool along = (pm.edge_forward[u.edge] != 0) != u.reversed;  // the side walks along the curve
        in.curves[c].mode = CurveMode::kNodes;  // sides[1] walks fine -> coarse, sides[3] coarse -> fine
        in.curves[c].nodes = place_band_cap_nodes(line, along == (k == 1), options.band_row_fractions[b]);
      }
    }
  }

  // Mesh, with the quality fallback of the axisymmetric slice on the revolve regions.
  std::vector<char> quality_region(nr, 0);
  for (std::size_t r = 0; r < nr; ++r)
    quality_region[r] = pm.region_meshed[r] && emr.cells[g.regions[r].cell].kind == CellKind::kRevolve;
  auto quality = [&](const QuadMeshResult& qm) {
    QuadMesh sub;
    sub.nodes = qm.mesh.nodes;
    for (std::size_t q = 0; q < qm.mesh.quads.size(); ++q)
      if (quality_region[qm.mesh.region_ids[q]]) sub.quads.push_back(qm.mesh.quads[q]);
    QuadQuality qq = measure_quad_quality(sub);
    if (sub.quads.empty()) {
      qq.min_scaled_jacobian = 1;
      qq.share_ge_0_5 = 1;
    }
    return qq;
  };
  auto meets = [&](const QuadQuality& q) {
    return q.min_scaled_jacobian >= options.min_scaled_jacobian && q.share_ge_0_5 >= options.min_share_ge_0_5;
  };
  auto better = [](const QuadQuality& a, const QuadQuality& b) {
    return std::min(a.share_ge_0_5, 0.95) + a.min_scaled_jacobian > std::min(b.share_ge_0_5, 0.95) + b.min_scaled_jacobian;
  };
  QuadMeshOptions free_only;
  free_only.allow_mapped = false;
  free_only.allow_submapped = false;
  pm.result = mesh_quad_regions(in);
  QuadQuality best = quality(pm.result);
  double best_size = in.size;
  for (int attempt = 0; attempt <= options.max_refinements && !meets(best); ++attempt) {
    if (attempt > 0) {
      in.size *= 0.75;
      try {
        QuadMeshResult finer = mesh_quad_regions(in);
        const QuadQuality q = quality(finer);
        if (better(q, best)) { pm.result = std::move(finer); best = q; best_size = in.size; pm.refinements = attempt; }
      } catch (const GeometryError&) {
      }
      if (meets(best)) break;
    }
    try {
      QuadMeshResult free_mesh = mesh_quad_regions(in, free_only);
      const QuadQuality q = quality(free_mesh);
      if (better(q, best)) { pm.result = std::move(free_mesh); best = q; best_size = in.size; pm.refinements = attempt; }
    } catch (const GeometryError&) {
    }
  }
  in.size = best_size;
  pm.size_abs = best_size;
  for (std::size_t q = 0; q < pm.result.mesh.quads.size(); ++q)
    pm.region_quads[pm.result.mesh.region_ids[q]].push_back(static_cast<std::uint32_t>(q));
  return pm;
}

}  // namespace symhex::detail
