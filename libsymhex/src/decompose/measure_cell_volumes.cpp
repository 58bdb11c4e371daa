// Volume accounting of the EMR cells from the input tessellation (see decompose_detail.h).
#include <algorithm>
#include <array>
#include <cmath>

#include "decompose/decompose_detail.h"

namespace symhex::detail {

namespace {

struct RegionShape {
  std::int32_t region = -1, cell = -1;
  std::vector<std::vector<Vec2>> loops;
  double rmin = 1e300, rmax = -1e300, zmin = 1e300, zmax = -1e300;
};

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  double t = l2 > 0 ? dot(p - a, d) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + d * t));
}

/// Angular coverage Θ(c, z) of a component's material on the circle r = c at height z.
double angular_coverage(const std::vector<const TriangleMesh*>& meshes, const CylindricalFrame& frame, double c, double z) {
  // Section segments of the plane z (in the frame's x, y).
  std::vector<std::array<Vec2, 2>> segs;
  for (const TriangleMesh* m : meshes)
    for (const auto& T : m->triangles) {
      Vec3 p[3];
      double h[3];
      for (int k = 0; k < 3; ++k) {
        const Vec3 q = m->vertices[T[k]] - frame.axis().point;
        p[k] = {dot(q, frame.e_x()), dot(q, frame.e_y()), dot(q, frame.e_z())};
        h[k] = p[k].z - z;
      }
      Vec2 pts[2];
      int n = 0;
      for (int k = 0; k < 3 && n < 2; ++k) {
        const int j = (k + 1) % 3;
        if ((h[k] > 0) != (h[j] > 0)) {
          const double t = h[k] / (h[k] - h[j]);
          pts[n++] = {p[k].x + t * (p[j].x - p[k].x), p[k].y + t * (p[j].y - p[k].y)};
        }
      }
      if (n == 2) segs.push_back({pts[0], pts[1]});
    }
  if (segs.empty()) return 0;
  // Crossing angles of the circle with the segments.
  std::vector<double> ang;
  for (const auto& s : segs) {
    const Vec2 a = s[0], d = s[1] - s[0];
    const double A = dot(d, d), B = 2 * dot(a, d), C = dot(a, a) - c * c;
    const double disc = B * B - 4 * A * C;
    if (!(A > 0) || disc < 0) continue;
    const double sq = std::sqrt(disc);
    for (double t : {(-B - sq) / (2 * A), (-B + sq) / (2 * A)})
      if (t >= 0 && t <= 1) {
        const Vec2 q = a + d * t;
        ang.push_back(std::atan2(q.y, q.x));
      }
  }
  auto inside = [&](double th) {
    const Vec2 q{c * std::cos(th), c * std::sin(th)};
    bool in = false;
    for (const auto& s : segs) {
      const Vec2 a = s[0], b = s[1];
      if ((a.y > q.y) != (b.y > q.y)) {
        const double x = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (q.x < x) in = !in;
      }
    }
    return in;
  };
  if (ang.empty()) return inside(0.123) ? 2 * M_PI : 0;
  std::sort(ang.begin(), ang.end());
  double cov = 0;
  for (std::size_t i = 0; i < ang.size(); ++i) {
    const double a = ang[i], b = i + 1 < ang.size() ? ang[i + 1] : ang[0] + 2 * M_PI;
    if (b - a > 0 && inside(0.5 * (a + b))) cov += b - a;
  }
  return cov;
}

}  // namespace

void measure_cell_volumes(const Assembly& assembly, Emr& emr, const std::vector<std::int32_t>& master_of) {
  const CellGraph& g = emr.graph;
  const CylindricalFrame frame(emr.axis);
  const std::size_t nc = assembly.components.size();
  std::vector<std::vector<RegionShape>> shapes(nc);
  for (std::size_t r = 0; r < g.regions.size(); ++r) {
    const CellRegion& R = g.regions[r];
    if (R.component < 0 || R.cell < 0) continue;
    RegionShape s;
    s.region = static_cast<std::int32_t>(r);
    s.cell = R.cell;
    for (const auto& L : R.loops) {
      s.loops.push_back(loop_points(g, L));
      for (const Vec2& p : s.loops.back()) {
        s.rmin = std::min(s.rmin, p.x); s.rmax = std::max(s.rmax, p.x);
        s.zmin = std::min(s.zmin, p.y); s.zmax = std::max(s.zmax, p.y);
      }
    }
    shapes[R.component].push_back(std::move(s));
  }
  for (auto& c : emr.cells) c.volume = 0;
  const double d_leaf = 1e-4 * assembly.bbox().diagonal();  // straddling pieces smaller than this go by centroid
  auto locate = [&](std::size_t comp, const Vec2& p) -> std::int32_t {
    const auto& S = shapes[comp];
    for (const auto& s : S)
      if (p.x >= s.rmin && p.x <= s.rmax && p.y >= s.zmin && p.y <= s.zmax && point_in_loops(s.loops, p)) return s.cell;
    double best = 1e300;
    std::int32_t cell = -1;
    for (const auto& s : S)
      for (const auto& L : s.loops)
        for (std::size_t i = 0; i < L.size(); ++i) {
          const double d = point_segment_distance(p, L[i], L[(i + 1) % L.size()]);
          if (d < best) { best = d; cell = s.cell; }
        }
    return cell;
  };
  // Cut fluxes through unlabelled edges between two cells (r = const pieces; z = const pieces
  // carry none, sloped pieces are integrated the same way with their normal's e_r part).
  std::vector<std::vector<std::pair<std::int32_t, bool>>> users(g.edges.size());  // region, reversed
  for (std::size_t r = 0; r < g.regions.size(); ++r)
    for (const auto& L : g.regions[r].loops)
      for (const auto& u : L) users[u.edge].push_back({static_cast<std::int32_t>(r), u.reversed});
  // Edges between two regions of one component in different cells: the only lines a facet
  // must be split at (every facet lies on the material boundary, so that one cannot be
  // used to tell straddling facets).
  std::vector<std::vector<std::array<Vec2, 2>>> cuts_of(nc);
  const double cut_reach = 1e-2 * assembly.bbox().diagonal();  // far more than any facet's chord sagitta
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    if (users[e].size() != 2) continue;
    const CellRegion& R0 = g.regions[users[e][0].first];
    const CellRegion& R1 = g.regions[users[e][1].first];
    if (R0.component < 0 || R0.component != R1.component || R0.cell == R1.cell || R0.cell < 0 || R1.cell < 0) continue;
    const auto pts = edge_use_points(g, {static_cast<std::int32_t>(e), false});
    // Each piece lengthened at both ends: a cut ends on the material boundary, and pieces of
    // the facets there lie in the void beside it (inside the chord) yet straddle its line.
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 d = pts[i + 1] - pts[i];
      const double len = norm(d);
      if (!(len > 0)) continue;
      const Vec2 u = d * (cut_reach / len);
      cuts_of[R0.component].push_back({pts[i] - u, pts[i + 1] + u});
    }
  }
  const double box_pad = 1e-9 * assembly.bbox().diagonal();
  auto box_meets_cut = [&](std::size_t comp, double r0, double r1, double z0, double z1) {
    r0 -= box_pad; r1 += box_pad; z0 -= box_pad; z1 += box_pad;
    for (const auto& sg : cuts_of[comp]) {
      // Liang-Barsky: does the segment meet the box?
      const Vec2 a = sg[0], d = sg[1] - sg[0];
      double t0 = 0, t1 = 1;
      bool ok = true;
      auto clip = [&](double pp, double q) {
        if (pp == 0) { if (q < 0) ok = false; return; }
        const double t = q / pp;
        if (pp < 0) { if (t > t1) ok = false; else if (t > t0) t0 = t; }
        else { if (t < t0) ok = false; else if (t < t1) t1 = t; }
      };
      clip(-d.x, a.x - r0);
      if (ok) clip(d.x, r1 - a.x);
      if (ok) clip(-d.y, a.y - z0);
      if (ok) clip(d.y, z1 - a.y);
      if (ok) return true;
    }
    return false;
  };
  // Surface flux: each facet (split where its (r, z) image's box meets a cut) to the cell
  // holding its centroid.
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const std::size_t comp = master_of[ci];
    if (shapes[comp].empty()) continue;
    const TriangleMesh& m = assembly.components[ci].mesh;
    for (const auto& T : m.triangles) {
      Vec3 p[3];
      for (int k = 0; k < 3; ++k) {
        const Vec3 q = m.vertices[T[k]] - frame.axis().point;
        p[k] = {dot(q, frame.e_x()), dot(q, frame.e_y()), dot(q, frame.e_z())};
      }
      const Vec3 nA = cross(p[1] - p[0], p[2] - p[0]) * 0.5;  // area-weighted normal
      if (nA.x == 0 && nA.y == 0) continue;                   // no flux (a z-plane facet)
      auto rz = [](const Vec3& q) { return Vec2{std::sqrt(q.x * q.x + q.y * q.y), q.z}; };
      struct Tri { Vec3 a, b, c; int depth; };
      std::vector<Tri> stack{{p[0], p[1], p[2], 0}};
      const double A2 = norm(nA);
      while (!stack.empty()) {
        Tri t = stack.back();
        stack.pop_back();
        const Vec3 ctr = (t.a + t.b + t.c) / 3.0;
        const Vec2 ra = rz(t.a), rb = rz(t.b), rc = rz(t.c);
        const double diameter = std::max({norm(ra - rb), norm(rb - rc), norm(rc - ra)});
        bool split = t.depth < 9 && diameter > d_leaf;
        if (split) {
          // The (r, z) image's box: z from the corners, r from the xy projection (its largest
          // r at a corner, its smallest the projection's distance to the axis).
          const Vec2 qa{t.a.x, t.a.y}, qb{t.b.x, t.b.y}, qc{t.c.x, t.c.y};
          const double s1 = cross(qb - qa, qa * -1.0), s2 = cross(qc - qb, qb * -1.0), s3 = cross(qa - qc, qc * -1.0);
          const bool axis_inside = (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
          const Vec2 o{0, 0};
          const double r0 = axis_inside ? 0.0
                                        : std::min({point_segment_distance(o, qa, qb), point_segment_distance(o, qb, qc),
                                                    point_segment_distance(o, qc, qa)});
          const double r1 = std::max({ra.x, rb.x, rc.x});
          const double z0 = std::min({ra.y, rb.y, rc.y}), z1 = std::max({ra.y, rb.y, rc.y});
          split = box_meets_cut(comp, r0, r1, z0, z1);
        }
        if (!split) {
          const double frac = norm(cross(t.b - t.a, t.c - t.a)) * 0.5 / A2;
          const double flux = frac * 0.5 * (ctr.x * nA.x + ctr.y * nA.y);
          const std::int32_t cell = locate(comp, rz(ctr));
          if (cell >= 0) emr.cells[cell].volume += flux;
          continue;
        }
        const Vec3 ab = (t.a + t.b) * 0.5, bc = (t.b + t.c) * 0.5, ca3 = (t.c + t.a) * 0.5;
        stack.push_back({t.a, ab, ca3, t.depth + 1});
        stack.push_back({ab, t.b, bc, t.depth + 1});
        stack.push_back({ca3, bc, t.c, t.depth + 1});
        stack.push_back({ab, bc, ca3, t.depth + 1});
      }
    }
  }
  static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const double delta = 1e-8 * assembly.bbox().diagonal();  // tangent features cost O(sqrt(delta))
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const CellEdge& E = g.edges[e];
    if (E.role == CellEdgeRole::kAxis || users[e].size() != 2) continue;
    const CellRegion& R0 = g.regions[users[e][0].first];
    const CellRegion& R1 = g.regions[users[e][1].first];
    if (R0.component < 0 || R0.component != R1.component || R0.cell == R1.cell) continue;
    std::vector<const TriangleMesh*> meshes;
    for (std::size_t ci = 0; ci < nc; ++ci)
      if (master_of[ci] == R0.component) meshes.push_back(&assembly.components[ci].mesh);
    const auto pts = edge_use_points(g, {static_cast<std::int32_t>(e), false});
    double phi = 0;  // flux towards the left of the edge direction (out of the right-hand region)
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 a = pts[i], b = pts[i + 1];
      const Vec2 d = b - a;
      const double len = norm(d);
      if (!(len > 0)) continue;
      const double nr = d.y / len;  // left normal (-d.y, d.x)/len has r part -d.y/len; flux leftwards
      if (std::abs(nr) < 1e-12) continue;
      const int subs = std::max(1, static_cast<int>(std::ceil(std::abs(d.y) / std::max(1e-9, 0.05 * std::abs(d.y) + 1e-300))));
      for (int s = 0; s < subs; ++s)
        for (int q = 0; q < 4; ++q) {
          const double t = (s + 0.5 + 0.5 * gx[q]) / subs;
          const Vec2 p = a + d * t;
          // Material on both sides of the cut (a surface lying on it bounds one side only).
          const Vec2 nl{-d.y / len, d.x / len};
          const Vec2 pl = p + nl * delta, pr = p - nl * delta;
          const double theta = std::min(angular_coverage(meshes, frame, pl.x, pl.y), angular_coverage(meshes, frame, pr.x, pr.y));
          phi += gw[q] * 0.5 / subs * len * (-nr) * 0.5 * p.x * p.x * theta;
        }
    }
    // Region using the edge forward has it counter-clockwise: the region lies on the left.
    for (const auto& [r, rev] : users[e]) {
      const std::int32_t cell = g.regions[r].cell;
      if (cell < 0) continue;
      // Left region: flux leftwards enters it (negative outward flux).
      emr.cells[cell].volume += rev ? phi : -phi;
    }
  }
}

}  // namespace symhex::detail
