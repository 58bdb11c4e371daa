#include "symhex/sweep/mesh_emr.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

#include "sweep_detail.h"
#include "sweep_detail_profile.h"
#include "symhex/core/error.h"
#include "symhex/core/tolerance.h"
#include "symhex/quadmesh/mesh_quad_regions.h"
#include "symhex/sweep/mesh_swept_column.h"
#include "symhex/sweep/mesh_transition_band.h"

namespace symhex {

namespace {

constexpr double kTwoPi = 2 * 3.14159265358979323846;

struct GroupList {
  int divisions = 0;
  double phase = 0;
  int lcm = 1;
};

// What meshing one cell produced.
struct CellOutput {
  std::vector<HexMesh> pieces;
  std::size_t direct_hexahedra = 0, direct_quadrilaterals = 0;
  std::vector<std::string> warnings;
  std::vector<std::int32_t> unmeshed;  // cells left out
};

std::string cell_name(const Assembly& a, const Emr& emr, std::int32_t c) {
  const EmrCell& cell = emr.cells[c];
  std::string s = "cell " + std::to_string(c) + " (" + cell_kind_name(cell.kind);
  if (cell.component >= 0 && cell.component < static_cast<std::int32_t>(a.components.size()))
    s += " of component '" + a.components[cell.component].name + "'";
  return s + ")";
}

std::vector<Vec2> run_polyline(const CellGraph& g, const std::vector<EdgeUse>& run) {
  std::vector<Vec2> out;
  if (run.empty()) return out;
  out.push_back(g.vertices[detail::use_start(g, run.front())]);
  for (const EdgeUse& u : run) {
    const CellEdge& E = g.edges[u.edge];
    if (u.reversed) out.insert(out.end(), E.shape.rbegin(), E.shape.rend());
    else out.insert(out.end(), E.shape.begin(), E.shape.end());
    out.push_back(g.vertices[detail::use_end(g, u)]);
  }
  return out;
}

int lcm_int(int a, int b) { return a / std::gcd(a, b) * b; }

// The structured rows of a four-sided region from sides[0] to sides[2].
std::vector<std::vector<std::uint32_t>> region_rows(const detail::ProfileMesh& pm, const CellGraph& g, std::int32_t region,
                                                    const std::array<std::vector<EdgeUse>, 4>& sides,
                                                    const std::string& what) {
  const auto first = pm.run_nodes(g, sides[0], what);
  const auto link = pm.run_nodes(g, sides[1], what);
  auto rows = detail::extract_grid_rows(pm.result.mesh, pm.region_quads[region], first,
                                        static_cast<int>(link.size()) - 1, what);
  auto last = pm.run_nodes(g, sides[2], what);
  std::reverse(last.begin(), last.end());
  if (rows.back() != last) throw GeometryError(what + ": the mapped grid does not end on its far side");
  return rows;
}

// The layers of a side-by-side column: its (level, sub-strip) grid of pieces, material ones
// from the profile mesh's mapped rows, void ones interpolated (transfinite, from the
// neighbouring pieces' rows or straight between the grid corners); each layer is one row
// across all sub-strips. Fills layers, layer_segment (a segment of the band's level),
// layer_level and substrip_nodes.
void side_by_side_layers(const detail::ProfileMesh& pm, const CellGraph& g, const Column& col, const std::string& cw,
                         ColumnMeshInput& in) {
  const std::vector<Vec2>& nodes2d = pm.result.mesh.nodes;
  const int nl = static_cast<int>(col.level_lines.size()) - 1, ns = static_cast<int>(col.substrip_lines.size()) + 1;
  if (nl < 1) throw GeometryError(cw + ": no level lines");
  using Rows = std::vector<std::vector<Vec2>>;
  std::vector<std::vector<Rows>> piece(nl, std::vector<Rows>(ns));
  std::vector<std::vector<std::int32_t>> seg_of(nl, std::vector<std::int32_t>(ns, -1));
  std::vector<int> rows_of(nl, -1), nodes_of(ns, -1);
  // Pieces are indexed by their position p along a layer (p = 0 at the sides[3] end): axial
  // layers run r from strip_lo up (p = sub-strip), radial ones z from strip_hi down.
  const bool radial = col.radial_strip;
  for (std::size_t s = 0; s < col.segments.size(); ++s) {
    const ColumnSegment& seg = col.segments[s];
    if (seg.level < 0 || seg.level >= nl || seg.substrip < 0 || seg.substrip >= ns)
      throw GeometryError(cw + ": segment " + std::to_string(s) + " is not one piece of the column's grid");
    const int p = radial ? ns - 1 - seg.substrip : seg.substrip;
    if (seg_of[seg.level][p] >= 0) throw GeometryError(cw + ": two segments in one piece of the column's grid");
    const auto rows = region_rows(pm, g, seg.region, seg.sides, cw + " segment " + std::to_string(s));
    Rows& P = piece[seg.level][p];
    for (const auto& row : rows) {
      std::vector<Vec2> line;
      for (auto v : row) line.push_back(nodes2d[v]);
      P.push_back(std::move(line));
    }
    seg_of[seg.level][p] = static_cast<std::int32_t>(s);
    const int R = static_cast<int>(P.size()) - 1, C = static_cast<int>(P.front().size()) - 1;
    if ((rows_of[seg.level] >= 0 && rows_of[seg.level] != R) || (nodes_of[p] >= 0 && nodes_of[p] != C))
      throw GeometryError(cw + ": side-by-side segments of one level (or sub-strip) have different counts");
    rows_of[seg.level] = R;
    nodes_of[p] = C;
  }
  for (int l = 0; l < nl; ++l)
    if (rows_of[l] < 0) throw GeometryError(cw + ": level " + std::to_string(l) + " holds no material");
  for (int s = 0; s < ns; ++s)
    if (nodes_of[s] < 0) throw GeometryError(cw + ": sub-strip " + std::to_string(s) + " holds no material");
  auto line_s = [&](int s) { return s == 0 ? col.strip_lo : s == ns ? col.strip_hi : col.substrip_lines[s - 1]; };
  // (s along the strip, e along the sweep) -> (r, z); sub-strips run from sides[3] (s = 0 end).
  auto pt = [&](double sv, double ev) { return radial ? Vec2{ev, sv} : Vec2{sv, ev}; };
  auto fractions = [](const std::vector<Vec2>& line) {
    std::vector<double> f(line.size(), 0.0);
    for (std::size_t i = 1; i < line.size(); ++i) f[i] = f[i - 1] + norm(line[i] - line[i - 1]);
    for (double& x : f) x = f.back() > 0 ? x / f.back() : 0.0;
    return f;
  };
  for (int l = 0; l < nl; ++l)
    for (int s = 0; s < ns; ++s) {
      if (seg_of[l][s] >= 0) continue;
      const int R = rows_of[l], C = nodes_of[s];
      // Corners in the piece's own frame: row 0 at the level's first line, node 0 at the sub-strip's sides[3] end.
      const double e0 = col.level_lines[l], e1 = col.level_lines[l + 1];
      const double s0 = radial ? line_s(ns - s) : line_s(s), s1 = radial ? line_s(ns - s - 1) : line_s(s + 1);
      // Reference spacings: a material piece of the same sub-strip (across) and of the same level (along).
      std::vector<double> fa, fe;
      for (int l2 = 0; l2 < nl && fa.empty(); ++l2)
        if (seg_of[l2][s] >= 0) fa = fractions(piece[l2][s].front());
      for (int s2 = 0; s2 < ns && fe.empty(); ++s2)
        if (seg_of[l][s2] >= 0) {
          std::vector<Vec2> side;
          for (const auto& row : piece[l][s2]) side.push_back(row.front());
          fe = fractions(side);
        }
      std::vector<Vec2> bottom(C + 1), top(C + 1), left(R + 1), right(R + 1);
      for (int i = 0; i <= C; ++i) {
        bottom[i] = pt(s0 + fa[i] * (s1 - s0), e0);
        top[i] = pt(s0 + fa[i] * (s1 - s0), e1);
      }
      for (int j = 0; j <= R; ++j) {
        left[j] = pt(s0, e0 + fe[j] * (e1 - e0));
        right[j] = pt(s1, e0 + fe[j] * (e1 - e0));
      }
      if (l > 0 && seg_of[l - 1][s] >= 0) bottom = piece[l - 1][s].back();
      if (l + 1 < nl && seg_of[l + 1][s] >= 0) top = piece[l + 1][s].front();
      if (s > 0 && seg_of[l][s - 1] >= 0)
        for (int j = 0; j <= R; ++j) left[j] = piece[l][s - 1][j].back();
      if (s + 1 < ns && seg_of[l][s + 1] >= 0)
        for (int j = 0; j <= R; ++j) right[j] = piece[l][s + 1][j].front();
      Rows& P = piece[l][s];
      P.assign(R + 1, std::vector<Vec2>(C + 1));
      for (int j = 0; j <= R; ++j)
        for (int i = 0; i <= C; ++i) {
          const double u = static_cast<double>(i) / C, v = static_cast<double>(j) / R;
          P[j][i] = left[j] * (1 - u) + right[j] * u + bottom[i] * (1 - v) + top[i] * v -
                    (bottom[0] * (1 - u) * (1 - v) + bottom[C] * u * (1 - v) + top[0] * (1 - u) * v + top[C] * u * v);
        }
      P[0] = bottom;
      P[R] = top;
      for (int j = 0; j <= R; ++j) {
        P[j][0] = left[j];
        P[j][C] = right[j];
      }
    }
  // Layers: one row across every sub-strip (pieces in the order s = 0.. along the layer).
  in.substrip_nodes.clear();
  int acc = 0;
  for (int s = 0; s + 1 < ns; ++s) {
    acc += nodes_of[s];
    in.substrip_nodes.push_back(acc);
  }
  for (int l = 0; l < nl; ++l) {
    std::int32_t first_seg = -1;
    for (int s = 0; s < ns && first_seg < 0; ++s) first_seg = seg_of[l][s];
    for (int j = 0; j <= rows_of[l]; ++j) {
      std::vector<Vec2> layer;
      for (int s = 0; s < ns; ++s) {
        const auto& row = piece[l][s][j];
        if (!layer.empty()) {
          if (norm(layer.back() - row.front()) > 0) throw GeometryError(cw + ": side-by-side pieces do not share their nodes");
          layer.insert(layer.end(), row.begin() + 1, row.end());
        } else {
          layer = row;
        }
      }
      if (j == 0 && l > 0) {
        if (in.layers.back() != layer) throw GeometryError(cw + ": consecutive levels do not share their layer");
        continue;
      }
      if (j > 0) {
        in.layer_segment.push_back(first_seg);
        in.layer_level.push_back(l);
      }
      in.layers.push_back(std::move(layer));
    }
  }
}

}  // namespace

// One meshing run; mesh_emr (below) retries it with a cell whose profile mesh failed left out.
static EmrMeshResult mesh_emr_once(const Assembly& assembly, const Emr& emr, const EmrMeshOptions& options,
                                   const ProgressFn& progress) {
  EmrMeshResult res;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    res.stage_seconds.emplace_back(stage, std::chrono::duration<double>(now - clock).count());
    clock = now;
  };
  const CellGraph& g = emr.graph;
  const Tolerance tolerance = make_axis_tolerance(assembly, emr.axis);
  const double H = options.size_abs > 0 ? options.size_abs
                   : emr.size_abs > 0   ? emr.size_abs
                                        : tolerance.diagonal() / 40.0;
  const bool all_solid = emr.variant == EmrVariant::kAllSolid;
  if (progress) progress("quadmesh", 0.0);

  // Residual cells first: reported, or refused.
  for (const EmrCell& c : emr.cells)
    if (c.kind == CellKind::kResidual) {
      res.unmeshed_cells.push_back(c.id);
      res.warnings.push_back(cell_name(assembly, emr, c.id) + " is residual (" + (c.note.empty() ? "not sweepable" : c.note) +
                             "): not hex-meshed, left out");
    }
  if (options.require_complete && !res.unmeshed_cells.empty())
    throw GeometryError("--require-complete: " + res.warnings.front() +
                        (res.unmeshed_cells.size() > 1 ? " (and " + std::to_string(res.unmeshed_cells.size() - 1) + " more)" : ""));

  // Angular groups: M_g = k · angular_division_unit (emr.h; × 4 with a core), k from H at the group's
  // largest radius; the EMR's proposal is kept when it was made for this size and divides.
  const std::size_t ng = emr.groups.size();
  std::vector<GroupList> lists(std::max<std::size_t>(ng, 1));
  {
    std::vector<double> r_max(lists.size(), 0);
    std::vector<char> has_core(lists.size(), 0);
    for (const EmrCell& c : emr.cells) {
      const std::size_t gi = c.angular_group >= 0 && c.angular_group < static_cast<std::int32_t>(lists.size())
                                 ? static_cast<std::size_t>(c.angular_group) : 0;
      if (c.kind == CellKind::kCore) has_core[gi] = 1;
      for (std::int32_t r : c.regions)
        if (r >= 0 && r < static_cast<std::int32_t>(g.regions.size()))
          for (const auto& loop : g.regions[r].loops)
            for (const EdgeUse& u : loop) {
              const CellEdge& E = g.edges[u.edge];
              r_max[gi] = std::max({r_max[gi], g.vertices[E.vertices[0]].x, g.vertices[E.vertices[1]].x});
              for (const Vec2& p : E.shape) r_max[gi] = std::max(r_max[gi], p.x);
            }
    }
    for (std::size_t gi = 0; gi < lists.size(); ++gi) {
      const AngularGroup* grp = gi < ng ? &emr.groups[gi] : nullptr;
      int base = grp ? angular_division_unit(*grp) : 4;
      if (has_core[gi]) base = lcm_int(base, 4);
      const int k = std::max(1, static_cast<int>(std::ceil(kTwoPi * r_max[gi] / H / base - 1e-9)));
      int M = k * base;
      while (M < 8) M += base;
      const bool same_size = emr.size_abs > 0 && std::abs(emr.size_abs - H) <= 1e-9 * H;
      if (grp && same_size && grp->divisions > 0 && grp->divisions % base == 0) M = grp->divisions;
      lists[gi].divisions = M;
      lists[gi].phase = grp ? grp->phase_rad : 0.0;
      lists[gi].lcm = grp ? std::max(1, grp->lcm) : 1;
    }
    // Transition bands tie their groups: M_fine = (proposed ratio) · M_coarse.
    for (int pass = 0; pass < 4; ++pass)
      for (const TransitionBand& b : emr.transitions) {
        if (b.fine_group < 0 || b.coarse_group < 0 || b.coarse_divisions <= 0) continue;
        const int ratio = b.fine_divisions / b.coarse_divisions;
        lists[b.fine_group].divisions = ratio * lists[b.coarse_group].divisions;
      }
  }
  for (const auto& l : lists) res.group_divisions.push_back(l.divisions);
  auto list_of = [&](std::int32_t group) -> const GroupList& {
    return lists[group >= 0 && group < static_cast<std::int32_t>(lists.size()) ? group : 0];
  };

  // The cell graph quad-meshed once.
  detail::ProfileMeshOptions po;
  po.size_abs = H;
  po.min_scaled_jacobian = options.min_scaled_jacobian;
  po.min_share_ge_0_5 = options.min_share_ge_0_5;
  po.max_refinements = options.max_refinements;
  for (const TransitionBand& b : emr.transitions) {
    std::vector<std::int32_t> steps = b.steps;
    po.band_rows.push_back(static_cast<int>(steps.size()) + 2);  // one buffer row each side
    po.band_row_fractions.push_back(b.row_fractions);            // graded (docs/transitions.md)
  }
  const detail::ProfileMesh pm = detail::mesh_cell_graph(assembly, emr, po);
  res.warnings.insert(res.warnings.end(), pm.warnings.begin(), pm.warnings.end());
  res.profile = pm.result.mesh;
  res.size_abs = pm.size_abs;
  res.profile_refinements = pm.refinements;
  for (const auto& rr : pm.result.regions) res.region_methods.push_back(rr.method);
  for (auto& id : res.profile.region_ids) id = g.regions[id].component;
  lap("quadmesh");
  if (progress) progress("cells", 0.0);

  // One task per cell (a column is meshed by its first cell, the others add nothing).
  std::vector<std::int32_t> column_owner(emr.columns.size(), -1);
  for (const EmrCell& c : emr.cells)
    if (c.kind == CellKind::kSector && c.column >= 0 && c.column < static_cast<std::int32_t>(emr.columns.size()) &&
        column_owner[c.column] < 0)
      column_owner[c.column] = c.id;
  const std::vector<Quad>& quads2d = pm.result.mesh.quads;
  const std::vector<Vec2>& nodes2d = pm.result.mesh.nodes;
  std::vector<CellOutput> outputs(emr.cells.size());

  auto mesh_cell = [&](std::size_t ci) {
    const EmrCell& cell = emr.cells[ci];
    CellOutput& out = outputs[ci];
    const std::string what = cell_name(assembly, emr, cell.id);
    const GroupList& gl = list_of(cell.angular_group);
    try {
      switch (cell.kind) {
        case CellKind::kRevolve: {
          std::vector<Quad> qs;
          std::vector<std::int32_t> comp;
          for (std::int32_t r : cell.regions)
            if (r >= 0 && r < static_cast<std::int32_t>(g.regions.size()) && pm.region_meshed[r])
              for (std::uint32_t q : pm.region_quads[r]) {
                qs.push_back(quads2d[q]);
                comp.push_back(g.regions[r].component);
              }
          if (qs.empty()) break;
          if (!all_solid) {
            HexMesh piece;
            detail::revolve_quads(nodes2d, qs, comp, gl.divisions, gl.phase, 0, gl.divisions, emr.axis, cell.id,
                                  CellKind::kRevolve, piece);
            out.direct_quadrilaterals += qs.size();
            out.pieces.push_back(std::move(piece));
          } else {
            // All-solid EMR: one sector of M/n divisions meshed, n - 1 rotations.
            const int n = gl.lcm, per = gl.divisions / n;
            HexMesh master;
            detail::revolve_quads(nodes2d, qs, comp, gl.divisions, gl.phase, 0, per, emr.axis, cell.id,
                                  CellKind::kRevolve, master);
            out.direct_hexahedra += master.hexes.size();
            for (int k = 1; k < n; ++k) {
              HexMesh copy = master;
              detail::rotate_piece(copy, emr.axis, kTwoPi * k / n);
              out.pieces.push_back(std::move(copy));
            }
            out.pieces.insert(out.pieces.begin(), std::move(master));
          }
          break;
        }
        case CellKind::kCore: {
          for (std::int32_t r : cell.regions) {
            const CellRegion& R = g.regions[r];
            if (R.loops.empty()) continue;
            const auto& loop = R.loops[0];
            const std::size_t n = loop.size();
            auto role = [&](std::size_t i) { return g.edges[loop[i % n].edge].role; };
            std::size_t rim_start = n;
            for (std::size_t i = 0; i < n; ++i)
              if (role(i) == CellEdgeRole::kCoreRim && role(i + n - 1) != CellEdgeRole::kCoreRim) { rim_start = i; break; }
            if (rim_start == n) throw GeometryError(what + ": its region has no core rim");
            std::vector<EdgeUse> rim, top, bottom;
            std::size_t i = rim_start;
            while (role(i) == CellEdgeRole::kCoreRim && rim.size() < n) rim.push_back(loop[i++ % n]);
            while (role(i) != CellEdgeRole::kAxis && role(i) != CellEdgeRole::kCoreRim && top.size() < n) top.push_back(loop[i++ % n]);
            std::size_t j = rim_start + n - 1;
            while (role(j) != CellEdgeRole::kAxis && role(j) != CellEdgeRole::kCoreRim && bottom.size() < n) bottom.push_back(loop[j-- % n]);
            std::reverse(bottom.begin(), bottom.end());
            if (top.empty() || bottom.empty()) throw GeometryError(what + ": its region has no caps between the rim and the axis");
            detail::CoreSweepInput ci2;
            for (auto v : pm.run_nodes(g, rim, what)) ci2.rim.push_back(nodes2d[v]);
            std::vector<Vec2> top_line = run_polyline(g, top);  // rim top -> axis
            std::reverse(top_line.begin(), top_line.end());
            ci2.top_cap = top_line;
            ci2.bottom_cap = run_polyline(g, bottom);  // axis -> rim bottom
            if (ci2.rim.front().y > ci2.rim.back().y) {
              std::reverse(ci2.rim.begin(), ci2.rim.end());
              std::swap(ci2.top_cap, ci2.bottom_cap);
            }
            ci2.divisions = gl.divisions;
            ci2.phase_rad = gl.phase;
            ci2.component = R.component >= 0 ? R.component : cell.component;
            ci2.cell = cell.id;
            HexMesh piece;
            out.direct_quadrilaterals += detail::sweep_core(ci2, emr.axis, piece);
            out.pieces.push_back(std::move(piece));
          }
          break;
        }
        case CellKind::kSector: {
          if (cell.column < 0 || column_owner[cell.column] != cell.id) break;
          const Column& col = emr.columns[cell.column];
          const std::string cw = "column " + std::to_string(col.id) + " (" + what + ")";
          ColumnMeshInput in;
          if (!col.substrip_lines.empty()) side_by_side_layers(pm, g, col, cw, in);
          for (std::size_t s = 0; s < col.segments.size() && col.substrip_lines.empty(); ++s) {
            const ColumnSegment& seg = col.segments[s];
            const auto rows = region_rows(pm, g, seg.region, seg.sides, cw + " segment " + std::to_string(s));
            for (std::size_t k = 0; k < rows.size(); ++k) {
              std::vector<Vec2> layer;
              for (auto v : rows[k]) layer.push_back(nodes2d[v]);
              if (k == 0 && s > 0) {
                if (in.layers.back() != layer) throw GeometryError(cw + ": consecutive segments do not share their layer");
                continue;
              }
              if (k > 0) in.layer_segment.push_back(static_cast<std::int32_t>(s));
              in.layers.push_back(std::move(layer));
            }
          }
          const GroupList& cg = list_of(col.angular_group >= 0 ? col.angular_group : cell.angular_group);
          in.group_divisions = cg.divisions;
          in.phase_rad = cg.phase;
          in.size_abs = pm.size_abs;
          in.pattern = true;
          in.free_sides = detail::find_free_linking_sides(g, col);
          ColumnMeshResult cr = mesh_swept_column(assembly, emr.axis, col, in);
          if (col.reflected && !cr.reflected)
            out.warnings.push_back(cw + " is reflected but meshed as a whole sector: " + cr.reflection_note);
          out.direct_hexahedra += cr.direct_hexahedra;
          out.direct_quadrilaterals += cr.direct_quadrilaterals;
          out.pieces.push_back(std::move(cr.mesh));
          break;
        }
        case CellKind::kTransition: {
          if (cell.transition < 0 || cell.transition >= static_cast<std::int32_t>(emr.transitions.size()))
            throw GeometryError(what + ": no transition band");
          const TransitionBand& band = emr.transitions[cell.transition];
          // Stacked bands are meshed as one by the first of the stack.
          const std::vector<std::int32_t> members =
              band.stack.size() > 1 ? band.stack : std::vector<std::int32_t>{cell.transition};
          if (members.front() != cell.transition) break;
          const GroupList& fine = list_of(band.fine_group);
          const GroupList& coarse = list_of(band.coarse_group);
          TransitionMeshInput in;
          in.steps = plan_transition_steps(fine.divisions, coarse.divisions);
          in.buffer_rows = 1;
          for (std::int32_t m : members) {
            const TransitionBand& mb = emr.transitions[m];
            const auto rows = region_rows(pm, g, mb.region, mb.sides, what);
            if (static_cast<int>(rows.size()) - 1 != static_cast<int>(in.steps.size()) + 2 * in.buffer_rows)
              throw GeometryError(what + ": its band has " + std::to_string(rows.size() - 1) + " rows, the templates need " +
                                  std::to_string(in.steps.size() + 2));
            std::vector<std::vector<Vec2>> lines(rows.front().size());
            for (const auto& row : rows)
              for (std::size_t i = 0; i < row.size(); ++i) lines[i].push_back(nodes2d[row[i]]);
            if (!in.lines.empty()) {
              if (in.lines.back() != lines.front()) throw GeometryError(what + ": stacked bands do not share their cap");
              lines.erase(lines.begin());
            }
            for (auto& line : lines) in.lines.push_back(std::move(line));
            in.interval_components.resize(in.lines.size() - 1, emr.cells[mb.cell].component);
            in.interval_cells.resize(in.lines.size() - 1, mb.cell);
          }
          if (std::abs(fine.phase - coarse.phase) > 1e-12)
            out.warnings.push_back(what + ": the coarse group's phase differs from the fine group's");
          in.fine_divisions = fine.divisions;
          in.fine_phase_rad = fine.phase;
          in.component = cell.component;
          in.cell = cell.id;
          TransitionMeshResult tr = mesh_transition_band(emr.axis, in);
          out.direct_hexahedra += tr.direct_hexahedra;
          out.pieces.push_back(std::move(tr.mesh));
          break;
        }
        case CellKind::kResidual:
          break;
      }
    } catch (const Error& e) {
      if (options.require_complete) throw;
      out.pieces.clear();
      out.direct_hexahedra = out.direct_quadrilaterals = 0;
      out.warnings.push_back(what + " could not be meshed and is left out: " + e.what());
      if (cell.kind == CellKind::kSector && cell.column >= 0) {
        for (const EmrCell& other : emr.cells)
          if (other.kind == CellKind::kSector && other.column == cell.column) out.unmeshed.push_back(other.id);
      } else if (cell.kind == CellKind::kTransition && cell.transition >= 0 &&
                 emr.transitions[cell.transition].stack.size() > 1) {
        for (std::int32_t m : emr.transitions[cell.transition].stack) out.unmeshed.push_back(emr.transitions[m].cell);
      } else {
        out.unmeshed.push_back(cell.id);
      }
    }
  };
  {
    tbb::task_arena arena(std::max(1, options.threads));
    // Exceptions (require_complete) propagate out of parallel_for to here.
    arena.execute([&] {
      tbb::parallel_for(std::size_t(0), emr.cells.size(), [&](std::size_t ci) { mesh_cell(ci); });
    });
  }
  lap("cells");
  if (progress) progress("join", 0.0);

  // Assemble in cell order; congruent members as the master's mesh rotated.
  std::vector<HexMesh> pieces;
  for (auto& o : outputs) {
    res.direct_hexahedra += o.direct_hexahedra;
    res.direct_quadrilaterals += o.direct_quadrilaterals;
    res.warnings.insert(res.warnings.end(), o.warnings.begin(), o.warnings.end());
    res.unmeshed_cells.insert(res.unmeshed_cells.end(), o.unmeshed.begin(), o.unmeshed.end());
    for (auto& p : o.pieces)
      if (!p.hexes.empty()) pieces.push_back(std::move(p));
  }
  for (const auto& set : emr.congruent) {
    HexMesh master;
    for (const HexMesh& p : pieces) {
      std::vector<std::uint32_t> local(p.nodes.size(), UINT32_MAX);
      for (std::size_t h = 0; h < p.hexes.size(); ++h) {
        if (p.component_ids.empty() || p.component_ids[h] != set.master) continue;
        Hex hex = p.hexes[h];
        for (auto& v : hex) {
          if (local[v] == UINT32_MAX) {
            local[v] = static_cast<std::uint32_t>(master.nodes.size());
            master.nodes.push_back(p.nodes[v]);
          }
          v = local[v];
        }
        master.hexes.push_back(hex);
        master.component_ids.push_back(set.master);
        master.cell_ids.push_back(p.cell_ids.empty() ? 0 : p.cell_ids[h]);
        master.kind_ids.push_back(p.kind_ids.empty() ? 0 : p.kind_ids[h]);
      }
    }
    if (master.hexes.empty()) continue;
    for (std::size_t m = 0; m < set.members.size(); ++m) {
      if (set.members[m] == set.master) continue;
      HexMesh copy = master;
      detail::rotate_piece(copy, emr.axis, m < set.rotations_rad.size() ? set.rotations_rad[m] : 0.0);
      std::fill(copy.component_ids.begin(), copy.component_ids.end(), set.members[m]);
      pieces.push_back(std::move(copy));
    }
  }
  std::sort(res.unmeshed_cells.begin(), res.unmeshed_cells.end());
  res.unmeshed_cells.erase(std::unique(res.unmeshed_cells.begin(), res.unmeshed_cells.end()), res.unmeshed_cells.end());
  res.mesh = detail::join_pieces(pieces, tolerance.floor_abs(), &res.merged_nodes);
  for (const auto& c : assembly.components) res.mesh.component_names.push_back(c.name);
  lap("join");
  if (progress) progress("join", 1.0);
  return res;
}

namespace {

// The cell whose region the cell graph's quad mesh could not mesh (QuadRegionError's label
// is the cell-graph region index, mesh_emr_profile.cpp): -1 when the error names no region.
std::int32_t find_failed_profile_cell(const Emr& emr, const GeometryError& error) {
  const auto* region_error = dynamic_cast<const QuadRegionError*>(&error);
  if (!region_error) return -1;
  const std::int32_t region = region_error->region_label();
  if (region < 0 || region >= static_cast<std::int32_t>(emr.graph.regions.size())) return -1;
  const std::int32_t cell = emr.graph.regions[region].cell;
  return cell >= 0 && cell < static_cast<std::int32_t>(emr.cells.size()) ? cell : -1;
}

}  // namespace

// A cell whose region cannot be quad-meshed fails the one quad mesh of the whole cell graph:
// that cell (a sector cell: its whole column; a stacked band: the stack) is made residual,
// with the failure as its note, and the assembly meshed again without it, so one bad cell is
// reported and left out instead of failing the whole mesh. At most 8 cells are left out so.
EmrMeshResult mesh_emr(const Assembly& assembly, const Emr& emr, const EmrMeshOptions& options,
                       const ProgressFn& progress) {
  std::optional<Emr> patched;
  for (int attempt = 0;; ++attempt) {
    const Emr& current = patched ? *patched : emr;
    try {
      return mesh_emr_once(assembly, current, options, progress);
    } catch (const GeometryError& e) {
      if (options.require_complete || attempt >= 8) throw;
      const std::int32_t failed = find_failed_profile_cell(current, e);
      if (failed < 0 || current.cells[failed].kind == CellKind::kResidual) throw;
      if (!patched) patched = emr;
      Emr& p = *patched;
      std::vector<std::int32_t> out{failed};
      const EmrCell& fc = p.cells[failed];
      if (fc.kind == CellKind::kSector && fc.column >= 0) {
        for (const EmrCell& other : p.cells)
          if (other.kind == CellKind::kSector && other.column == fc.column && other.id != failed) out.push_back(other.id);
      } else if (fc.kind == CellKind::kTransition && fc.transition >= 0 &&
                 fc.transition < static_cast<std::int32_t>(p.transitions.size())) {
        for (std::int32_t m : p.transitions[fc.transition].stack)
          if (p.transitions[m].cell != failed) out.push_back(p.transitions[m].cell);
      }
      const std::string why = "could not be meshed (" + cell_name(assembly, current, failed) + ": " + e.what() + ")";
      for (std::int32_t c : out) {
        p.cells[c].kind = CellKind::kResidual;
        p.cells[c].order = 0;
        p.cells[c].note = why;
      }
    }
  }
}

}  // namespace symhex
