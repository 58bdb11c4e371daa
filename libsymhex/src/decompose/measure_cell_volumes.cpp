// Volume accounting of the EMR cells from the input tessellation (see decompose_detail.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "decompose/decompose_detail.h"
#include "meridian/profile_chains.h"

namespace symhex::detail {

namespace {

struct RegionShape {
  std::int32_t region = -1, cell = -1;
  std::vector<std::vector<Vec2>> loops;
  double rmin = 1e300, rmax = -1e300, zmin = 1e300, zmax = -1e300;
  // Loop edges (a = L[i], b = L[i - 1], as point_in_loops takes them) binned by their z range:
  // a crossing test visits the one slab holding the point's z.
  double slab_z0 = 0, slab_inv = 0;
  std::vector<std::vector<std::array<Vec2, 2>>> slabs;
};

void index_slabs(RegionShape& s) {
  std::size_t n_edges = 0;
  for (const auto& L : s.loops) n_edges += L.size();
  const std::size_t n = std::clamp<std::size_t>(n_edges / 4, 1, 4096);
  s.slabs.assign(n, {});
  s.slab_z0 = s.zmin;
  s.slab_inv = s.zmax > s.zmin ? n / (s.zmax - s.zmin) : 0;
  auto slab = [&](double z) {
    return static_cast<std::size_t>(std::clamp((z - s.slab_z0) * s.slab_inv, 0.0, static_cast<double>(n - 1)));
  };
  for (const auto& L : s.loops)
    for (std::size_t i = 0, j = L.size() - 1; i < L.size(); j = i++) {
      const Vec2 a = L[i], b = L[j];
      for (std::size_t k = slab(std::min(a.y, b.y)), k1 = slab(std::max(a.y, b.y)); k <= k1; ++k) s.slabs[k].push_back({a, b});
    }
}

/// point_in_loops(s.loops, p) for p inside the shape's box, through its slabs (same parity).
bool point_in_shape(const RegionShape& s, const Vec2& p) {
  const std::size_t n = s.slabs.size();
  const auto k = static_cast<std::size_t>(std::clamp((p.y - s.slab_z0) * s.slab_inv, 0.0, static_cast<double>(n - 1)));
  bool in = false;
  for (const auto& e : s.slabs[k]) {
    const Vec2 a = e[0], b = e[1];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

/// A uniform grid over a box in (r, z): each cell lists the items whose boxes meet it, in
/// item order (so a first-match scan over a cell's list finds what a scan of all items finds).
struct BoxGrid {
  double r0 = 0, z0 = 0, ir = 0, iz = 0;
  int nr = 1, nz = 1;
  std::vector<std::vector<std::int32_t>> items;

  void build(const std::vector<std::array<double, 4>>& boxes) {  // rmin, rmax, zmin, zmax
    double rl = 1e300, rh = -1e300, zl = 1e300, zh = -1e300;
    for (const auto& b : boxes) { rl = std::min(rl, b[0]); rh = std::max(rh, b[1]); zl = std::min(zl, b[2]); zh = std::max(zh, b[3]); }
    const int side = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(boxes.size()))) * 2, 1, 256);
    nr = nz = side;
    r0 = rl; z0 = zl;
    ir = rh > rl ? nr / (rh - rl) : 0;
    iz = zh > zl ? nz / (zh - zl) : 0;
    rmax_ = rh; zmax_ = zh;
    items.assign(static_cast<std::size_t>(nr) * nz, {});
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto& b = boxes[i];
      for (int a = ri(b[0]); a <= ri(b[1]); ++a)
        for (int c = zi(b[2]); c <= zi(b[3]); ++c) items[static_cast<std::size_t>(a) * nz + c].push_back(static_cast<std::int32_t>(i));
    }
  }
  int ri(double r) const { return static_cast<int>(std::clamp((r - r0) * ir, 0.0, nr - 1.0)); }
  int zi(double z) const { return static_cast<int>(std::clamp((z - z0) * iz, 0.0, nz - 1.0)); }
  bool outside(double rl, double rh, double zl, double zh) const { return items.empty() || rh < r0 || rl > rmax_ || zh < z0 || zl > zmax_; }
  const std::vector<std::int32_t>& at(const Vec2& p) const { return items[static_cast<std::size_t>(ri(p.x)) * nz + zi(p.y)]; }

 private:
  double rmax_ = 0, zmax_ = 0;
};

/// A component's triangles in the axis frame, binned by their z range (a z-section visits one bin).
struct FrameTriangles {
  std::vector<std::array<Vec3, 3>> tris;  // mesh order
  double z0 = 0, inv = 0;
  std::vector<std::vector<std::int32_t>> bins;

  FrameTriangles(const std::vector<const TriangleMesh*>& meshes, const CylindricalFrame& frame) {
    double zl = 1e300, zh = -1e300;
    for (const TriangleMesh* m : meshes)
      for (const auto& T : m->triangles) {
        std::array<Vec3, 3> p;
        for (int k = 0; k < 3; ++k) {
          const Vec3 q = m->vertices[T[k]] - frame.axis().point;
          p[k] = {dot(q, frame.e_x()), dot(q, frame.e_y()), dot(q, frame.e_z())};
          zl = std::min(zl, p[k].z); zh = std::max(zh, p[k].z);
        }
        tris.push_back(p);
      }
    const std::size_t n = std::clamp<std::size_t>(tris.size() / 8, 1, 8192);
    bins.assign(n, {});
    z0 = zl;
    inv = zh > zl ? n / (zh - zl) : 0;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const auto& p = tris[t];
      const std::size_t k0 = bin(std::min({p[0].z, p[1].z, p[2].z})), k1 = bin(std::max({p[0].z, p[1].z, p[2].z}));
      for (std::size_t k = k0; k <= k1; ++k) bins[k].push_back(static_cast<std::int32_t>(t));
    }
  }
  std::size_t bin(double z) const {
    return static_cast<std::size_t>(std::clamp((z - z0) * inv, 0.0, static_cast<double>(bins.size() - 1)));
  }
};

/// Angular coverage Θ(c, z) of a component's material on the circle r = c at height z.
double angular_coverage(const FrameTriangles& ft, double c, double z) {
  // Section segments of the plane z (in the frame's x, y): only triangles of z's bin can cross it
  // (one whose z range misses the bin has all corners on one side).
  std::vector<std::array<Vec2, 2>> segs;
  for (const std::int32_t ti : ft.bins[ft.bin(z)]) {
      const auto& p = ft.tris[ti];
      double h[3];
      for (int k = 0; k < 3; ++k) h[k] = p[k].z - z;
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
    index_slabs(s);
    shapes[R.component].push_back(std::move(s));
  }
  std::vector<BoxGrid> shape_grid(nc), seg_grid(nc);
  struct LoopSegment { Vec2 a, b; std::int32_t cell; };
  std::vector<std::vector<LoopSegment>> segs_of(nc);  // every loop edge, in shape, loop, edge order
  for (std::size_t c = 0; c < nc; ++c) {
    std::vector<std::array<double, 4>> boxes, seg_boxes;
    for (const auto& s : shapes[c]) {
      boxes.push_back({s.rmin, s.rmax, s.zmin, s.zmax});
      for (const auto& L : s.loops)
        for (std::size_t i = 0; i < L.size(); ++i) {
          const Vec2 a = L[i], b = L[(i + 1) % L.size()];
          segs_of[c].push_back({a, b, s.cell});
          seg_boxes.push_back({std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)});
        }
    }
    if (!boxes.empty()) shape_grid[c].build(boxes);
    if (!seg_boxes.empty()) seg_grid[c].build(seg_boxes);
  }
  for (auto& c : emr.cells) c.volume = 0;
  const double d_leaf = 1e-4 * assembly.bbox().diagonal();  // straddling pieces smaller than this go by centroid
  auto locate = [&](std::size_t comp, const Vec2& p) -> std::int32_t {
    const auto& S = shapes[comp];
    if (!shape_grid[comp].outside(p.x, p.x, p.y, p.y))
      for (const std::int32_t i : shape_grid[comp].at(p)) {
        const auto& s = S[i];
        if (p.x >= s.rmin && p.x <= s.rmax && p.y >= s.zmin && p.y <= s.zmax && point_in_shape(s, p)) return s.cell;
      }
    // Outside every region (chord sagitta): the nearest loop edge's cell (the first in loop order
    // among equally near ones), searched ring by ring on the edge grid. After ring k every edge
    // not yet seen lies in cells at least k cell sizes away.
    const auto& segs = segs_of[comp];
    const BoxGrid& G = seg_grid[comp];
    double best = 1e300;
    std::int32_t best_i = -1;
    auto consider = [&](std::int32_t i) {
      const double d = point_segment_distance(p, segs[i].a, segs[i].b);
      if (d < best || (d == best && i < best_i)) { best = d; best_i = i; }
    };
    if (segs.empty()) return -1;
    if (G.outside(p.x, p.x, p.y, p.y)) {
      for (std::size_t i = 0; i < segs.size(); ++i) consider(static_cast<std::int32_t>(i));
    } else {
      const int pr = G.ri(p.x), pz = G.zi(p.y);
      const double step = std::min(G.ir > 0 ? 1 / G.ir : 1e300, G.iz > 0 ? 1 / G.iz : 1e300);
      for (int k = 0;; ++k) {
        bool any_cell = false;
        for (int a = pr - k; a <= pr + k; ++a)
          for (int c = pz - k; c <= pz + k; ++c) {
            if (std::max(std::abs(a - pr), std::abs(c - pz)) != k || a < 0 || c < 0 || a >= G.nr || c >= G.nz) continue;
            any_cell = true;
            for (const std::int32_t i : G.items[static_cast<std::size_t>(a) * G.nz + c]) consider(i);
          }
        if (!any_cell || (best_i >= 0 && best < k * step)) break;
      }
    }
    return best_i >= 0 ? segs[best_i].cell : -1;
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
    // The edge lengthened at both ends: a cut ends on the material boundary, and pieces of
    // the facets there lie in the void beside it (inside the chord) yet straddle its line.
    // Interior pieces are not lengthened (on a long faceted cut every lengthened piece's box
    // met thousands of others').
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec2 d = pts[i + 1] - pts[i];
      const double len = norm(d);
      if (!(len > 0)) continue;
      const Vec2 u = d * (cut_reach / len);
      cuts_of[R0.component].push_back({i == 0 ? pts[i] - u : pts[i], i + 2 == pts.size() ? pts[i + 1] + u : pts[i + 1]});
    }
  }
  const double box_pad = 1e-9 * assembly.bbox().diagonal();
  std::vector<BoxGrid> cut_grid(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    std::vector<std::array<double, 4>> boxes;
    for (const auto& sg : cuts_of[c])
      boxes.push_back({std::min(sg[0].x, sg[1].x), std::max(sg[0].x, sg[1].x), std::min(sg[0].y, sg[1].y), std::max(sg[0].y, sg[1].y)});
    if (!boxes.empty()) cut_grid[c].build(boxes);
  }
  std::vector<std::vector<std::uint32_t>> cut_mark(nc);
  for (std::size_t c = 0; c < nc; ++c) cut_mark[c].assign(cuts_of[c].size(), 0);
  std::uint32_t query = 0;
  // How many cut pieces meet the box (0, 1 or 2 for two or more); the first in `hit`.
  auto cuts_meeting_box = [&](std::size_t comp, double r0, double r1, double z0, double z1, std::int32_t& hit) {
    r0 -= box_pad; r1 += box_pad; z0 -= box_pad; z1 += box_pad;
    const BoxGrid& G = cut_grid[comp];
    if (G.outside(r0, r1, z0, z1)) return 0;
    ++query;
    int count = 0;
    for (int a = G.ri(r0); a <= G.ri(r1); ++a)
      for (int c = G.zi(z0); c <= G.zi(z1); ++c)
        for (const std::int32_t ci : G.items[static_cast<std::size_t>(a) * G.nz + c]) {
      if (cut_mark[comp][ci] == query) continue;
      cut_mark[comp][ci] = query;
      const auto& sg = cuts_of[comp][ci];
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
      if (ok) {
        if (count == 0) hit = ci;
        if (++count == 2) return 2;
      }
        }
    return count;
  };
  // Surface flux: each facet (split where its (r, z) image's box meets a cut) to the cell
  // holding its centroid. A piece whose box meets one cut piece and whose (r, z) image is a
  // triangle to within 1e-3 of its size (r nearly affine over it) is cut along that line at once:
  // the line's signed distance is linear over the piece, its two parts are exact planar
  // polygons, each with its exact flux (F is linear) to the cell holding its centroid. Only
  // pieces meeting two cuts or curving in (r, z) are subdivided (4 children) down to 1e-4 L.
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
          std::int32_t hit = -1;
          const int meets = cuts_meeting_box(comp, r0, r1, z0, z1, hit);
          split = meets > 0;
          if (meets == 1) {
            // r at the edge midpoints against the chord's: is the image a triangle?
            const double dev = std::max({std::abs(rz((t.a + t.b) * 0.5).x - 0.5 * (ra.x + rb.x)),
                                         std::abs(rz((t.b + t.c) * 0.5).x - 0.5 * (rb.x + rc.x)),
                                         std::abs(rz((t.c + t.a) * 0.5).x - 0.5 * (rc.x + ra.x))});
            if (dev <= 1e-3 * diameter) {
              const auto& sg = cuts_of[comp][hit];
              const Vec2 dl = sg[1] - sg[0];
              const Vec3 v[3] = {t.a, t.b, t.c};
              const double f[3] = {cross(dl, ra - sg[0]), cross(dl, rb - sg[0]), cross(dl, rc - sg[0])};
              std::vector<Vec3> side[2];
              for (int k = 0; k < 3; ++k) {
                const int j = (k + 1) % 3;
                side[f[k] > 0 ? 1 : 0].push_back(v[k]);
                if ((f[k] > 0) != (f[j] > 0)) {
                  const Vec3 x = v[k] + (v[j] - v[k]) * (f[k] / (f[k] - f[j]));
                  side[0].push_back(x);
                  side[1].push_back(x);
                }
              }
              for (const auto& poly : side) {
                if (poly.size() < 3) continue;
                Vec3 area_c{0, 0, 0};
                double area = 0;
                for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
                  const double a = norm(cross(poly[k] - poly[0], poly[k + 1] - poly[0])) * 0.5;
                  area_c = area_c + (poly[0] + poly[k] + poly[k + 1]) * (a / 3.0);
                  area += a;
                }
                if (!(area > 0)) continue;
                const Vec3 pc = area_c / area;
                const double flux = area / A2 * 0.5 * (pc.x * nA.x + pc.y * nA.y);
                const std::int32_t cell = locate(comp, rz(pc));
                if (cell >= 0) emr.cells[cell].volume += flux;
              }
              continue;
            }
          }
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
  std::vector<std::unique_ptr<FrameTriangles>> frame_tris(nc);  // per master component, on first use
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const CellEdge& E = g.edges[e];
    if (E.role == CellEdgeRole::kAxis || users[e].size() != 2) continue;
    const CellRegion& R0 = g.regions[users[e][0].first];
    const CellRegion& R1 = g.regions[users[e][1].first];
    if (R0.component < 0 || R0.component != R1.component || R0.cell == R1.cell) continue;
    auto& ft = frame_tris[R0.component];
    if (!ft) {
      std::vector<const TriangleMesh*> meshes;
      for (std::size_t ci = 0; ci < nc; ++ci)
        if (master_of[ci] == R0.component) meshes.push_back(&assembly.components[ci].mesh);
      ft = std::make_unique<FrameTriangles>(meshes, frame);
    }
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
          const double theta = std::min(angular_coverage(*ft, pl.x, pl.y), angular_coverage(*ft, pr.x, pr.y));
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
