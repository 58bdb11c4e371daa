#include "sweep/mesh_reflected_section.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "detail/point_in_polygon.h"
#include "sweep/trace_curve_faces.h"
#include "symhex/core/error.h"

namespace symhex::detail {

namespace {

double distance_to_polygon(const std::vector<Vec2>& p, const Vec2& q) {
  double best = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], d = p[(i + 1) % p.size()] - a;
    const double l2 = dot(d, d);
    const double lam = l2 > 0 ? std::clamp(dot(q - a, d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(q - (a + d * lam)));
  }
  return best;
}

double hausdorff(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double h = 0;
  for (const Vec2& q : a) h = std::max(h, distance_to_polygon(b, q));
  for (const Vec2& q : b) h = std::max(h, distance_to_polygon(a, q));
  return h;
}

// A loop's polygon: its start point, then its shape (closed, first point not repeated).
std::vector<Vec2> loop_polygon(const QuadMeshInput& in, const Curve& c) {
  std::vector<Vec2> p{in.points[c.start]};
  p.insert(p.end(), c.shape.begin(), c.shape.end());
  while (p.size() > 1 && p.back() == p.front()) p.pop_back();
  return p;
}

// The part of a closed counter-clockwise polygon below the line y = v (one run of vertices
// below it): from the point where it enters the half (smaller U for a convex loop) to where
// it leaves, both exactly on the line. False when the polygon is cut more than twice.
bool clip_below(const std::vector<Vec2>& p, double v, double margin, std::vector<Vec2>& chain) {
  const std::size_t n = p.size();
  std::vector<int> side(n);
  for (std::size_t i = 0; i < n; ++i) side[i] = p[i].y < v - margin ? -1 : p[i].y > v + margin ? 1 : 0;
  // Start of the below run: a below vertex whose predecessor is not below.
  std::size_t runs = 0, start = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (side[i] < 0 && side[(i + n - 1) % n] >= 0) {
      ++runs;
      start = i;
    }
  if (runs != 1) return false;
  auto on_line = [&](std::size_t a, std::size_t b) {  // a not below, b below (or the reverse)
    if (side[a] == 0) return Vec2{p[a].x, v};
    const double f = (v - p[b].y) / (p[a].y - p[b].y);
    return Vec2{p[b].x + (p[a].x - p[b].x) * f, v};
  };
  chain.clear();
  chain.push_back(on_line((start + n - 1) % n, start));
  std::size_t i = start;
  for (std::size_t guard = 0; side[i] < 0 && guard < n; ++guard, i = (i + 1) % n) chain.push_back(p[i]);
  chain.push_back(on_line(i, (i + n - 1) % n));
  return true;
}

Vec2 mirror(const Vec2& p, double v) { return {p.x, 2 * v - p.y}; }

}  // namespace

ReflectedSection mesh_reflected_section(const ReflectedSectionInput& input, const QuadMeshOptions& options) {
  const QuadMeshInput& W = *input.whole;
  const std::string& name = input.name;
  const int K = input.arc_intervals;
  const double vm = input.mirror_v, margin = input.margin;
  if (K < 2 || K % 2 != 0) throw GeometryError(name + ": the arcs' " + std::to_string(K) + " intervals are not even");
  const int nloops = static_cast<int>(W.curves.size()) - input.loop_first;
  if (nloops < 0 || W.points.size() < 4 || static_cast<int>(input.parent.size()) != nloops)
    throw InternalError(name + ": the reflected cross-section's input is not the untraced layout");
  const Curve &c0 = W.curves[0], &c1 = W.curves[1], &c3 = W.curves[3];
  if (static_cast<int>(c1.nodes.size()) != K - 1 || static_cast<int>(c3.nodes.size()) != K - 1)
    throw InternalError(name + ": the arcs do not carry K - 1 nodes");
  const double U0 = W.points[0].x, UC = W.points[1].x;

  // ---- loops: below, above (mirror partners) or cut by the line -------------------------
  enum class Side { kBelow, kAbove, kCut };
  std::vector<std::vector<Vec2>> poly(nloops);
  std::vector<Side> side(nloops);
  std::vector<std::vector<Vec2>> chain(nloops);
  for (int l = 0; l < nloops; ++l) {
    poly[l] = loop_polygon(W, W.curves[input.loop_first + l]);
    bool below = false, above = false, on = false;
    for (const Vec2& p : poly[l]) {
      below = below || p.y < vm - margin;
      above = above || p.y > vm + margin;
      on = on || std::abs(p.y - vm) <= margin;
    }
    if (below && above) {
      side[l] = Side::kCut;
      if (!clip_below(poly[l], vm, margin, chain[l]))
        throw GeometryError(name + ": feature loop " + std::to_string(l) + " is cut by the mirror line more than twice");
      if (!(chain[l].front().x < chain[l].back().x - margin) || chain[l].front().x <= U0 + margin ||
          chain[l].back().x >= UC - margin)
        throw GeometryError(name + ": feature loop " + std::to_string(l) + " is cut by the mirror line in an unexpected order");
      std::vector<Vec2> m;
      for (const Vec2& p : poly[l]) m.push_back(mirror(p, vm));
      if (hausdorff(m, poly[l]) > input.match_tol)
        throw GeometryError(name + ": feature loop " + std::to_string(l) + " is not mirror-symmetric");
    } else if (on) {
      throw GeometryError(name + ": feature loop " + std::to_string(l) + " touches the mirror line");
    } else {
      side[l] = below ? Side::kBelow : Side::kAbove;
    }
  }
  // Partners: every loop above is the image of one below (a cut loop is its own).
  std::vector<int> partner(nloops, -1);
  for (int a = 0; a < nloops; ++a) {
    if (side[a] != Side::kAbove) continue;
    std::vector<Vec2> m;
    for (const Vec2& p : poly[a]) m.push_back(mirror(p, vm));
    double best = input.match_tol;
    for (int b = 0; b < nloops; ++b)
      if (side[b] == Side::kBelow && partner[b] < 0) {
        const double h = hausdorff(m, poly[b]);
        if (h <= best) {
          best = h;
          partner[a] = b;
        }
      }
    if (partner[a] < 0) throw GeometryError(name + ": feature loop " + std::to_string(a) + " has no mirror image");
    partner[partner[a]] = a;
  }
  for (int l = 0; l < nloops; ++l)
    if (side[l] == Side::kBelow && partner[l] < 0)
      throw GeometryError(name + ": feature loop " + std::to_string(l) + " has no mirror image");
  for (int l = 0; l < nloops; ++l) {
    const int p = input.parent[l];
    if (p < 0) continue;
    // Nesting must be symmetric too: a loop below inside a loop above cannot happen for
    // disjoint halves; a cut loop inside a loop not cut neither.
    if ((side[l] == Side::kCut && side[p] != Side::kCut) || (side[l] == Side::kBelow && side[p] == Side::kAbove))
      throw GeometryError(name + ": feature loops " + std::to_string(l) + " and " + std::to_string(p) +
                          " are nested across the mirror line");
  }

  // ---- the half's planar graph -------------------------------------------------------------
  QuadMeshInput H;
  H.size = W.size;
  H.points = {W.points[0], W.points[1], {UC, vm}, {U0, vm}};
  {
    Curve a = c0;
    a.start = 0;
    a.end = 1;
    H.curves.push_back(a);  // 0: the θ0 side
    Curve b = c1;
    b.start = 1;
    b.end = 2;
    b.nodes.assign(c1.nodes.begin(), c1.nodes.begin() + (K / 2 - 1));
    b.name = c1.name + " (to the mirror line)";
    H.curves.push_back(b);  // 1: the s = 1 arc, V0 -> Vm
    Curve d = c3;
    d.start = 3;
    d.end = 0;
    d.nodes.assign(c3.nodes.begin() + K / 2, c3.nodes.end());
    d.name = c3.name + " (from the mirror line)";
    H.curves.push_back(d);  // 2: the s = 0 arc, Vm -> V0
  }
  // Cut loops: their chains, and their two points on the line.
  std::vector<int> chain_curve(nloops, -1);
  std::vector<std::pair<double, int>> on_line{{U0, 3}, {UC, 2}};
  for (int l = 0; l < nloops; ++l) {
    if (side[l] != Side::kCut) continue;
    const int pa = static_cast<int>(H.points.size());
    H.points.push_back(chain[l].front());
    H.points.push_back(chain[l].back());
    on_line.push_back({chain[l].front().x, pa});
    on_line.push_back({chain[l].back().x, pa + 1});
    Curve c;
    c.start = pa;
    c.end = pa + 1;
    c.shape.assign(chain[l].begin() + 1, chain[l].end() - 1);
    // Even counts on the chains and on the mirror pieces inside loops: their ends are 90°
    // corners, and the all-quad split needs an even count between sharp corners (a skipped
    // corner gives a flat quad); outside pieces are free (interval assignment keeps parity).
    double len = 0;
    for (std::size_t i = 0; i + 1 < chain[l].size(); ++i) len += norm(chain[l][i + 1] - chain[l][i]);
    const double cs = W.curves[input.loop_first + l].size > 0 ? W.curves[input.loop_first + l].size : W.size;
    c.mode = CurveMode::kIntervals;
    c.intervals = std::max(4, 2 * static_cast<int>(std::lround(len / cs / 2)));  // a half loop of >= 6 nodes
    c.name = W.curves[input.loop_first + l].name + " (half)";
    chain_curve[l] = static_cast<int>(H.curves.size());
    H.curves.push_back(std::move(c));
  }
  std::sort(on_line.begin(), on_line.end());
  for (std::size_t i = 0; i + 1 < on_line.size(); ++i)
    if (!(on_line[i + 1].first > on_line[i].first + margin))
      throw GeometryError(name + ": two feature loops meet on the mirror line");
  std::vector<int> mirror_curves;
  const double hs = W.size * input.size_factor;
  for (std::size_t i = 0; i + 1 < on_line.size(); ++i) {
    Curve c;
    c.start = on_line[i].second;
    c.end = on_line[i + 1].second;
    const Vec2 mid{0.5 * (on_line[i].first + on_line[i + 1].first), vm - margin};
    int inner = -1;  // the innermost cut loop holding the piece
    for (int l = 0; l < nloops; ++l)
      if (side[l] == Side::kCut && point_in_polygon(mid, poly[l]) &&
          (inner < 0 || point_in_polygon(poly[l][0], poly[inner]) || input.parent[l] == inner))
        inner = l;
    const double size = inner >= 0 && W.regions.at(static_cast<std::size_t>(inner + 1)).size > 0
                            ? W.regions[static_cast<std::size_t>(inner + 1)].size * input.size_factor
                            : hs;
    const double target = (on_line[i + 1].first - on_line[i].first) / size;
    if (inner >= 0) {
      c.mode = CurveMode::kIntervals;
      c.intervals = std::max(2, 2 * static_cast<int>(std::lround(target / 2)));
    } else {
      c.mode = CurveMode::kFree;
    }
    c.name = name + " mirror line piece " + std::to_string(i);
    mirror_curves.push_back(static_cast<int>(H.curves.size()));
    H.curves.push_back(std::move(c));
  }
  // Loops below, whole.
  std::vector<int> below_curve(nloops, -1);
  for (int l = 0; l < nloops; ++l) {
    if (side[l] != Side::kBelow) continue;
    const Curve& wc = W.curves[input.loop_first + l];
    Curve c = wc;
    c.start = c.end = static_cast<int>(H.points.size());
    H.points.push_back(W.points[wc.start]);
    below_curve[l] = static_cast<int>(H.curves.size());
    H.curves.push_back(std::move(c));
  }
  // Faces of the traced graph (sides, mirror pieces, chains), labelled by the loop whose
  // chain they walk forward (inside it), else the parent of one walked backward, else 0.
  std::vector<int> use{0, 1, 2};
  use.insert(use.end(), mirror_curves.begin(), mirror_curves.end());
  for (int l = 0; l < nloops; ++l)
    if (chain_curve[l] >= 0) use.push_back(chain_curve[l]);
  const auto faces = trace_curve_faces(H.points, H.curves, use, name);
  std::vector<std::vector<Vec2>> face_poly;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    int inside = -1, outside = -1;
    for (const CurveRef& r : faces[f])
      for (int l = 0; l < nloops; ++l)
        if (chain_curve[l] == r.curve) (r.reversed ? outside : inside) = l;
    const int loop = inside >= 0 ? inside : outside >= 0 ? input.parent[outside] : -1;
    Region g;
    g.loops.push_back(faces[f]);
    const Region& wr = W.regions.at(static_cast<std::size_t>(loop + 1));
    g.label = wr.label;
    g.size = wr.size;
    g.name = wr.name + " (half, face " + std::to_string(f) + ")";
    H.regions.push_back(std::move(g));
    face_poly.push_back(face_polygon(H.points, H.curves, faces[f]));
  }
  // Below loops: holes of the traced face holding them (outermost ones and those inside a cut
  // loop), and regions of their own with their children as holes.
  for (int l = 0; l < nloops; ++l) {
    if (side[l] != Side::kBelow) continue;
    const int p = input.parent[l];
    if (p < 0 || side[p] == Side::kCut) {
      int holder = -1;
      for (std::size_t f = 0; f < faces.size() && holder < 0; ++f)
        if (point_in_polygon(poly[l][0], face_poly[f])) holder = static_cast<int>(f);
      if (holder < 0) throw GeometryError(name + ": feature loop " + std::to_string(l) + " lies in no face of the half");
      H.regions[holder].loops.push_back({{below_curve[l], true}});
    }
    Region g;
    g.loops.push_back({{below_curve[l], false}});
    for (int c = 0; c < nloops; ++c)
      if (input.parent[c] == l) g.loops.push_back({{below_curve[c], true}});
    const Region& wr = W.regions.at(static_cast<std::size_t>(l + 1));
    g.label = wr.label;
    g.size = wr.size;
    g.name = wr.name + " (half)";
    H.regions.push_back(std::move(g));
  }

  if (input.size_factor != 1) {
    H.size *= input.size_factor;
    for (Region& g : H.regions)
      if (g.size > 0) g.size *= input.size_factor;
  }
  ReflectedSection out;
  const QuadMeshResult hm = mesh_quad_regions(H, options);
  const std::size_t Nh = hm.mesh.nodes.size(), Qh = hm.mesh.quads.size();
  out.half_nodes = Nh;
  out.half_quads = Qh;
  out.on_mirror.assign(Nh, 0);
  for (int c : mirror_curves)
    for (auto v : hm.curve_nodes[c]) out.on_mirror[v] = 1;

  // ---- the mirror image, node for node ----------------------------------------------------
  QuadMesh& m = out.qm.mesh;
  m.nodes = hm.mesh.nodes;
  out.image.assign(Nh, 0);
  for (std::size_t j = 0; j < Nh; ++j) {
    if (out.on_mirror[j]) {
      m.nodes[j].y = vm;
      out.image[j] = static_cast<std::uint32_t>(j);
    } else {
      if (std::abs(m.nodes[j].y - vm) <= margin || m.nodes[j].y > vm)
        throw GeometryError(name + ": a node of the half cross-section lies on or beyond the mirror line");
      out.image[j] = static_cast<std::uint32_t>(m.nodes.size());
      m.nodes.push_back(mirror(hm.mesh.nodes[j], vm));
    }
  }
  out.image.resize(m.nodes.size());
  for (std::size_t j = 0; j < Nh; ++j)
    if (!out.on_mirror[j]) out.image[out.image[j]] = static_cast<std::uint32_t>(j);
  out.on_mirror.resize(m.nodes.size(), 0);
  m.quads = hm.mesh.quads;
  m.region_ids = hm.mesh.region_ids;
  for (std::size_t q = 0; q < Qh; ++q) {
    const Quad& a = hm.mesh.quads[q];
    m.quads.push_back({out.image[a[0]], out.image[a[3]], out.image[a[2]], out.image[a[1]]});
    if (!hm.mesh.region_ids.empty()) m.region_ids.push_back(hm.mesh.region_ids[q]);
  }
  // Curve nodes in the whole layout.
  auto img = [&](std::vector<std::uint32_t> ids) {
    for (auto& v : ids) v = out.image[v];
    return ids;
  };
  auto rev = [](std::vector<std::uint32_t> ids) {
    std::reverse(ids.begin(), ids.end());
    return ids;
  };
  auto& cn = out.qm.curve_nodes;
  cn.assign(W.curves.size(), {});
  cn[0] = hm.curve_nodes[0];
  cn[2] = rev(img(hm.curve_nodes[0]));
  cn[1] = hm.curve_nodes[1];
  {
    const auto up = rev(img(hm.curve_nodes[1]));
    cn[1].insert(cn[1].end(), up.begin() + 1, up.end());
  }
  cn[3] = rev(img(hm.curve_nodes[2]));
  cn[3].insert(cn[3].end(), hm.curve_nodes[2].begin() + 1, hm.curve_nodes[2].end());
  for (int l = 0; l < nloops; ++l) {
    auto& ids = cn[input.loop_first + l];
    if (side[l] == Side::kBelow) {
      ids = hm.curve_nodes[below_curve[l]];
    } else if (side[l] == Side::kAbove) {
      ids = rev(img(hm.curve_nodes[below_curve[partner[l]]]));
    } else {
      ids = hm.curve_nodes[chain_curve[l]];
      const auto up = rev(img(hm.curve_nodes[chain_curve[l]]));
      ids.insert(ids.end(), up.begin() + 1, up.end());
    }
  }
  out.qm.curve_counts.clear();
  for (const auto& ids : cn) out.qm.curve_counts.push_back(ids.empty() ? 0 : static_cast<int>(ids.size()) - 1);
  out.qm.regions = hm.regions;
  out.qm.quality = hm.quality;
  return out;
}

}  // namespace symhex::detail
