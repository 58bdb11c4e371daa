#include "symhex/sweep/mesh_transition_band.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"

namespace symhex {
namespace {

// A template node: on the row's fine (bottom) level, its coarse (top) level, or interior.
enum class Where : std::uint8_t { kBottom, kTop, kInterior };
struct NodeRef {
  Where where;
  std::uint8_t index;
};
using TemplateQuad = std::array<NodeRef, 4>;  // counter-clockwise in (x = θ, t = across)

struct TemplateShape {
  int fine_edges = 0, coarse_edges = 0, interior = 0, parameters = 0;
  std::vector<TemplateQuad> quads;
};

constexpr NodeRef b(int i) { return {Where::kBottom, static_cast<std::uint8_t>(i)}; }
constexpr NodeRef t(int i) { return {Where::kTop, static_cast<std::uint8_t>(i)}; }
constexpr NodeRef in(int i) { return {Where::kInterior, static_cast<std::uint8_t>(i)}; }

// docs/transitions.md draws both. 3:1: interior 0 = A (left), 1 = B (mirror of A).
// 4:2: interior 0 = A (left), 1 = C (on the mirror line x = 2), 2 = B (mirror of A).
const TemplateShape& template_shape(int step) {
  static const TemplateShape k31{3, 1, 2, 2,
                                 {{b(0), b(1), in(0), t(0)},
                                  {b(1), b(2), in(1), in(0)},
                                  {b(2), b(3), t(1), in(1)},
                                  {in(0), in(1), t(1), t(0)}}};
  static const TemplateShape k42{4, 2, 3, 3,
                                 {{b(0), b(1), in(0), t(0)},
                                  {b(1), b(2), in(1), in(0)},
                                  {b(2), b(3), in(2), in(1)},
                                  {b(3), b(4), t(2), in(2)},
                                  {in(0), in(1), t(1), t(0)},
                                  {in(1), in(2), t(2), t(1)}}};
  if (step == 3) return k31;
  if (step == 2) return k42;
  throw GeometryError("transition: a template row steps by 3 (3:1) or 2 (4:2), got " + std::to_string(step));
}

struct Local {
  double x = 0, t = 0;  // x in fine edges from the template's left end, t fraction of the row interval
};

// The left half is placed from the parameters; the right half is its reflection x -> n - x.
std::array<Local, 3> place_interior(int step, const std::array<double, 3>& p) {
  std::array<Local, 3> out{};
  if (step == 3) {
    out[0] = {p[0], p[1]};
    out[1] = {3.0 - out[0].x, out[0].t};
  } else {
    out[0] = {p[0], p[1]};
    out[1] = {2.0, p[2]};
    out[2] = {4.0 - out[0].x, out[0].t};
  }
  return out;
}

struct Layout {
  int levels = 0;                      // K + 1
  std::vector<int> divisions;          // per level
  std::vector<int> row_step;           // per interval: 0 buffer, 2 or 3 template
  std::vector<std::size_t> level_offset;     // per level, within a line block
  std::vector<std::size_t> interior_offset;  // per interval (template rows), within a line block
  std::size_t block = 0;               // nodes per line
};

Layout make_layout(const TransitionMeshInput& in) {
  if (in.buffer_rows < 0)
    throw GeometryError("transition: buffer_rows must be >= 0, got " + std::to_string(in.buffer_rows));
  if (in.fine_divisions < 3)
    throw GeometryError("transition: at least 3 fine divisions are needed, got " + std::to_string(in.fine_divisions));
  Layout lay;
  const int K = static_cast<int>(in.steps.size()) + 2 * in.buffer_rows;
  if (K < 1) throw GeometryError("transition: the band has no row (no steps and no buffer rows)");
  lay.levels = K + 1;
  lay.divisions.resize(lay.levels);
  lay.row_step.assign(K, 0);
  int m = in.fine_divisions;
  lay.divisions[0] = m;
  for (int k = 0; k < K; ++k) {
    const int row = k - in.buffer_rows;
    if (row >= 0 && row < static_cast<int>(in.steps.size())) {
      const int s = in.steps[row];
      const TemplateShape& shape = template_shape(s);
      if (m % shape.fine_edges != 0)
        throw GeometryError("transition: template row " + std::to_string(row) + " (" + (s == 3 ? "3:1" : "4:2") +
                            ") needs a multiple of " + std::to_string(shape.fine_edges) +
                            " divisions on its fine side, got " + std::to_string(m));
      m /= s;
      lay.row_step[k] = s;
    }
    lay.divisions[k + 1] = m;
  }
  if (m < 3)
    throw GeometryError("transition: the coarse side needs at least 3 divisions, got " + std::to_string(m) + " (" +
                        std::to_string(in.fine_divisions) + " fine)");
  lay.level_offset.resize(lay.levels);
  lay.interior_offset.assign(K, 0);
  std::size_t off = 0;
  for (int k = 0; k < lay.levels; ++k) {
    lay.level_offset[k] = off;
    off += static_cast<std::size_t>(lay.divisions[k]);
  }
  for (int k = 0; k < K; ++k) {
    if (!lay.row_step[k]) continue;
    const TemplateShape& shape = template_shape(lay.row_step[k]);
    lay.interior_offset[k] = off;
    off += static_cast<std::size_t>(lay.divisions[k] / shape.fine_edges) * shape.interior;
  }
  lay.block = off;
  return lay;
}

void validate_lines(const TransitionMeshInput& in, const Layout& lay) {
  if (in.lines.size() < 2)
    throw GeometryError("transition: at least 2 lines across the band are needed (cap to cap), got " +
                        std::to_string(in.lines.size()));
  for (std::size_t l = 0; l < in.lines.size(); ++l) {
    if (static_cast<int>(in.lines[l].size()) != lay.levels)
      throw GeometryError("transition: line " + std::to_string(l) + " has " + std::to_string(in.lines[l].size()) +
                          " nodes; " + std::to_string(in.steps.size()) + " template rows and 2 x " +
                          std::to_string(in.buffer_rows) + " buffer rows need " + std::to_string(lay.levels));
    for (std::size_t k = 0; k < in.lines[l].size(); ++k) {
      const Vec2 p = in.lines[l][k];
      if (!(p.x > 0) || !std::isfinite(p.x) || !std::isfinite(p.y))
        throw GeometryError("transition: line " + std::to_string(l) + " node " + std::to_string(k) +
                            " lies on or across the axis (r = " + std::to_string(p.x) + ")");
    }
  }
}

// Node placement, written exactly as revolve_quad_mesh writes it so shared faces agree bit for bit.
struct Placer {
  Axis axis;
  Vec3 ex, ey;
  double phase = 0;

  explicit Placer(const Axis& a, double phase_rad) : axis(a), phase(phase_rad) {
    const CylindricalFrame frame(a);
    ex = frame.e_x();
    ey = frame.e_y();
  }
  Vec3 at(const Vec2& p, double cs, double sn) const {
    const Vec3 base = axis.point + axis.direction * p.y;
    const Vec3 ux = ex * p.x, uy = ey * p.x;
    return base + ux * cs + uy * sn;
  }
  // Node j of a level with m divisions.
  Vec3 level(const Vec2& p, int j, int m) const {
    const double a = phase + 2 * M_PI * j / m;
    return at(p, std::cos(a), std::sin(a));
  }
  // A template node at angle position u (in divisions of the row's fine side, m) and fraction
  // t of the row interval [p0, p1]: that (r, z) point revolved to its angle. (Blending the
  // fine and coarse polygons' chords instead was tried: same minimum on every test band, as
  // the minimum sits at the coarse corner t0, whose angle the interior nodes only share out.)
  Vec3 inside(const Vec2& p0, const Vec2& p1, double u, double t, int m) const {
    const double a = phase + 2 * M_PI * u / m;
    return at(p0 + (p1 - p0) * t, std::cos(a), std::sin(a));
  }
};

// Position of a template node of template 0 of row k on line l.
Vec3 template_node(const Placer& pl, const std::vector<Vec2>& line, int k, int m_bottom, int step, const NodeRef& r,
                   const std::array<Local, 3>& interior) {
  switch (r.where) {
    case Where::kBottom: return pl.level(line[k], r.index, m_bottom);
    case Where::kTop: return pl.level(line[k + 1], r.index, m_bottom / step);
    default: {
      const Local q = interior[r.index];
      return pl.inside(line[k], line[k + 1], q.x, q.t, m_bottom);
    }
  }
}

std::array<Vec3, 8> make_hex(const std::array<Vec3, 4>& lo, const std::array<Vec3, 4>& hi, bool flip) {
  const auto& a = flip ? hi : lo;
  const auto& c = flip ? lo : hi;
  return {a[0], a[1], a[2], a[3], c[0], c[1], c[2], c[3]};
}

// Row objective: the minimum scaled Jacobian of template 0's hexes over every line interval,
// minus penalties keeping the interior nodes inside and their edges no shorter than 0.35 of
// min(fine chord, row height) (the scaled Jacobian alone would let a node collapse onto b1).
double score_row(const Placer& pl, const TransitionMeshInput& in, int k, int m_bottom, int step, bool flip,
                 const std::array<double, 3>& p) {
  const TemplateShape& shape = template_shape(step);
  double penalty = 0;
  const double half = shape.fine_edges / 2.0;
  penalty += std::max(0.0, 0.2 - p[0]) + std::max(0.0, p[0] - (half - 0.1));
  penalty += std::max(0.0, 0.1 - p[1]) + std::max(0.0, p[1] - 0.9);
  if (step == 2) penalty += std::max(0.0, 0.1 - p[2]) + std::max(0.0, p[2] - 0.9);
  if (penalty > 0) return -1 - 10 * penalty;
  const auto interior = place_interior(step, p);
  double worst = std::numeric_limits<double>::infinity();
  double edge_short = 0;
  const std::size_t L = in.lines.size();
  std::vector<std::array<Vec3, 4>> prev(shape.quads.size()), cur(shape.quads.size());
  for (std::size_t l = 0; l < L; ++l) {
    const auto& line = in.lines[l];
    for (std::size_t q = 0; q < shape.quads.size(); ++q)
      for (int c = 0; c < 4; ++c) cur[q][c] = template_node(pl, line, k, m_bottom, step, shape.quads[q][c], interior);
    const double chord = 2 * line[k].x * std::sin(M_PI / m_bottom);
    const double h = norm(line[k + 1] - line[k]);
    const double ref = std::min(chord, h);
    for (const auto& quad : cur)
      for (int c = 0; c < 4; ++c) edge_short = std::max(edge_short, 0.35 - distance(quad[c], quad[(c + 1) % 4]) / ref);
    if (l > 0)
      for (std::size_t q = 0; q < shape.quads.size(); ++q) worst = std::min(worst, scaled_jacobian(make_hex(prev[q], cur[q], flip)));
    std::swap(prev, cur);
  }
  return worst - 10 * std::max(0.0, edge_short);
}

// Deterministic Nelder–Mead maximising f over n ≤ 3 parameters.
template <class F>
std::array<double, 3> maximise(F f, int n, const std::array<double, 3>& start, double& best_value) {
  std::array<std::array<double, 3>, 4> x{};
  std::array<double, 4> v{};
  for (int i = 0; i <= n; ++i) {
    x[i] = start;
    if (i > 0) x[i][i - 1] += 0.08;
    v[i] = f(x[i]);
  }
  auto order = [&]() {
    for (int i = 1; i <= n; ++i)
      for (int j = i; j > 0 && v[j] > v[j - 1]; --j) {
        std::swap(v[j], v[j - 1]);
        std::swap(x[j], x[j - 1]);
      }
  };
  for (int it = 0; it < 120 * n; ++it) {
    order();
    if (v[0] - v[n] < 1e-9) break;
    std::array<double, 3> centre{};
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < n; ++d) centre[d] += x[i][d] / n;
    auto along = [&](double s) {
      std::array<double, 3> y = start;
      for (int d = 0; d < n; ++d) y[d] = centre[d] + s * (x[n][d] - centre[d]);
      return y;
    };
    const auto xr = along(-1);
    const double vr = f(xr);
    if (vr > v[0]) {
      const auto xe = along(-2);
      const double ve = f(xe);
      if (ve > vr) { x[n] = xe; v[n] = ve; } else { x[n] = xr; v[n] = vr; }
    } else if (vr > v[n - 1]) {
      x[n] = xr; v[n] = vr;
    } else {
      const auto xc = along(vr > v[n] ? -0.5 : 0.5);
      const double vc = f(xc);
      if (vc > std::max(vr, v[n])) {
        x[n] = xc; v[n] = vc;
      } else {
        for (int i = 1; i <= n; ++i) {
          for (int d = 0; d < n; ++d) x[i][d] = x[0][d] + 0.5 * (x[i][d] - x[0][d]);
          v[i] = f(x[i]);
        }
      }
    }
  }
  order();
  best_value = v[0];
  return x[0];
}

}  // namespace

std::vector<std::int32_t> plan_transition_steps(std::int32_t m_fine, std::int32_t m_coarse) {
  const std::string pair = std::to_string(m_fine) + " -> " + std::to_string(m_coarse);
  if (m_coarse < 3) throw GeometryError("transition " + pair + ": the coarse side needs at least 3 divisions");
  if (m_fine < m_coarse || m_fine % m_coarse != 0)
    throw GeometryError("transition " + pair + ": the fine count must be a multiple of the coarse count");
  int ratio = m_fine / m_coarse, twos = 0, threes = 0;
  while (ratio % 2 == 0) { ratio /= 2; ++twos; }
  while (ratio % 3 == 0) { ratio /= 3; ++threes; }
  if (ratio != 1)
    throw GeometryError("transition " + pair + ": the ratio " + std::to_string(m_fine / m_coarse) +
                        " is not of the form 2^b 3^a (templates step by 3:1 and 4:2 only); factor " +
                        std::to_string(ratio) + " remains");
  if (twos > 0 && m_coarse % 2 != 0)
    throw GeometryError("transition " + pair + ": a 4:2 row needs a multiple of 4 on its fine side, so the coarse "
                        "count must be even when the ratio is even");
  std::vector<std::int32_t> steps(twos, 2);
  steps.insert(steps.end(), threes, 3);
  return steps;
}

std::int32_t count_template_quads(std::int32_t step) {
  return static_cast<std::int32_t>(template_shape(step).quads.size());
}

std::size_t count_transition_hexahedra(const TransitionMeshInput& input) {
  const Layout lay = make_layout(input);
  const std::size_t L = input.lines.size();
  if (L < 2) return 0;
  std::size_t per = 0;
  for (int k = 0; k + 1 < lay.levels; ++k) {
    if (!lay.row_step[k]) {
      per += static_cast<std::size_t>(lay.divisions[k]);
    } else {
      const TemplateShape& s = template_shape(lay.row_step[k]);
      per += static_cast<std::size_t>(lay.divisions[k] / s.fine_edges) * s.quads.size();
    }
  }
  return per * (L - 1);
}

TransitionMeshResult mesh_transition_band(const Axis& axis, const TransitionMeshInput& input) {
  const Layout lay = make_layout(input);
  validate_lines(input, lay);
  const Placer pl(axis, input.fine_phase_rad);
  const std::size_t L = input.lines.size();
  const int K = lay.levels - 1;
  if (L * lay.block > UINT32_MAX) throw GeometryError("transition: more than 2^32 nodes");

  // Orientation: a structured hex at the fine side, (θ, across, sweep) as (u, v, w).
  bool flip = false;
  {
    const auto& l0 = input.lines[0];
    const auto& l1 = input.lines[1];
    const int m = lay.divisions[0];
    const std::array<Vec3, 4> lo{pl.level(l0[0], 0, m), pl.level(l0[0], 1, m), pl.level(l0[1], 1, m),
                                 pl.level(l0[1], 0, m)};
    const std::array<Vec3, 4> hi{pl.level(l1[0], 0, m), pl.level(l1[0], 1, m), pl.level(l1[1], 1, m),
                                 pl.level(l1[1], 0, m)};
    const double v = hex_volume(make_hex(lo, hi, false));
    if (!(std::abs(v) > 0) || !std::isfinite(v))
      throw GeometryError("transition: the band is degenerate (zero volume between its first two lines)");
    flip = v < 0;
  }

  // Template placement per row (the same on every line of the row).
  TransitionMeshResult result;
  std::vector<std::array<Local, 3>> row_interior(K);
  for (int k = 0; k < K; ++k) {
    const int s = lay.row_step[k];
    if (!s) continue;
    const int n = template_shape(s).parameters;
    auto f = [&](const std::array<double, 3>& p) { return score_row(pl, input, k, lay.divisions[k], s, flip, p); };
    const std::array<std::array<double, 3>, 3> starts{{{0.9, 0.33, 0.62}, {1.0, 0.5, 0.55}, {1.1, 0.6, 0.5}}};
    std::array<double, 3> best{};
    double best_value = -std::numeric_limits<double>::infinity();
    for (const auto& st : starts) {
      double v = 0;
      const auto x = maximise(f, n, st, v);
      if (v > best_value) { best_value = v; best = x; }
    }
    row_interior[k] = place_interior(s, best);
    TransitionRowReport rep;
    rep.step = s;
    rep.fine_divisions = lay.divisions[k];
    rep.templates = lay.divisions[k] / template_shape(s).fine_edges;
    rep.x_a = best[0];
    rep.t_a = best[1];
    rep.t_c = s == 2 ? best[2] : 0;
    result.rows.push_back(rep);
  }

  // Nodes, line by line.
  HexMesh& mesh = result.mesh;
  mesh.nodes.resize(L * lay.block);
  for (std::size_t l = 0; l < L; ++l) {
    const auto& line = input.lines[l];
    Vec3* block = mesh.nodes.data() + l * lay.block;
    for (int k = 0; k <= K; ++k)
      for (int j = 0; j < lay.divisions[k]; ++j) block[lay.level_offset[k] + j] = pl.level(line[k], j, lay.divisions[k]);
    for (int k = 0; k < K; ++k) {
      const int s = lay.row_step[k];
      if (!s) continue;
      const TemplateShape& shape = template_shape(s);
      const int m = lay.divisions[k], count = m / shape.fine_edges;
      for (int tau = 0; tau < count; ++tau)
        for (int i = 0; i < shape.interior; ++i) {
          const Local q = row_interior[k][i];
          block[lay.interior_offset[k] + static_cast<std::size_t>(tau) * shape.interior + i] =
              pl.inside(line[k], line[k + 1], tau * shape.fine_edges + q.x, q.t, m);
        }
    }
  }

  // The 2D strip in local ids of a line block, with the interval (row) of each quad.
  std::vector<std::array<std::uint32_t, 4>> strip;
  std::vector<int> strip_row;
  for (int k = 0; k < K; ++k) {
    const int m = lay.divisions[k];
    const auto lev = [&](int level, int j) {
      const int mm = lay.divisions[level];
      return static_cast<std::uint32_t>(lay.level_offset[level] + static_cast<std::size_t>(((j % mm) + mm) % mm));
    };
    if (!lay.row_step[k]) {
      for (int j = 0; j < m; ++j) {
        strip.push_back({lev(k, j), lev(k, j + 1), lev(k + 1, j + 1), lev(k + 1, j)});
        strip_row.push_back(k);
      }
      continue;
    }
    const TemplateShape& shape = template_shape(lay.row_step[k]);
    for (int tau = 0; tau < m / shape.fine_edges; ++tau)
      for (const TemplateQuad& tq : shape.quads) {
        std::array<std::uint32_t, 4> ids{};
        for (int c = 0; c < 4; ++c) {
          const NodeRef r = tq[c];
          if (r.where == Where::kBottom) ids[c] = lev(k, tau * shape.fine_edges + r.index);
          else if (r.where == Where::kTop) ids[c] = lev(k + 1, tau * shape.coarse_edges + r.index);
          else ids[c] = static_cast<std::uint32_t>(lay.interior_offset[k] + static_cast<std::size_t>(tau) * shape.interior + r.index);
        }
        strip.push_back(ids);
        strip_row.push_back(k);
      }
  }

  // Hexes: each strip quad swept between consecutive lines.
  const std::size_t nh = strip.size() * (L - 1);
  mesh.hexes.reserve(nh);
  std::vector<double> row_min(K, std::numeric_limits<double>::infinity());
  std::size_t good = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l + 1 < L; ++l) {
    const auto lo = static_cast<std::uint32_t>(l * lay.block), hi = static_cast<std::uint32_t>((l + 1) * lay.block);
    for (std::size_t q = 0; q < strip.size(); ++q) {
      const auto& s = strip[q];
      const std::uint32_t a = flip ? hi : lo, c = flip ? lo : hi;
      const Hex h{a + s[0], a + s[1], a + s[2], a + s[3], c + s[0], c + s[1], c + s[2], c + s[3]};
      mesh.hexes.push_back(h);
      std::array<Vec3, 8> corners;
      for (int i = 0; i < 8; ++i) corners[i] = mesh.nodes[h[i]];
      const double sj = scaled_jacobian(corners);
      worst = std::min(worst, sj);
      row_min[strip_row[q]] = std::min(row_min[strip_row[q]], sj);
      if (sj >= 0.5) ++good;
    }
  }
  mesh.component_ids.assign(nh, input.component);
  mesh.cell_ids.assign(nh, input.cell);
  // Stacked bands (components stacked cap to cap): ids per line interval.
  const std::size_t per = strip.size();
  for (std::size_t l = 0; l + 1 < L; ++l) {
    if (l < input.interval_components.size())
      std::fill(mesh.component_ids.begin() + l * per, mesh.component_ids.begin() + (l + 1) * per, input.interval_components[l]);
    if (l < input.interval_cells.size())
      std::fill(mesh.cell_ids.begin() + l * per, mesh.cell_ids.begin() + (l + 1) * per, input.interval_cells[l]);
  }
  mesh.kind_ids.assign(nh, static_cast<std::int32_t>(CellKind::kTransition));

  result.min_scaled_jacobian = nh ? worst : 0;
  result.share_scaled_jacobian_ge_0_5 = nh ? static_cast<double>(good) / static_cast<double>(nh) : 0;
  std::size_t r = 0;
  for (int k = 0; k < K; ++k) {
    if (!lay.row_step[k]) continue;
    result.rows[r].min_scaled_jacobian = row_min[k];
    result.direct_hexahedra += template_shape(lay.row_step[k]).quads.size() / 2 * (L - 1);
    ++r;
  }
  return result;
}

}  // namespace symhex
