#include <algorithm>
#include <cmath>
#include <cstring>

#include "classify/classify_detail.h"

namespace symhex::detail {

double wrap_angle(double a) {
  a = std::fmod(a, 2 * M_PI);
  if (a <= -M_PI) a += 2 * M_PI;
  if (a > M_PI) a -= 2 * M_PI;
  return a;
}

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
  const std::size_t nt = mesh.triangles.size();
  g.vertex_cyl.resize(mesh.vertices.size());
  // Each vertex's position in the plane ⟂ axis, once (not per incident triangle).
  std::vector<std::array<double, 2>> vertex_xy(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Cylindrical& v = g.vertex_cyl[i] = frame.to_cylindrical(mesh.vertices[i]);
    vertex_xy[i] = {v.r * std::cos(v.theta), v.r * std::sin(v.theta)};
  }
  g.normal.resize(nt);
  g.centroid.resize(nt);
  g.area.resize(nt);
  g.theta.resize(nt);
  g.r.resize(nt);
  g.span_lo.resize(nt);
  g.span_hi.resize(nt);
  g.local_tol.resize(nt);
  g.verify_tol.resize(nt);
  g.min_edge.resize(nt);
  g.neighbour.assign(nt, {-1, -1, -1});
  g.dihedral.assign(nt, {0.f, 0.f, 0.f});
  const double on_axis = 1e-9 * std::max(tol.diagonal(), 1e-300);

  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    // Relative to a vertex: cancellation-free far from the origin.
    const Vec3 n = cross(b - a, c - a);
    const double len = norm(n);
    g.area[t] = 0.5 * len;
    g.normal[t] = len > 0 ? n / len : Vec3{0, 0, 0};
    g.centroid[t] = a + ((b - a) + (c - a)) / 3.0;
    g.min_edge[t] = std::min({distance(a, b), distance(b, c), distance(c, a)});
    const Cylindrical cc = frame.to_cylindrical(g.centroid[t]);
    g.theta[t] = cc.theta;
    g.r[t] = cc.r;
    double lo = 0, hi = 0;
    // Does the triangle's projection contain the axis? Then it spans every angle.
    double px[3], py[3];
    for (int k = 0; k < 3; ++k) {
      px[k] = vertex_xy[tri[k]][0];
      py[k] = vertex_xy[tri[k]][1];
    }
    const double s0 = px[0] * py[1] - px[1] * py[0], s1 = px[1] * py[2] - px[2] * py[1],
                 s2 = px[2] * py[0] - px[0] * py[2];
    const bool around = (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
    if (around || cc.r <= on_axis) {
      lo = -M_PI;
      hi = M_PI;
    } else {
      for (int k = 0; k < 3; ++k) {
        const Cylindrical& v = g.vertex_cyl[tri[k]];
        if (v.r <= on_axis) continue;
        const double d = wrap_angle(v.theta - cc.theta);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    }
    g.span_lo[t] = lo;
    g.span_hi[t] = hi;
  }

  // Edges: sort (canonical min, max) keys.
  const std::vector<std::uint32_t> canon = canonical_vertices(mesh);
  struct EdgeRef {
    std::uint64_t key;
    std::uint32_t slot;  // 3 t + k
    bool forward;        // canonical(v_k) < canonical(v_k+1)
  };
  std::vector<EdgeRef> edges;
  edges.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = canon[tri[k]], v = canon[tri[(k + 1) % 3]];
      if (u == v) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(u, v)) << 32) | std::max(u, v);
      edges.push_back({key, static_cast<std::uint32_t>(3 * t + k), u < v});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const EdgeRef& x, const EdgeRef& y) { return x.key != y.key ? x.key < y.key : x.slot < y.slot; });
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2) {
      const EdgeRef &e0 = edges[i], &e1 = edges[i + 1];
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

  // Local tolerance: max(floor, c · chord sagitta) from dihedral angles and widths across
  // smooth edges, and from the facet's own angular span on a circle.
  const double smooth_limit = std::max(options.sharp_angle_rad, options.delta_theta_max_rad) + 1e-9;
  std::vector<double> sagitta(nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      if (g.neighbour[t][k] < 0 || g.dihedral[t][k] > smooth_limit) continue;
      const double len = distance(mesh.vertices[tri[k]], mesh.vertices[tri[(k + 1) % 3]]);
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
