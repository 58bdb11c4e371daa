#include <algorithm>
#include <cmath>
#include <cstring>

#include "classify/classify_detail.h"
#include "symhex/core/angles.h"

namespace symhex::detail {

double wrap_angle(double a) { return wrap_angle_pi(a); }

namespace {

// Vertices with bit-identical coordinates are one vertex for adjacency (an unwelded soup
// still gets its edges).
std::vector<std::uint32_t> canonical_vertices(const TriangleMesh& mesh) {
  auto bits = [](double v) {
    if (v == 0) v = 0;  // -0 equals +0
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  struct Key {
    std::uint64_t a, b, c;
    std::uint32_t index;
  };
  std::vector<Key> keys(mesh.vertices.size());
  for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    keys[i] = {bits(v.x), bits(v.y), bits(v.z), i};
  }
  // Sorted by coordinates, then index: each run's first is its smallest index.
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    if (x.c != y.c) return x.c < y.c;
    return x.index < y.index;
  });
  std::vector<std::uint32_t> canon(mesh.vertices.size());
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j].a == keys[i].a && keys[j].b == keys[i].b && keys[j].c == keys[i].c)
      canon[keys[j++].index] = keys[i].index;
    i = j;
  }
  return canon;
}

}  // namespace

ComponentGeometry make_component_geometry(const TriangleMesh& mesh, const CylindricalFrame& frame,
                                          const Tolerance& tol, const ClassifyOptions& options) {
  ComponentGeometry g;
  g.mesh = &mesh;
  const std::size_t nt = mesh.triangles.size(), nv = mesh.vertices.size();
  g.vertex_cyl.resize(nv);
  // Each vertex's position in the plane ⟂ axis, once (not per incident triangle); a
  // triangle's centroid there is the mean of its vertices' (linear), so no per-triangle
  // frame change is needed.
  const Vec3 &o = frame.axis().point, &ex = frame.e_x(), &ey = frame.e_y(), &ez = frame.e_z();
  std::vector<std::array<double, 2>> vertex_xy(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3 q = mesh.vertices[i] - o;
    const double x = dot(q, ex), y = dot(q, ey);
    vertex_xy[i] = {x, y};
    g.vertex_cyl[i] = {std::sqrt(x * x + y * y), std::atan2(y, x), dot(q, ez)};
  }
  g.normal.resize(nt);
  g.centroid.resize(nt);
  g.area.resize(nt);
  g.theta.resize(nt);
  g.r.resize(nt);
  g.z.resize(nt);
  g.n_r.resize(nt);
  g.n_theta.resize(nt);
  g.n_z.resize(nt);
  g.span_lo.resize(nt);
  g.span_hi.resize(nt);
  g.local_tol.resize(nt);
  g.verify_tol.resize(nt);
  g.min_edge.resize(nt);
  g.neighbour.assign(nt, {-1, -1, -1});
  g.dihedral.assign(nt, {0.f, 0.f, 0.f});
  std::vector<std::array<double, 3>> edge_len(nt);
  const double on_axis = 1e-9 * std::max(tol.diagonal(), 1e-300);

  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    // Relative to a vertex: cancellation-free far from the origin.
    const Vec3 ab = b - a, ac = c - a, bc = c - b;
    const Vec3 n = cross(ab, ac);
    const double len = norm(n);
    g.area[t] = 0.5 * len;
    const Vec3 nu = len > 0 ? n / len : Vec3{0, 0, 0};
    g.normal[t] = nu;
    g.centroid[t] = a + (ab + ac) / 3.0;
    edge_len[t] = {norm(ab), norm(bc), norm(ac)};
    g.min_edge[t] = std::min({edge_len[t][0], edge_len[t][1], edge_len[t][2]});
    const auto &xa = vertex_xy[tri[0]], &xb = vertex_xy[tri[1]], &xc = vertex_xy[tri[2]];
    const double cx = (xa[0] + xb[0] + xc[0]) / 3.0, cy = (xa[1] + xb[1] + xc[1]) / 3.0;
    const double cr = std::sqrt(cx * cx + cy * cy);
    const double ct = std::atan2(cy, cx);
    g.theta[t] = ct;
    g.r[t] = cr;
    g.z[t] = (g.vertex_cyl[tri[0]].z + g.vertex_cyl[tri[1]].z + g.vertex_cyl[tri[2]].z) / 3.0;
    {
      // e_r = (cx e_x + cy e_y) / r, e_θ = e_z × e_r = (cx e_y − cy e_x) / r (e_x, e_θ on the axis).
      const double nx = dot(nu, ex), ny = dot(nu, ey);
      if (cr > 0) {
        g.n_r[t] = (nx * cx + ny * cy) / cr;
        g.n_theta[t] = (ny * cx - nx * cy) / cr;
      } else {
        g.n_r[t] = nx;
        g.n_theta[t] = ny;
      }
      g.n_z[t] = dot(nu, ez);
    }
    double lo = 0, hi = 0;
    // Does the triangle's projection contain the axis? Then it spans every angle.
    const double s0 = xa[0] * xb[1] - xb[0] * xa[1], s1 = xb[0] * xc[1] - xc[0] * xb[1],
                 s2 = xc[0] * xa[1] - xa[0] * xc[1];
    const bool around = (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
    if (around || cr <= on_axis) {
      lo = -M_PI;
      hi = M_PI;
    } else {
      for (int k = 0; k < 3; ++k) {
        const Cylindrical& v = g.vertex_cyl[tri[k]];
        if (v.r <= on_axis) continue;
        // Both angles lie in (-π, π]: one turn at most brings the difference into range.
        double d = v.theta - ct;
        if (d > M_PI) d -= 2 * M_PI;
        else if (d <= -M_PI) d += 2 * M_PI;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    }
    g.span_lo[t] = lo;
    g.span_hi[t] = hi;
  }

  // Edges: bucketed by their smaller canonical vertex (a counting sort, linear time), then
  // each small bucket sorted by (other vertex, slot); an edge used exactly twice links the
  // two triangles.
  const std::vector<std::uint32_t> canon = canonical_vertices(mesh);
  struct EdgeRef {
    std::uint32_t other;  // larger canonical vertex
    std::uint32_t slot;   // 3 t + k
    bool forward;         // canonical(v_k) < canonical(v_k+1)
  };
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = canon[tri[k]], v = canon[tri[(k + 1) % 3]];
      if (u != v) ++start[std::min(u, v) + 1];
    }
  }
  for (std::size_t i = 0; i < nv; ++i) start[i + 1] += start[i];
  std::vector<EdgeRef> edges(start[nv]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < nt; ++t) {
      const auto& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t u = canon[tri[k]], v = canon[tri[(k + 1) % 3]];
        if (u == v) continue;
        edges[fill[std::min(u, v)]++] = {std::max(u, v), static_cast<std::uint32_t>(3 * t + k), u < v};
      }
    }
  }
  for (std::size_t vtx = 0; vtx < nv; ++vtx) {
    EdgeRef* b = edges.data() + start[vtx];
    EdgeRef* e = edges.data() + start[vtx + 1];
    // Insertion sort: buckets hold a vertex's few edges (slots ascend already within a key).
    for (EdgeRef* p = b + 1; p < e; ++p) {
      const EdgeRef x = *p;
      EdgeRef* q = p;
      while (q > b && (q[-1].other > x.other || (q[-1].other == x.other && q[-1].slot > x.slot))) {
        *q = q[-1];
        --q;
      }
      *q = x;
    }
    for (EdgeRef* i = b; i < e;) {
      EdgeRef* j = i;
      while (j < e && j->other == i->other) ++j;
      if (j - i == 2) {
        const EdgeRef &e0 = i[0], &e1 = i[1];
        const std::uint32_t t0 = e0.slot / 3, t1 = e1.slot / 3;
        g.neighbour[t0][e0.slot % 3] = static_cast<std::int32_t>(t1);
        g.neighbour[t1][e1.slot % 3] = static_cast<std::int32_t>(t0);
        // Consistently oriented neighbours traverse the edge in opposite directions; a
        // flipped one (a known defect of real tessellations) is unflipped for the angle.
        const double sgn = e0.forward != e1.forward ? 1.0 : -1.0;
        const double cosang = std::clamp(sgn * dot(g.normal[t0], g.normal[t1]), -1.0, 1.0);
        const float ang = static_cast<float>(std::acos(cosang));
        g.dihedral[t0][e0.slot % 3] = ang;
        g.dihedral[t1][e1.slot % 3] = ang;
      }
      i = j;
    }
  }

  // Local tolerance: max(floor, c · chord sagitta) from dihedral angles and widths across
  // smooth edges, and from the facet's own angular span on a circle.
  const double smooth_limit = std::max(options.sharp_angle_rad, options.delta_theta_max_rad) + 1e-9;
  std::vector<double> sagitta(nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      if (g.neighbour[t][k] < 0 || g.dihedral[t][k] > smooth_limit) continue;
      const double len = edge_len[t][k];
      if (len <= 0) continue;
      s = std::max(s, chord_sagitta(2 * g.area[t] / len, g.dihedral[t][k]));
    }
    const double sp = g.span(t);
    if (sp <= options.delta_theta_max_rad + 1e-12) {
      double rmax = 0;
      for (int k = 0; k < 3; ++k) rmax = std::max(rmax, g.vertex_cyl[tri[k]].r);
      s = std::max(s, rmax * (1 - std::cos(0.5 * sp)));
    }
    sagitta[t] = s;
    g.local_tol[t] = tol.local(s);
  }
  // Verification tolerance. Where a flat face meets a faceted curved one (a planar slot wall cut into a faceted rim),
  // the intersection curve follows the curved tessellation, so near it the flat face is only
  // known to within the curved neighbour's sagitta (DESIGN.md §4: a coarse tessellation cuts
  // into another by up to R(1 - cos(π/k))). Each triangle therefore takes the largest sagitta
  // over the triangles sharing one of its vertices.
  std::vector<double> vertex_sagitta(mesh.vertices.size(), 0.0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      double& v = vertex_sagitta[canon[mesh.triangles[t][k]]];
      v = std::max(v, sagitta[t]);
    }
  for (std::size_t t = 0; t < nt; ++t) {
    double s = sagitta[t];
    for (int k = 0; k < 3; ++k) s = std::max(s, vertex_sagitta[canon[mesh.triangles[t][k]]]);
    g.verify_tol[t] = tol.local(s);
  }
  return g;
}

std::vector<std::uint32_t> pick_evenly(const std::vector<std::uint32_t>& items, std::size_t count) {
  if (items.size() <= count) return items;
  std::vector<std::uint32_t> out;
  out.reserve(count);
  const double step = static_cast<double>(items.size()) / static_cast<double>(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(items[static_cast<std::size_t>((i + 0.5) * step)]);
  return out;
}

void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2 * M_PI / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> w(1);
      for (std::size_t j = 0; j < len / 2; ++j) {
        const std::complex<double> u = a[i + j], v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

void RotationCheck::merge(const RotationCheck& c) {
  if (c.worst_ratio > worst_ratio) {
    worst_ratio = c.worst_ratio;
    worst_abs = c.worst_abs;
    worst_threshold = c.worst_threshold;
  }
  samples += c.samples;
  above += c.above;
}

RotationCheck check_rotation(const ComponentGeometry& a, const std::vector<std::uint32_t>& samples, double angle,
                             const CylindricalFrame& frame, const ComponentGeometry& b, const SurfaceDistance& surface_b,
                             double stop_ratio, double min_threshold_abs) {
  RotationCheck rc;
  for (std::uint32_t t : samples) {
    const Vec3 q = frame.rotate(a.centroid[t], angle);
    const SurfaceDistance::Hit h = surface_b.closest(q);
    // A's vertices lie on the true surface, its centroid within its sagitta, B's facets within
    // theirs: the larger of two tolerances (each twice a sagitta) bounds the distance.
    const double thr = std::max({a.verify_tol[t], h.triangle >= 0 ? b.verify_tol[static_cast<std::size_t>(h.triangle)] : 0.0,
                                 min_threshold_abs});
    const double ratio = thr > 0 ? h.distance / thr : (h.distance > 0 ? 1e300 : 0);
    ++rc.samples;
    if (ratio > 1) ++rc.above;
    if (ratio > rc.worst_ratio) {
      rc.worst_ratio = ratio;
      rc.worst_abs = h.distance;
      rc.worst_threshold = thr;
    }
    if (stop_ratio > 0 && rc.worst_ratio > stop_ratio) break;  // already failed: save the queries
  }
  return rc;
}

}  // namespace symhex::detail
