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

double distance_to_origin(const Vec2 (&p)[3]) {
  const double s0 = cross(p[1] - p[0], Vec2{0, 0} - p[0]), s1 = cross(p[2] - p[1], Vec2{0, 0} - p[1]),
               s2 = cross(p[0] - p[2], Vec2{0, 0} - p[2]);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0;
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % 3], d = b - a;
    const double l2 = dot(d, d);
    const double t = l2 > 0 ? std::clamp(-dot(a, d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, norm(a + d * t));
  }
  return best;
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
    e.r_min[t] = distance_to_origin(xy);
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

}  // namespace

InterfaceResult find_interfaces(const Assembly& assembly, const ClassifyResult& classification,
                                const MeridianArrangement& arrangement, const InterfaceOptions& options) {
  InterfaceResult result;
  const Tolerance tolerance = make_tolerance(assembly.bbox(), options.tolerance);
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
  std::vector<detail::FacetCurvature> curvature_of(nc);
  auto curvature = [&](std::size_t c) -> const detail::FacetCurvature& {
    if (curvature_of[c].angle_rad.size() != assembly.components[c].mesh.triangles.size())
      curvature_of[c] = detail::measure_facet_curvature(assembly.components[c].mesh, options.max_normal_tolerance_rad);
    return curvature_of[c];
  };
  auto sagitta = [&](std::size_t c, std::int32_t t) {
    const double axial = ext[c].r_max[t] * (1 - std::cos(std::min(ext[c].span[t], M_PI / 2) / 2));
    return std::max(axial, curvature(c).sagitta_abs[t]);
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
        const auto crossings = detail::find_crossings(ma, reaching(i, ext[j].box), mb, reaching(j, ext[i].box), tol);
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
  for (const Zone& z : zones) {
    const auto t_pred = std::chrono::steady_clock::now();
    detail::ContactSide side[2];
    const int comp[2] = {z.a, z.b};
    for (int s = 0; s < 2; ++s) {
      const TriangleExtents& e = ext[comp[s]];
      side[s].mesh = &assembly.components[comp[s]].mesh;
      for (std::size_t t = 0; t < e.r_min.size(); ++t) {
        if (e.r_max[t] < z.r0 || e.r_min[t] > z.r1 || e.z_max[t] < z.z0 || e.z_min[t] > z.z1) continue;
        side[s].triangles.push_back(static_cast<std::int32_t>(t));
        side[s].span_rad.push_back(std::min(e.span[t], M_PI));
        side[s].r_max.push_back(e.r_max[t]);
        side[s].facet_rad.push_back(curvature(comp[s]).angle_rad[t]);
        side[s].facet_sagitta.push_back(curvature(comp[s]).sagitta_abs[t]);
      }
    }
    result.contact_triangles += static_cast<std::int64_t>(side[0].triangles.size() + side[1].triangles.size());
    detail::PredicateParams params;
    params.contact_abs = tol;
    params.min_normal_rad = options.min_normal_tolerance_rad;
    params.max_normal_rad = options.max_normal_tolerance_rad;
    params.min_piece_area = tolerance.floor_abs() * tolerance.floor_abs();
    detail::PredicateResult pr = detail::find_contact_pieces(side[0], side[1], params);
    // Fully axisymmetric face pairs are the meridian's.
    std::vector<detail::RawPiece> pieces;
    for (auto& p : pr.pieces)
      if (!(cls_of(z.a, p.ta) == SymmetryClass::kAxisymmetric && cls_of(z.b, p.tb) == SymmetryClass::kAxisymmetric))
        pieces.push_back(std::move(p));
    // Patches narrower than the contact tolerance are two faces meeting along an edge, seen
    // through different facets (a column's end under a hole of the same radius): the slivers
    // between the two polygons are no contact. Narrow: area below tolerance × the patch's
    // extent (its box diagonal), i.e. a mean width below ~tolerance for a strip, tolerance/π
    // for a ring. Pieces within a tenth of the tolerance are one patch, so a contact whose
    // pieces do not weld exactly is not cut into small patches.
    if (!pieces.empty()) {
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
      if (dropped > 0 || all_narrow) {
        std::vector<detail::RawPiece> kept;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
          const int patch = patches.piece_patch[k];
          if (patch < 0 ? all_narrow : narrow[patch] != 0) {
            if (patch < 0) dropped_area += pieces[k].area;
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
        result.notes.push_back(line);
      }
    }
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
    Interface3D in;
    in.components = {z.a, z.b};
    double total = 0, dev = 0;
    bool exact = true;
    std::map<int, double> face_area[2];
    for (const auto& p : pieces) {
      total += p.area;
      dev = std::max(dev, p.deviation);
      exact = exact && p.exact;
      face_area[0][face_of(z.a, p.ta)] += p.area;
      face_area[1][face_of(z.b, p.tb)] += p.area;
    }
    in.area_predicates = total;
    in.exact = exact;
    in.max_deviation_abs = dev;
    SymmetryClass dominant[2];
    for (int s = 0; s < 2; ++s) {
      const ComponentSymmetry& cs = classification.components[comp[s]];
      int order = 0;
      double best = -1;
      for (const auto& [f, a] : face_area[s]) {
        in.faces[s].push_back(f);
        order = gcd_orders(order, face_order(cs, f, tol));
        if (a > best) { best = a; dominant[s] = cs.faces[f].cls; }
      }
      in.side_orders[s] = order;
    }
    // Paper §4.1 names: a pseudo-axisymmetric side with an order counts as cyclic against a
    // non-axisymmetric-of-revolution neighbour (two discs with hole patterns: cyclic-cyclic).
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
    int n = gcd_orders(in.side_orders[0], in.side_orders[1]);
    in.order = n;
    const int sector_order = std::max(n, 1);
    const double period = 2 * M_PI / sector_order;
    // θ0: the middle of the widest angular gap between the pieces (modulo the period).
    {
      const int bins = 3600;
      std::vector<char> covered(bins, 0);
      const Vec3 o = frame.axis().point;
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
        const int b0 = static_cast<int>(std::floor(a0 / period * bins)), b1 = static_cast<int>(std::ceil((a0 + span) / period * bins));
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
    }
    // The master sector's pieces.
    std::vector<std::vector<Vec3>> master;
    std::set<std::int32_t> master_a, master_b;
    double master_area = 0, mr0 = 1e300, mr1 = -1e300, mz0 = 1e300, mz1 = -1e300;
    const Vec3 o = frame.axis().point;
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
        const detail::NefContact nef = detail::compute_nef_contact(nz);
        in.nef_seconds = nef.seconds;
        in.nef_facets = nef.input_facets;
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
    result.interfaces.push_back(std::move(found[i]));
  }
  return result;
}

}  // namespace symhex
