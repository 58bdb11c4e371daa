// The interface stage's entry: contact zones from the meridian arrangement's footprints
// (and its pseudo-axisymmetric contacts), the predicate path on each zone's whole turn, the
// master sector (θ0 in an angular gap), the Nef path there, classes and orders (paper §4.1).
#include "symhex/interfaces/find_interfaces.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <string>

#include "detail/distance_to_origin.h"
#include "interfaces/interfaces_detail.h"
#include "symhex/core/angles.h"
#include "symhex/core/axis.h"
#include "symhex/core/error.h"

namespace symhex {
namespace detail {

long peak_memory_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

}  // namespace detail

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Per-triangle cylindrical extents of one component.
struct TriangleExtents {
  std::vector<double> r_min, r_max, z_min, z_max, th_lo, span;  // span ≥ 2π: surrounds the axis
  double box[4] = {1e300, -1e300, 1e300, -1e300};                 // r0, r1, z0, z1
};

// Angular interval [lo, lo + span] of points given by their frame coordinates.
void angular_interval(const std::vector<Vec2>& xy, double& lo, double& span) {
  const double base = std::atan2(xy[0].y, xy[0].x);
  double mn = 0, mx = 0;
  for (std::size_t i = 1; i < xy.size(); ++i) {
    const double d = wrap_angle_pi(std::atan2(xy[i].y, xy[i].x) - base);
    mn = std::min(mn, d);
    mx = std::max(mx, d);
  }
  lo = base + mn;
  span = mx - mn;
}

TriangleExtents compute_extents(const TriangleMesh& m, const CylindricalFrame& frame) {
  TriangleExtents e;
  const std::size_t n = m.triangles.size();
  e.r_min.resize(n); e.r_max.resize(n); e.z_min.resize(n); e.z_max.resize(n); e.th_lo.resize(n); e.span.resize(n);
  const Vec3 o = frame.axis().point;
  for (std::size_t t = 0; t < n; ++t) {
    Vec2 xy[3];
    double zs[3], rmax = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = m.vertices[m.triangles[t][k]] - o;
      xy[k] = {dot(d, frame.e_x()), dot(d, frame.e_y())};
      zs[k] = dot(d, frame.e_z());
      rmax = std::max(rmax, norm(xy[k]));
    }
    e.r_min[t] = detail::distance_to_origin(xy);
    e.r_max[t] = rmax;
    e.z_min[t] = std::min({zs[0], zs[1], zs[2]});
    e.z_max[t] = std::max({zs[0], zs[1], zs[2]});
    if (e.r_min[t] <= 0) {
      e.th_lo[t] = -M_PI;
      e.span[t] = 2 * M_PI;
    } else {
      angular_interval({xy[0], xy[1], xy[2]}, e.th_lo[t], e.span[t]);
    }
    e.box[0] = std::min(e.box[0], e.r_min[t]);
    e.box[1] = std::max(e.box[1], e.r_max[t]);
    e.box[2] = std::min(e.box[2], e.z_min[t]);
    e.box[3] = std::max(e.box[3], e.z_max[t]);
  }
  return e;
}

struct Zone {
  int a = -1, b = -1;
  double r0 = 0, r1 = 0, z0 = 0, z1 = 0;
  std::vector<int> meridian;  // meridian interfaces this zone refines
};

bool boxes_overlap(const double* p, const double* q, double tol) {
  return p[0] <= q[1] + tol && q[0] <= p[1] + tol && p[2] <= q[3] + tol && q[2] <= p[3] + tol;
}

int gcd_orders(int a, int b) {  // 0 = axisymmetric (identity), 1 = none
  if (a == 0) return b;
  if (b == 0) return a;
  return std::gcd(a, b);
}

// The order of a face: its group's for a cyclic face, the orders of the groups whose band
// holds its inner loops for a pseudo-axisymmetric face, 0 axisymmetric, 1 none.
int face_order(const ComponentSymmetry& cs, int face_id, double tol) {
  const ClassifiedFace& f = cs.faces[face_id];
  switch (f.cls) {
    case SymmetryClass::kAxisymmetric: return 0;
    case SymmetryClass::kNonAxisymmetric: return 1;
    case SymmetryClass::kCyclic:
      if (f.group >= 0 && f.group < static_cast<int>(cs.groups.size())) return cs.groups[f.group].order;
      return std::max(cs.order, 1);
    case SymmetryClass::kPseudoAxisymmetric: {
      int order = 0;
      for (const NonCircularLoop& l : f.loops)
        for (const CyclicGroup& g : cs.groups)
          if (l.r_min <= g.r_max + tol && g.r_min <= l.r_max + tol && l.z_min <= g.z_max + tol && g.z_min <= l.z_max + tol)
            order = gcd_orders(order, g.order);
      if (order == 0) order = cs.order >= 2 ? cs.order : 1;
      return order;
    }
  }
  return 1;
}

std::string class_name(SymmetryClass c) { return to_string(c); }

// Clips a planar convex polygon to {p : dot(p − o, n) ≥ 0}.
std::vector<Vec3> clip_half_space(const std::vector<Vec3>& poly, const Vec3& o, const Vec3& n) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % poly.size()];
    const double sp = dot(p - o, n), sq = dot(q - o, n);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

double polygon_area(const std::vector<Vec3>& p) {
  Vec3 s{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * norm(s);
}

// Does triangle t's angular interval meet the window [lo, lo + len]? (len ≥ 2π: the whole turn)
bool meets_window(const TriangleExtents& e, std::int32_t t, double lo, double len) {
  if (len >= 2 * M_PI || e.span[t] >= 2 * M_PI) return true;
  double d = std::fmod(e.th_lo[t] - lo, 2 * M_PI);
  if (d < 0) d += 2 * M_PI;
  return d <= len || d + e.span[t] >= 2 * M_PI;
}

// The candidates of a zone side whose angular interval meets the window (order kept).
detail::ContactSide window_side(const detail::ContactSide& s, const TriangleExtents& e, double lo, double len) {
  detail::ContactSide out;
  out.mesh = s.mesh;
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    if (!meets_window(e, s.triangles[i], lo, len)) continue;
    out.triangles.push_back(s.triangles[i]);
    out.span_rad.push_back(s.span_rad[i]);
    out.r_max.push_back(s.r_max[i]);
    out.facet_rad.push_back(s.facet_rad[i]);
    out.facet_sagitta.push_back(s.facet_sagitta[i]);
  }
  return out;
}

// Per face of a component: area, area-weighted (r, z) centroid and mean direction about the
// axis (|dir| ≤ 1; ~0 for a face around the axis): what identifies its images under rotation.
struct FaceSignature {
  double area = 0, r = 0, z = 0, cx = 0, cy = 0;
};

std::vector<FaceSignature> compute_face_signatures(const TriangleMesh& m, const ComponentSymmetry& cs,
                                                   const CylindricalFrame& frame) {
  std::vector<FaceSignature> sig(cs.faces.size());
  const Vec3 o = frame.axis().point;
  for (std::size_t t = 0; t < m.triangles.size() && t < cs.triangle_face.size(); ++t) {
    const int f = cs.triangle_face[t];
    if (f < 0 || f >= static_cast<int>(sig.size())) continue;
    const Vec3 a = m.vertices[m.triangles[t][0]], b = m.vertices[m.triangles[t][1]], c = m.vertices[m.triangles[t][2]];
    const double area = 0.5 * norm(cross(b - a, c - a));
    const Vec3 d = (a + b + c) * (1.0 / 3) - o;
    const double x = dot(d, frame.e_x()), y = dot(d, frame.e_y()), r = std::hypot(x, y);
    FaceSignature& g = sig[f];
    g.area += area;
    g.r += area * r;
    g.z += area * dot(d, frame.e_z());
    if (r > 0) {
      g.cx += area * x / r;
      g.cy += area * y / r;
    }
  }
  for (FaceSignature& g : sig)
    if (g.area > 0) {
      g.r /= g.area;
      g.z /= g.area;
      g.cx /= g.area;
      g.cy /= g.area;
    }
  return sig;
}

// The faces of a component that are images of face f under rotations by multiples of
// `period` (f itself included): same class and group, equal area and (r, z) centroid, mean
// directions a multiple of the period apart. A face around the axis is its own only image.
std::vector<int> find_face_images(int f, const std::vector<FaceSignature>& sig, const ComponentSymmetry& cs,
                                  double period, double tol) {
  std::vector<int> out;
  const FaceSignature& a = sig[f];
  const double ma = std::hypot(a.cx, a.cy);
  if (ma < 1e-3) return {f};
  const double th = std::atan2(a.cy, a.cx);
  const double angle_tol = std::max(1e-6, 0.1 * tol / std::max(a.r, tol));
  for (std::size_t g = 0; g < sig.size(); ++g) {
    if (static_cast<int>(g) == f) { out.push_back(f); continue; }
    if (cs.faces[g].cls != cs.faces[f].cls || cs.faces[g].group != cs.faces[f].group) continue;
    const FaceSignature& b = sig[g];
    if (std::fabs(b.area - a.area) > 1e-6 * a.area || std::fabs(b.r - a.r) > tol || std::fabs(b.z - a.z) > tol ||
        std::fabs(std::hypot(b.cx, b.cy) - ma) > 1e-6)
      continue;
    const double d = wrap_angle_pi(std::atan2(b.cy, b.cx) - th);
    if (std::fabs(d - std::round(d / period) * period) <= angle_tol) out.push_back(static_cast<int>(g));
  }
  return out;
}

}  // namespace

InterfaceResult find_interfaces(const Assembly& assembly, const ClassifyResult& classification,
                                const MeridianArrangement& arrangement, const InterfaceOptions& options) {
  InterfaceResult result;
  const Tolerance tolerance = make_axis_tolerance(assembly, classification.axis, options.tolerance);
  const double tol = tolerance.contact_abs();
  result.contact_tolerance_abs = tol;
  const CylindricalFrame frame(classification.axis);
  const std::size_t nc = assembly.components.size();
  if (classification.components.size() != nc)
    throw InternalError("find_interfaces: the classification has " + std::to_string(classification.components.size()) +
                        " components, the assembly " + std::to_string(nc));
  std::vector<TriangleExtents> ext(nc);
  for (std::size_t c = 0; c < nc; ++c) ext[c] = compute_extents(assembly.components[c].mesh, frame);
  auto face_of = [&](int c, int t) { return classification.components[c].triangle_face[t]; };
  auto cls_of = [&](int c, int t) { return classification.components[c].faces[face_of(c, t)].cls; };

  // ---- interpenetration: every pair whose boxes meet, whatever the zones ----
  // Facet angles and sagittas, measured for a component when it is first needed.
  // Per triangle on first request (the zone and crossing triangles only).
  std::vector<detail::FacetCurvatureCache> curvature_of(nc);
  auto curvature = [&](std::size_t c) -> detail::FacetCurvatureCache& {
    if (curvature_of[c].empty())
      curvature_of[c] = detail::FacetCurvatureCache(assembly.components[c].mesh, options.max_normal_tolerance_rad);
    return curvature_of[c];
  };
  auto sagitta = [&](std::size_t c, std::int32_t t) {
    const double axial = ext[c].r_max[t] * (1 - std::cos(std::min(ext[c].span[t], M_PI / 2) / 2));
    return std::max(axial, curvature(c).sagitta_abs(t));
  };
  // Face orders (face_order), memoised per component, and the order every face of a set of
  // triangles is invariant under (gcd_orders: 0 all axisymmetric, 1 none).
  std::vector<std::vector<int>> face_orders(nc);
  auto order_of_face = [&](std::size_t c, int f) {
    std::vector<int>& v = face_orders[c];
    if (v.empty()) {
      const ComponentSymmetry& cs = classification.components[c];
      v.resize(cs.faces.size());
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = face_order(cs, static_cast<int>(k), tol);
    }
    return f >= 0 && f < static_cast<int>(v.size()) ? v[f] : 1;
  };
  auto invariant_order = [&](std::size_t c, const std::vector<std::int32_t>& tris, int n) {
    for (const std::int32_t t : tris) {
      if (n == 1) break;
      n = gcd_orders(n, order_of_face(c, face_of(static_cast<int>(c), t)));
    }
    return n;
  };
  {
    std::vector<BBox> boxes(nc);
    for (std::size_t c = 0; c < nc; ++c) boxes[c] = assembly.components[c].mesh.bbox();
    for (std::size_t i = 0; i < nc; ++i)
      for (std::size_t j = i + 1; j < nc; ++j) {
        bool meet = true;
        for (int k = 0; k < 3 && meet; ++k)
          meet = boxes[i].min[k] <= boxes[j].max[k] + tol && boxes[j].min[k] <= boxes[i].max[k] + tol;
        if (!meet) continue;
        const TriangleMesh &ma = assembly.components[i].mesh, &mb = assembly.components[j].mesh;
        // Only a triangle whose (r, z) extent reaches the other's (r, z) box can meet it.
        auto reaching = [&](std::size_t c, const double* box) {
          std::vector<std::int32_t> out;
          const TriangleExtents& e = ext[c];
          for (std::size_t t = 0; t < e.r_min.size(); ++t)
            if (e.r_max[t] >= box[0] - tol && e.r_min[t] <= box[1] + tol && e.z_max[t] >= box[2] - tol &&
                e.z_min[t] <= box[3] + tol)
              out.push_back(static_cast<std::int32_t>(t));
          return out;
        };
        std::vector<std::int32_t> ra = reaching(i, ext[j].box), rb = reaching(j, ext[i].box);
        // Zone symmetry: when every face of both candidate sets is invariant under 2π/n, a
        // crossing anywhere has an image whose crossing point (in both triangles) lies in
        // [0, 2π/n]: only the triangles meeting that window are tested.
        if (options.use_zone_symmetry) {
          const int n = invariant_order(i, ra, invariant_order(j, rb, 0));
          if (n >= 2) {
            const double period = 2 * M_PI / n, mu = 1e-6;
            auto keep = [&](std::size_t c, std::vector<std::int32_t>& tris) {
              std::vector<std::int32_t> out;
              for (const std::int32_t t : tris)
                if (meets_window(ext[c], t, -mu, period + 2 * mu)) out.push_back(t);
              tris.swap(out);
            };
            keep(i, ra);
            keep(j, rb);
          }
        }
        const auto crossings = detail::find_crossings(ma, ra, mb, rb, tol);
        if (crossings.empty()) continue;
        std::vector<double> allowance;
        allowance.reserve(crossings.size());
        for (const auto& [ta, tb] : crossings) allowance.push_back(tol + sagitta(i, ta) + sagitta(j, tb));
        std::string problem;
        const detail::Penetration pen = detail::measure_penetration(ma, mb, crossings, allowance, &problem);
        if (!pen.found) {
          if (!problem.empty())
            result.notes.push_back("components '" + assembly.components[i].name + "' and '" +
                                   assembly.components[j].name + "': " + problem);
          continue;
        }
        const Cylindrical c = frame.to_cylindrical(pen.point);
        char line[768];
        std::snprintf(line, sizeof line,
                      "components '%s' and '%s' interpenetrate: a vertex of '%s' at (%.6g, %.6g, %.6g) (r = %.6g, z = "
                      "%.6g) lies %.6g inside '%s', beyond the contact tolerance %.6g",
                      assembly.components[i].name.c_str(), assembly.components[j].name.c_str(),
                      assembly.components[pen.point_of_a ? i : j].name.c_str(), pen.point.x, pen.point.y, pen.point.z,
                      c.r, c.z, pen.depth, assembly.components[pen.point_of_a ? j : i].name.c_str(), tol);
        throw GeometryError(line);
      }
  }

  // ---- zones ----
  std::vector<Zone> zones;
  auto add_zone = [&](int a, int b, const double* box, int meridian_index) {
    if (a > b) std::swap(a, b);
    Zone z;
    z.a = a;
    z.b = b;
    z.r0 = std::max(0.0, box[0] - tol);
    z.r1 = box[1] + tol;
    z.z0 = box[2] - tol;
    z.z1 = box[3] + tol;
    if (meridian_index >= 0) z.meridian.push_back(meridian_index);
    zones.push_back(z);
  };
  for (const Footprint& f : arrangement.footprints) {
    double fb[4] = {1e300, -1e300, 1e300, -1e300};
    for (const auto& loop : f.loops)
      for (const Vec2& p : loop) {
        fb[0] = std::min(fb[0], p.x); fb[1] = std::max(fb[1], p.x);
        fb[2] = std::min(fb[2], p.y); fb[3] = std::max(fb[3], p.y);
      }
    if (fb[0] > fb[1]) continue;
    for (std::size_t d = 0; d < nc; ++d) {
      if (static_cast<int>(d) == f.component) continue;
      const double* db = ext[d].box;
      if (!boxes_overlap(fb, db, tol)) continue;
      const double box[4] = {std::max(fb[0], db[0]), std::min(fb[1], db[1]), std::max(fb[2], db[2]), std::min(fb[3], db[3])};
      add_zone(f.component, static_cast<int>(d), box, -1);
    }
  }
  for (std::size_t i = 0; i < arrangement.interfaces.size(); ++i) {
    const AxisymmetricInterface& ai = arrangement.interfaces[i];
    bool pseudo = false;
    for (int s = 0; s < 2; ++s) {
      const auto& cs = classification.components[ai.components[s]];
      if (ai.faces[s] >= 0 && ai.faces[s] < static_cast<int>(cs.faces.size()) &&
          cs.faces[ai.faces[s]].cls != SymmetryClass::kAxisymmetric)
        pseudo = true;
    }
    if (!pseudo || !options.refine_pseudo_axisymmetric || ai.segments.empty()) continue;
    double box[4] = {1e300, -1e300, 1e300, -1e300};
    for (const auto& s : ai.segments)
      for (const Vec2& p : s) {
        box[0] = std::min(box[0], p.x); box[1] = std::max(box[1], p.x);
        box[2] = std::min(box[2], p.y); box[3] = std::max(box[3], p.y);
      }
    add_zone(ai.components[0], ai.components[1], box, static_cast<int>(i));
  }
  // Merge overlapping zones of one pair (to a fixpoint).
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < zones.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < zones.size() && !merged; ++j) {
        Zone &p = zones[i], &q = zones[j];
        const double pb[4] = {p.r0, p.r1, p.z0, p.z1}, qb[4] = {q.r0, q.r1, q.z0, q.z1};
        if (p.a != q.a || p.b != q.b || !boxes_overlap(pb, qb, 0)) continue;
        p.r0 = std::min(p.r0, q.r0); p.r1 = std::max(p.r1, q.r1);
        p.z0 = std::min(p.z0, q.z0); p.z1 = std::max(p.z1, q.z1);
        p.meridian.insert(p.meridian.end(), q.meridian.begin(), q.meridian.end());
        zones.erase(zones.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
  }

  std::set<int> replaced_meridian;
  std::vector<Interface3D> found;
  std::vector<std::vector<detail::RawPiece>> found_pieces;
  std::vector<int> found_zone;  // per found interface: its zone when its pieces are one window's, else -1
  detail::PredicateParams params;
  params.contact_abs = tol;
  params.min_normal_rad = options.min_normal_tolerance_rad;
  params.max_normal_rad = options.max_normal_tolerance_rad;
  params.min_piece_area = tolerance.floor_abs() * tolerance.floor_abs();
  std::vector<std::vector<FaceSignature>> signatures(nc);
  const Vec3 o = frame.axis().point;
  // The sector [lo, lo + width] as two half-space normals (clip_half_space keeps dot ≥ 0 of n_lo
  // and of −n_hi).
  auto sector_normals = [&](double lo, double width, Vec3& n_lo, Vec3& n_hi) {
    n_lo = frame.e_y() * std::cos(lo) - frame.e_x() * std::sin(lo);
    n_hi = frame.e_y() * std::cos(lo + width) - frame.e_x() * std::sin(lo + width);
  };
  std::vector<int> closed_of(nc, -1);  // has_closed_edges per component, when first needed
  for (std::size_t zi = 0; zi < zones.size(); ++zi) {
    const Zone& z = zones[zi];
    const auto t_pred = std::chrono::steady_clock::now();
    detail::ContactSide side[2];
    const int comp[2] = {z.a, z.b};
    double max_sagitta = 0;
    for (int s = 0; s < 2; ++s) {
      const TriangleExtents& e = ext[comp[s]];
      side[s].mesh = &assembly.components[comp[s]].mesh;
      for (std::size_t t = 0; t < e.r_min.size(); ++t) {
        if (e.r_max[t] < z.r0 || e.r_min[t] > z.r1 || e.z_max[t] < z.z0 || e.z_min[t] > z.z1) continue;
        side[s].triangles.push_back(static_cast<std::int32_t>(t));
        side[s].span_rad.push_back(std::min(e.span[t], M_PI));
        side[s].r_max.push_back(e.r_max[t]);
        side[s].facet_rad.push_back(curvature(comp[s]).angle_rad(static_cast<std::int32_t>(t)));
        side[s].facet_sagitta.push_back(curvature(comp[s]).sagitta_abs(static_cast<std::int32_t>(t)));
        // (left out: triangles spanning a quarter turn or more, e.g. one whose projection holds
        // the axis; their axial sagitta r (1 − cos 45°) would make the margin a large part of the
        // turn, and a contact deviating that far is not one. An assumption: see docs/interfaces.md)
        if (e.span[t] < M_PI / 2) max_sagitta = std::max(max_sagitta, sagitta(comp[s], static_cast<std::int32_t>(t)));
      }
    }
    result.contact_triangles += static_cast<std::int64_t>(side[0].triangles.size() + side[1].triangles.size());
    // Zone symmetry: every face with triangles in the zone invariant under 2π/n (computed from
    // the classification, before any pair test). A piece at radius r ≥ r0 lies within
    // (tol + both sagittas) of both its triangles, so the triangles of a piece meeting a sector
    // meet it widened by mu.
    int zone_order = 0;
    if (options.use_zone_symmetry)
      for (int s = 0; s < 2; ++s) zone_order = invariant_order(comp[s], side[s].triangles, zone_order);
    const double mu = z.r0 > 0 ? 2 * (tol + 2 * max_sagitta) / z.r0 : 1e300;
    const double zone_period = zone_order >= 2 ? 2 * M_PI / zone_order : 2 * M_PI;
    bool restricted = zone_order >= 2 && zone_period + 2 * mu < 2 * M_PI - 1e-9;
    // The pieces of the triangle pairs meeting [lo, lo + len] (len ≥ 2π: the whole turn), fully
    // axisymmetric face pairs left out (they are the meridian's).
    auto pieces_in = [&](double lo, double len) {
      const detail::ContactSide wa = len >= 2 * M_PI ? side[0] : window_side(side[0], ext[z.a], lo, len);
      const detail::ContactSide wb = len >= 2 * M_PI ? side[1] : window_side(side[1], ext[z.b], lo, len);
      const detail::PredicateResult pr = detail::find_contact_pieces(wa, wb, params);
      std::vector<detail::RawPiece> out;
      for (const auto& p : pr.pieces)
        if (!(cls_of(z.a, p.ta) == SymmetryClass::kAxisymmetric && cls_of(z.b, p.tb) == SymmetryClass::kAxisymmetric))
          out.push_back(p);
      return out;
    };
    // Patches narrower than the contact tolerance are two faces meeting along an edge, seen
    // through different facets (a column's end under a hole of the same radius): the slivers
    // between the two polygons are no contact. Narrow: area below tolerance × the patch's
    // extent (its box diagonal), i.e. a mean width below ~tolerance for a strip, tolerance/π
    // for a ring. Pieces within a tenth of the tolerance are one patch, so a contact whose
    // pieces do not weld exactly is not cut into small patches. Returns true when a piece
    // was dropped or a note is due (note set).
    auto drop_narrow = [&](std::vector<detail::RawPiece>& pieces, std::string& note) {
      note.clear();
      if (pieces.empty()) return false;
      std::vector<std::vector<Vec3>> polys;
      polys.reserve(pieces.size());
      for (const auto& p : pieces) polys.push_back(p.polygon);
      const detail::PieceLoops patches = detail::extract_imprint_loops(polys, 0.1 * tol);
      std::vector<BBox> extent(patches.patch_area.size());
      for (std::size_t k = 0; k < pieces.size(); ++k)
        if (patches.piece_patch[k] >= 0)
          for (const Vec3& v : pieces[k].polygon) extent[patches.piece_patch[k]].extend(v);
      std::vector<char> narrow(patches.patch_area.size(), 0);
      int dropped = 0;
      double dropped_area = 0, widest = 0;
      for (std::size_t k = 0; k < narrow.size(); ++k) {
        const double diagonal = distance(extent[k].min, extent[k].max);
        if (patches.patch_area[k] >= tol * diagonal) continue;
        narrow[k] = 1;
        ++dropped;
        dropped_area += patches.patch_area[k];
        widest = std::max(widest, diagonal > 0 ? patches.patch_area[k] / diagonal : 0.0);
      }
      // Pieces that weld to fewer than 3 points (narrower than a tenth of the tolerance) go
      // with the rest when every patch is narrow, and stay otherwise (slivers of a contact).
      const bool all_narrow = std::find(narrow.begin(), narrow.end(), 0) == narrow.end();
      bool changed = false;
      if (dropped > 0 || all_narrow) {
        std::vector<detail::RawPiece> kept;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
          const int patch = patches.piece_patch[k];
          if (patch < 0 ? all_narrow : narrow[patch] != 0) {
            if (patch < 0) dropped_area += pieces[k].area;
            changed = true;
            continue;
          }
          kept.push_back(std::move(pieces[k]));
        }
        pieces = std::move(kept);
      }
      if (dropped > 0 || (all_narrow && dropped_area > 0)) {
        char line[512];
        std::snprintf(line, sizeof line,
                      "components '%s' and '%s': %d contact patch(es) narrower than the contact tolerance %.6g (area "
                      "%.6g, largest area / extent %.3g): faces meeting along an edge, not an interface",
                      assembly.components[z.a].name.c_str(), assembly.components[z.b].name.c_str(), dropped, tol,
                      dropped_area, widest);
        note = line;
      }
      return changed || !note.empty();
    };
    // Faces, side orders, class and order from per-face contact areas (paper §4.1 names: a
    // pseudo-axisymmetric side with an order counts as cyclic against a non-axisymmetric-of-
    // revolution neighbour, two discs with hole patterns: cyclic-cyclic).
    auto describe = [&](Interface3D& in, const std::map<int, double> (&face_area)[2]) {
      SymmetryClass dominant[2];
      for (int s = 0; s < 2; ++s) {
        const ComponentSymmetry& cs = classification.components[comp[s]];
        int order = 0;
        double best = -1;
        in.faces[s].clear();
        for (const auto& [f, a] : face_area[s]) {
          in.faces[s].push_back(f);
          order = gcd_orders(order, face_order(cs, f, tol));
          if (a > best) { best = a; dominant[s] = cs.faces[f].cls; }
        }
        in.side_orders[s] = order;
      }
      std::string names[2];
      int rank[2];
      for (int s = 0; s < 2; ++s) {
        SymmetryClass c = dominant[s];
        const SymmetryClass other = dominant[1 - s];
        if (c == SymmetryClass::kPseudoAxisymmetric && in.side_orders[s] >= 2 && other != SymmetryClass::kAxisymmetric)
          c = SymmetryClass::kCyclic;
        names[s] = class_name(c);
        rank[s] = static_cast<int>(c);
      }
      in.cls = rank[0] <= rank[1] ? names[0] + "-" + names[1] : names[1] + "-" + names[0];
      in.order = gcd_orders(in.side_orders[0], in.side_orders[1]);
    };
    // θ0: the middle of the widest angular gap between the pieces (modulo the period).
    auto choose_theta0 = [&](Interface3D& in, const std::vector<detail::RawPiece>& pieces, int sector_order) {
      const double period = 2 * M_PI / sector_order;
      const int bins = 3600;
      std::vector<char> covered(bins, 0);
      for (const auto& p : pieces) {
        std::vector<Vec2> xy;
        bool axis = false;
        for (const Vec3& v : p.polygon) {
          const Vec3 d = v - o;
          xy.push_back({dot(d, frame.e_x()), dot(d, frame.e_y())});
          if (norm(xy.back()) <= tol) axis = true;
        }
        double lo = 0, span = 2 * M_PI;
        if (!axis) angular_interval(xy, lo, span);
        if (axis || span >= period) { std::fill(covered.begin(), covered.end(), 1); break; }
        double a0 = std::fmod(lo, period);
        if (a0 < 0) a0 += period;
        // Rounded outward by 1e-7 of a bin: a piece edge exactly on a bin boundary (a lug at a
        // whole number of degrees) covers the bin on either side whatever the rounding of its
        // angle, so every rotated copy of a piece covers the same bins (the symmetry-restricted
        // window sees one copy, the whole turn all of them: both give the same θ0).
        const int b0 = static_cast<int>(std::floor(a0 / period * bins - 1e-7)),
                  b1 = static_cast<int>(std::ceil((a0 + span) / period * bins + 1e-7));
        for (int b = b0; b <= b1; ++b) covered[((b % bins) + bins) % bins] = 1;
      }
      int best_len = 0, best_start = 0;
      for (int s = 0; s < bins; ++s) {
        if (covered[s] || covered[(s + bins - 1) % bins] == 0) continue;
        int len = 0;
        while (len < bins && !covered[(s + len) % bins]) ++len;
        if (len > best_len) { best_len = len; best_start = s; }
      }
      if (best_len == 0 && std::find(covered.begin(), covered.end(), 1) == covered.end()) best_len = bins;
      in.theta0_in_gap = best_len > 0 && sector_order > 1;
      in.theta0_rad = best_len > 0 ? (best_start + 0.5 * best_len) / bins * period : 0.0;
      if (sector_order == 1) in.theta0_in_gap = true;  // nothing is cut
    };

    std::vector<detail::RawPiece> pieces;
    std::string narrow_note;
    Interface3D in;
    double total = 0;
    for (int attempt = 0;; ++attempt) {
      // Attempt 0 on one window of the zone's period when the zone is symmetric; the whole turn
      // otherwise, or when the window shows a narrow patch, no angular gap, or an order the
      // zone's period does not divide.
      restricted = restricted && attempt == 0;
      pieces = restricted ? pieces_in(-mu, zone_period + 2 * mu) : pieces_in(0, 4 * M_PI);
      if (drop_narrow(pieces, narrow_note) && restricted) continue;
      in = Interface3D{};
      if (pieces.empty()) break;
      std::map<int, double> face_area[2];
      for (const auto& p : pieces) {
        face_area[0][face_of(z.a, p.ta)] += p.area;
        face_area[1][face_of(z.b, p.tb)] += p.area;
      }
      describe(in, face_area);
      choose_theta0(in, pieces, std::max(in.order, 1));
      if (!restricted) {
        for (const auto& p : pieces) total += p.area;
        break;
      }
      // The master sector [θ0, θ0 + 2π/order] and the zone's sector [θ0, θ0 + zone period]
      // (θ0 < 2π/order ≤ zone period) need the pieces up to θ0 + zone period: the window
      // [zone period − mu, θ0 + zone period + mu] is added (pieces of pairs in both windows
      // are the same computation: kept once, in (ta, tb) order, the whole turn's order).
      if (in.order < 2 || in.order % zone_order != 0 || !in.theta0_in_gap ||
          in.theta0_rad + zone_period + 2 * mu >= 2 * M_PI - 1e-9)
        continue;
      if (in.theta0_rad > 0) {
        std::vector<detail::RawPiece> more = pieces_in(zone_period - mu, in.theta0_rad + 2 * mu);
        std::string more_note;
        if (drop_narrow(more, more_note)) continue;
        std::vector<detail::RawPiece> merged;
        merged.reserve(pieces.size() + more.size());
        std::size_t i = 0, j = 0;
        while (i < pieces.size() || j < more.size()) {
          if (j == more.size() || (i < pieces.size() && std::make_pair(pieces[i].ta, pieces[i].tb) <
                                                            std::make_pair(more[j].ta, more[j].tb))) {
            merged.push_back(std::move(pieces[i++]));
          } else if (i == pieces.size() || std::make_pair(more[j].ta, more[j].tb) <
                                               std::make_pair(pieces[i].ta, pieces[i].tb)) {
            merged.push_back(std::move(more[j++]));
          } else {
            merged.push_back(std::move(pieces[i++]));
            ++j;
          }
        }
        pieces = std::move(merged);
      }
      // The zone's sector holds one image of every piece: its area × n is the whole turn's;
      // per face, the orbit's sector area spread over the orbit's faces (every instance).
      Vec3 n_lo, n_hi;
      sector_normals(in.theta0_rad, zone_period, n_lo, n_hi);
      std::map<int, double> sector_area[2];
      double area = 0;
      for (const auto& p : pieces) {
        std::vector<Vec3> poly = clip_half_space(p.polygon, o, n_lo);
        if (poly.size() >= 3) poly = clip_half_space(poly, o, n_hi * -1.0);
        if (poly.size() < 3) continue;
        const double a = polygon_area(poly);
        if (a <= params.min_piece_area) continue;
        area += a;
        sector_area[0][face_of(z.a, p.ta)] += a;
        sector_area[1][face_of(z.b, p.tb)] += a;
      }
      total = zone_order * area;
      for (int s = 0; s < 2; ++s) {
        const ComponentSymmetry& cs = classification.components[comp[s]];
        if (signatures[comp[s]].empty())
          signatures[comp[s]] = compute_face_signatures(assembly.components[comp[s]].mesh, cs, frame);
        face_area[s].clear();
        for (const auto& [f, a] : sector_area[s]) {
          const std::vector<int> orbit = find_face_images(f, signatures[comp[s]], cs, zone_period, tol);
          double orbit_area = 0;
          for (int g : orbit) {
            const auto it = sector_area[s].find(g);
            if (it != sector_area[s].end()) orbit_area += it->second;
          }
          for (int g : orbit) face_area[s][g] = zone_order * orbit_area / static_cast<double>(orbit.size());
        }
      }
      const double theta0 = in.theta0_rad;
      const bool gap = in.theta0_in_gap;
      describe(in, face_area);
      in.theta0_rad = theta0;
      in.theta0_in_gap = gap;
      in.window_order = zone_order;
      break;
    }
    if (!narrow_note.empty()) result.notes.push_back(narrow_note);
    if (pieces.empty()) {
      // The 3D test is authoritative for pseudo-axisymmetric faces: nothing touches here.
      for (int mi : z.meridian) {
        const AxisymmetricInterface& ai = arrangement.interfaces[mi];
        char line[512];
        std::snprintf(line, sizeof line,
                      "the meridian's %s contact of '%s' and '%s' (revolved area %.6g) has no 3D contact within the "
                      "tolerance %.6g: dropped",
                      ai.kind.c_str(), assembly.components[ai.components[0]].name.c_str(),
                      assembly.components[ai.components[1]].name.c_str(), ai.area, tol);
        result.notes.push_back(line);
        replaced_meridian.insert(mi);
      }
      continue;
    }
    in.components = {z.a, z.b};
    double dev = 0;
    bool exact = true;
    for (const auto& p : pieces) {
      dev = std::max(dev, p.deviation);
      exact = exact && p.exact;
    }
    in.area_predicates = total;
    in.exact = exact;
    in.max_deviation_abs = dev;
    const int n = in.order;
    const int sector_order = std::max(n, 1);
    const double period = 2 * M_PI / sector_order;
    // The master sector's pieces.
    std::vector<std::vector<Vec3>> master;
    std::set<std::int32_t> master_a, master_b;
    double master_area = 0, mr0 = 1e300, mr1 = -1e300, mz0 = 1e300, mz1 = -1e300;
    const double th1 = in.theta0_rad + period;
    const Vec3 n0 = frame.e_y() * std::cos(in.theta0_rad) - frame.e_x() * std::sin(in.theta0_rad);
    const Vec3 n1 = frame.e_y() * std::cos(th1) - frame.e_x() * std::sin(th1);
    for (const auto& p : pieces) {
      std::vector<Vec3> poly = p.polygon;
      if (sector_order > 1) {
        poly = clip_half_space(poly, o, n0);
        if (poly.size() >= 3) poly = clip_half_space(poly, o, n1 * -1.0);
      }
      if (poly.size() < 3) continue;
      const double a = polygon_area(poly);
      if (a <= params.min_piece_area) continue;
      master_area += a;
      master_a.insert(p.ta);
      master_b.insert(p.tb);
      for (const Vec3& v : poly) {
        const Cylindrical c = frame.to_cylindrical(v);
        mr0 = std::min(mr0, c.r); mr1 = std::max(mr1, c.r);
        mz0 = std::min(mz0, c.z); mz1 = std::max(mz1, c.z);
      }
      master.push_back(std::move(poly));
    }
    const detail::PieceLoops loops = detail::extract_imprint_loops(master, 10 * tolerance.floor_abs());
    in.patches_per_sector = loops.patches;
    in.loops_per_sector = loops.loops;
    auto set_imprints = [&](const std::vector<std::vector<Vec3>>& lines, const std::vector<bool>& closed) {
      in.imprints.clear();
      for (std::size_t k = 0; k < lines.size(); ++k) {
        ImprintCurve c;
        c.points = lines[k];
        c.closed = closed[k];
        for (const Vec3& v : c.points) {
          const Cylindrical cy = frame.to_cylindrical(v);
          c.rz.push_back({cy.r, cy.z});
          if (sector_order > 1 && (std::fabs(dot(v - o, n0)) <= 10 * tolerance.floor_abs() ||
                                   std::fabs(dot(v - o, n1)) <= 10 * tolerance.floor_abs()))
            c.on_sector_cut = true;
        }
        in.imprints.push_back(std::move(c));
      }
    };
    set_imprints(loops.polylines, loops.closed);
    in.predicate_seconds = seconds_since(t_pred);
    result.seconds_predicates += in.predicate_seconds;
    in.method = "predicates";
    in.area = total;
    if (options.method == InterfaceMethod::kNef && exact && !master.empty()) {
      detail::NefZone nz;
      nz.a = side[0].mesh;
      nz.b = side[1].mesh;
      nz.origin = o;
      nz.e_x = frame.e_x();
      nz.e_y = frame.e_y();
      nz.e_z = frame.e_z();
      nz.merge_coplanar = options.merge_coplanar_facets;
      nz.clip_submesh = options.clip_zone_submesh;
      for (int s = 0; s < 2; ++s)
        if (closed_of[comp[s]] < 0) closed_of[comp[s]] = curvature(comp[s]).has_closed_edges() ? 1 : 0;
      nz.a_closed = closed_of[comp[0]];
      nz.b_closed = closed_of[comp[1]];
      nz.theta0 = in.theta0_rad;
      nz.alpha = sector_order > 1 ? period : 2 * M_PI;
      const double margin = 2 * tol;
      // The prism's angle: the master pieces' angular extent, widened by the margin's angle at
      // their smallest radius, within the sector (pieces reaching the cut keep the sector's
      // side; a contact surrounding the axis keeps the whole turn). Nef's cost goes with the
      // facets inside the prism, and a lug's tip covers half of its sector.
      if (mr0 > margin) {
        const double widen = margin / mr0;
        const double base = sector_order > 1 ? in.theta0_rad : frame.to_cylindrical(master[0][0]).theta;
        double lo = 1e300, hi = -1e300;
        for (const auto& poly : master)
          for (const Vec3& v : poly) {
            const double rel = wrap_angle_pi(frame.to_cylindrical(v).theta - base);
            lo = std::min(lo, rel);
            hi = std::max(hi, rel);
          }
        if (sector_order > 1) {
          lo = std::max(0.0, lo - widen);
          hi = std::min(period, hi + widen);
        } else {
          lo -= widen;
          hi += widen;
        }
        if (hi - lo < M_PI - 1e-9 && (sector_order > 1 || hi - lo < M_PI / 2)) {
          nz.theta0 = base + lo;
          nz.alpha = hi - lo;
        }
      }
      nz.r0 = std::max(0.0, mr0 - margin);
      nz.r1 = mr1 + margin;
      nz.z0 = mz0 - margin;
      nz.z1 = mz1 + margin;
      nz.candidates_a.assign(master_a.begin(), master_a.end());
      nz.candidates_b.assign(master_b.begin(), master_b.end());
      // Facet estimate: zone triangles of both sides in the sector.
      std::int64_t estimate = 0;
      for (int s = 0; s < 2; ++s) {
        const TriangleExtents& e = ext[comp[s]];
        for (std::int32_t t : side[s].triangles) {
          if (e.r_max[t] < nz.r0 || e.r_min[t] > nz.r1 || e.z_max[t] < nz.z0 || e.z_min[t] > nz.z1) continue;
          ++estimate;
        }
      }
      if (sector_order > 1) estimate /= sector_order;
      if (estimate <= options.max_nef_facets) {
        // The planar patch intersection gives Nef's 2D part of A ∩ B without Nef (closed sides only,
        // as the Nef path's local clip); a zone it declines goes to Nef.
        detail::NefContact nef;
        bool planar = false;
        if (options.planar_contact && nz.a_closed > 0 && nz.b_closed > 0) {
          nef = detail::compute_planar_contact(nz);
          planar = nef.ok;
        }
        if (!planar) nef = detail::compute_nef_contact(nz);
        in.nef_polyhedra = !planar;
        in.nef_seconds = nef.seconds;
        in.nef_facets = nef.input_facets;
        in.nef_clip_fallbacks = nef.clip_fallbacks;
        result.seconds_nef += nef.seconds;
        if (nef.ok) {
          in.area_nef = nef.area * sector_order;
          in.area = in.area_nef;
          in.method = "nef";
          in.patches_per_sector = nef.patches;
          in.loops_per_sector = nef.loops;
          set_imprints(nef.polylines, nef.closed);
        }
      }
    }
    // Without a gap the sector's loops include the cut: count the whole turn's loops instead.
    int bounded = sector_order * in.loops_per_sector;
    if (!in.theta0_in_gap) {
      std::vector<std::vector<Vec3>> all;
      for (const auto& p : pieces) all.push_back(p.polygon);
      bounded = detail::extract_imprint_loops(all, 10 * tolerance.floor_abs()).loops;
    }
    for (int s = 0; s < 2; ++s) {
      double face_total = 0;
      for (int f : in.faces[s]) face_total += classification.components[comp[s]].faces[f].area;
      in.imprinted_faces[s] = face_total > in.area * (1 + 1e-3) + tol * tol ? bounded : 0;
    }
    for (int m : z.meridian) replaced_meridian.insert(m);
    found.push_back(std::move(in));
    found_pieces.push_back(std::move(pieces));
    found_zone.push_back(in.window_order >= 2 ? static_cast<int>(zi) : -1);
  }

  // ---- the meridian's axisymmetric interfaces, then the 3D ones ----
  for (std::size_t i = 0; i < arrangement.interfaces.size(); ++i) {
    if (replaced_meridian.count(static_cast<int>(i))) continue;
    const AxisymmetricInterface& ai = arrangement.interfaces[i];
    Interface3D in;
    in.components = ai.components;
    in.faces[0] = {ai.faces[0]};
    in.faces[1] = {ai.faces[1]};
    in.area = ai.area;
    in.cls = ai.kind;
    in.order = 0;
    in.exact = ai.exact;
    in.max_deviation_abs = ai.max_deviation_abs;
    in.method = "meridian";
    in.theta0_in_gap = true;
    for (const auto& s : ai.segments) {
      ImprintCurve c;
      for (const Vec2& p : s) {
        c.rz.push_back(p);
        c.points.push_back(frame.to_cartesian({p.x, 0.0, p.y}));
      }
      in.imprints.push_back(std::move(c));
    }
    if (in.components[0] > in.components[1]) {
      std::swap(in.components[0], in.components[1]);
      std::swap(in.faces[0], in.faces[1]);
    }
    found.push_back(std::move(in));
    found_pieces.emplace_back();
    found_zone.push_back(-1);
  }
  std::vector<std::size_t> order(found.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    if (found[x].components != found[y].components) return found[x].components < found[y].components;
    return found[x].area > found[y].area;
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    for (const auto& p : found_pieces[i]) {
      result.pieces.push_back({static_cast<std::int32_t>(k), found[i].components[0], p.ta, p.polygon});
      result.pieces.push_back({static_cast<std::int32_t>(k), found[i].components[1], p.tb, p.polygon_b});
    }
    if (found_zone[i] >= 0) {
      const Zone& z = zones[found_zone[i]];
      result.partial_zones.push_back({static_cast<std::int32_t>(k), z.r0, z.r1, z.z0, z.z1});
    }
    result.interfaces.push_back(std::move(found[i]));
  }
  result.options = options;
  return result;
}

void complete_contact_pieces(const Assembly& assembly, const ClassifyResult& classification, InterfaceResult& result) {
  if (result.partial_zones.empty()) return;
  const InterfaceOptions& options = result.options;
  const Tolerance tolerance = make_axis_tolerance(assembly, classification.axis, options.tolerance);
  const double tol = result.contact_tolerance_abs;
  const CylindricalFrame frame(classification.axis);
  const std::size_t nc = assembly.components.size();
  std::vector<TriangleExtents> ext(nc);
  std::vector<detail::FacetCurvatureCache> curvature(nc);
  std::vector<char> prepared(nc, 0);
  detail::PredicateParams params;
  params.contact_abs = tol;
  params.min_normal_rad = options.min_normal_tolerance_rad;
  params.max_normal_rad = options.max_normal_tolerance_rad;
  params.min_piece_area = tolerance.floor_abs() * tolerance.floor_abs();
  // The whole turn's pieces of each partial zone, by interface index (the zones' own order).
  std::vector<std::vector<ContactPiece>> whole(result.interfaces.size());
  std::vector<char> replaced(result.interfaces.size(), 0);
  for (const InterfaceResult::PartialZone& z : result.partial_zones) {
    const Interface3D& in = result.interfaces[z.interface];
    detail::ContactSide side[2];
    for (int s = 0; s < 2; ++s) {
      const int c = in.components[s];
      if (!prepared[c]) {
        ext[c] = compute_extents(assembly.components[c].mesh, frame);
        curvature[c] = detail::FacetCurvatureCache(assembly.components[c].mesh, options.max_normal_tolerance_rad);
        prepared[c] = 1;
      }
      const TriangleExtents& e = ext[c];
      side[s].mesh = &assembly.components[c].mesh;
      for (std::size_t t = 0; t < e.r_min.size(); ++t) {
        if (e.r_max[t] < z.r0 || e.r_min[t] > z.r1 || e.z_max[t] < z.z0 || e.z_min[t] > z.z1) continue;
        side[s].triangles.push_back(static_cast<std::int32_t>(t));
        side[s].span_rad.push_back(std::min(e.span[t], M_PI));
        side[s].r_max.push_back(e.r_max[t]);
        side[s].facet_rad.push_back(curvature[c].angle_rad(static_cast<std::int32_t>(t)));
        side[s].facet_sagitta.push_back(curvature[c].sagitta_abs(static_cast<std::int32_t>(t)));
      }
    }
    const auto& ca = classification.components[in.components[0]];
    const auto& cb = classification.components[in.components[1]];
    const detail::PredicateResult pr = detail::find_contact_pieces(side[0], side[1], params);
    for (const auto& p : pr.pieces) {
      if (ca.faces[ca.triangle_face[p.ta]].cls == SymmetryClass::kAxisymmetric &&
          cb.faces[cb.triangle_face[p.tb]].cls == SymmetryClass::kAxisymmetric)
        continue;
      whole[z.interface].push_back({z.interface, in.components[0], p.ta, p.polygon});
      whole[z.interface].push_back({z.interface, in.components[1], p.tb, p.polygon_b});
    }
    replaced[z.interface] = 1;
  }
  // result.pieces is grouped by ascending interface index: rebuild it in that order.
  std::vector<ContactPiece> out;
  std::size_t k = 0;
  for (std::size_t i = 0; i < result.interfaces.size(); ++i) {
    const std::size_t start = k;
    while (k < result.pieces.size() && result.pieces[k].interface == static_cast<std::int32_t>(i)) ++k;
    if (replaced[i]) {
      for (auto& p : whole[i]) out.push_back(std::move(p));
    } else {
      for (std::size_t j = start; j < k; ++j) out.push_back(std::move(result.pieces[j]));
    }
  }
  result.pieces = std::move(out);
  result.partial_zones.clear();
}

}  // namespace symhex
