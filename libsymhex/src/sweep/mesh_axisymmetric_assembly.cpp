#include "symhex/sweep/mesh_axisymmetric_assembly.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "symhex/core/error.h"
#include "symhex/core/tolerance.h"
#include "symhex/quadmesh/mesh_disc_ogrid.h"
#include "symhex/quadmesh/measure_quad_quality.h"
#include "symhex/quadmesh/mesh_quad_regions.h"
#include "symhex/sweep/revolve_quad_mesh.h"

namespace symhex {

namespace {

/// One core cell: the part of a region between the axis and r = r_core.
struct CorePolygon {
  std::int32_t component = -1;
  std::int32_t bottom_cut = -1, top_cut = -1;  // vertex ids of CQ (bottom) and CP (top) on r = r_core
  Vec2 bottom_axis, top_axis;                  // Q and P on r = 0
  int cut_curve = -1;                          // the quad-mesh curve CQ -> CP
};

struct Graph {
  std::vector<Vec2> vertices;
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::array<std::int32_t, 2>>> labels;  // undirected
  std::vector<std::vector<std::int32_t>> loops;   // material loops (outer CCW first per region, then holes)
  std::vector<std::int32_t> loop_region;          // region index per loop
  std::vector<std::int32_t> region_component;     // per meshed region
};

std::pair<std::int32_t, std::int32_t> key(std::int32_t a, std::int32_t b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

AxisymmetricMeshResult mesh_axisymmetric_assembly(const Assembly& assembly, const Axis& axis,
                                                  const MeridianArrangement& arr,
                                                  const AxisymmetricMeshOptions& options,
                                                  const ProgressFn& progress) {
  for (const auto& p : arr.profiles)
    if (!p.complete)
      throw GeometryError("component '" + assembly.components[p.component].name +
                          "': not meshed: " + (p.problem.empty() ? "its profile is incomplete" : p.problem) +
                          " (cyclic and non-axisymmetric cells are not meshed yet)");
  AxisymmetricMeshResult res;
  const double H = options.size_abs > 0 ? options.size_abs : measure_axis_diagonal(assembly, axis) / 40.0;
  res.size_abs = H;
  if (progress) progress("quadmesh", 0.0);

  // Material regions and whether a core is needed.
  Graph g;
  g.vertices = arr.vertices;
  for (const auto& e : arr.edges) g.labels[key(e.vertices[0], e.vertices[1])] = e.labels;
  std::vector<std::int32_t> material;
  for (std::size_t r = 0; r < arr.regions.size(); ++r)
    if (arr.regions[r].component >= 0) material.push_back(static_cast<std::int32_t>(r));
  if (material.empty()) throw GeometryError("no material region in the meridian arrangement");
  auto on_axis = [&](std::int32_t v) { return g.vertices[v].x == 0.0; };
  double r_max = 0, r_min_off_axis = std::numeric_limits<double>::infinity();
  bool needs_core = false;
  for (std::int32_t r : material)
    for (const auto& loop : arr.regions[r].loops) {
      bool touches = false;
      for (std::int32_t v : loop) {
        r_max = std::max(r_max, g.vertices[v].x);
        touches = touches || on_axis(v);
      }
      if (touches) needs_core = true;
    }
  // r_core stays below every vertex of every loop (holes included) of the regions touching
  // the axis, so the cut meets only the edges leaving the axis.
  for (std::int32_t r : material) {
    bool touches = false;
    for (const auto& loop : arr.regions[r].loops)
      for (std::int32_t v : loop) touches = touches || on_axis(v);
    if (!touches) continue;
    for (const auto& loop : arr.regions[r].loops)
      for (std::int32_t v : loop)
        if (!on_axis(v)) r_min_off_axis = std::min(r_min_off_axis, g.vertices[v].x);
  }
  int M = options.angle_divisions;
  if (M <= 0) M = std::max(8, 4 * static_cast<int>(std::ceil(2 * M_PI * r_max / H / 4.0)));
  if (needs_core && M % 4 != 0) throw UsageError("angle divisions must be a multiple of 4 when a core is present");
  res.angle_divisions = M;
  const double r_core = needs_core ? options.core_radius_fraction * r_min_off_axis : 0.0;
  res.core_radius_abs = r_core;

  // Cut every region touching the axis at r = r_core.
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> split;  // edge -> vertex on r = r_core
  auto cut_vertex = [&](std::int32_t a, std::int32_t b) {  // a on the axis, b off it
    auto k = key(a, b);
    auto it = split.find(k);
    if (it != split.end()) return it->second;
    const Vec2 pa = g.vertices[a], pb = g.vertices[b];
    const double t = r_core / pb.x;
    Vec2 c{r_core, pa.y + (pb.y - pa.y) * t};
    const auto id = static_cast<std::int32_t>(g.vertices.size());
    g.vertices.push_back(c);
    split[k] = id;
    auto labels = g.labels[k];
    g.labels[key(a, id)] = labels;
    g.labels[key(id, b)] = labels;
    return id;
  };
  std::vector<CorePolygon> cores;
  for (std::int32_t r : material) {
    const auto& region = arr.regions[r];
    const std::int32_t comp = region.component;
    const std::int32_t meshed = static_cast<std::int32_t>(g.region_component.size());
    g.region_component.push_back(comp);
    for (std::size_t l = 0; l < region.loops.size(); ++l) {
      const auto& loop = region.loops[l];
      const std::size_t n = loop.size();
      std::vector<std::int32_t> out;
      // Start at a vertex off the axis so that axis runs are contiguous.
      std::size_t s = 0;
      while (s < n && on_axis(loop[s])) ++s;
      if (s == n) throw GeometryError("component '" + assembly.components[comp].name + "': region lies on the axis");
      for (std::size_t k = 0; k < n;) {
        const std::int32_t v = loop[(s + k) % n];
        if (!on_axis(v)) {
          out.push_back(v);
          ++k;
          continue;
        }
        // A run of axis vertices: X (= out.back()) -> P ... Q -> Y.
        const std::int32_t X = out.back(), P = v;
        std::size_t e = k;
        while (e < n && on_axis(loop[(s + e) % n])) ++e;
        const std::int32_t Q = loop[(s + e - 1) % n], Y = loop[(s + e) % n];
        CorePolygon core;
        core.component = comp;
        core.top_cut = cut_vertex(P, X);
        core.bottom_cut = cut_vertex(Q, Y);
        core.top_axis = g.vertices[P];
        core.bottom_axis = g.vertices[Q];
        if (P == Q)
          throw GeometryError("component '" + assembly.components[comp].name + "': its profile touches the axis at the "
                              "single point (r, z) = (0, " + std::to_string(core.top_axis.y) +
                              ") (an apex between two sloped faces): no core cell can be placed there");
        if (!(core.top_axis.y > core.bottom_axis.y))
          throw GeometryError("component '" + assembly.components[comp].name +
                              "': a region touches the axis from the wrong side (inconsistent profile orientation)");
        g.labels[key(core.top_cut, core.bottom_cut)] = {};
        cores.push_back(core);
        out.push_back(core.top_cut);
        out.push_back(core.bottom_cut);
        k = e;
      }
      g.loops.push_back(out);
      g.loop_region.push_back(meshed);
    }
  }

  // Curves: maximal paths through degree-2 vertices with one label set and no sharp turn.
  std::map<std::pair<std::int32_t, std::int32_t>, int> edge_use;  // undirected edge -> count of loop uses
  std::vector<std::set<std::int32_t>> adj(g.vertices.size());
  for (const auto& loop : g.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::int32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      edge_use[key(a, b)]++;
      adj[a].insert(b);
      adj[b].insert(a);
    }
  auto is_break = [&](std::int32_t v) {
    if (adj[v].size() != 2) return true;
    const std::int32_t a = *adj[v].begin(), b = *adj[v].rbegin();
    if (g.labels[key(a, v)] != g.labels[key(v, b)]) return true;
    for (const auto& c : cores)
      if (v == c.top_cut || v == c.bottom_cut) return true;
    const Vec2 d1 = g.vertices[v] - g.vertices[a], d2 = g.vertices[b] - g.vertices[v];
    const double turn = std::abs(std::atan2(cross(d1, d2), dot(d1, d2)));
    return turn > options.feature_angle_rad;
  };
  QuadMeshInput in;
  in.size = H;
  std::map<std::int32_t, int> point_of;
  auto point = [&](std::int32_t v) {
    auto it = point_of.find(v);
    if (it != point_of.end()) return it->second;
    const int id = static_cast<int>(in.points.size());
    in.points.push_back(g.vertices[v]);
    point_of[v] = id;
    return id;
  };
  std::map<std::pair<std::int32_t, std::int32_t>, std::pair<int, bool>> directed;  // (a, next) -> curve, reversed
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> curve_end;        // (a, next) -> far end vertex
  std::vector<char> breaks(g.vertices.size());
  for (std::size_t v = 0; v < g.vertices.size(); ++v) breaks[v] = !adj[v].empty() && is_break(static_cast<std::int32_t>(v));
  auto trace = [&](std::int32_t start, std::int32_t next) {
    std::vector<std::int32_t> path{start, next};
    while (!breaks[path.back()] && path.back() != start) {
      const std::int32_t v = path.back(), prev = path[path.size() - 2];
      const std::int32_t nx = *adj[v].begin() == prev ? *adj[v].rbegin() : *adj[v].begin();
      path.push_back(nx);
    }
    return path;
  };
  std::vector<char> covered(g.vertices.size(), 0);  // vertices on a traced curve
  auto add_curve = [&](const std::vector<std::int32_t>& path) {
    for (std::int32_t v : path) covered[v] = 1;
    Curve c;
    c.start = point(path.front());
    c.end = point(path.back());
    for (std::size_t i = 1; i + 1 < path.size(); ++i) c.shape.push_back(g.vertices[path[i]]);
    const int id = static_cast<int>(in.curves.size());
    std::ostringstream name;
    name << "curve " << id << " (r, z) (" << g.vertices[path.front()].x << ", " << g.vertices[path.front()].y << ")";
    c.name = name.str();
    in.curves.push_back(c);
    directed[{path[0], path[1]}] = {id, false};
    curve_end[{path[0], path[1]}] = path.back();
    directed[{path.back(), path[path.size() - 2]}] = {id, true};
    curve_end[{path.back(), path[path.size() - 2]}] = path.front();
    return id;
  };
  for (std::size_t v = 0; v < g.vertices.size(); ++v) {
    if (!breaks[v]) continue;
    for (std::int32_t nx : adj[v])
      if (!directed.count({static_cast<std::int32_t>(v), nx})) add_curve(trace(static_cast<std::int32_t>(v), nx));
  }
  // Closed loops without any break vertex (a circle-like profile): break at one of their vertices.
  for (std::size_t v = 0; v < g.vertices.size(); ++v)
    if (!adj[v].empty() && !covered[v]) {
      breaks[v] = 1;
      for (std::int32_t nx : adj[v])
        if (!directed.count({static_cast<std::int32_t>(v), nx})) add_curve(trace(static_cast<std::int32_t>(v), nx));
    }
  for (auto& c : cores) {
    auto it = directed.find({c.bottom_cut, c.top_cut});
    if (it == directed.end()) throw InternalError("core cut curve missing");
    c.cut_curve = it->second.first;
  }
  // Regions from loops.
  in.regions.resize(g.region_component.size());
  for (std::size_t r = 0; r < in.regions.size(); ++r) {
    in.regions[r].label = g.region_component[r];
    in.regions[r].name = "component '" + assembly.components[g.region_component[r]].name + "' region " + std::to_string(r);
  }
  for (std::size_t l = 0; l < g.loops.size(); ++l) {
    const auto& loop = g.loops[l];
    std::vector<CurveRef> refs;
    // Start at a break vertex.
    std::size_t s = 0;
    while (s < loop.size() && !breaks[loop[s]]) ++s;
    if (s == loop.size()) throw InternalError("loop without a curve end");
    std::size_t k = 0;
    while (k < loop.size()) {
      const std::int32_t a = loop[(s + k) % loop.size()], b = loop[(s + k + 1) % loop.size()];
      auto it = directed.find({a, b});
      if (it == directed.end()) throw InternalError("loop edge without a curve");
      refs.push_back({it->second.first, it->second.second});
      const std::int32_t far = curve_end[{a, b}];
      // Advance to the far end.
      std::size_t adv = 1;
      while (loop[(s + k + adv) % loop.size()] != far) ++adv;
      k += adv;
    }
    in.regions[g.loop_region[l]].loops.push_back(refs);
  }

  // Hex quality is born in the profile: a revolved quad keeps its corner angles. When the
  // profile misses the quality bounds (min scaled Jacobian 0.3, 95 % of quads at least 0.5),
  // typically because a curved region is only one or two cells thick at this size, the
  // profile is re-meshed finer, at most options.max_refinements times.
  // Attempts: the preferred methods (mapped, submapped, free), then the free mesher alone
  // (a structured map of a strongly curved band shears its cells), each finer in turn.
  auto meets = [&](const QuadQuality& q) {
    return q.min_scaled_jacobian >= options.min_scaled_jacobian && q.share_ge_0_5 >= options.min_share_ge_0_5;
  };
  auto better = [](const QuadQuality& a, const QuadQuality& b) {
    return std::min(a.share_ge_0_5, 0.95) + a.min_scaled_jacobian > std::min(b.share_ge_0_5, 0.95) + b.min_scaled_jacobian;
  };
  QuadMeshOptions free_only;
  free_only.allow_mapped = false;
  free_only.allow_submapped = false;
  QuadMeshResult qm = mesh_quad_regions(in);
  QuadQuality best_quality = measure_quad_quality(qm.mesh);
  double best_size = in.size;
  for (int attempt = 0; attempt <= options.max_refinements && !meets(best_quality); ++attempt) {
    if (attempt > 0) {
      in.size *= 0.75;
      for (auto& region : in.regions)
        if (region.size > 0) region.size *= 0.75;
      QuadMeshResult finer = mesh_quad_regions(in);
      const QuadQuality q = measure_quad_quality(finer.mesh);
      if (better(q, best_quality)) { qm = std::move(finer); best_quality = q; best_size = in.size; res.profile_refinements = attempt; }
      if (meets(best_quality)) break;
    }
    QuadMeshResult free_mesh = mesh_quad_regions(in, free_only);
    const QuadQuality q = measure_quad_quality(free_mesh.mesh);
    if (better(q, best_quality)) { qm = std::move(free_mesh); best_quality = q; best_size = in.size; res.profile_refinements = attempt; }
  }
  in.size = best_size;
  res.size_abs = in.size;
  {
    // Keep only nodes used by a quad or a core's cut curve: every 2D node is revolved M times.
    std::vector<char> used(qm.mesh.nodes.size(), 0);
    for (const Quad& q : qm.mesh.quads)
      for (auto v : q) used[v] = 1;
    for (const auto& core : cores)
      for (auto v : qm.curve_nodes[core.cut_curve]) used[v] = 1;
    std::vector<std::uint32_t> remap(qm.mesh.nodes.size(), UINT32_MAX);
    std::vector<Vec2> kept;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) { remap[i] = static_cast<std::uint32_t>(kept.size()); kept.push_back(qm.mesh.nodes[i]); }
    qm.mesh.nodes = std::move(kept);
    for (Quad& q : qm.mesh.quads)
      for (auto& v : q) v = remap[v];
    for (auto& c : qm.curve_nodes)
      for (auto& v : c) v = v < remap.size() ? remap[v] : UINT32_MAX;
  }
  res.profile = qm.mesh;
  for (const auto& rr : qm.regions) res.region_methods.push_back(rr.method);
  if (progress) progress("revolve", 0.3);

  // Revolve: node = 2D node · M + j (the mesh is empty, so the first id is 0).
  const CylindricalFrame frame(axis);
  HexMesh& mesh = res.mesh;
  for (const auto& c : assembly.components) mesh.component_names.push_back(c.name);
  revolve_quad_mesh(qm.mesh, M, axis, mesh, 0);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) mesh.cell_ids[h] = mesh.component_ids[h];
  const std::size_t nq = qm.mesh.quads.size();
  res.direct_quadrilaterals = nq;
  if (progress) progress("core", 0.8);

  // Cores: one O-grid disc for all, swept through each core's cut-line nodes.
  if (!cores.empty()) {
    const QuadMesh disc = mesh_disc_ogrid(M, r_core);
    res.direct_quadrilaterals += disc.quads.size();
    const std::size_t nd = disc.nodes.size();
    std::map<std::uint32_t, std::uint32_t> interior_block;  // 2D cut node -> first id of its disc interior nodes
    std::int32_t cell = static_cast<std::int32_t>(in.regions.size());
    for (const auto& core : cores) {
      std::vector<std::uint32_t> layers = qm.curve_nodes[core.cut_curve];
      if (in.curves[core.cut_curve].start != point_of[core.bottom_cut]) std::reverse(layers.begin(), layers.end());
      const Vec2 cq = g.vertices[core.bottom_cut], cp = g.vertices[core.top_cut];
      const double span = cp.y - cq.y;
      std::vector<std::vector<std::uint32_t>> ids(layers.size(), std::vector<std::uint32_t>(nd));
      for (std::size_t k = 0; k < layers.size(); ++k) {
        const std::uint32_t node2d = layers[k];
        const double zk = qm.mesh.nodes[node2d].y;
        for (std::size_t d = 0; d < static_cast<std::size_t>(M); ++d) ids[k][d] = static_cast<std::uint32_t>(node2d * M + d);
        auto it = interior_block.find(node2d);
        if (it == interior_block.end()) {
          const auto first = static_cast<std::uint32_t>(mesh.nodes.size());
          interior_block[node2d] = first;
          const double s = span > 0 ? (zk - cq.y) / span : 0.0;
          for (std::size_t d = M; d < nd; ++d) {
            const Vec2 xy = disc.nodes[d];
            const double rho = std::hypot(xy.x, xy.y);
            const double zb = core.bottom_axis.y + (cq.y - core.bottom_axis.y) * rho / r_core;
            const double zt = core.top_axis.y + (cp.y - core.top_axis.y) * rho / r_core;
            const double z = zb + s * (zt - zb);
            mesh.nodes.push_back(axis.point + axis.direction * z + frame.e_x() * xy.x + frame.e_y() * xy.y);
          }
          it = interior_block.find(node2d);
        }
        for (std::size_t d = M; d < nd; ++d) ids[k][d] = static_cast<std::uint32_t>(it->second + (d - M));
      }
      for (std::size_t k = 0; k + 1 < layers.size(); ++k)
        for (const Quad& dq : disc.quads) {
          mesh.hexes.push_back({ids[k][dq[0]], ids[k][dq[1]], ids[k][dq[2]], ids[k][dq[3]], ids[k + 1][dq[0]],
                                ids[k + 1][dq[1]], ids[k + 1][dq[2]], ids[k + 1][dq[3]]});
          mesh.component_ids.push_back(core.component);
          mesh.cell_ids.push_back(cell);
          mesh.kind_ids.push_back(static_cast<std::int32_t>(CellKind::kCore));
        }
      ++cell;
    }
    res.core_cells = cores.size();
  }
  if (progress) progress("core", 1.0);
  return res;
}

}  // namespace symhex
