#include "symhex/sweep/mesh_swept_column.h"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "detail/point_in_polygon.h"
#include "sweep/column_inside.h"
#include "sweep/mesh_reflected_section.h"
#include "sweep/trace_curve_faces.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"
#include "symhex/core/tolerance.h"
#include "symhex/quadmesh/mesh_quad_regions.h"
#include "symhex/sweep/slice_revolved.h"

namespace symhex {

namespace {

constexpr double kTwoPi = 2 * M_PI;
// The quality bounds a reflected column's half-sector mesh must meet (DESIGN.md §3 check).
constexpr double kReflectedMinScaledJacobian = 0.3, kReflectedMinShare = 0.95;

// ---------------------------------------------------------------------------------------
// Layer polylines: the index parameter t ∈ [0, C] (t = i is node i exactly, linear by arc
// length in between), so every layer maps a cross-section node to its own nodes.
// ---------------------------------------------------------------------------------------

Vec2 point_at(const std::vector<Vec2>& layer, double t) {
  const int C = static_cast<int>(layer.size()) - 1;
  if (t <= 0) return layer[0];
  if (t >= C) return layer[C];
  const int i = std::min(static_cast<int>(std::floor(t)), C - 1);
  const double f = t - i;
  if (f == 0) return layer[i];
  if (f == 1) return layer[i + 1];
  return layer[i] * (1 - f) + layer[i + 1] * f;
}

double t_of_s(const std::vector<Vec2>& layer, double s) {
  const int C = static_cast<int>(layer.size()) - 1;
  std::vector<double> acc(layer.size(), 0.0);
  for (int i = 0; i < C; ++i) acc[i + 1] = acc[i] + norm(layer[i + 1] - layer[i]);
  const double a = std::clamp(s, 0.0, 1.0) * acc[C];
  int i = static_cast<int>(std::upper_bound(acc.begin(), acc.end(), a) - acc.begin()) - 1;
  i = std::clamp(i, 0, C - 1);
  const double len = acc[i + 1] - acc[i];
  return i + std::clamp(len > 0 ? (a - acc[i]) / len : 0.0, 0.0, 1.0);
}

std::vector<Vec2> interpolate_layer(const std::vector<std::vector<Vec2>>& layers, double x) {
  const int k = std::clamp(static_cast<int>(std::floor(x)), 0, static_cast<int>(layers.size()) - 1);
  const double f = x - k;
  if (f == 0 || k + 1 >= static_cast<int>(layers.size())) return layers[k];
  std::vector<Vec2> out(layers[k].size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = layers[k][i] * (1 - f) + layers[k + 1][i] * f;
  return out;
}

// ---------------------------------------------------------------------------------------
// Planar polygons (closed, first point not repeated)
// ---------------------------------------------------------------------------------------

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

Vec2 area_centroid(const std::vector<Vec2>& p) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 u = p[i], v = p[(i + 1) % p.size()];
    const double w = cross(u, v);
    a += w;
    cx += (u.x + v.x) * w;
    cy += (u.y + v.y) * w;
  }
  if (a == 0) return p[0];
  return {cx / (3 * a), cy / (3 * a)};
}

// Closest point on the closed polygon: returns the arc length of the foot from p[0].
double project_on_polygon(const std::vector<Vec2>& p, const Vec2& q, double* distance = nullptr) {
  double best = INFINITY, best_a = 0, acc = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()], d = b - a;
    const double l2 = dot(d, d), len = std::sqrt(l2);
    const double lam = l2 > 0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
    const double dist = norm(q - (a + d * lam));
    if (dist < best) {
      best = dist;
      best_a = acc + lam * len;
    }
    acc += len;
  }
  if (distance) *distance = best;
  return best_a;
}



// Max over the vertices of each polygon of the distance to the other (symmetric).
double polygon_hausdorff(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double h = 0, d = 0;
  for (const Vec2& q : a) {
    project_on_polygon(b, q, &d);
    h = std::max(h, d);
  }
  for (const Vec2& q : b) {
    project_on_polygon(a, q, &d);
    h = std::max(h, d);
  }
  return h;
}

// ---------------------------------------------------------------------------------------
// The column's cross-section plane: (U, V) = conformal coordinates of the reference layer's
// surface of revolution, U = R_ref ∫ da / r along the layer, V = R_ref (θ − θ_mid). Angles
// are preserved on that surface, so quads shaped in (U, V) keep their shape in 3D.
// ---------------------------------------------------------------------------------------

// A layer's U coordinate per node index t (piecewise linear between nodes): the reference
// layer's own table, or another layer's conformal arc length fitted onto it between anchors.
struct UMap {
  std::vector<double> U;

  double u_of_t(double t) const {
    const int C = static_cast<int>(U.size()) - 1;
    if (t <= 0) return U[0];
    if (t >= C) return U[C];
    const int i = std::min(static_cast<int>(std::floor(t)), C - 1);
    const double f = t - i;
    return U[i] * (1 - f) + U[i + 1] * f;
  }
  double t_of_u(double u) const {
    const int C = static_cast<int>(U.size()) - 1;
    if (u <= U[0]) return 0;
    if (u >= U[C]) return C;
    int i = static_cast<int>(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;
    i = std::clamp(i, 0, C - 1);
    return i + (u - U[i]) / (U[i + 1] - U[i]);
  }
};

// The section plane: the reference layer's U table (UMap) and the (θ <-> v) scale.
struct SectionPlane : UMap {
  double rref = 0, theta_mid = 0;

  double v_of_theta(double th) const { return rref * (th - theta_mid); }
  double theta_of_v(double v) const { return theta_mid + v / rref; }
};

// A layer polyline's conformal arc length U (x = r): dU = rref |dp| (ln rb - ln ra) / (rb - ra),
// U[0] = 0. Returns the first segment along which U does not increase, or -1.
int measure_conformal_arc_length(const std::vector<Vec2>& poly, double rref, std::vector<double>& U) {
  U.assign(poly.size(), 0.0);
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const double len = norm(poly[i + 1] - poly[i]), ra = poly[i].x, rb = poly[i + 1].x;
    const double w = std::abs(rb - ra) > 1e-12 * std::max(ra, rb) ? std::log(rb / ra) / (rb - ra) : 1.0 / ra;
    U[i + 1] = U[i] + rref * len * w;
    if (!(U[i + 1] > U[i])) return static_cast<int>(i);
  }
  return -1;
}

// Node-wise improvement: each node of `nodes` (in that order: deterministic) goes to the best of
// a few candidates (towards its edge neighbours' mean, towards pull[j] when given, small steps
// along the axes and diagonals) when that raises quality_at(j, position), the minimum quality of
// the elements around it; commit(j) is told. Returns the number of moves.
template <class QualityAt, class Commit>
std::size_t improve_nodes(std::vector<Vec2>& x, const std::vector<std::uint32_t>& nodes,
                          const std::vector<std::vector<std::uint32_t>>& nbrs, const std::vector<Vec2>* pull,
                          QualityAt quality_at, Commit commit, int passes) {
  std::size_t moves = 0;
  for (int pass = 0; pass < passes; ++pass) {
    std::size_t moved = 0;
    for (std::uint32_t j : nodes) {
      if (nbrs[j].empty()) continue;
      const Vec2 x0 = x[j];
      Vec2 lap{0, 0};
      double h = 0;
      for (std::uint32_t o : nbrs[j]) {
        lap = lap + x[o];
        h += norm(x[o] - x0);
      }
      lap = lap * (1.0 / static_cast<double>(nbrs[j].size()));
      h /= static_cast<double>(nbrs[j].size());
      double best_q = quality_at(j, x0);
      Vec2 best = x0;
      auto consider = [&](const Vec2& c) {
        const double q = quality_at(j, c);
        if (q > best_q + 1e-9) {
          best_q = q;
          best = c;
        }
      };
      std::vector<Vec2> goals{lap};
      if (pull) {
        goals.push_back((*pull)[j]);
        goals.push_back((lap + (*pull)[j]) * 0.5);
      }
      for (const Vec2& g : goals)
        for (double a : {1.0, 0.5, 0.25}) consider(x0 + (g - x0) * a);
      for (double d : {0.2, 0.08, 0.03}) {
        const Vec2 c = best;
        for (const Vec2 dir : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}, Vec2{0.7071, 0.7071}, Vec2{-0.7071, 0.7071},
                               Vec2{0.7071, -0.7071}, Vec2{-0.7071, -0.7071}})
          consider(c + dir * (d * h));
      }
      if (!(best == x0)) {
        x[j] = best;
        commit(j);
        ++moved;
      }
    }
    moves += moved;
    if (moved == 0) break;
  }
  return moves;
}

struct FeatureLoop {
  std::int32_t component = -1;
  std::int32_t segment = -1;
  std::vector<Vec2> uv;   // counter-clockwise, first point not repeated
  std::vector<Vec3> xyz;  // the same section points in 3D (on the input surface)
  std::vector<Vec2> poly; // the (r, z) polyline it was sliced from
  UMap umap;              // that polyline's U per node index
  Vec2 centroid;          // area centroid in (U, V)
  Vec3 centroid3;         // perimeter centroid in 3D (independent of collinear points)
  double area = 0, radius = 0, perimeter3 = 0;
  int parent = -1;
};

Vec3 perimeter_centroid(const std::vector<Vec3>& p, double& per) {
  Vec3 c{0, 0, 0};
  per = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 a = p[i], b = p[(i + 1) % p.size()];
    const double len = distance(a, b);
    c += (a + b) * (0.5 * len);
    per += len;
  }
  return per > 0 ? c / per : p[0];
}

// Closest point of the closed 3D polygon: segment index and fraction; returns the arc length.
double project_on_polygon3(const std::vector<Vec3>& p, const Vec3& q, std::size_t* seg = nullptr, double* frac = nullptr) {
  double best = INFINITY, best_a = 0, acc = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 a = p[i], b = p[(i + 1) % p.size()], d = b - a;
    const double l2 = dot(d, d), len = std::sqrt(l2);
    const double lam = l2 > 0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
    const double dist = distance(q, a + d * lam);
    if (dist < best) {
      best = dist;
      best_a = acc + lam * len;
      if (seg) *seg = i;
      if (frac) *frac = lam;
    }
    acc += len;
  }
  return best_a;
}

Vec3 point_at_arc3(const std::vector<Vec3>& p, double per, double a) {
  a = std::fmod(a, per);
  if (a < 0) a += per;
  double acc = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 u = p[i], v = p[(i + 1) % p.size()];
    const double len = distance(u, v);
    if (acc + len >= a && len > 0) return u + (v - u) * ((a - acc) / len);
    acc += len;
  }
  return p[0];
}

// Index parameter t of the foot of (r, z) on a layer polyline.
double t_of_rz(const std::vector<Vec2>& layer, const Vec2& q) {
  double best = INFINITY, t = 0;
  for (std::size_t i = 0; i + 1 < layer.size(); ++i) {
    const Vec2 d = layer[i + 1] - layer[i];
    const double lam = std::clamp(dot(q - layer[i], d) / dot(d, d), 0.0, 1.0);
    const double dist = norm(q - (layer[i] + d * lam));
    if (dist < best) {
      best = dist;
      t = static_cast<double>(i) + lam;
    }
  }
  return t;
}

// The (U, V) and 3D coordinates of a closed section curve of `poly`.
template <class Revolve>
FeatureLoop make_loop(const SectionCurve& c, const std::vector<Vec2>& poly, const UMap& umap, const SectionPlane& plane,
                      std::int32_t component, std::int32_t segment, const Revolve& revolve) {
  FeatureLoop l;
  l.component = component;
  l.segment = segment;
  l.poly = poly;
  l.umap = umap;
  for (const Vec2& p : c.points) {
    const double t = t_of_s(poly, p.x);
    const Vec2 q{umap.u_of_t(t), plane.v_of_theta(p.y)};
    if (!l.uv.empty() && norm(q - l.uv.back()) == 0) continue;
    l.uv.push_back(q);
    l.xyz.push_back(revolve(point_at(poly, t), p.y));
  }
  while (l.uv.size() > 1 && l.uv.back() == l.uv.front()) {
    l.uv.pop_back();
    l.xyz.pop_back();
  }
  if (l.uv.size() < 3) return l;
  if (signed_area(l.uv) < 0) {
    std::reverse(l.uv.begin(), l.uv.end());
    std::reverse(l.xyz.begin(), l.xyz.end());
  }
  l.area = signed_area(l.uv);
  l.centroid = area_centroid(l.uv);
  for (const Vec2& p : l.uv) l.radius = std::max(l.radius, norm(p - l.centroid));
  l.centroid3 = perimeter_centroid(l.xyz, l.perimeter3);
  return l;
}

// Every point of the open section curve within 1 % of the strip width (in (r, z)) of the
// layer's s = 0 or s = 1 end.
bool hugs_linking_side(const SectionCurve& c, const std::vector<Vec2>& layer) {
  double len = 0;
  for (std::size_t i = 0; i + 1 < layer.size(); ++i) len += norm(layer[i + 1] - layer[i]);
  const double d = 0.01 * len;
  bool at0 = true, at1 = true;
  for (const Vec2& p : c.points) {
    at0 = at0 && p.x * len <= d;
    at1 = at1 && (1 - p.x) * len <= d;
  }
  return at0 || at1;
}

bool quad_valid(const std::vector<Vec2>& x, const Quad& q) {
  for (int c = 0; c < 4; ++c) {
    const Vec2 p = x[q[c]], a = x[q[(c + 1) % 4]], b = x[q[(c + 3) % 4]];
    if (!(cross(a - p, b - p) > 0)) return false;
  }
  return true;
}

std::string column_name(const Column& column) { return "column " + std::to_string(column.id); }

// A wall: an open section curve between two sub-strip lines (or back to the same one), in
// (U, V), its ends exactly on the lines.
struct Wall {
  std::int32_t component = -1;
  std::vector<Vec2> uv;
  std::array<int, 2> line{0, 0};  // per end: the sub-strip line index, or kArc0 / kArc1
};

// Wall ends on a free linking side: the s = 0 arc (sides[3]) or the s = 1 arc (sides[1]).
constexpr int kArc0 = -1, kArc1 = -2;

// The pieces of an open section curve (s, θ) that leave the sub-strip lines `hug_s` (s values,
// within `d` of one: hugging the line, i.e. the free surface or interface along it), each
// with its ends moved onto the line it leaves / reaches. Returns false when a piece starts or
// ends away from every line (it then leaves the sector or crosses a linking side).
// `hug_r` (when given): per line, its radius over the layer's length. A run off the line
// between two points on the same line that stays within the chord sagitta r (1 - cos(Δθ/2))
// of its angular span Δθ (at most classify's default facet span, 20 deg) is a faceted circle's
// chords (a tooth's tip land, a root arc of one facet), so it hugs the line too.
bool split_at_lines(const SectionCurve& c, const std::vector<double>& hug_s, double d, std::vector<std::vector<Vec2>>& out,
                    std::vector<std::array<int, 2>>& ends, const std::vector<double>* hug_r = nullptr) {
  auto line_of = [&](const Vec2& p) {
    int best = -1;
    double bd = d;
    for (std::size_t i = 0; i < hug_s.size(); ++i)
      if (std::abs(p.x - hug_s[i]) <= bd) { bd = std::abs(p.x - hug_s[i]); best = static_cast<int>(i); }
    return best;
  };
  const auto& P = c.points;
  std::size_t i = 0;
  while (i < P.size()) {
    if (line_of(P[i]) >= 0) { ++i; continue; }
    // A piece off every line: from the last hugging point before it to the first after it.
    if (i == 0) return false;
    std::size_t j = i;
    while (j < P.size() && line_of(P[j]) < 0) ++j;
    if (j == P.size()) return false;
    if (const int a = line_of(P[i - 1]); hug_r && a == line_of(P[j])) {
      const double span = std::abs(P[j].y - P[i - 1].y);
      const double bound = d + (*hug_r)[a] * (1 - std::cos(0.5 * span));
      bool chords = span <= 20.0 * M_PI / 180.0;
      for (std::size_t k = i; chords && k < j; ++k) chords = std::abs(P[k].x - hug_s[a]) <= bound;
      if (chords) {
        i = j;
        continue;
      }
    }
    std::vector<Vec2> piece(P.begin() + static_cast<long>(i) - 1, P.begin() + static_cast<long>(j) + 1);
    const int a = line_of(piece.front()), b = line_of(piece.back());
    piece.front().x = hug_s[a];
    piece.back().x = hug_s[b];
    out.push_back(std::move(piece));
    ends.push_back({a, b});
    i = j;
  }
  return true;
}

}  // namespace

namespace {

ColumnMeshResult mesh_column(const Assembly& assembly, const Axis& axis, const Column& column, const ColumnMeshInput& input,
                             bool reflect) {
  const std::string name = column_name(column);
  // ---- validation -------------------------------------------------------------------
  const int n = column.order;
  const int M = input.group_divisions;
  if (n < 1) throw GeometryError(name + ": order " + std::to_string(n) + " < 1");
  if (M < 3 || M % n != 0)
    throw GeometryError(name + ": the angular group's " + std::to_string(M) + " divisions are not a multiple of the order " +
                        std::to_string(n) + " (or fewer than 3)");
  const int K = M / n;  // arc intervals of the master sector
  if (input.layers.size() < 2) throw GeometryError(name + ": fewer than 2 layers");
  const int L = static_cast<int>(input.layers.size()) - 1;  // layer bands
  const int C = static_cast<int>(input.layers[0].size()) - 1;
  if (C < 1) throw GeometryError(name + ": a layer needs at least 2 nodes");
  for (const auto& layer : input.layers) {
    if (static_cast<int>(layer.size()) != C + 1) throw GeometryError(name + ": layers have different node counts");
    for (const Vec2& p : layer)
      if (!(p.x > 0))
        throw GeometryError(name + ": a layer node lies on or across the axis (r = " + std::to_string(p.x) +
                            "); such columns need a core");
  }
  if (static_cast<int>(input.layer_segment.size()) != L)
    throw GeometryError(name + ": layer_segment has " + std::to_string(input.layer_segment.size()) + " entries, expected " +
                        std::to_string(L));
  const bool side_by_side = !input.substrip_nodes.empty();
  if (side_by_side && static_cast<int>(input.layer_level.size()) != L)
    throw GeometryError(name + ": layer_level has " + std::to_string(input.layer_level.size()) + " entries, expected " +
                        std::to_string(L));
  for (int i : input.substrip_nodes)
    if (i <= 0 || i >= C) throw GeometryError(name + ": a sub-strip line at layer node " + std::to_string(i) + " is not inside the layer");
  for (std::int32_t g : input.layer_segment)
    if (g < 0 || g >= static_cast<std::int32_t>(column.segments.size()))
      throw GeometryError(name + ": layer band in segment " + std::to_string(g) + ", which does not exist");
  for (const ColumnSegment& seg : column.segments)
    if (seg.component < 0 || seg.component >= static_cast<std::int32_t>(assembly.components.size()))
      throw GeometryError(name + ": a segment names component " + std::to_string(seg.component) + ", which does not exist");
  if (!(input.size_abs > 0)) throw GeometryError(name + ": size_abs must be > 0");

  const double list_step = kTwoPi / M;
  const double jr = (column.theta0_rad - input.phase_rad) / list_step;
  const long long j0_raw = std::llround(jr);
  if (std::abs(jr - static_cast<double>(j0_raw)) > 1e-6)
    throw GeometryError(name + ": theta0 " + std::to_string(column.theta0_rad) + " is not a node of the group's angle list");
  const long long j0 = ((j0_raw % M) + M) % M;
  // θ of list node j: the expression revolve cells use (phase + 2πj/M, j in [0, M)), so arc
  // nodes match the neighbouring revolve cells bitwise.
  auto theta_list = [&](long long j) {
    j %= M;
    if (j < 0) j += M;
    return input.phase_rad + 2 * M_PI * static_cast<double>(j) / M;
  };
  auto theta_unwrapped = [&](long long j) { return input.phase_rad + 2 * M_PI * static_cast<double>(j) / M; };
  const double theta_b = theta_unwrapped(j0), theta_e = theta_unwrapped(j0 + K);

  const Tolerance tol = make_axis_tolerance(assembly, axis);
  const CylindricalFrame frame(axis);
  const Vec3 ex = frame.e_x(), ey = frame.e_y();
  auto revolve = [&](const Vec2& rz, double theta) {
    const Vec3 base = axis.point + axis.direction * rz.y;
    const Vec3 ux = ex * rz.x, uy = ey * rz.x;
    return base + ux * std::cos(theta) + uy * std::sin(theta);
  };

  // ---- the section plane ------------------------------------------------------------
  const auto& ref = input.layers[L / 2];
  SectionPlane plane;
  plane.rref = point_at(ref, 0.5 * C).x;
  plane.theta_mid = 0.5 * (theta_b + theta_e);
  if (const int bad = measure_conformal_arc_length(ref, plane.rref, plane.U); bad >= 0)
    throw GeometryError(name + ": zero-length layer segment " + std::to_string(bad));
  const double U0 = plane.U[0], UC = plane.U[C];
  const double V0 = plane.v_of_theta(theta_b), V1 = plane.v_of_theta(theta_e);
  // Each layer's U per node index: its own conformal arc length (the reference's formula),
  // fitted piecewise linearly onto the reference's U at the anchor nodes (the ends and the
  // sub-strip lines, which every layer shares exactly). So a cross-section node lands on every
  // layer at the same conformal fraction between anchors, not on the same node index: layers
  // whose nodes are spaced unlike the reference's (a radial column's cap rows, pieced at the
  // port's footprint vertices) no longer squeeze the cross-section. Within the floor tolerance
  // of the reference's table: that table itself (such layers map bitwise as before).
  std::vector<int> anchors{0};
  for (int i : input.substrip_nodes)
    if (i > anchors.back() && i < C) anchors.push_back(i);
  anchors.push_back(C);
  std::vector<char> is_anchor(C + 1, 0);
  for (int a : anchors) is_anchor[a] = 1;
  const UMap ref_map{plane.U};
  auto umap_of = [&](const std::vector<Vec2>& poly) -> UMap {
    if (static_cast<int>(poly.size()) != C + 1) return ref_map;
    std::vector<double> raw;
    if (measure_conformal_arc_length(poly, plane.rref, raw) >= 0) return ref_map;
    UMap m{plane.U};
    double dev = 0;
    for (std::size_t a = 0; a + 1 < anchors.size(); ++a) {
      const int lo = anchors[a], hi = anchors[a + 1];
      for (int i = lo + 1; i < hi; ++i) {
        m.U[i] = plane.U[lo] + (raw[i] - raw[lo]) / (raw[hi] - raw[lo]) * (plane.U[hi] - plane.U[lo]);
        dev = std::max(dev, std::abs(m.U[i] - plane.U[i]));
      }
    }
    return dev <= tol.floor_abs() ? ref_map : m;
  };
  std::vector<UMap> layer_map;
  std::vector<char> remapped(L + 1, 0);
  for (int k = 0; k <= L; ++k) {
    layer_map.push_back(umap_of(input.layers[k]));
    remapped[k] = layer_map[k].U != plane.U;
  }

  // ---- feature loops: every segment's component sliced at the segment's middle layer ----
  std::vector<FeatureLoop> loops;
  std::vector<Wall> walls;
  const double dup_tol = std::max(0.05 * input.size_abs, tol.floor_abs());
  for (std::int32_t g = 0; g < static_cast<std::int32_t>(column.segments.size()); ++g) {
    int kb = -1, ke = -1;
    for (int b = 0; b < L; ++b)
      if (side_by_side ? input.layer_level[b] == column.segments[g].level : input.layer_segment[b] == g) {
        if (kb < 0) kb = b;
        ke = b + 1;
      }
    if (kb < 0) continue;
    const ColumnSegment& seg = column.segments[g];
    const Component& comp = assembly.components[seg.component];
    const auto mid = interpolate_layer(input.layers, 0.5 * (kb + ke));
    const UMap mid_map = umap_of(mid);
    const auto curves = slice_by_revolved_polyline(comp.mesh, axis, mid, theta_b, theta_e);
    // Side by side: the sub-strip lines' s on this layer, and s = 0, 1 (open pieces hugging
    // them are those surfaces; the pieces between two lines are walls).
    // A free linking side (no cell across it) is one more such line: walls ending on it (rim
    // slots) split its arc.
    std::vector<double> hug_s;
    std::vector<int> hug_line;  // per hug_s: the sub-strip line index, or kArc0 / kArc1
    if (side_by_side) {
      std::vector<double> acc(mid.size(), 0.0);
      for (std::size_t i = 1; i < mid.size(); ++i) acc[i] = acc[i - 1] + norm(mid[i] - mid[i - 1]);
      const double mid_len = acc.back();
      for (std::size_t i = 0; i < input.substrip_nodes.size(); ++i) {
        hug_s.push_back(acc[input.substrip_nodes[i]] / mid_len);
        hug_line.push_back(static_cast<int>(i));
      }
    }
    if (input.free_sides[0]) { hug_s.push_back(0.0); hug_line.push_back(kArc0); }
    if (input.free_sides[1]) { hug_s.push_back(1.0); hug_line.push_back(kArc1); }
    std::vector<double> hug_r;  // per hug_s: the line's radius over the layer's length (chord sagittae)
    {
      double len = 0;
      for (std::size_t i = 1; i < mid.size(); ++i) len += norm(mid[i] - mid[i - 1]);
      for (int code : hug_line)
        hug_r.push_back((code >= 0 ? mid[input.substrip_nodes[code]].x : code == kArc0 ? mid.front().x : mid.back().x) / len);
    }
    auto line_u = [&](int code) { return code >= 0 ? plane.U[input.substrip_nodes[code]] : code == kArc0 ? U0 : UC; };
    for (const SectionCurve& c : curves) {
      if (!c.closed && !hug_s.empty() && !hugs_linking_side(c, mid)) {
        std::vector<std::vector<Vec2>> pieces;
        std::vector<std::array<int, 2>> ends;
        if (!split_at_lines(c, hug_s, 0.01, pieces, ends, &hug_r))
          throw GeometryError(name + ": component '" + comp.name + "' in segment " + std::to_string(g) +
                              ": a feature of the section leaves the master sector or crosses a linking side (near s = " +
                              std::to_string(c.points.front().x) + ", θ = " + std::to_string(c.points.front().y) + ")");
        for (std::size_t w = 0; w < pieces.size(); ++w) {
          Wall wall;
          wall.component = seg.component;
          for (const Vec2& p : pieces[w]) {
            const Vec2 q{mid_map.u_of_t(t_of_s(mid, p.x)), plane.v_of_theta(p.y)};
            if (wall.uv.empty() || norm(q - wall.uv.back()) > tol.floor_abs()) wall.uv.push_back(q);
            else if (&p == &pieces[w].back()) wall.uv.back() = q;  // keep the end exact
          }
          if (wall.uv.size() < 2) continue;
          wall.line = {hug_line[ends[w][0]], hug_line[ends[w][1]]};
          wall.uv.front().x = line_u(wall.line[0]);
          wall.uv.back().x = line_u(wall.line[1]);
          // One orientation: from the lower line (same line: the lower V) up.
          const double ua = wall.uv.front().x, ub = wall.uv.back().x;
          if (ua > ub || (ua == ub && wall.uv.front().y > wall.uv.back().y)) {
            std::reverse(wall.uv.begin(), wall.uv.end());
            std::swap(wall.line[0], wall.line[1]);
          }
          bool dup = false;
          for (const Wall& o : walls)
            if (norm(o.uv.front() - wall.uv.front()) <= dup_tol && norm(o.uv.back() - wall.uv.back()) <= dup_tol &&
                polygon_hausdorff(o.uv, wall.uv) <= dup_tol)
              dup = true;
          if (!dup) walls.push_back(std::move(wall));
        }
        continue;
      }
      // A linking side on a faceted free surface (the strip ends where the material does)
      // slices the facets' chords just inside it: open curves hugging s = 0 or s = 1 within
      // the chord sagitta are that surface, not a feature.
      if (!c.closed && hugs_linking_side(c, mid)) continue;
      if (!c.closed)
        throw GeometryError(name + ": component '" + comp.name + "' in segment " + std::to_string(g) +
                            ": a feature of the section leaves the master sector or crosses a linking side (near s = " +
                            std::to_string(c.points.front().x) + ", θ = " + std::to_string(c.points.front().y) + ")");
      FeatureLoop l = make_loop(c, mid, mid_map, plane, seg.component, g, revolve);
      if (l.uv.size() < 3 || !(l.area > 0)) continue;
      bool dup = false;
      for (const FeatureLoop& o : loops)
        if (norm(o.centroid - l.centroid) <= o.radius + l.radius && polygon_hausdorff(o.uv, l.uv) <= dup_tol) dup = true;
      if (!dup) loops.push_back(std::move(l));
    }
  }
  const double margin = tol.floor_abs();
  for (const FeatureLoop& l : loops)
    for (const Vec2& p : l.uv)
      if (!(p.x > U0 + margin && p.x < UC - margin && p.y > V0 + margin && p.y < V1 - margin))
        throw GeometryError(name + ": a feature loop of component '" + assembly.components[l.component].name +
                            "' touches the boundary of the master sector's cross-section");
  for (const FeatureLoop& l : loops)
    for (int i : input.substrip_nodes) {
      bool below = false, above = false;
      for (const Vec2& p : l.uv) {
        below = below || p.x < plane.U[i] + margin;
        above = above || p.x > plane.U[i] - margin;
      }
      if (below && above)
        throw GeometryError(name + ": a feature loop of component '" + assembly.components[l.component].name +
                            "' crosses a sub-strip line (a free surface or interface along the sweep)");
    }
  std::sort(walls.begin(), walls.end(), [](const Wall& a, const Wall& b) {
    return std::make_pair(a.uv.front().x, a.uv.front().y) < std::make_pair(b.uv.front().x, b.uv.front().y);
  });
  for (std::size_t a = 0; a < loops.size(); ++a) {
    double best = INFINITY;
    for (std::size_t b = 0; b < loops.size(); ++b)
      if (a != b && loops[b].area > loops[a].area && detail::point_in_polygon(loops[a].uv[0], loops[b].uv) &&
          loops[b].area < best) {
        best = loops[b].area;
        loops[a].parent = static_cast<int>(b);
      }
  }

  // ---- the cross-section's planar graph -------------------------------------------------
  QuadMeshInput qin;
  qin.size = input.size_abs;
  // Curves: 0-3 the sector's sides (stacked columns without walls), then one per feature
  // loop. With sub-strip lines or walls the graph is traced: the periodic sides split at the
  // sub-strip lines, the arcs of free linking sides at the walls' ends (side_curves lists the
  // pieces of each side), then the loops, the walls, the sub-strip line pieces and the pieces
  // of split arcs.
  const bool traced = side_by_side || !walls.empty();
  std::array<bool, 2> arc_split{false, false};  // the s = 0 / s = 1 arc holds wall ends
  for (const Wall& w : walls)
    for (int code : w.line) {
      if (code == kArc0) arc_split[0] = true;
      if (code == kArc1) arc_split[1] = true;
    }
  std::array<std::vector<int>, 4> side_curves{std::vector<int>{0}, {1}, {2}, {3}};
  std::vector<int> loop_curve(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l) loop_curve[l] = static_cast<int>(4 + l);
  std::vector<int> fixed_curves;  // sub-strip line pieces and walls: their nodes never move
  std::vector<std::array<int, 2>> line_points;  // side by side: each sub-strip line's points on θ0 and θ1
  qin.points = {{U0, V0}, {UC, V0}, {UC, V1}, {U0, V1}};
  {
    Curve c0;
    c0.start = 0;
    c0.end = 1;  // θ = θ0 side: the layer's nodes
    c0.mode = CurveMode::kNodes;
    for (int i = 1; i < C; ++i) c0.nodes.push_back({plane.U[i], V0});
    c0.name = name + " periodic side θ0";
    Curve c1;
    c1.start = 1;
    c1.end = 2;  // the s = 1 arc: list nodes
    c1.mode = CurveMode::kNodes;
    for (int q = 1; q < K; ++q) c1.nodes.push_back({UC, plane.v_of_theta(theta_unwrapped(j0 + q))});
    c1.name = name + " arc s = 1";
    Curve c2;
    c2.start = 2;
    c2.end = 3;  // θ = θ0 + 2π/n side, the same nodes
    c2.mode = CurveMode::kNodes;
    for (int i = C - 1; i >= 1; --i) c2.nodes.push_back({plane.U[i], V1});
    c2.name = name + " periodic side θ1";
    Curve c3;
    c3.start = 3;
    c3.end = 0;  // the s = 0 arc
    c3.mode = CurveMode::kNodes;
    for (int q = K - 1; q >= 1; --q) c3.nodes.push_back({U0, plane.v_of_theta(theta_unwrapped(j0 + q))});
    c3.name = name + " arc s = 0";
    qin.curves = {c0, c1, c2, c3};
    if (traced) {
      // The periodic sides split at the sub-strip lines' layer nodes.
      qin.curves.clear();
      std::vector<int> cut{0};
      cut.insert(cut.end(), input.substrip_nodes.begin(), input.substrip_nodes.end());
      cut.push_back(C);
      std::vector<int> p0(cut.size()), p1(cut.size());
      for (std::size_t i = 0; i < cut.size(); ++i) {
        p0[i] = i == 0 ? 0 : i + 1 == cut.size() ? 1 : static_cast<int>(qin.points.size());
        if (p0[i] >= 4) qin.points.push_back({plane.U[cut[i]], V0});
        p1[i] = i == 0 ? 3 : i + 1 == cut.size() ? 2 : static_cast<int>(qin.points.size());
        if (p1[i] >= 4) qin.points.push_back({plane.U[cut[i]], V1});
      }
      side_curves = {};
      for (std::size_t i = 0; i + 1 < cut.size(); ++i) {
        Curve a;
        a.start = p0[i];
        a.end = p0[i + 1];
        a.mode = CurveMode::kNodes;
        for (int q = cut[i] + 1; q < cut[i + 1]; ++q) a.nodes.push_back({plane.U[q], V0});
        a.name = name + " periodic side θ0 piece " + std::to_string(i);
        side_curves[0].push_back(static_cast<int>(qin.curves.size()));
        qin.curves.push_back(std::move(a));
      }
      if (!arc_split[1]) {
        side_curves[1].push_back(static_cast<int>(qin.curves.size()));
        qin.curves.push_back(c1);
      }
      for (std::size_t i = cut.size() - 1; i >= 1; --i) {
        Curve a;
        a.start = p1[i];
        a.end = p1[i - 1];
        a.mode = CurveMode::kNodes;
        for (int q = cut[i] - 1; q > cut[i - 1]; --q) a.nodes.push_back({plane.U[q], V1});
        a.name = name + " periodic side θ1 piece " + std::to_string(i - 1);
        side_curves[2].push_back(static_cast<int>(qin.curves.size()));
        qin.curves.push_back(std::move(a));
      }
      if (!arc_split[0]) {
        side_curves[3].push_back(static_cast<int>(qin.curves.size()));
        qin.curves.push_back(c3);
      }
      const int base_curves = static_cast<int>(qin.curves.size());
      for (std::size_t l = 0; l < loops.size(); ++l) loop_curve[l] = base_curves + static_cast<int>(l);
      // Sub-strip lines from θ0 to θ1, split where walls end on them.
      for (std::size_t i = 1; i + 1 < cut.size(); ++i) line_points.push_back({p0[i], p1[i]});
    }
  }
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const int p = static_cast<int>(qin.points.size());
    qin.points.push_back(loops[l].uv[0]);
    Curve c;
    c.start = p;
    c.end = p;
    c.shape.assign(loops[l].uv.begin() + 1, loops[l].uv.end());
    c.mode = CurveMode::kFree;
    const double r = point_at(ref, plane.t_of_u(loops[l].centroid.x)).x;
    c.size = input.size_abs * plane.rref / r;
    c.name = name + " loop " + std::to_string(l) + " of '" + assembly.components[loops[l].component].name + "'";
    qin.curves.push_back(std::move(c));
  }
  if (traced) {
    // Sub-strip line pieces between the walls' ends, the walls, the pieces of split arcs, then
    // the faces of that graph.
    const double lm = std::max(margin, 1e-9 * (UC - U0));
    const std::size_t nlines = line_points.size();
    // (V, point) per sub-strip line, then the s = 0 and the s = 1 arc.
    std::vector<std::vector<std::pair<double, int>>> on_line(nlines + 2);
    for (std::size_t w = 0; w < walls.size(); ++w) {
      int ends[2];
      for (int e = 0; e < 2; ++e) {
        const Vec2 q = e == 0 ? walls[w].uv.front() : walls[w].uv.back();
        const int code = walls[w].line[e];
        const int li = code >= 0 ? code : static_cast<int>(nlines) + (code == kArc0 ? 0 : 1);
        if (li < 0 || li >= static_cast<int>(on_line.size())) throw InternalError(name + ": a wall does not end on a sub-strip line");
        if (!(q.y > V0 + lm && q.y < V1 - lm))
          throw GeometryError(name + ": a wall of component '" + assembly.components[walls[w].component].name +
                              "' ends on the master sector's periodic side");
        int pid = -1;
        for (const auto& [v, pt] : on_line[li])
          if (std::abs(v - q.y) <= lm) pid = pt;
        if (pid < 0) {
          pid = static_cast<int>(qin.points.size());
          qin.points.push_back(q);
          on_line[li].push_back({q.y, pid});
        }
        ends[e] = pid;
      }
      Curve c;
      c.start = ends[0];
      c.end = ends[1];
      c.shape.assign(walls[w].uv.begin() + 1, walls[w].uv.end() - 1);
      c.mode = CurveMode::kFree;
      c.name = name + " wall " + std::to_string(w) + " of '" + assembly.components[walls[w].component].name + "'";
      fixed_curves.push_back(static_cast<int>(qin.curves.size()));
      qin.curves.push_back(std::move(c));
    }
    for (std::size_t i = 0; i < line_points.size(); ++i) {
      std::sort(on_line[i].begin(), on_line[i].end());
      std::vector<int> pts{line_points[i][0]};
      for (const auto& [v, pt] : on_line[i]) pts.push_back(pt);
      pts.push_back(line_points[i][1]);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        Curve c;
        c.start = pts[k];
        c.end = pts[k + 1];
        c.mode = CurveMode::kFree;
        c.name = name + " sub-strip line " + std::to_string(i) + " piece " + std::to_string(k);
        fixed_curves.push_back(static_cast<int>(qin.curves.size()));
        qin.curves.push_back(std::move(c));
      }
    }
    // Split arcs: free pieces between the walls' ends (no cell across them shares their
    // nodes), sized like the loops for the arc's radius. s = 1 runs from point 1 (V0) to 2
    // (V1), s = 0 from point 3 (V1) to 0 (V0).
    for (int a = 0; a < 2; ++a) {
      if (!arc_split[a]) continue;
      auto& ol = on_line[nlines + a];
      std::sort(ol.begin(), ol.end());
      std::vector<int> pts{a == 1 ? 1 : 0};
      for (const auto& [v, pt] : ol) pts.push_back(pt);
      pts.push_back(a == 1 ? 2 : 3);
      if (a == 0) std::reverse(pts.begin(), pts.end());
      const double r_arc = point_at(ref, a == 1 ? C : 0).x;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        Curve c;
        c.start = pts[k];
        c.end = pts[k + 1];
        c.mode = CurveMode::kFree;
        c.size = input.size_abs * plane.rref / r_arc;
        c.name = name + " arc s = " + std::to_string(a) + " piece " + std::to_string(k);
        side_curves[a == 1 ? 1 : 3].push_back(static_cast<int>(qin.curves.size()));
        qin.curves.push_back(std::move(c));
      }
    }
    std::vector<int> use;
    for (const auto& sc : side_curves) use.insert(use.end(), sc.begin(), sc.end());
    use.insert(use.end(), fixed_curves.begin(), fixed_curves.end());
    const auto faces = detail::trace_curve_faces(qin.points, qin.curves, use, name);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      Region outer;
      outer.loops.push_back(faces[f]);
      std::vector<Vec2> poly;
      for (const CurveRef& r : faces[f]) {
        const Curve& c = qin.curves[r.curve];
        std::vector<Vec2> p{qin.points[c.start]};
        if (c.mode == CurveMode::kNodes) p.insert(p.end(), c.nodes.begin(), c.nodes.end());
        else p.insert(p.end(), c.shape.begin(), c.shape.end());
        p.push_back(qin.points[c.end]);
        if (r.reversed) std::reverse(p.begin(), p.end());
        poly.insert(poly.end(), p.begin(), p.end() - 1);
      }
      for (std::size_t l = 0; l < loops.size(); ++l)
        if (loops[l].parent < 0 && detail::point_in_polygon(loops[l].uv[0], poly)) outer.loops.push_back({{loop_curve[l], true}});
      outer.label = 0;
      outer.name = name + " cross-section face " + std::to_string(f);
      qin.regions.push_back(std::move(outer));
    }
  }
  {
    if (!traced) {
      Region outer;
      outer.loops.push_back({{0, false}, {1, false}, {2, false}, {3, false}});
      for (std::size_t l = 0; l < loops.size(); ++l)
        if (loops[l].parent < 0) outer.loops.push_back({{static_cast<int>(4 + l), true}});
      outer.label = 0;
      outer.name = name + " cross-section";
      qin.regions.push_back(std::move(outer));
    }
    for (std::size_t l = 0; l < loops.size(); ++l) {
      Region r;
      r.loops.push_back({{loop_curve[l], false}});
      for (std::size_t c = 0; c < loops.size(); ++c)
        if (loops[c].parent == static_cast<int>(l)) r.loops.push_back({{loop_curve[c], true}});
      r.label = static_cast<std::int32_t>(1 + l);
      r.name = name + " inside loop " + std::to_string(l);
      const double rr = point_at(ref, plane.t_of_u(loops[l].centroid.x)).x;
      r.size = input.size_abs * plane.rref / rr;
      qin.regions.push_back(std::move(r));
    }
  }
  // The boundary counts are prescribed; the loops' and the interior's sizes are not. The free
  // mesher occasionally fails on one loop count (a degenerate quad next to a loop): retry with
  // other loop sizes, in a fixed order (deterministic), before giving up.
  // A reflected column (docs/emr.md "Reflection"): the half [θ0, θm] of the cross-section is
  // meshed (the mirror line a boundary, loops cut by it halved) and mirrored node for node, so
  // the section, every layer and the masks are symmetric; list node K/2 is θm. Sections with
  // traced lines (side by side, walls) are meshed whole.
  QuadMeshResult qm;
  std::unique_ptr<detail::ReflectedSection> refl_keep;
  const detail::ReflectedSection* refl = nullptr;  // refl_keep when the half is used
  std::string reflection_note;
  const double theta_m = theta_unwrapped(j0 + K / 2);
  const double Vm = plane.v_of_theta(theta_m);
  if (reflect) {
    const double dm = std::remainder(column.mirror_theta_rad - theta_m, kTwoPi);
    if (traced) reflection_note = "its cross-section has sub-strip lines or walls";
    else if (K % 2 != 0) reflection_note = "the arcs' " + std::to_string(K) + " intervals are odd";
    else if (std::abs(dm) > 1e-9) reflection_note = "the mirror plane is not the list node in the sector's middle";
  }
  const auto scaled_input = [&](const QuadMeshInput& qin0, double factor) {
    QuadMeshInput q = qin0;
    for (std::size_t l = 0; l < loops.size(); ++l) q.curves[loop_curve[l]].size *= factor;
    for (std::size_t r = 0; r < q.regions.size(); ++r)
      if (r > 0 || traced) q.regions[r].size *= factor;
    if (factor < 1) q.size *= factor;
    return q;
  };
  constexpr double kRetryFactors[] = {1.0, 0.8, 1.25, 0.65, 1.5, 0.5, 0.4};
  std::vector<std::int32_t> comp_order_base;
  for (const ColumnSegment& seg : column.segments) comp_order_base.push_back(seg.component);
  for (std::int32_t c : column.components)
    if (c >= 0 && c < static_cast<std::int32_t>(assembly.components.size())) comp_order_base.push_back(c);
  std::map<std::int32_t, std::unique_ptr<detail::SolidInside>> inside;
  auto solid = [&](std::int32_t c) -> const detail::SolidInside& {
    auto it = inside.find(c);
    if (it == inside.end())
      it = inside.emplace(c, std::make_unique<detail::SolidInside>(assembly.components[c].mesh, assembly.components[c].name)).first;
    return *it->second;
  };
  // The whole sector's section is meshed in any case: a reflected column keeps its half only
  // when the mirrored section has no more material quads than the whole one. Material quads:
  // each quad weighs the layer bands in which its region is material (one sample per region,
  // the centroid of its largest quad on the band's middle surface; a region inside a loop is
  // void or material band by band: through holes, blind holes, counterbores).
  bool whole_meshed = false;
  const QuadMeshInput qin_base = qin;
  std::string whole_error;
  {
    const QuadMeshInput& qin0 = qin_base;
    std::string& first_error = whole_error;
    bool meshed = false;
    for (double factor : kRetryFactors) {
      qin = scaled_input(qin0, factor);
      try {
        qm = mesh_quad_regions(qin);
        meshed = true;
        break;
      } catch (const Error& e) {
        if (first_error.empty()) first_error = e.what();
      }
    }
    if (!meshed && !(reflect && reflection_note.empty()))
      throw GeometryError(name + ": the cross-section cannot be quad-meshed: " + first_error);
    whole_meshed = meshed;
  }
  std::map<std::int32_t, int> label_bands;  // region label -> bands in which it is material
  auto material_quads = [&](const QuadMesh& m) {
    std::size_t w = 0;
    for (std::size_t q = 0; q < m.quads.size(); ++q) {
      const auto it = label_bands.find(m.region_ids.empty() ? 0 : m.region_ids[q]);
      w += it == label_bands.end() ? static_cast<std::size_t>(L) : static_cast<std::size_t>(it->second);
    }
    return w;
  };
  if (reflect && reflection_note.empty() && whole_meshed) {
    const QuadMesh& wm = qm.mesh;
    std::map<std::int32_t, std::pair<double, Vec2>> sample;  // label -> (area, centroid)
    for (std::size_t q = 0; q < wm.quads.size(); ++q) {
      std::vector<Vec2> p;
      for (auto v : wm.quads[q]) p.push_back(wm.nodes[v]);
      const double a = signed_area(p);
      const std::int32_t lab = wm.region_ids.empty() ? 0 : wm.region_ids[q];
      auto it = sample.find(lab);
      if (it == sample.end() || a > it->second.first) sample[lab] = {a, area_centroid(p)};
    }
    for (const auto& [lab, s] : sample) {
      int bands = 0;
      for (int b = 0; b < L; ++b) {
        const auto mid = interpolate_layer(input.layers, b + 0.5);
        const Vec3 c = revolve(point_at(mid, plane.t_of_u(s.second.x)), plane.theta_of_v(s.second.y));
        bool in = solid(column.segments[input.layer_segment[b]].component).contains(c);
        for (std::size_t i = 0; !in && i < comp_order_base.size(); ++i) in = solid(comp_order_base[i]).contains(c);
        bands += in;
      }
      label_bands[lab] = bands;
    }
  }
  if (reflect && reflection_note.empty()) {
    const QuadMeshInput& qin0 = qin_base;
    const std::size_t whole_weight = whole_meshed ? material_quads(qm.mesh) : 0;
    detail::ReflectedSectionInput ri;
    ri.loop_first = 4;
    for (const FeatureLoop& l : loops) ri.parent.push_back(l.parent);
    ri.arc_intervals = K;
    ri.mirror_v = Vm;
    ri.margin = std::max(margin, 1e-9 * (UC - U0));
    ri.match_tol = dup_tol;
    ri.name = name;
    // The half's free mesh depends on its interior size more than the whole's: it is meshed
    // with every target size × 1, 1.25, 1.5 and 0.8, and the fewest material quads within
    // the quality bounds (then the better quality) kept; else the first of × 0.65, 0.5, 0.4
    // that meshes.
    std::string first_error;
    struct Candidate {
      std::unique_ptr<detail::ReflectedSection> section;
      std::size_t weight = 0;
    };
    auto better = [](const Candidate& ca, const Candidate& cb) {
      const detail::ReflectedSection &a = *ca.section, &b = *cb.section;
      const std::size_t wa = ca.weight, wb = cb.weight;
      const QuadQuality &qa = a.qm.quality, &qb = b.qm.quality;
      const bool ia = qa.min_scaled_jacobian >= 0.3 && qa.share_ge_0_5 >= 0.95;
      const bool ib = qb.min_scaled_jacobian >= 0.3 && qb.share_ge_0_5 >= 0.95;
      if (ia != ib) return ia;
      if (ia && wa != wb) return wa < wb;
      return qa.min_scaled_jacobian > qb.min_scaled_jacobian;
    };
    Candidate best;
    int tried = 0;
    for (double factor : {1.0, 1.25, 1.5, 0.8, 0.65, 0.5, 0.4}) {
      if (refl && tried >= 4) break;
      ++tried;
      ri.whole = &qin0;
      ri.size_factor = factor;
      try {
        Candidate cand;
        cand.section = std::make_unique<detail::ReflectedSection>(detail::mesh_reflected_section(ri));
        cand.weight = material_quads(cand.section->qm.mesh);
        if (!refl || better(cand, best)) {
          best.weight = cand.weight;
          best.section = std::move(cand.section);
          refl = best.section.get();
        }
      } catch (const Error& e) {
        if (first_error.empty()) first_error = e.what();
      }
    }
    if (!refl) reflection_note = first_error;
    if (refl && whole_meshed && best.weight > whole_weight) {
      reflection_note = "the mirrored half cross-section has " + std::to_string(best.weight) +
                        " material quad-bands, the whole sector's " + std::to_string(whole_weight);
      refl = nullptr;
    }
    if (refl) {
      refl_keep = std::move(best.section);
      qm = refl->qm;
      qin = qin_base;
    } else if (!whole_meshed) {
      throw GeometryError(name + ": the cross-section cannot be quad-meshed: " + whole_error);
    }
  }
  // Mirror partner of every node (itself on the mirror line or without reflection) and
  // whether it is an image (the half's nodes are the generated ones).
  std::vector<std::uint32_t> mirror_of;
  std::vector<char> is_image, on_mirror;
  if (refl) {
    mirror_of = refl->image;
    on_mirror = refl->on_mirror;
    is_image.assign(mirror_of.size(), 0);
    for (std::size_t j = refl->half_nodes; j < mirror_of.size(); ++j) is_image[j] = 1;
  }
  auto mirror_uv = [&](const Vec2& p) { return Vec2{p.x, 2 * Vm - p.y}; };
  const QuadMesh& tm = qm.mesh;
  const std::size_t N = tm.nodes.size();
  // The four sides' nodes in order (pieces concatenated).
  if (qm.curve_nodes.size() != qin.curves.size()) throw InternalError(name + ": the quad mesher dropped a curve");
  std::array<std::vector<std::uint32_t>, 4> side_nodes;
  for (int c = 0; c < 4; ++c)
    for (int cv : side_curves[c]) {
      const auto& ids = qm.curve_nodes[cv];
      side_nodes[c].insert(side_nodes[c].end(), ids.begin() + (side_nodes[c].empty() ? 0 : 1), ids.end());
    }
  if (side_nodes[0].size() != static_cast<std::size_t>(C + 1) || side_nodes[2].size() != static_cast<std::size_t>(C + 1) ||
      (!arc_split[1] && side_nodes[1].size() != static_cast<std::size_t>(K + 1)) ||
      (!arc_split[0] && side_nodes[3].size() != static_cast<std::size_t>(K + 1)))
    throw InternalError(name + ": the quad mesher changed a prescribed boundary count");

  // A 3D point on (or next to) the revolution of `poly` -> (U, V).
  auto uv_of_point = [&](const Vec3& p, const std::vector<Vec2>& poly, const UMap& umap) {
    const Vec3 d = p - axis.point;
    const double x = dot(d, ex), y = dot(d, ey);
    const double t = t_of_rz(poly, {std::hypot(x, y), dot(d, axis.direction)});
    const double th = theta_b + std::fmod(std::fmod(std::atan2(y, x) - theta_b, kTwoPi) + kTwoPi, kTwoPi);
    return Vec2{umap.u_of_t(t), plane.v_of_theta(th)};
  };

  // Loop nodes are placed by the mesher along the (U, V) image of the section; put them on
  // the section's 3D polygon (same chord, same fraction), so they lie on the input surface,
  // and record their 3D arc-length parameter from the loop's start node.
  std::vector<Vec2> base = tm.nodes;
  std::vector<std::vector<double>> loop_lambda(loops.size());
  std::vector<Vec3> loop_start3(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const FeatureLoop& fl = loops[l];
    const auto& ids = qm.curve_nodes[loop_curve[l]];
    double acc0 = 0;
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
      // Closest chord of the (U, V) polygon.
      double best = INFINITY, frac = 0, acc = 0, arc = 0;
      std::size_t seg = 0;
      for (std::size_t e = 0; e < fl.uv.size(); ++e) {
        const Vec2 a = fl.uv[e], b = fl.uv[(e + 1) % fl.uv.size()], dd = b - a;
        const double lam = std::clamp(dot(base[ids[i]] - a, dd) / dot(dd, dd), 0.0, 1.0);
        const double dist = norm(base[ids[i]] - (a + dd * lam));
        const double len3 = distance(fl.xyz[e], fl.xyz[(e + 1) % fl.xyz.size()]);
        if (dist < best) {
          best = dist;
          seg = e;
          frac = lam;
          arc = acc + lam * len3;
        }
        acc += len3;
      }
      const Vec3 p3 = fl.xyz[seg] + (fl.xyz[(seg + 1) % fl.xyz.size()] - fl.xyz[seg]) * frac;
      base[ids[i]] = uv_of_point(p3, fl.poly, fl.umap);
      if (i == 0) {
        acc0 = arc;
        loop_start3[l] = p3;
      }
      double lam3 = (arc - acc0) / fl.perimeter3;
      if (lam3 < 0) lam3 += 1;
      if (i > 0 && lam3 <= loop_lambda[l].back()) lam3 += 1;  // past the start: keep monotone
      loop_lambda[l].push_back(i == 0 ? 0.0 : lam3);
    }
    base[ids.back()] = base[ids.front()];
  }
  if (refl)  // the image nodes are the half's mirrored (the sliced loop is symmetric only to tolerance)
    for (std::size_t j = 0; j < N; ++j) {
      if (on_mirror[j]) base[j].y = Vm;
      else if (is_image[j]) base[j] = mirror_uv(base[mirror_of[j]]);
    }
  for (std::size_t q = 0; q < tm.quads.size(); ++q)
    if (!quad_valid(base, tm.quads[q]))
      throw GeometryError(name + ": putting the feature loops' nodes on the input surface inverts cross-section quad " +
                          std::to_string(q));

  // Edge neighbours and incident quads of every cross-section node (in index order).
  std::vector<std::vector<std::uint32_t>> nbrs(N), node_quads(N);
  for (std::size_t q = 0; q < tm.quads.size(); ++q)
    for (int c = 0; c < 4; ++c) {
      const std::uint32_t a = tm.quads[q][c], b = tm.quads[q][(c + 1) % 4];
      nbrs[a].push_back(b);
      nbrs[b].push_back(a);
      node_quads[a].push_back(static_cast<std::uint32_t>(q));
    }
  for (auto& v : nbrs) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }

  // ---- template nodes: (t, θ) and what is exact about them ---------------------------------
  std::vector<double> t_tm(N), th_tm(N);
  std::vector<long long> list_idx(N, -1);  // θ on a list node (relative to j0: 0..K)
  std::vector<int> int_t(N, -1);           // t exactly a layer node index
  std::vector<char> side1(N, 0);
  std::vector<std::uint32_t> partner(N);
  std::vector<char> on_boundary(N, 0);
  for (std::size_t j = 0; j < N; ++j) {
    t_tm[j] = plane.t_of_u(base[j].x);
    th_tm[j] = plane.theta_of_v(base[j].y);
    partner[j] = static_cast<std::uint32_t>(j);
  }
  for (int q = 0; q <= C; ++q) {
    const auto a = side_nodes[0][q];
    int_t[a] = q;
    list_idx[a] = 0;
    const auto b = side_nodes[2][q];
    int_t[b] = C - q;
    list_idx[b] = K;
  }
  for (int q = 0; q <= C; ++q) {
    const auto b = side_nodes[2][q];
    side1[b] = 1;
    partner[b] = side_nodes[0][C - q];
  }
  // Arcs: the list nodes, or (split arcs of free sides) free nodes between the corners,
  // which keep their list nodes from the periodic sides.
  const int n1 = static_cast<int>(side_nodes[1].size()) - 1, n3 = static_cast<int>(side_nodes[3].size()) - 1;
  for (int q = 0; q <= n1; ++q) {
    const auto a = side_nodes[1][q];
    int_t[a] = C;
    if (!arc_split[1]) list_idx[a] = q;
  }
  for (int q = 0; q <= n3; ++q) {
    const auto b = side_nodes[3][q];
    int_t[b] = 0;
    if (!arc_split[0]) list_idx[b] = K - q;
  }
  for (int c = 0; c < 4; ++c)
    for (auto v : side_nodes[c]) on_boundary[v] = 1;
  for (int cv : fixed_curves)
    for (auto v : qm.curve_nodes[cv]) on_boundary[v] = 1;
  // Nodes on the sub-strip lines (wall ends included) are exactly their layer node.
  for (int cv : fixed_curves)
    for (auto v : qm.curve_nodes[cv])
      for (int i : input.substrip_nodes)
        if (std::abs(base[v].x - plane.U[i]) <= 1e-9 * (UC - U0)) int_t[v] = i;
  if (refl)  // nodes on the mirror line are pinned to θm (list node K/2) on every layer
    for (std::size_t j = 0; j < N; ++j)
      if (on_mirror[j] && list_idx[j] < 0) list_idx[j] = K / 2;
  for (std::size_t j = 0; j < N; ++j) {
    if (int_t[j] >= 0) t_tm[j] = int_t[j];
    if (list_idx[j] >= 0) th_tm[j] = theta_unwrapped(j0 + list_idx[j]);
  }
  if (refl)
    for (std::size_t j = 0; j < N; ++j)
      if (is_image[j] && list_idx[j] < 0) {
        t_tm[j] = t_tm[mirror_of[j]];
        th_tm[j] = 2 * theta_m - th_tm[mirror_of[j]];
      }

  // ---- per layer: feature loops moved onto the layer's own section, interior blended -----
  // Layer k's positions in the plane (only layers where some loop moves get their own).
  std::vector<std::vector<double>> t_layer(L + 1), th_layer(L + 1);
  std::vector<char> layer_moved(L + 1, 0);
  std::vector<std::vector<char>> layer_matched(L + 1), still(L + 1);  // per moved layer: loops it has; nodes it keeps
  std::vector<std::vector<Vec2>> uv_layer(L + 1);                      // per moved layer: (U, V) of every node
  // Which side of layer k holds layer k + 1 (for the on-surface convention of the slices).
  auto up_is_left = [&](int k) {
    const int c = std::min(C / 2, C - 1);
    const auto& P = input.layers[k];
    const Vec2 d = P[c + 1] - P[c];
    if (k < L) return cross(d, input.layers[k + 1][c] - P[c]) > 0;
    return !(cross(d, input.layers[k - 1][c] - P[c]) > 0);
  };
  // Sections of layer x (fractional: a layer nudged into a band), cached.
  std::map<std::tuple<double, int, bool>, std::vector<FeatureLoop>> slices;
  auto layer_loops = [&](double x, int component, bool left) -> const std::vector<FeatureLoop>& {
    const auto key = std::make_tuple(x, component, left);
    auto it = slices.find(key);
    if (it != slices.end()) return it->second;
    SliceOptions so;
    so.on_surface_counts_left = left;
    const std::vector<Vec2> poly = interpolate_layer(input.layers, x);
    std::vector<FeatureLoop> out;
    for (const SectionCurve& c :
         slice_by_revolved_polyline(assembly.components[component].mesh, axis, poly, theta_b, theta_e, so)) {
      if (!c.closed) continue;
      FeatureLoop l = make_loop(c, poly, umap_of(poly), plane, component, -1, revolve);
      if (l.uv.size() >= 3 && l.area > 0) out.push_back(std::move(l));
    }
    return slices.emplace(key, std::move(out)).first->second;
  };

  // The harmonic blend: graph Laplacian over quad edges, Dirichlet on the outer boundary
  // (which never moves) and on the loops the layer has (moved onto its section), solved for
  // the rest, loops without a section on the layer included (a counterbore's wide loop on the
  // through hole's layers follows the hole instead of pinning the ring between them).
  // Factorised once per set of matched loops.
  std::vector<int> node_loop(N, -1);
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (auto v : qm.curve_nodes[loop_curve[l]]) node_loop[v] = static_cast<int>(l);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const Quad& q : tm.quads)
    for (int c = 0; c < 4; ++c) {
      std::uint32_t a = q[c], b = q[(c + 1) % 4];
      if (a > b) std::swap(a, b);
      edges.push_back({a, b});
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  // Uniform weights (1/length weights were measured worse on the chamfer: thin first rings).
  std::vector<double> edge_w(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
    edge_w[e] = 1.0;
  struct Blend {
    std::vector<int> unknown;
    int n_unknown = 0;
    std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> solver;
  };
  std::map<std::vector<char>, Blend> blends;  // keyed by the matched loops
  auto blend_for = [&](const std::vector<char>& matched) -> Blend& {
    auto it = blends.find(matched);
    if (it != blends.end()) return it->second;
    Blend& bl = blends[matched];
    bl.unknown.assign(N, -1);
    for (std::size_t j = 0; j < N; ++j)
      if (!on_boundary[j] && (node_loop[j] < 0 || !matched[node_loop[j]])) bl.unknown[j] = bl.n_unknown++;
    const std::vector<int>& unknown = bl.unknown;
    const int n_unknown = bl.n_unknown;
    if (n_unknown == 0) return bl;
    std::vector<Eigen::Triplet<double>> trip;
    std::vector<double> diag(n_unknown, 0.0);
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const auto [a, b] = edges[e];
      const double w = edge_w[e];
      if (unknown[a] >= 0) diag[unknown[a]] += w;
      if (unknown[b] >= 0) diag[unknown[b]] += w;
      if (unknown[a] >= 0 && unknown[b] >= 0) {
        trip.emplace_back(unknown[a], unknown[b], -w);
        trip.emplace_back(unknown[b], unknown[a], -w);
      }
    }
    for (int i = 0; i < n_unknown; ++i) trip.emplace_back(i, i, diag[i]);
    Eigen::SparseMatrix<double> A(n_unknown, n_unknown);
    A.setFromTriplets(trip.begin(), trip.end());
    bl.solver = std::make_unique<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>(A);
    if (bl.solver->info() != Eigen::Success) throw InternalError(name + ": the blending system is singular");
    return bl;
  };

  const double move_tol = tol.floor_abs();
  for (int k = 0; k <= L; ++k) {
    std::vector<Vec2> disp(N, Vec2{0, 0});
    std::vector<char> matched(loops.size(), 0);
    bool any = false;
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const FeatureLoop& tl = loops[l];
      const bool has_above = k < L, has_below = k > 0;
      bool use_above;
      if (has_above && input.layer_segment[k] == tl.segment) use_above = true;
      else if (has_below && input.layer_segment[k - 1] == tl.segment) use_above = false;
      else use_above = has_above;
      const bool ul = up_is_left(k);
      const bool left = use_above ? !ul : ul;
      // The layer's own section of this feature: the closed loop nearest the template loop
      // (Hausdorff within half its radius). A cap layer on a faceted surface (a circle
      // through the facets' vertices) may only touch the solid there: then the layer is
      // nudged into its band by growing fractions until the feature shows.
      const FeatureLoop* match = nullptr;
      const double toward = use_above ? 1.0 : -1.0;
      for (double nudge : {0.0, 0.1, 0.25, 0.5}) {
        double best = INFINITY;
        for (const FeatureLoop& c : layer_loops(k + toward * nudge, tl.component, left)) {
          if (norm(c.centroid - tl.centroid) > tl.radius + c.radius || !(c.area > 0.2 * tl.area && c.area < 5 * tl.area))
            continue;
          const double h = polygon_hausdorff(c.uv, tl.uv);
          if (!(h < best && h <= tl.radius + dup_tol)) continue;
          // Mutual: no other template loop of the component is nearer to this section loop
          // (a counterbore's wide loop must not collapse onto the through hole's section).
          bool nearer = false;
          for (std::size_t o = 0; o < loops.size() && !nearer; ++o)
            if (o != l && loops[o].component == tl.component && norm(c.centroid - loops[o].centroid) <= loops[o].radius + c.radius &&
                polygon_hausdorff(c.uv, loops[o].uv) < h)
              nearer = true;
          if (nearer) continue;
          best = h;
          match = &c;
        }
        if (match) break;
      }
      if (!match) continue;
      matched[l] = 1;
      const auto& ids = qm.curve_nodes[loop_curve[l]];
      // The layer's start: its closest 3D point to the template's start node shifted by the
      // loops' perimeter centroids; nodes at the template's 3D arc-length fractions.
      const double a0 = project_on_polygon3(match->xyz, loop_start3[l] + (match->centroid3 - tl.centroid3));
      for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
        const Vec3 target = point_at_arc3(match->xyz, match->perimeter3, a0 + loop_lambda[l][i] * match->perimeter3);
        const Vec2 d = uv_of_point(target, match->poly, match->umap) - base[ids[i]];
        if (norm(d) > move_tol) any = true;
        disp[ids[i]] = d;
      }
    }
    if (!any) continue;
    const Blend& bl = blend_for(matched);
    const std::vector<int>& unknown = bl.unknown;
    std::vector<Vec2> x(N);
    if (bl.n_unknown > 0) {
      // Each matched loop's displacement = its least-squares similarity (scale, rotation,
      // translation about the template loop, in the (U, V) plane) + a residual. The similarity
      // is carried into the interior with the loop's harmonic weight (1 on the loop, 0 on the
      // fixed nodes and the other matched loops), the residuals by the harmonic blend. A loop
      // that grows (a chamfer: radius 4 -> 6 in two bands) then takes the quads next to it
      // along, scaled, instead of squeezing its first ring against the unmoved interior; a
      // translated loop gives the plain harmonic blend of its displacement.
      const int n_unknown = bl.n_unknown;
      std::vector<Vec2> res = disp;  // residual on the known nodes
      struct Sim { double ar, ai, br, bi; };
      std::vector<Sim> sims(loops.size(), Sim{1, 0, 0, 0});
      auto apply = [](const Sim& m, const Vec2& z) {  // a z + b - z
        return Vec2{m.ar * z.x - m.ai * z.y + m.br - z.x, m.ai * z.x + m.ar * z.y + m.bi - z.y};
      };
      std::vector<std::size_t> sim_loops;
      for (std::size_t l = 0; l < loops.size(); ++l) {
        if (!matched[l]) continue;
        const auto& ids = qm.curve_nodes[loop_curve[l]];
        const std::size_t m = ids.size() - 1;
        if (m < 3) continue;
        Vec2 zc{0, 0}, wc{0, 0};
        for (std::size_t i = 0; i < m; ++i) {
          zc = zc + base[ids[i]];
          wc = wc + base[ids[i]] + disp[ids[i]];
        }
        zc = zc * (1.0 / m);
        wc = wc * (1.0 / m);
        double sr = 0, si = 0, zz = 0;  // Σ conj(z - zc) (w - wc), Σ |z - zc|²
        for (std::size_t i = 0; i < m; ++i) {
          const Vec2 z = base[ids[i]] - zc, w = base[ids[i]] + disp[ids[i]] - wc;
          sr += z.x * w.x + z.y * w.y;
          si += z.x * w.y - z.y * w.x;
          zz += z.x * z.x + z.y * z.y;
        }
        if (!(zz > 0)) continue;
        Sim sm{sr / zz, si / zz, 0, 0};
        sm.br = wc.x - (sm.ar * zc.x - sm.ai * zc.y);
        sm.bi = wc.y - (sm.ai * zc.x + sm.ar * zc.y);
        sims[l] = sm;
        sim_loops.push_back(l);
        for (std::size_t i = 0; i < m; ++i) res[ids[i]] = disp[ids[i]] - apply(sm, base[ids[i]]);
      }
      Eigen::VectorXd bu = Eigen::VectorXd::Zero(n_unknown), bv = Eigen::VectorXd::Zero(n_unknown);
      for (std::size_t e = 0; e < edges.size(); ++e) {
        const auto [a, b] = edges[e];
        const double w = edge_w[e];
        if (unknown[a] >= 0 && unknown[b] < 0) {
          bu[unknown[a]] += w * res[b].x;
          bv[unknown[a]] += w * res[b].y;
        }
        if (unknown[b] >= 0 && unknown[a] < 0) {
          bu[unknown[b]] += w * res[a].x;
          bv[unknown[b]] += w * res[a].y;
        }
      }
      const Eigen::VectorXd du = bl.solver->solve(bu), dv = bl.solver->solve(bv);
      for (std::size_t j = 0; j < N; ++j)
        if (unknown[j] >= 0) disp[j] = {du[unknown[j]], dv[unknown[j]]};
      for (std::size_t l : sim_loops) {
        Eigen::VectorXd bw = Eigen::VectorXd::Zero(n_unknown);
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const auto [a, b] = edges[e];
          if (unknown[a] >= 0 && unknown[b] < 0 && node_loop[b] == static_cast<int>(l)) bw[unknown[a]] += edge_w[e];
          if (unknown[b] >= 0 && unknown[a] < 0 && node_loop[a] == static_cast<int>(l)) bw[unknown[b]] += edge_w[e];
        }
        const Eigen::VectorXd wl = bl.solver->solve(bw);
        for (std::size_t j = 0; j < N; ++j)
          if (unknown[j] >= 0) disp[j] = disp[j] + apply(sims[l], base[j]) * wl[unknown[j]];
      }
    }
    for (std::size_t j = 0; j < N; ++j) x[j] = base[j] + disp[j];
    layer_moved[k] = 1;
    layer_matched[k] = matched;
    still[k].assign(N, 0);
    for (std::size_t j = 0; j < N; ++j) still[k][j] = on_boundary[j] || norm(disp[j]) <= move_tol;
    uv_layer[k] = std::move(x);
  }

  // Layer k's t of a node that does not move on it: the template's, through the layer's own map
  // when remapped (anchors and the template's exact layer nodes stay exact otherwise).
  auto t_still = [&](int k, std::size_t j) {
    if (!remapped[k] || (int_t[j] >= 0 && is_anchor[int_t[j]])) return t_tm[j];
    return layer_map[k].t_of_u(base[j].x);
  };
  std::vector<char> own(L + 1, 0);
  for (int k = 0; k <= L; ++k) {
    own[k] = layer_moved[k] || remapped[k];
    if (!own[k]) continue;
    t_layer[k].resize(N);
    th_layer[k].resize(N);
    for (std::size_t j = 0; j < N; ++j) {
      if (!layer_moved[k] || still[k][j]) {
        t_layer[k][j] = t_still(k, j);
        th_layer[k][j] = th_tm[j];
      } else {
        t_layer[k][j] = layer_map[k].t_of_u(uv_layer[k][j].x);
        th_layer[k][j] = plane.theta_of_v(uv_layer[k][j].y);
      }
    }
  }

  // ---- master sector nodes in 3D (sector s rotates by s·2π/n) -----------------------------
  auto node_position = [&](int k, std::size_t j, int s) {
    const double t = own[k] ? t_layer[k][j] : t_tm[j];
    const bool exact = int_t[j] >= 0 && (!remapped[k] || is_anchor[int_t[j]]);
    const Vec2 rz = exact ? input.layers[k][int_t[j]] : point_at(input.layers[k], t);
    double th;
    if (list_idx[j] >= 0) th = theta_list(j0 + list_idx[j] + static_cast<long long>(s) * K);
    else th = (own[k] ? th_layer[k][j] : th_tm[j]) + (s == 0 ? 0.0 : kTwoPi * s / n);
    return revolve(rz, th);
  };

  // ---- sweep improvement: on the layers whose loops moved, the blend's worst hexes (scaled
  // Jacobian below kSweepTarget in the bands beside the layer) lend their free nodes (not on the
  // sector's boundary, a sub-strip line, a wall or a loop the layer has) to the node-wise search,
  // each node staying on its layer's surface and scored by the hexes around it in 3D; candidates
  // also pull towards the node's mean position on the layers above and below (a straighter sweep).
  // Layers are visited in order, up to three rounds. A chamfer's loop growing by one band
  // thickness per band squeezes the first ring of quads round it: this spreads that.
  {
    constexpr double kSweepTarget = 0.5;
    std::vector<std::vector<Vec3>> P(L + 1, std::vector<Vec3>(N));
    for (int k = 0; k <= L; ++k)
      for (std::size_t j = 0; j < N; ++j) P[k][j] = node_position(k, j, 0);
    std::size_t negative = 0, total = 0;
    auto hex_at = [&](std::uint32_t q, int b, bool flip) {
      std::array<Vec3, 8> c;
      const Quad& Q = tm.quads[q];
      const int lo = flip ? b + 1 : b, hi = flip ? b : b + 1;
      for (int i = 0; i < 4; ++i) {
        c[i] = P[lo][Q[i]];
        c[4 + i] = P[hi][Q[i]];
      }
      return c;
    };
    bool any_moved = false;
    for (int k = 0; k <= L; ++k) any_moved = any_moved || layer_moved[k];
    if (any_moved)
      for (int b = 0; b < L; ++b)
        for (std::uint32_t q = 0; q < tm.quads.size(); ++q, ++total)
          if (hex_volume(hex_at(q, b, false)) < 0) ++negative;
    const bool flip0 = 2 * negative > total;
    auto uv_of = [&](int k) -> const std::vector<Vec2>& { return layer_moved[k] ? uv_layer[k] : base; };
    for (int round = 0; any_moved && round < 3; ++round) {
      std::size_t moves = 0;
      for (int k = 0; k <= L; ++k) {
        if (!layer_moved[k]) continue;
        std::vector<char> fixed(N, 0), pick(N, 0);
        for (std::size_t j = 0; j < N; ++j)
          fixed[j] = on_boundary[j] || (node_loop[j] >= 0 && layer_matched[k][node_loop[j]]) ||
                     (refl && is_image[j]);  // images follow the half (mirrored below)
        for (int b : {k - 1, k}) {
          if (b < 0 || b >= L) continue;
          for (std::uint32_t q = 0; q < tm.quads.size(); ++q)
            if (scaled_jacobian(hex_at(q, b, flip0)) < kSweepTarget)
              for (int c = 0; c < 4; ++c) {
                const auto v = tm.quads[q][c];
                pick[v] = 1;
                for (auto o : nbrs[v]) pick[o] = 1;
              }
        }
        std::vector<std::uint32_t> active;
        for (std::size_t j = 0; j < N; ++j)
          if (pick[j] && !fixed[j]) active.push_back(static_cast<std::uint32_t>(j));
        if (active.empty()) continue;
        std::vector<Vec2> pull(N);
        for (auto j : active) {
          Vec2 sum{0, 0};
          int cnt = 0;
          for (int m : {k - 1, k + 1})
            if (m >= 0 && m <= L) {
              sum = sum + uv_of(m)[j];
              ++cnt;
            }
          pull[j] = sum * (1.0 / cnt);
        }
        auto pos3 = [&](const Vec2& uv) {
          return revolve(point_at(input.layers[k], layer_map[k].t_of_u(uv.x)), plane.theta_of_v(uv.y));
        };
        auto quality_at = [&](std::uint32_t j, const Vec2& p) {
          const Vec3 keep = P[k][j];
          P[k][j] = pos3(refl && on_mirror[j] ? Vec2{p.x, Vm} : p);  // mirror nodes slide along the line
          double m = 1;
          for (auto q : node_quads[j])
            for (int b : {k - 1, k})
              if (refl && q >= refl->half_quads) continue;  // the images follow the half
              else
              if (b >= 0 && b < L) m = std::min(m, scaled_jacobian(hex_at(q, b, flip0)));
          P[k][j] = keep;
          return m;
        };
        std::vector<Vec2>& x = uv_layer[k];
        auto commit = [&](std::uint32_t j) {
          if (refl && on_mirror[j]) x[j].y = Vm;
          still[k][j] = 0;
          t_layer[k][j] = layer_map[k].t_of_u(x[j].x);
          th_layer[k][j] = plane.theta_of_v(x[j].y);
          P[k][j] = node_position(k, j, 0);
        };
        moves += improve_nodes(x, active, nbrs, &pull, quality_at, commit, 4);
      }
      if (moves == 0) break;
    }
  }
  if (refl)  // every layer symmetric: the image nodes mirror the half's
    for (int k = 0; k <= L; ++k) {
      if (!own[k]) continue;
      for (std::size_t j = 0; j < N; ++j) {
        if (layer_moved[k] && on_mirror[j]) uv_layer[k][j].y = Vm;
        if (!is_image[j]) continue;
        const std::uint32_t o = mirror_of[j];
        t_layer[k][j] = t_layer[k][o];
        th_layer[k][j] = 2 * theta_m - th_layer[k][o];
        if (layer_moved[k]) uv_layer[k][j] = mirror_uv(uv_layer[k][o]);
      }
    }
  for (int k = 0; k <= L; ++k) {
    if (!layer_moved[k]) continue;
    for (std::size_t q = 0; q < tm.quads.size(); ++q)
      if (!quad_valid(uv_layer[k], tm.quads[q]))
        throw GeometryError(name + ": layer " + std::to_string(k) + ": moving the feature loops onto the layer's section inverts cross-section quad " +
                            std::to_string(q) + " (the section changes too much between layers for one-to-one sweeping)");
  }

  // ---- masks: per (quad, band) the hex is kept when its centroid is inside the segment's
  // component (or else another component of the column) -----------------------------------
  auto cell_of = [&](std::int32_t g, std::int32_t c) {
    if (column.segments[g].component == c) return column.segments[g].cell;
    for (const ColumnSegment& seg : column.segments)
      if (seg.component == c) return seg.cell;
    return column.segments[g].cell;
  };

  struct Kept {
    int band;
    std::uint32_t quad;
    std::int32_t component, cell;
  };
  std::vector<Kept> kept;
  std::vector<Vec3> lower(N), upper(N);
  std::vector<char> have_lower(N, 0);
  ColumnMeshResult res;
  for (int b = 0; b < L; ++b) {
    for (std::size_t j = 0; j < N; ++j) {
      lower[j] = node_position(b, j, 0);
      upper[j] = node_position(b + 1, j, 0);
    }
    const std::int32_t g = input.layer_segment[b];
    std::vector<std::int32_t> order = {column.segments[g].component};
    for (std::int32_t c : comp_order_base)
      if (std::find(order.begin(), order.end(), c) == order.end()) order.push_back(c);
    // Reflected: an image quad takes its half quad's decision (symmetric masks).
    const std::size_t Qh = refl ? refl->half_quads : tm.quads.size();
    std::vector<std::int64_t> decision(Qh, -1);  // index into kept, or -1 masked out
    for (std::size_t q = 0; q < tm.quads.size(); ++q) {
      if (q >= Qh) {
        const std::int64_t d = decision[q - Qh];
        if (d < 0) {
          ++res.masked_out;
          continue;
        }
        Kept h = kept[static_cast<std::size_t>(d)];
        h.quad = static_cast<std::uint32_t>(q);
        kept.push_back(h);
        continue;
      }
      const Quad& Q = tm.quads[q];
      Vec3 c{0, 0, 0};
      for (int i = 0; i < 4; ++i) c += lower[Q[i]] + upper[Q[i]];
      c = c / 8.0;
      std::int32_t hit = -1;
      for (std::int32_t comp : order)
        if (solid(comp).contains(c)) {
          hit = comp;
          break;
        }
      if (hit < 0) {
        ++res.masked_out;
        continue;
      }
      std::int32_t cell = cell_of(g, hit);
      if (side_by_side) {  // the segment of this (level, sub-strip) piece, else one of the level
        double tq = 0;
        for (int i = 0; i < 4; ++i) tq += t_tm[Q[i]] / 4;
        const int p = static_cast<int>(std::upper_bound(input.substrip_nodes.begin(), input.substrip_nodes.end(), tq) -
                                       input.substrip_nodes.begin());
        const int ns = static_cast<int>(input.substrip_nodes.size()) + 1;
        const int sub = column.radial_strip ? ns - 1 - p : p;
        std::int32_t best = -1;
        for (const ColumnSegment& seg : column.segments)
          if (seg.level == input.layer_level[b] && seg.component == hit && (best < 0 || seg.substrip == sub))
            best = seg.cell;
        if (best >= 0) cell = best;
      }
      decision[q] = static_cast<std::int64_t>(kept.size());
      kept.push_back({b, static_cast<std::uint32_t>(q), hit, cell});
    }
  }

  // ---- orientation and quality of the master hexes ------------------------------------------
  auto corners = [&](const Kept& h, bool flip) {
    std::array<Vec3, 8> p;
    const Quad& Q = tm.quads[h.quad];
    const int lo = flip ? h.band + 1 : h.band, hi = flip ? h.band : h.band + 1;
    for (int i = 0; i < 4; ++i) {
      p[i] = node_position(lo, Q[i], 0);
      p[4 + i] = node_position(hi, Q[i], 0);
    }
    return p;
  };
  std::size_t negative = 0;
  for (const Kept& h : kept)
    if (hex_volume(corners(h, false)) < 0) ++negative;
  const bool flip = 2 * negative > kept.size();
  res.min_scaled_jacobian = kept.empty() ? 0.0 : 1.0;
  std::size_t ge_half = 0;
  for (const Kept& h : kept) {
    const double sj = scaled_jacobian(corners(h, flip));
    res.min_scaled_jacobian = std::min(res.min_scaled_jacobian, sj);
    ge_half += sj >= 0.5;
  }
  res.share_scaled_jacobian_ge_0_5 = kept.empty() ? 0.0 : static_cast<double>(ge_half) / static_cast<double>(kept.size());

  // ---- nodes by index arithmetic: sector s owns every (layer, node) but the θ1 side, which is
  // sector s+1's θ0 side --------------------------------------------------------------------
  const bool pattern = input.pattern;
  const int sectors = pattern ? n : 1;
  auto owner = [&](std::size_t j) -> std::size_t { return (pattern && side1[j]) ? partner[j] : j; };
  std::vector<std::int64_t> local((L + 1) * N, -1);
  for (const Kept& h : kept)
    for (int i = 0; i < 4; ++i) {
      local[static_cast<std::size_t>(h.band) * N + owner(tm.quads[h.quad][i])] = 0;
      local[static_cast<std::size_t>(h.band + 1) * N + owner(tm.quads[h.quad][i])] = 0;
    }
  std::int64_t per_sector = 0;
  for (auto& v : local)
    if (v == 0) v = per_sector++;
  if (static_cast<double>(per_sector) * sectors > 4.0e9) throw GeometryError(name + ": more than 2^32 nodes");

  HexMesh& mesh = res.mesh;
  mesh.nodes.reserve(static_cast<std::size_t>(per_sector) * sectors);
  for (int s = 0; s < sectors; ++s)
    for (int k = 0; k <= L; ++k)
      for (std::size_t j = 0; j < N; ++j)
        if (local[static_cast<std::size_t>(k) * N + j] >= 0) mesh.nodes.push_back(node_position(k, j, s));
  auto node_id = [&](int s, int k, std::size_t j) {
    int sec = s;
    if (pattern && side1[j]) {
      sec = (s + 1) % n;
      j = partner[j];
    }
    return static_cast<std::uint32_t>(sec * per_sector + local[static_cast<std::size_t>(k) * N + j]);
  };
  mesh.hexes.reserve(kept.size() * sectors);
  for (int s = 0; s < sectors; ++s)
    for (const Kept& h : kept) {
      const Quad& Q = tm.quads[h.quad];
      const int lo = flip ? h.band + 1 : h.band, hi = flip ? h.band : h.band + 1;
      Hex hex;
      for (int i = 0; i < 4; ++i) {
        hex[i] = node_id(s, lo, Q[i]);
        hex[4 + i] = node_id(s, hi, Q[i]);
      }
      mesh.hexes.push_back(hex);
      mesh.component_ids.push_back(h.component);
      mesh.cell_ids.push_back(h.cell);
      mesh.kind_ids.push_back(static_cast<std::int32_t>(CellKind::kSector));
    }
  for (const Component& c : assembly.components) mesh.component_names.push_back(c.name);
  // Reflected: the half's hexes and quads are generated, their mirror images patterned.
  const std::size_t Qh = refl ? refl->half_quads : tm.quads.size();
  res.direct_hexahedra = 0;
  for (const Kept& h : kept)
    if (h.quad < Qh) ++res.direct_hexahedra;
  res.direct_quadrilaterals = Qh;
  res.reflected = refl != nullptr;
  res.reflection_note = reflection_note;
  return res;
}

}  // namespace

ColumnMeshResult mesh_swept_column(const Assembly& assembly, const Axis& axis, const Column& column,
                                   const ColumnMeshInput& input) {
  if (!column.reflected) return mesh_column(assembly, axis, column, input, false);
  // A reflected column keeps its half-sector mesh only within the quality bounds of the swept
  // hexes (the half's section is chosen in 2D; the layers' blend near the mirror line can
  // still be worse than the whole sector's): else the whole sector, with the reason.
  std::string why;
  try {
    ColumnMeshResult r = mesh_column(assembly, axis, column, input, true);
    if (!r.reflected || (r.min_scaled_jacobian >= kReflectedMinScaledJacobian && r.share_scaled_jacobian_ge_0_5 >= kReflectedMinShare))
      return r;
    why = "the half-sector mesh has min scaled Jacobian " + std::to_string(r.min_scaled_jacobian) + ", " +
          std::to_string(100 * r.share_scaled_jacobian_ge_0_5) + " % >= 0.5";
  } catch (const Error& e) {
    why = std::string("the half-sector mesh failed: ") + e.what();
  }
  ColumnMeshResult r = mesh_column(assembly, axis, column, input, false);
  r.reflection_note = why;
  return r;
}

}  // namespace symhex
