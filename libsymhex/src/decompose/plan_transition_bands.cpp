// Transition bands of the coarse intent: placement beside columns, checks after the pass
// that inserted them, the EMR entries (docs/transitions.md "Bands in the decomposition").
#include "decompose/plan_transition_bands.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "symhex/core/error.h"
#include "symhex/sweep/mesh_transition_band.h"

namespace symhex::detail {

namespace {

constexpr double kTwoPi = 2 * M_PI;

// Coordinate along which the band's lines are constant (u) and the one along them (v).
double coord_u(const BandPlan& b, const Vec2& p) { return b.across_z ? p.y : p.x; }
double coord_v(const BandPlan& b, const Vec2& p) { return b.across_z ? p.x : p.y; }

// The size-based division count at radius r (as decompose_assembly's angular groups).
int size_count(double r_max, double H) { return std::max(8, 4 * static_cast<int>(std::ceil(kTwoPi * r_max / H / 4.0))); }

// One material interval of one region on a line u = const.
struct Hit {
  double v0 = 0, v1 = 0;
  std::int32_t region = -1;
  std::int32_t edge0 = -1, edge1 = -1;  // the cell-graph edges the interval ends on
};

// Region intervals along the line u = const (across_z false: r = u, v = z; true: z = u, v = r).
std::vector<Hit> cut_line(const CellGraph& g, bool across_z, double u) {
  std::vector<Hit> out;
  for (std::size_t r = 0; r < g.regions.size(); ++r) {
    const CellRegion& R = g.regions[r];
    if (R.component < 0) continue;
    std::vector<std::pair<double, std::int32_t>> xs;
    for (const auto& loop : R.loops)
      for (const EdgeUse& use : loop) {
        const auto pts = edge_use_points(g, use);
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
          const Vec2 a = pts[i], b = pts[i + 1];
          const double ua = across_z ? a.y : a.x, ub = across_z ? b.y : b.x;
          const double va = across_z ? a.x : a.y, vb = across_z ? b.x : b.y;
          if ((ua > u) != (ub > u)) xs.push_back({va + (u - ua) * (vb - va) / (ub - ua), use.edge});
        }
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
      out.push_back({xs[k].first, xs[k + 1].first, static_cast<std::int32_t>(r), xs[k].second, xs[k + 1].second});
  }
  std::sort(out.begin(), out.end(), [](const Hit& a, const Hit& b) { return a.v0 < b.v0; });
  return out;
}

bool free_edge(const CellGraph& g, std::int32_t e) {
  return e >= 0 && g.edges[e].role == CellEdgeRole::kBoundary && g.edges[e].labels.size() <= 1;
}

// The coarse count of a band: the largest M_fine / 2^b 3^a not above `target` (the
// size-based count of the material beyond) that plan_transition_steps accepts (at least 8
// divisions, even when b > 0) and that is a multiple of `unit`; returns the ratio
// (1: none, M_fine is not above the target or nothing fits).
int choose_ratio(int m_fine, int target, int unit) {
  if (m_fine <= target) return 1;
  int best = 1, best_mc = 0;
  for (int q2 = 1; q2 <= m_fine; q2 *= 2)
    for (int q = q2; q <= m_fine; q *= 3) {
      if (q == 1 || m_fine % q != 0) continue;
      const int mc = m_fine / q;
      if (mc < 8 || mc > target || mc % unit != 0 || (q2 > 1 && mc % 2 != 0)) continue;
      if (mc > best_mc) { best_mc = mc; best = q; }
    }
  return best;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// The region's points' largest r.
double region_r_max(const CellGraph& g, std::int32_t r) {
  double m = 0;
  for (const auto& loop : g.regions[r].loops)
    for (const Vec2& p : loop_points(g, loop)) m = std::max(m, p.x);
  return m;
}

}  // namespace

std::vector<std::int32_t> find_revolve_pieces(const CellGraph& g, const std::vector<char>& revolve,
                                              const std::vector<std::int32_t>& component_of_region) {
  const std::size_t n = g.regions.size();
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::vector<std::int32_t>> edge_regions(g.edges.size());
  for (std::size_t r = 0; r < n; ++r)
    if (r < revolve.size() && revolve[r])
      for (const auto& loop : g.regions[r].loops)
        for (const EdgeUse& u : loop) edge_regions[u.edge].push_back(static_cast<std::int32_t>(r));
  for (const auto& er : edge_regions)
    for (std::size_t i = 1; i < er.size(); ++i)
      if (component_of_region[er[0]] == component_of_region[er[i]]) {
        const std::int32_t a = find(er[0]), b = find(er[i]);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the piece's first region
      }
  std::vector<std::int32_t> piece(n, -1), id_of_root(n, -1);
  std::int32_t next = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (r >= revolve.size() || !revolve[r]) continue;
    const std::int32_t root = find(static_cast<std::int32_t>(r));
    if (id_of_root[root] < 0) id_of_root[root] = next++;
    piece[r] = id_of_root[root];
  }
  return piece;
}

bool band_contains(const BandPlan& b, const Vec2& p) {
  const double u = coord_u(b, p), v = coord_v(b, p);
  const double u0 = std::min(b.fine_line, b.far_line), u1 = std::max(b.fine_line, b.far_line);
  return u > u0 && u < u1 && v > b.lo && v < b.hi;
}

void append_band_cuts(const std::vector<BandPlan>& bands, std::vector<CutSegment>& cuts) {
  for (const BandPlan& b : bands) {
    const double m = 0.05 * (b.hi - b.lo);
    for (double u : {b.far_line, b.fine_line}) {
      Vec2 a = b.across_z ? Vec2{b.lo - m, u} : Vec2{u, b.lo - m};
      Vec2 c = b.across_z ? Vec2{b.hi + m, u} : Vec2{u, b.hi + m};
      a.x = std::max(a.x, 0.0);
      c.x = std::max(c.x, 0.0);
      cuts.push_back({a, c, CellEdgeRole::kCut});
    }
  }
}

std::vector<char> find_band_coarse_edges(const CellGraph& g, const std::vector<std::int32_t>& band_of_region,
                                         const std::vector<BandPlan>& bands, double tol) {
  std::vector<char> out(g.edges.size(), 0);
  for (std::size_t r = 0; r < g.regions.size(); ++r) {
    const std::int32_t b = r < band_of_region.size() ? band_of_region[r] : -1;
    if (b < 0 || b >= static_cast<std::int32_t>(bands.size())) continue;
    for (const auto& loop : g.regions[r].loops)
      for (const EdgeUse& use : loop) {
        bool on = true;
        for (const Vec2& p : edge_use_points(g, use))
          if (std::abs(coord_u(bands[b], p) - bands[b].far_line) > tol) { on = false; break; }
        if (on) out[use.edge] = 1;
      }
  }
  return out;
}

namespace {

// Row heights at full grading, fine side first: the fine buffer one fine edge, template row i
// 1.5 of its own fine edge, the coarse buffer half a coarse edge, each edge measured where the
// row starts (growth: the relative change of the arc length per unit distance across the band).
std::vector<double> full_row_heights(const std::vector<std::int32_t>& steps, double fine_edge, double growth) {
  std::vector<double> h;
  double w = fine_edge, d = 0;
  auto push = [&](double factor) {
    const double dh = factor * w * std::max(0.1, 1 + growth * d);
    h.push_back(dh);
    d += dh;
  };
  push(1.0);
  for (auto s : steps) {
    push(1.5);
    w *= s;
  }
  push(0.5);
  return h;
}

// Least share of its graded height a buffer row keeps, and of its 1.5 fine edges a template row
// keeps (1.0 fine edge: min SJ about 0.59 flat, docs/transitions.md) when the band is thinner.
constexpr double kBufferFloor = 0.35;
constexpr double kTemplateFloor = 1.0 / 1.5;

}  // namespace

std::vector<double> grade_band_rows(const std::vector<std::int32_t>& steps, double fine_edge, double thickness,
                                    double growth) {
  std::vector<double> h = full_row_heights(steps, fine_edge, growth);
  const double total = std::accumulate(h.begin(), h.end(), 0.0);
  if (thickness > 0 && thickness < total) {
    // Buffer rows (plain structured rows, near 1 at any height) give way first, then the
    // templates, whose quality falls with their height against their fine edge.
    const double B = h.front() + h.back(), S = total - B;
    double a = 1, b = (thickness - S) / B;
    if (b < kBufferFloor) {
      b = kBufferFloor;
      a = (thickness - b * B) / S;
      if (a < kTemplateFloor) {
        const double shrink = thickness / (kTemplateFloor * S + kBufferFloor * B);
        a = kTemplateFloor * shrink;
        b = kBufferFloor * shrink;
      }
    }
    h.front() *= b;
    h.back() *= b;
    for (std::size_t i = 1; i + 1 < h.size(); ++i) h[i] *= a;
  }
  const double sum = std::accumulate(h.begin(), h.end(), 0.0);
  std::vector<double> f{0.0};
  double acc = 0;
  for (std::size_t i = 0; i + 1 < h.size(); ++i) f.push_back((acc += h[i]) / sum);
  f.push_back(1.0);
  return f;
}

double measure_min_band_thickness(const std::vector<std::int32_t>& steps, double fine_edge, double growth) {
  const std::vector<double> h = full_row_heights(steps, fine_edge, growth);
  const double total = std::accumulate(h.begin(), h.end(), 0.0);
  const double B = h.front() + h.back();
  return kTemplateFloor * (total - B) + kBufferFloor * B;
}

double measure_band_thickness(const std::vector<std::int32_t>& steps, double fine_edge, double growth) {
  const std::vector<double> h = full_row_heights(steps, fine_edge, growth);
  return std::accumulate(h.begin(), h.end(), 0.0);
}

std::vector<BandPlan> plan_transition_bands(const Emr& emr, double H, double tol, std::vector<std::string>& warnings) {
  std::vector<BandPlan> plans;
  const CellGraph& g = emr.graph;
  for (const Column& col : emr.columns) {
    if (col.angular_group < 0 || col.segments.empty()) continue;
    const AngularGroup& grp = emr.groups[col.angular_group];
    if (grp.lcm <= 1) continue;
    const std::string cname = "column " + std::to_string(col.id) + " (C" + std::to_string(col.order) + ")";
    bool residual = false;
    for (const auto& s : col.segments) residual = residual || emr.cells[s.cell].kind != CellKind::kSector;
    if (residual) continue;
    if (col.sweep == SweepKind::kOblique) {
      warnings.push_back("coarse intent: no transition band beside " + cname + ": oblique columns get none; its group stays fine");
      continue;
    }
    const bool across_z = col.sweep == SweepKind::kRadial;
    // Linking lines and the column's extent along them.
    // Linking lines: the outermost linking-side lines of all segments (side-by-side segments
    // have linking sides inside the strip too, between their sub-strips).
    double lmin = 1e300, lmax = -1e300, ext_lo = 1e300, ext_hi = -1e300;
    for (const auto& s : col.segments) {
      for (int k : {1, 3})
        for (const EdgeUse& use : s.sides[k])
          for (const Vec2& p : edge_use_points(g, use)) {
            lmin = std::min(lmin, across_z ? p.y : p.x);
            lmax = std::max(lmax, across_z ? p.y : p.x);
          }
      for (const Vec2& p : loop_points(g, g.regions[s.region].loops[0])) {
        ext_lo = std::min(ext_lo, across_z ? p.x : p.y);
        ext_hi = std::max(ext_hi, across_z ? p.x : p.y);
      }
    }
    if (!(lmin < lmax)) continue;
    const int M = grp.divisions;
    for (int side = 0; side < 2; ++side) {
      const double c0 = side == 0 ? lmin : lmax;
      const double dir = side == 0 ? -1.0 : 1.0;
      const std::string where = std::string(across_z ? "z = " : "r = ") + fmt(c0);
      const double delta = std::max(10 * tol, 1e-3 * H);
      // What lies beside the linking side.
      // What lies beside the linking side: a chain of touching intervals (stacked
      // components meet at interfaces) overlapping the column's extent.
      const double touch = std::max(tol, 1e-9 * H);
      auto chain_at = [&](double u, double lo, double hi) {
        const std::vector<Hit> hits = cut_line(g, across_z, u);
        int first = -1, last = -1;
        for (int i = 0; i < static_cast<int>(hits.size()); ++i)
          if (std::min(hits[i].v1, hi) - std::max(hits[i].v0, lo) > delta) {
            if (first < 0) first = i;
            last = i;
          }
        std::vector<Hit> chain;
        if (first < 0) return chain;
        while (first > 0 && std::abs(hits[first - 1].v1 - hits[first].v0) <= touch) --first;
        while (last + 1 < static_cast<int>(hits.size()) && std::abs(hits[last].v1 - hits[last + 1].v0) <= touch) ++last;
        for (int i = first; i <= last; ++i) {
          if (i > first && std::abs(hits[i - 1].v1 - hits[i].v0) > touch) return std::vector<Hit>{};  // gaps: not one piece
          chain.push_back(hits[i]);
        }
        return chain;
      };
      const std::vector<Hit> beside = chain_at(c0 + dir * delta, ext_lo, ext_hi);
      if (beside.empty()) continue;  // void beside the column: no band needed
      std::vector<std::int32_t> seq;
      bool revolve = true, other_column = false;
      double r_region_max = 0;
      for (const Hit& h : beside) {
        seq.push_back(h.region);
        const EmrCell& rc = emr.cells[g.regions[h.region].cell];
        other_column = other_column || rc.kind == CellKind::kSector || rc.kind == CellKind::kResidual;
        revolve = revolve && rc.kind == CellKind::kRevolve && rc.angular_group == col.angular_group;
        r_region_max = std::max(r_region_max, region_r_max(g, h.region));
      }
      if (other_column) continue;  // another column beside: the fine zone goes on
      // The coarse count the material beside would have, and the ratio nearest to it.
      const double r_beyond = (!across_z && dir < 0) ? c0 : r_region_max;
      int q = 1;
      std::vector<std::int32_t> steps;
      double T_full = 0, w0 = 0, growth = 0;
      {
        const double r_fine = across_z ? beside.back().v1 : c0;
        w0 = kTwoPi * r_fine / M;
        growth = across_z ? 0.0 : dir / r_fine;
        // Inner bands: the material beyond ends nearer the axis; one refinement of the estimate.
        int target = size_count(r_beyond, H);
        q = choose_ratio(M, target, 1);
        if (q > 1 && !across_z && dir < 0) {
          const double t = measure_band_thickness(plan_transition_steps(M, M / q), w0, growth);
          q = choose_ratio(M, size_count(std::max(c0 - t, 0.0), H), 1);
        }
        if (q == 1) continue;  // the size-based count is not coarser than M_fine: stays fine
        steps = plan_transition_steps(M, M / q);
        T_full = measure_band_thickness(steps, w0, growth);
      }
      std::ostringstream why;
      why << "coarse intent: no transition band beside " << cname << " at " << where << " (" << M << " -> " << M / q
          << " divisions, needs " << fmt(T_full) << " of revolve material): ";
      if (!revolve) {
        why << "the material beside it is not revolve material of its group; its group stays fine";
        warnings.push_back(why.str());
        continue;
      }
      // Room: lines away from the column while the material stays the same chain of
      // regions between free caps.
      const double step = std::min(H, T_full) / 8;
      double lo = beside.front().v0, hi = beside.back().v1, room = 0;
      std::string stop;
      const double reach = T_full + 2 * H;
      // The extent of the previous line: a jump of more than H/2 from one line to the next (a
      // step of the profile, as the toothed disc's hub at r = 18 beside its teeth column) would
      // make the band L-shaped, not four-sided (a sloped cap changes by at most its slope x H/8).
      double prev_lo = lo, prev_hi = hi;
      for (double d = delta; d <= reach + 1e-12; d += step) {
        const double u = c0 + dir * std::min(d, reach);
        if (!across_z && u <= std::max(emr.core_radius_abs, 0.0) + 0.5 * H) { stop = "the axis or core is near"; break; }
        if (across_z && u <= 0) break;
        const std::vector<Hit> on = chain_at(u, lo - step, hi + step);
        if (on.empty()) { stop = "the material ends"; break; }
        bool same = on.size() == seq.size();
        for (std::size_t i = 0; same && i < on.size(); ++i) same = on[i].region == seq[i];
        if (!same) { stop = "other material or cells lie within it"; break; }
        if (!free_edge(g, on.front().edge0) || !free_edge(g, on.back().edge1)) {
          stop = "its caps are not free surface (an interface or cut)";
          break;
        }
        if (std::abs(on.front().v0 - prev_lo) > 0.5 * H || std::abs(on.back().v1 - prev_hi) > 0.5 * H) {
          stop = "the material's extent steps (a corner of the profile)";
          break;
        }
        prev_lo = on.front().v0;
        prev_hi = on.back().v1;
        room = d;
        if (room <= T_full + 0.5 * H) {
          lo = std::min(lo, on.front().v0);
          hi = std::max(hi, on.back().v1);
        }
      }
      const double available = room - 0.5 * H;  // leave some revolve material beyond the band
      const double scale = std::min(1.0, available / T_full);
      if (!(available >= measure_min_band_thickness(steps, w0, growth))) {
        why << "no room (" << fmt(std::max(room, 0.0)) << " before " << (stop.empty() ? "the reach" : stop)
            << "); its group stays fine";
        warnings.push_back(why.str());
        continue;
      }
      BandPlan b;
      b.column = col.id;
      b.across_z = across_z;
      b.fine_line = c0;
      b.far_line = c0 + dir * scale * T_full;
      b.lo = lo;
      b.hi = hi;
      b.fine_divisions = M;
      b.coarse_divisions = M / q;
      std::ostringstream note;
      note << "band beside " << cname << " from " << where << " to " << fmt(b.far_line) << " (" << M << " -> " << M / q
           << ", rows at " << fmt(scale) << " of the graded thickness " << fmt(T_full) << ")";
      b.note = note.str();
      bool overlaps = false;
      for (const BandPlan& o : plans)
        if (o.across_z == b.across_z && std::min(std::max(o.fine_line, o.far_line), std::max(b.fine_line, b.far_line)) >
                                            std::max(std::min(o.fine_line, o.far_line), std::min(b.fine_line, b.far_line)) &&
            std::min(o.hi, b.hi) > std::max(o.lo, b.lo))
          overlaps = true;
      if (overlaps) {
        why << "it would overlap another band; its group stays fine";
        warnings.push_back(why.str());
        continue;
      }
      plans.push_back(b);
    }
  }
  return plans;
}

std::vector<std::int32_t> finish_transition_bands(Emr& emr, const std::vector<BandPlan>& bands, double H, double tol,
                                                  std::vector<std::string>& warnings) {
  CellGraph& g = emr.graph;
  const std::int32_t nb = static_cast<std::int32_t>(bands.size());
  std::vector<std::int32_t> failed;
  auto fail = [&](std::int32_t b, const std::string& why) {
    if (std::find(failed.begin(), failed.end(), b) != failed.end()) return;
    failed.push_back(b);
    warnings.push_back("coarse intent: " + bands[b].note + " dropped: " + why + "; its group stays fine there");
  };
  auto is_failed = [&](std::int32_t b) { return std::find(failed.begin(), failed.end(), b) != failed.end(); };
  std::vector<std::vector<std::int32_t>> regions_of(nb);
  std::vector<std::vector<std::int32_t>> edge_regions(g.edges.size());
  std::vector<std::int32_t> plan_of_region(g.regions.size(), -1);
  for (std::size_t r = 0; r < g.regions.size(); ++r) {
    const CellRegion& R = g.regions[r];
    for (const auto& loop : R.loops)
      for (const EdgeUse& u : loop) edge_regions[u.edge].push_back(static_cast<std::int32_t>(r));
    if (R.cell < 0) continue;
    const EmrCell& c = emr.cells[R.cell];
    if (c.kind == CellKind::kTransition && c.transition >= 0 && c.transition < nb) {
      regions_of[c.transition].push_back(static_cast<std::int32_t>(r));
      plan_of_region[r] = c.transition;
    }
  }
  // Per plan: its bands (one per region: stacked components), in line order.
  std::vector<std::vector<TransitionBand>> out(nb);
  std::vector<std::int32_t> coarse_of(nb, -1), fine_of(nb, -1);
  for (std::int32_t b = 0; b < nb; ++b) {
    const BandPlan& P = bands[b];
    if (regions_of[b].empty()) { fail(b, "it holds no region"); continue; }
    std::vector<TransitionBand> members;
    std::string problem;
    for (std::int32_t r : regions_of[b]) {
      const CellRegion& R = g.regions[r];
      if (R.loops.size() != 1) { problem = "its region has holes"; break; }
      if (emr.cells[R.cell].regions.size() != 1) { problem = "its cell has more than one region"; break; }
      const auto& loop = R.loops[0];
      const std::size_t n = loop.size();
      auto on_line = [&](const EdgeUse& u, double line) {
        for (const Vec2& p : edge_use_points(g, u))
          if (std::abs(coord_u(P, p) - line) > tol) return false;
        return true;
      };
      // A cap edge is free surface, or an interface with the next stacked band of this plan.
      auto cap_ok = [&](const EdgeUse& u) {
        if (free_edge(g, u.edge)) return true;
        for (std::int32_t o : edge_regions[u.edge])
          if (o != r && plan_of_region[o] != b) return false;
        return edge_regions[u.edge].size() == 2;
      };
      std::vector<int> tag(n, 0);
      for (std::size_t i = 0; i < n; ++i) tag[i] = on_line(loop[i], P.fine_line) ? 1 : on_line(loop[i], P.far_line) ? 2 : 0;
      std::size_t start = n;
      for (std::size_t i = 0; i < n; ++i)
        if (tag[i] == 1 && tag[(i + n - 1) % n] != 1) { start = i; break; }
      TransitionBand tb;
      bool ok = start < n;
      int phase = 0;
      for (std::size_t k = 0; ok && k < n; ++k) {
        const EdgeUse& u = loop[(start + k) % n];
        const int t = tag[(start + k) % n];
        if (phase == 0 && t != 1) phase = 1;
        if (phase == 1 && t == 2) phase = 2;
        if (phase == 2 && t != 2) phase = 3;
        if ((phase == 1 || phase == 3) && t != 0) ok = false;
        if ((phase == 1 || phase == 3) && ok && !cap_ok(u)) { problem = "a cap is neither free surface nor shared with a stacked band"; ok = false; }
        tb.sides[phase].push_back(u);
      }
      if (!ok || tb.sides[1].empty() || tb.sides[2].empty() || tb.sides[3].empty()) {
        if (problem.empty()) problem = "its region is not four-sided (fine side, cap, coarse side, cap)";
        break;
      }
      tb.cell = R.cell;
      tb.region = r;
      tb.fine_group = emr.cells[R.cell].angular_group;
      members.push_back(tb);
    }
    if (!problem.empty()) { fail(b, problem); continue; }
    // Line order: from the member whose sides[3] is free surface, through shared caps.
    std::vector<TransitionBand> ordered;
    std::vector<char> used(members.size(), 0);
    for (std::size_t i = 0; i < members.size() && ordered.empty(); ++i)
      if (free_edge(g, members[i].sides[3].front().edge)) { ordered.push_back(members[i]); used[i] = 1; }
    while (!ordered.empty() && ordered.size() < members.size()) {
      const std::int32_t e = ordered.back().sides[1].front().edge;
      std::size_t next = members.size();
      for (std::size_t i = 0; i < members.size(); ++i)
        if (!used[i] && members[i].sides[3].back().edge == e) next = i;
      if (next == members.size()) break;
      ordered.push_back(members[next]);
      used[next] = 1;
    }
    if (ordered.size() != members.size()) { fail(b, "its stacked pieces do not follow each other cap to cap"); continue; }
    for (std::size_t i = 0; i < ordered.size(); ++i)
      if (!free_edge(g, ordered[i].sides[1].front().edge) != (i + 1 < ordered.size())) problem = "x";
    if (!problem.empty()) { fail(b, "its stacked pieces do not end on free caps"); continue; }
    // Groups: the column's group, the material beyond in one other group without columns.
    const std::int32_t fine = ordered.front().fine_group;
    std::int32_t coarse = -1;
    bool mixed = false;
    for (const TransitionBand& tb : ordered) {
      mixed = mixed || tb.fine_group != fine;
      for (const EdgeUse& u : tb.sides[2])
        for (std::int32_t o : edge_regions[u.edge]) {
          if (o == tb.region) continue;
          const std::int32_t grp = emr.cells[g.regions[o].cell].angular_group;
          if (coarse >= 0 && grp != coarse) mixed = true;
          coarse = grp;
        }
    }
    if (P.column >= 0 && P.column < static_cast<std::int32_t>(emr.columns.size()) && emr.columns[P.column].angular_group != fine) {
      fail(b, "it is not in its column's angular group");
      continue;
    }
    if (coarse < 0) { fail(b, "no material beyond its coarse side"); continue; }
    if (mixed) { fail(b, "the material beyond it is in more than one angular group"); continue; }
    if (coarse == fine) {
      fail(b, "the material beyond it is joined to the column's group elsewhere (a side of the column without a band)");
      continue;
    }
    if (emr.groups[coarse].lcm > 1) { fail(b, "the material beyond it holds columns"); continue; }
    for (auto& tb : ordered) tb.coarse_group = coarse;
    coarse_of[b] = coarse;
    fine_of[b] = fine;
    out[b] = std::move(ordered);
  }
  // Per coarse group: one fine group, one ratio.
  std::vector<std::int32_t> groups_done;
  for (std::int32_t b = 0; b < nb; ++b) {
    if (coarse_of[b] < 0 || is_failed(b)) continue;
    const std::int32_t cg = coarse_of[b];
    if (std::find(groups_done.begin(), groups_done.end(), cg) != groups_done.end()) continue;
    groups_done.push_back(cg);
    std::vector<std::int32_t> plans;
    for (std::int32_t o = 0; o < nb; ++o)
      if (coarse_of[o] == cg && !is_failed(o)) plans.push_back(o);
    bool same_fine = true;
    for (auto o : plans) same_fine = same_fine && fine_of[o] == fine_of[b];
    if (!same_fine) {
      for (auto o : plans) fail(o, "the material beyond it borders bands of two fine groups");
      continue;
    }
    const AngularGroup& fg = emr.groups[fine_of[b]];
    const AngularGroup& cgrp = emr.groups[cg];
    double r_max = 0;
    bool core = false;
    for (auto c : cgrp.cells) {
      core = core || emr.cells[c].kind == CellKind::kCore;
      for (auto rr : emr.cells[c].regions) r_max = std::max(r_max, region_r_max(g, rr));
    }
    const int target = size_count(r_max, H);
    const int q = choose_ratio(fg.divisions, target, core ? 4 : 1);
    if (q == 1) {
      for (auto o : plans)
        fail(o, "no count M_fine / 2^b 3^a fits the material beyond (M_fine " + std::to_string(fg.divisions) +
                    ", size-based count " + std::to_string(target) + (core ? ", a multiple of 4 with its core" : "") + ")");
      continue;
    }
    const int mc = fg.divisions / q;
    const auto steps = plan_transition_steps(fg.divisions, mc);
    for (auto o : plans) {
      // Rows graded against the fine edge at the band's fine side (one grading per stack).
      double r_fine = 0;
      for (const auto& tb : out[o])
        for (const EdgeUse& u : tb.sides[0])
          for (const Vec2& p : edge_use_points(g, u)) r_fine = std::max(r_fine, p.x);
      const BandPlan& P = bands[o];
      const double growth = P.across_z ? 0.0 : (P.far_line > P.fine_line ? 1.0 : -1.0) / r_fine;
      const auto fractions =
          grade_band_rows(steps, kTwoPi * r_fine / fg.divisions, std::abs(P.far_line - P.fine_line), growth);
      for (auto& tb : out[o]) {
        tb.fine_divisions = fg.divisions;
        tb.coarse_divisions = mc;
        tb.steps = steps;
        tb.row_fractions = fractions;
      }
    }
  }
  if (!failed.empty()) return failed;
  // Commit: coarse groups' divisions and phase, the bands.
  emr.transitions.clear();
  for (std::int32_t b = 0; b < nb; ++b) {
    std::vector<std::int32_t> stack;
    for (std::size_t i = 0; i < out[b].size(); ++i) stack.push_back(static_cast<std::int32_t>(emr.transitions.size() + i));
    for (TransitionBand& tb : out[b]) {
      AngularGroup& cg = emr.groups[tb.coarse_group];
      cg.divisions = tb.coarse_divisions;
      cg.phase_rad = emr.groups[tb.fine_group].phase_rad;
      if (stack.size() > 1) tb.stack = stack;
      emr.cells[tb.cell].transition = static_cast<std::int32_t>(emr.transitions.size());
      emr.transitions.push_back(tb);
    }
  }
  return failed;
}

Emr insert_transition_bands(Emr first, const std::function<Emr(const std::vector<BandPlan>&)>& pass, double tol) {
  const double H = first.size_abs;
  std::vector<std::string> warnings;
  std::vector<BandPlan> bands = plan_transition_bands(first, H, tol, warnings);
  while (!bands.empty()) {
    Emr emr;
    try {
      emr = pass(bands);
    } catch (const Error& e) {
      warnings.push_back(std::string("coarse intent: the decomposition with transition bands failed (") + e.what() +
                         "); every group stays fine");
      break;
    }
    const std::vector<std::int32_t> failed = finish_transition_bands(emr, bands, H, tol, warnings);
    if (failed.empty()) {
      emr.warnings.insert(emr.warnings.end(), warnings.begin(), warnings.end());
      return emr;
    }
    std::vector<BandPlan> kept;
    for (std::int32_t b = 0; b < static_cast<std::int32_t>(bands.size()); ++b)
      if (std::find(failed.begin(), failed.end(), b) == failed.end()) kept.push_back(bands[b]);
    bands = std::move(kept);
  }
  first.warnings.insert(first.warnings.end(), warnings.begin(), warnings.end());
  return first;
}

}  // namespace symhex::detail
