// decompose_assembly: columns to a fixpoint over the meridian arrangement, the cell graph,
// cells, angular groups, congruent components, residuals (DESIGN.md §2, §3 step 5).
#include "symhex/decompose/decompose_assembly.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "decompose/decompose_detail.h"
#include "detail/distance_to_origin.h"
#include "decompose/plan_transition_bands.h"
#include "decompose/test_mirror_symmetry.h"
#include "symhex/core/error.h"

namespace symhex {

const char* to_string(SimulationIntent intent) { return intent == SimulationIntent::kCoarse ? "coarse" : "fine"; }

const char* to_string(SweepKind kind) {
  switch (kind) {
    case SweepKind::kAxial: return "axial";
    case SweepKind::kRadial: return "radial";
    case SweepKind::kOblique: return "oblique";
  }
  return "?";
}

const char* cell_kind_name(CellKind kind) {
  switch (kind) {
    case CellKind::kRevolve: return "revolve";
    case CellKind::kSector: return "sector";
    case CellKind::kCore: return "core";
    case CellKind::kTransition: return "transition";
    case CellKind::kResidual: return "residual";
  }
  return "?";
}

std::int32_t angular_division_unit(const AngularGroup& group) {
  const std::int32_t m = std::max(1, group.multiplier), lcm = std::max(1, group.lcm);
  const bool core = m % 4 == 0, reflected = (core ? m / 4 : m) % 2 == 0;
  return std::lcm(lcm * (reflected ? 2 : 1), core ? 4 : 1);
}

namespace {

constexpr double kTwoPi = 2 * M_PI;

double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}
double wrap_pi(double a) {  // into (-π, π]
  a = wrap_2pi(a);
  return a > M_PI ? a - kTwoPi : a;
}

/// One cyclic or non-axisymmetric feature: a footprint with its faces' geometry.
struct Feature {
  std::int32_t footprint = -1;
  std::int32_t component = -1;
  std::int32_t order = 1;
  SweepKind sweep = SweepKind::kAxial;
  bool radial_strip = false;            // strip across z (radial) instead of across r
  double strip_lo = 0, strip_hi = 0;    // r (axial-like) or z (radial) range
  double other_lo = 0, other_hi = 0;    // the other coordinate's range of the footprint
  // Angular coverage of the master instance: [theta_lo, theta_lo + theta_width] (absolute).
  double theta_lo = 0, theta_width = kTwoPi;
  // Per facet of the master instance that tells the angular extent: its smallest arc
  // [lo, lo + width] (absolute). A sector cut strictly inside one of them (or a rotation of it
  // by 2π/order) crosses the feature. Empty when the instances are not known.
  std::vector<std::pair<double, double>> facet_arcs;
  std::vector<char> facet_is_cap;  ///< per facet arc: the facet is normal to e_z (z = const)
  std::vector<double> levels;           // transverse feature levels (z axial-like, r radial)
  double note_fold = -1;                // >= 0: its faces' image folds at this radius (below the outline)
  bool twisted = false;
  double drift_rad = 0;
  double dev_axial = 0, dev_radial = 0;
  std::string note;
};

/// A column cap on a face of revolution pierced by the column's features (snap_ragged_caps):
/// the straight line between the arrangement vertices (s0, e0) and (s1, e1) of the face's
/// chains next to the two linking lines, with the face's labels.
struct RaggedCap {
  bool on = false;
  double s0 = 0, e0 = 0, s1 = 0, e1 = 0;
  std::vector<std::array<std::int32_t, 2>> labels;
  double at(double s) const { return s1 > s0 ? e0 + (e1 - e0) * (s - s0) / (s1 - s0) : e0; }
};

struct ColumnBuild {
  std::vector<std::int32_t> features;
  bool radial_strip = false;
  SweepKind sweep = SweepKind::kAxial;
  double strip_lo = 0, strip_hi = 0;
  double ext_lo = 0, ext_hi = 0;
  std::int32_t order = 1;
  std::vector<double> levels;
  /// Side-by-side: free-surface / interface lines along the sweep inside the strip (s values).
  std::vector<double> substrips;
  bool residual = false;
  std::string residual_note;
  std::string note;
  std::set<std::int32_t> components;
  /// Ragged caps (snap_ragged_caps): caps[0] the one at ext_lo, caps[1] at ext_hi.
  std::array<RaggedCap, 2> caps;
  std::int32_t cap_component = -1;
  bool has_ragged_cap() const { return caps[0].on || caps[1].on; }
};

/// Widths of the even-odd region of `loops` across lines u = const (u the coordinate
/// `axis_u`: 0 for r, 1 for z), as the intervals between consecutive vertex coordinates
/// where the width exceeds `threshold_frac` of the largest one; returns [lo, hi].
std::pair<double, double> robust_extent(const std::vector<std::vector<Vec2>>& loops, int axis_u, double threshold_frac) {
  auto U = [&](const Vec2& p) { return axis_u == 0 ? p.x : p.y; };
  auto V = [&](const Vec2& p) { return axis_u == 0 ? p.y : p.x; };
  std::vector<double> ev;
  for (const auto& L : loops)
    for (const Vec2& p : L) ev.push_back(U(p));
  std::sort(ev.begin(), ev.end());
  ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
  if (ev.size() < 2) return {ev.empty() ? 0 : ev[0], ev.empty() ? 0 : ev[0]};
  std::vector<double> width(ev.size() - 1, 0);
  for (std::size_t i = 0; i + 1 < ev.size(); ++i) {
    const double u = 0.5 * (ev[i] + ev[i + 1]);
    std::vector<double> xs;
    for (const auto& L : loops)
      for (std::size_t k = 0, j = L.size() - 1; k < L.size(); j = k++) {
        const double ua = U(L[k]), ub = U(L[j]);
        if ((ua > u) != (ub > u)) xs.push_back(V(L[k]) + (u - ua) * (V(L[j]) - V(L[k])) / (ub - ua));
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) width[i] += xs[k + 1] - xs[k];
  }
  const double wmax = *std::max_element(width.begin(), width.end());
  std::size_t first = width.size(), last = 0;
  for (std::size_t i = 0; i < width.size(); ++i)
    if (width[i] > threshold_frac * wmax) { first = std::min(first, i); last = i; }
  if (first == width.size()) return {ev.front(), ev.back()};
  return {ev[first], ev[last + 1]};
}

/// The distance from the axis to a triangle (the nearest radius on it, not only at its vertices).
double distance_to_axis(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& tri, const CylindricalFrame& frame) {
  Vec2 p[3];
  for (int k = 0; k < 3; ++k) {
    const Cylindrical c = frame.to_cylindrical(mesh.vertices[tri[k]]);
    p[k] = {c.r * std::cos(c.theta), c.r * std::sin(c.theta)};
  }
  return detail::distance_to_origin(p);
}

/// Area-weighted min(|n·v|, |n × v|) of the triangles `tris` not normal to a cylindrical basis
/// direction, for the direction v ⟂ the axis that their normals are most nearly perpendicular to
/// (the smaller eigenvector of the normals' in-plane second moment): small when the walls are
/// parallel to one radial direction (a straight radial hole), whatever its instances' centres.
double deviation_from_best_radial(const TriangleMesh& mesh, const std::vector<std::size_t>& tris, const CylindricalFrame& frame) {
  double sxx = 0, sxy = 0, syy = 0;
  std::vector<std::pair<Vec3, double>> normals;
  for (std::size_t t : tris) {
    const auto& T = mesh.triangles[t];
    const Vec3 a = mesh.vertices[T[0]], b = mesh.vertices[T[1]], c = mesh.vertices[T[2]];
    Vec3 n = cross(b - a, c - a);
    const double A = 0.5 * norm(n);
    if (!(A > 0)) continue;
    n = n / (2 * A);
    const Cylindrical cc = frame.to_cylindrical((a + b + c) / 3.0);
    const Vec3 er = frame.e_x() * std::cos(cc.theta) + frame.e_y() * std::sin(cc.theta);
    const Vec3 et = frame.e_y() * std::cos(cc.theta) - frame.e_x() * std::sin(cc.theta);
    if (std::max({std::abs(dot(n, frame.e_z())), std::abs(dot(n, er)), std::abs(dot(n, et))}) > 0.995) continue;
    const double nx = dot(n, frame.e_x()), ny = dot(n, frame.e_y());
    sxx += A * nx * nx;
    sxy += A * nx * ny;
    syy += A * ny * ny;
    normals.push_back({n, A});
  }
  if (normals.empty()) return 1;
  // The smaller eigenvalue's eigenvector of [[sxx, sxy], [sxy, syy]].
  const double phi = 0.5 * std::atan2(2 * sxy, sxx - syy) + M_PI / 2;
  const Vec3 v = frame.e_x() * std::cos(phi) + frame.e_y() * std::sin(phi);
  double dev = 0, area = 0;
  for (const auto& [n, A] : normals) {
    const double d = std::abs(dot(n, v));
    dev += A * std::min(d, std::sqrt(std::max(0.0, 1 - d * d)));
    area += A;
  }
  return dev / area;
}

/// The area-weighted mean twist rate dθ/dz (rad per model unit) of the master instance's facets
/// (instance <= 0) that are not normal to e_z: θ's gradient on the facet along its direction
/// nearest e_z. 0 on every facet of a wall parallel to the axis, whatever the tessellation.
double master_twist_rate(const TriangleMesh& mesh, const std::vector<std::size_t>& tris, const ComponentSymmetry& cs,
                         const CylindricalFrame& frame) {
  double sum = 0, area = 0;
  for (std::size_t t : tris) {
    const std::int32_t f = cs.triangle_face[t];
    if (f < 0 || f >= static_cast<std::int32_t>(cs.faces.size()) || cs.faces[f].instance > 0) continue;
    const auto& T = mesh.triangles[t];
    const Vec3 p0 = mesh.vertices[T[0]], e1 = mesh.vertices[T[1]] - p0, e2 = mesh.vertices[T[2]] - p0;
    Vec3 n = cross(e1, e2);
    const double A = 0.5 * norm(n);
    if (!(A > 0)) continue;
    n = n / (2 * A);
    const double nz = dot(n, frame.e_z());
    if (std::abs(nz) > 0.995) continue;  // a cap: no direction along z on it
    double th[3];
    for (int k = 0; k < 3; ++k) th[k] = frame.to_cylindrical(mesh.vertices[T[k]]).theta;
    const double d1 = wrap_pi(th[1] - th[0]), d2 = wrap_pi(th[2] - th[0]);
    // g = a e1 + b e2 with g·e1 = d1, g·e2 = d2.
    const double g11 = dot(e1, e1), g12 = dot(e1, e2), g22 = dot(e2, e2), det = g11 * g22 - g12 * g12;
    if (!(det > 0)) continue;
    const double a = (d1 * g22 - d2 * g12) / det, b = (d2 * g11 - d1 * g12) / det;
    const Vec3 g = e1 * a + e2 * b, d = frame.e_z() - n * nz;  // d: e_z in the facet's plane, |d|² = 1 - nz²
    sum += A * dot(g, d) / (1 - nz * nz);
    area += A;
  }
  return area > 0 ? sum / area : 0;
}

/// The smallest arc [lo, lo + width] holding every angle (radians).
std::pair<double, double> covering_arc(std::vector<double> th) {
  if (th.empty()) return {0, kTwoPi};
  for (double& t : th) t = wrap_2pi(t);
  std::sort(th.begin(), th.end());
  double best_gap = -1;
  std::size_t at = 0;
  for (std::size_t i = 0; i < th.size(); ++i) {
    const double next = i + 1 < th.size() ? th[i + 1] : th[0] + kTwoPi;
    if (next - th[i] > best_gap) { best_gap = next - th[i]; at = i; }
  }
  const double lo = at + 1 < th.size() ? th[at + 1] : th[0];
  return {lo, kTwoPi - best_gap};
}

/// Faces whose (r, z) image lies on the footprint's outline (flat blind-hole bottoms and
/// counterbore steps: their triangles' images are segments on the outline, so the footprint
/// does not list them) are added to `faces` when they belong to a cyclic group of the
/// footprint's faces and lie within its (r, z) box: they give the feature's levels.
void add_group_faces_on_outline(const Footprint& fp, const ComponentSymmetry& cs, const TriangleMesh& mesh,
                                const CylindricalFrame& frame, double tol_abs, std::set<std::int32_t>& faces) {
  std::set<int> groups;
  for (auto f : faces)
    if (f >= 0 && f < static_cast<std::int32_t>(cs.faces.size()) && cs.faces[f].group >= 0) groups.insert(cs.faces[f].group);
  if (groups.empty()) return;
  double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (const auto& L : fp.loops)
    for (const Vec2& p : L) { r0 = std::min(r0, p.x); r1 = std::max(r1, p.x); z0 = std::min(z0, p.y); z1 = std::max(z1, p.y); }
  std::map<std::int32_t, bool> inside;  // candidate face -> every vertex inside the box so far
  for (std::size_t t = 0; t < mesh.triangles.size() && t < cs.triangle_face.size(); ++t) {
    const std::int32_t f = cs.triangle_face[t];
    if (faces.count(f) || f < 0 || f >= static_cast<std::int32_t>(cs.faces.size()) || !groups.count(cs.faces[f].group)) continue;
    bool in = true;
    for (int k = 0; k < 3; ++k) {
      const Cylindrical c = frame.to_cylindrical(mesh.vertices[mesh.triangles[t][k]]);
      in = in && c.r >= r0 - tol_abs && c.r <= r1 + tol_abs && c.z >= z0 - tol_abs && c.z <= z1 + tol_abs;
    }
    auto it = inside.find(f);
    if (it == inside.end()) inside[f] = in;
    else it->second = it->second && in;
  }
  for (const auto& [f, in] : inside)
    if (in) faces.insert(f);
}

}  // namespace

namespace {

// One decomposition pass; `bands` (coarse intent) are inserted as transition cells.
// `cut_lines` (per footprint, when given): sub-strip lines where the first pass's sector cut
// crossed from material into void inside the column (find_cut_crossings).
Emr decompose_pass(const Assembly& assembly, const ClassifyResult& cls, const MeridianArrangement& arr,
                   const DecomposeOptions& options, const ProgressFn& progress, const std::vector<detail::BandPlan>& bands,
                   const std::map<std::int32_t, std::vector<double>>* cut_lines = nullptr) {
  if (cls.components.size() != assembly.components.size())
    throw InternalError("decompose_assembly: one classified component per assembly component expected");
  const Tolerance tol = make_axis_tolerance(assembly, cls.axis, options.tolerance);
  const CylindricalFrame frame(cls.axis);
  const double L = tol.diagonal();
  const double eps = std::max(tol.floor_abs() * 10, 1e-9 * L);
  Emr emr;
  emr.axis = cls.axis;
  emr.intent = options.intent;
  emr.variant = options.variant;
  const double H = options.size_abs > 0 ? options.size_abs : L / 40.0;
  emr.size_abs = H;
  if (progress) progress("decompose", 0.0);
  const std::size_t nc = assembly.components.size();

  // Congruent members other than the master: their material is the master's rotation.
  std::vector<std::int32_t> master_of(nc);
  std::iota(master_of.begin(), master_of.end(), 0);
  for (const auto& s : cls.congruent) {
    Emr::Congruent c;
    c.master = s.master;
    for (std::size_t k = 0; k < s.members.size(); ++k) {
      c.members.push_back(s.members[k]);
      c.rotations_rad.push_back(k < s.rotations.size() ? s.rotations[k] : 0.0);
      master_of[s.members[k]] = s.master;
    }
    emr.congruent.push_back(c);
  }

  // Material regions of the meridian arrangement (points), their component.
  const std::size_t nr = arr.regions.size();
  std::vector<std::vector<std::vector<Vec2>>> rloops(nr);
  std::vector<std::int32_t> rcomp(nr, -1);
  std::vector<BBox> rbox(nr);
  std::vector<char> rtouch(nr, 0), rfoot_only(nr, 0);
  for (std::size_t r = 0; r < nr; ++r) {
    const auto& R = arr.regions[r];
    std::int32_t comp = R.component;
    if (comp < 0 && !R.footprints.empty()) {  // overlapping footprints of congruent components
      std::set<std::int32_t> masters;
      for (auto f : R.footprints) masters.insert(master_of[arr.footprints[f].component]);
      if (masters.size() == 1) comp = *masters.begin();
    }
    if (comp >= 0) comp = master_of[comp];
    rcomp[r] = comp;
    for (const auto& Lp : R.loops) {
      std::vector<Vec2> pts;
      for (auto v : Lp) {
        pts.push_back(arr.vertices[v]);
        rbox[r].extend({arr.vertices[v].x, arr.vertices[v].y, 0});
        if (arr.vertices[v].x == 0.0) rtouch[r] = 1;
      }
      rloops[r].push_back(pts);
    }
    rfoot_only[r] = !R.footprints.empty();
  }
  auto region_at = [&](const Vec2& p) -> std::int32_t {
    std::int32_t best = -1;
    for (std::size_t r = 0; r < nr; ++r) {
      if (rcomp[r] < 0) continue;
      const BBox& b = rbox[r];
      if (p.x < b.min.x || p.x > b.max.x || p.y < b.min.y || p.y > b.max.y) continue;
      if (detail::point_in_loops(rloops[r], p)) { best = static_cast<std::int32_t>(r); break; }
    }
    return best;
  };
  // Material intervals along a line u = const (axis_u 0: vertical line r = u, intervals in z;
  // 1: horizontal line z = u, intervals in r), merged across components.
  auto material_intervals = [&](int axis_u, double u) {
    std::vector<double> xs;
    for (const auto& e : arr.edges) {
      const Vec2 a = arr.vertices[e.vertices[0]], b = arr.vertices[e.vertices[1]];
      const double ua = axis_u == 0 ? a.x : a.y, ub = axis_u == 0 ? b.x : b.y;
      const double va = axis_u == 0 ? a.y : a.x, vb = axis_u == 0 ? b.y : b.x;
      if ((ua > u) != (ub > u)) xs.push_back(va + (u - ua) * (vb - va) / (ub - ua));
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const double v = 0.5 * (xs[i] + xs[i + 1]);
      const Vec2 p = axis_u == 0 ? Vec2{u, v} : Vec2{v, u};
      if (region_at(p) < 0) continue;
      if (!out.empty() && std::abs(out.back().second - xs[i]) <= eps) out.back().second = xs[i + 1];
      else out.push_back({xs[i], xs[i + 1]});
    }
    return out;
  };

  // ---- features -------------------------------------------------------------------------------
  // Footprints of one component that share a face are one feature: a face's image is one
  // region, and the outline footprints split it where it folds (a cross hole's wall through the
  // axis: its triangles span r 0-10 but their vertices lie at r 10, so its outline is 15 slivers
  // at the rims). Grouped in footprint order; the group's faces and loops are pooled.
  std::vector<std::int32_t> fp_group(arr.footprints.size());
  std::iota(fp_group.begin(), fp_group.end(), 0);
  {
    std::function<std::int32_t(std::int32_t)> root = [&](std::int32_t x) { return fp_group[x] == x ? x : fp_group[x] = root(fp_group[x]); };
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> first_with_face;  // (component, face) -> footprint
    for (std::size_t f = 0; f < arr.footprints.size(); ++f)
      for (auto face : arr.footprints[f].faces) {
        auto [it, fresh] = first_with_face.emplace(std::make_pair(arr.footprints[f].component, face), static_cast<std::int32_t>(f));
        if (fresh) continue;
        const std::int32_t a = root(it->second), b = root(static_cast<std::int32_t>(f));
        if (a != b) fp_group[std::max(a, b)] = std::min(a, b);
      }
    for (std::size_t f = 0; f < fp_group.size(); ++f) fp_group[f] = root(static_cast<std::int32_t>(f));
  }
  std::vector<Feature> features;
  std::vector<std::vector<std::int32_t>> feature_footprints;  // every footprint of a feature (grouped ones)
  for (std::size_t f = 0; f < arr.footprints.size(); ++f) {
    if (fp_group[f] != static_cast<std::int32_t>(f)) continue;  // pooled into its group's first footprint
    Footprint fp = arr.footprints[f];
    if (fp.component < 0 || master_of[fp.component] != fp.component) continue;  // congruent member: the master's rotation
    std::vector<std::int32_t> group_fps{static_cast<std::int32_t>(f)};
    for (std::size_t o = f + 1; o < arr.footprints.size(); ++o)
      if (fp_group[o] == static_cast<std::int32_t>(f)) {
        group_fps.push_back(static_cast<std::int32_t>(o));
        const Footprint& other = arr.footprints[o];
        fp.faces.insert(fp.faces.end(), other.faces.begin(), other.faces.end());
        fp.loops.insert(fp.loops.end(), other.loops.begin(), other.loops.end());
        fp.order = std::gcd(std::max(1, fp.order), std::max(1, other.order));
      }
    std::sort(fp.faces.begin(), fp.faces.end());
    fp.faces.erase(std::unique(fp.faces.begin(), fp.faces.end()), fp.faces.end());
    Feature ft;
    ft.footprint = static_cast<std::int32_t>(f);
    ft.component = fp.component;
    ft.order = std::max(1, fp.order);
    const ComponentSymmetry& cs = cls.components[fp.component];
    const TriangleMesh& mesh = assembly.components[fp.component].mesh;
    std::set<std::int32_t> faces(fp.faces.begin(), fp.faces.end());
    add_group_faces_on_outline(fp, cs, mesh, frame, tol.contact_abs(), faces);
    // Normal deviations and the master instance's angles.
    double area = 0, dev_z = 0, dev_c = 0, mean_z = 0, mean_c = 0;
    std::vector<double> master_theta;
    struct Sample { double z, r, theta, w; };
    std::vector<Sample> samples;
    std::map<std::int32_t, std::pair<double, double>> face_dir;  // face -> area-weighted (cos, sin) of centroid θ
    std::vector<std::size_t> tris;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (faces.count(cs.triangle_face[t])) tris.push_back(t);
    for (std::size_t t : tris) {
      const auto& T = mesh.triangles[t];
      const Vec3 a = mesh.vertices[T[0]], b = mesh.vertices[T[1]], c = mesh.vertices[T[2]];
      const Vec3 n = cross(b - a, c - a);
      const double A = 0.5 * norm(n);
      const Cylindrical cc = frame.to_cylindrical((a + b + c) / 3.0);
      auto& d = face_dir[cs.triangle_face[t]];
      d.first += A * std::cos(cc.theta);
      d.second += A * std::sin(cc.theta);
    }
    for (std::size_t t : tris) {
      const auto& T = mesh.triangles[t];
      const Vec3 a = mesh.vertices[T[0]], b = mesh.vertices[T[1]], c = mesh.vertices[T[2]];
      Vec3 n = cross(b - a, c - a);
      const double A = 0.5 * norm(n);
      if (!(A > 0)) continue;
      n = n / (2 * A);
      const auto& d = face_dir[cs.triangle_face[t]];
      const double phi = std::atan2(d.second, d.first);
      const Vec3 ec = frame.e_x() * std::cos(phi) + frame.e_y() * std::sin(phi);
      const double nz = std::abs(dot(n, frame.e_z())), ncn = std::abs(dot(n, ec));
      // Facets normal to a cylindrical basis direction (r = const, z = const, θ = const
      // faces) suit every sweep: only the others tell the sweep direction.
      const Cylindrical cc0 = frame.to_cylindrical((a + b + c) / 3.0);
      const Vec3 er = frame.e_x() * std::cos(cc0.theta) + frame.e_y() * std::sin(cc0.theta);
      const Vec3 et = frame.e_y() * std::cos(cc0.theta) - frame.e_x() * std::sin(cc0.theta);
      const double nb = std::max({nz, std::abs(dot(n, er)), std::abs(dot(n, et))});
      if (nb > 0.995) {
        const int f_id0 = cs.triangle_face[t];
        // r = const facets (a bore or rim cut by the feature) do not tell its angular extent.
        if (f_id0 < static_cast<int>(cs.faces.size()) && cs.faces[f_id0].instance <= 0 && std::abs(dot(n, er)) <= 0.995) {
          std::vector<double> th3;
          for (int k = 0; k < 3; ++k) th3.push_back(frame.to_cylindrical(mesh.vertices[T[k]]).theta);
          master_theta.insert(master_theta.end(), th3.begin(), th3.end());
          ft.facet_arcs.push_back(covering_arc(th3));
          ft.facet_is_cap.push_back(nz > 0.995);
          samples.push_back({cc0.z, cc0.r, cc0.theta, A});
        }
        continue;
      }
      dev_z += A * std::min(nz, std::sqrt(std::max(0.0, 1 - nz * nz)));
      dev_c += A * std::min(ncn, std::sqrt(std::max(0.0, 1 - ncn * ncn)));
      mean_z += A * nz;
      mean_c += A * ncn;
      area += A;
      const int f_id = cs.triangle_face[t];
      const bool master = f_id < static_cast<int>(cs.faces.size()) && cs.faces[f_id].instance <= 0;
      if (master) {
        std::vector<double> th3;
        for (int k = 0; k < 3; ++k) th3.push_back(frame.to_cylindrical(mesh.vertices[T[k]]).theta);
        master_theta.insert(master_theta.end(), th3.begin(), th3.end());
        ft.facet_arcs.push_back(covering_arc(th3));
        ft.facet_is_cap.push_back(0);
        const Cylindrical cc = frame.to_cylindrical((a + b + c) / 3.0);
        samples.push_back({cc.z, cc.r, cc.theta, A});
      }
    }
    if (area > 0) { dev_z /= area; dev_c /= area; mean_z /= area; mean_c /= area; }
    ft.dev_axial = dev_z;
    ft.dev_radial = dev_c;
    const double straight = 0.1;  // area-weighted min(|n·e|, |n × e|): walls parallel or perpendicular
    if (dev_z <= straight) { ft.sweep = SweepKind::kAxial; ft.radial_strip = false; }
    else if (dev_c <= straight) { ft.sweep = SweepKind::kRadial; ft.radial_strip = true; }
    else if (const double dev_h = deviation_from_best_radial(mesh, tris, frame); dev_h <= straight) {
      // A radial hole through the axis: its C2 instances may be the halves on either side of a
      // plane along the hole, whose centre direction is across it; its walls are parallel to
      // one direction ⟂ the axis all the same.
      ft.sweep = SweepKind::kRadial;
      ft.radial_strip = true;
      ft.dev_radial = dev_h;
    } else { ft.sweep = SweepKind::kOblique; ft.radial_strip = mean_z > mean_c; }
    // Strip and extent from the footprint (robust to zero-width slivers).
    const auto se = robust_extent(fp.loops, ft.radial_strip ? 1 : 0, 0.02);
    ft.strip_lo = se.first;
    ft.strip_hi = se.second;
    const auto oe = robust_extent(fp.loops, ft.radial_strip ? 0 : 1, 0.02);
    ft.other_lo = oe.first;
    ft.other_hi = oe.second;
    // A face through the axis (a cross hole's wall) folds its image there, beyond its outline
    // footprint: the feature reaches down to r = 0. Only through the axis: every chord facet
    // passes nearer the axis than its vertices (laufrad's blades by 4 at r 480), which the
    // outline already accounts for.
    {
      double r_fold = 1e300;
      for (std::size_t t : tris) r_fold = std::min(r_fold, distance_to_axis(mesh, mesh.triangles[t], frame));
      double& r_lo = ft.radial_strip ? ft.other_lo : ft.strip_lo;
      if (r_fold <= tol.contact_abs() && r_lo > tol.contact_abs()) {
        ft.note_fold = r_fold;
        r_lo = 0;
      }
    }
    // Angular coverage: the smallest arc over the master instance (all triangles when the
    // instances are not known).
    if (master_theta.empty())  // (facet_arcs stay empty: no crossing test for this feature)
      for (std::size_t t : tris)
        for (int k = 0; k < 3; ++k) master_theta.push_back(frame.to_cylindrical(mesh.vertices[mesh.triangles[t][k]]).theta);
    const auto arc = covering_arc(master_theta);
    ft.theta_lo = arc.first;
    ft.theta_width = arc.second;
    if (ft.order >= 2 && ft.theta_width >= kTwoPi / ft.order - 1e-9) ft.theta_width = kTwoPi / ft.order;
    // Twist: the master instance's angular position along the sweep direction.
    if (!samples.empty()) {
      double lo = 1e300, hi = -1e300;
      for (const auto& s : samples) { const double u = ft.radial_strip ? s.r : s.z; lo = std::min(lo, u); hi = std::max(hi, u); }
      const double mid = 0.5 * (lo + hi), centre = arc.first + 0.5 * arc.second;
      double s0 = 0, c0 = 0, s1 = 0, c1 = 0, r_mean = 0, wsum = 0;
      for (const auto& s : samples) {
        const double u = ft.radial_strip ? s.r : s.z, d = wrap_pi(s.theta - centre);
        if (u < mid) { s0 += s.w * std::sin(d); c0 += s.w * std::cos(d); }
        else { s1 += s.w * std::sin(d); c1 += s.w * std::cos(d); }
        r_mean += s.w * s.r;
        wsum += s.w;
      }
      r_mean /= std::max(wsum, 1e-300);
      if ((c0 != 0 || s0 != 0) && (c1 != 0 || s1 != 0)) {
        ft.drift_rad = std::abs(wrap_pi(std::atan2(s1, c1) - std::atan2(s0, c0)));
        if (ft.sweep == SweepKind::kAxial && ft.order >= 2) {
          // Axial patterns: the walls' own twist rate dθ/dz over the feature's length (master_twist_rate).
          // The mean angle of the upper half against the lower half's is the tessellation's as
          // much as the feature's: a straight slot's walls on a 97-facet rim, split into a few
          // large triangles each, weigh the two walls differently in each half (drift 9.3 deg
          // on a 30 deg instance); a wall parallel to the axis has dθ/dz = 0 on every facet.
          // Order 1 keeps the halves' drift for now: kurbelwelle's pins (straight, drift 6.5
          // deg by the halves) would become sector cells that the column mesher has not met.
          const double rate = master_twist_rate(mesh, tris, cs, frame);
          ft.drift_rad = std::abs(rate) * std::max(0.0, ft.other_hi - ft.other_lo);
        }
        ft.twisted = ft.drift_rad > 0.05 * std::max(ft.theta_width, 1e-6) && ft.drift_rad * r_mean > tol.contact_abs();
      }
    }
    // Feature levels: faces flat across the sweep direction (z = const for axial-like).
    std::map<std::int32_t, std::pair<double, double>> face_range;
    for (std::size_t t : tris)
      for (int k = 0; k < 3; ++k) {
        const Cylindrical c = frame.to_cylindrical(mesh.vertices[mesh.triangles[t][k]]);
        const double u = ft.radial_strip ? c.r : c.z;
        auto it = face_range.find(cs.triangle_face[t]);
        if (it == face_range.end()) face_range[cs.triangle_face[t]] = {u, u};
        else { it->second.first = std::min(it->second.first, u); it->second.second = std::max(it->second.second, u); }
      }
    const double flat = std::max(tol.contact_abs(), 1e-4 * (ft.other_hi - ft.other_lo));
    for (const auto& [fid, rg] : face_range)
      if (rg.second - rg.first <= flat) ft.levels.push_back(0.5 * (rg.first + rg.second));
    std::sort(ft.levels.begin(), ft.levels.end());
    std::ostringstream note;
    note << "footprint " << f << " (" << assembly.components[fp.component].name << ", C" << ft.order << "): "
         << to_string(ft.sweep) << " (area-weighted deviation from e_z " << dev_z << ", from the centre direction " << dev_c
         << ")";
    if (ft.note_fold >= 0) note << ", its faces' image folds at r " << ft.note_fold << " below its outline";
    if (group_fps.size() > 1) note << ", " << group_fps.size() << " footprints sharing its faces";
    ft.note = note.str();
    features.push_back(ft);
    feature_footprints.push_back(group_fps);
  }

  // ---- columns to a fixpoint --------------------------------------------------------------------
  auto extent_of = [&](ColumnBuild& c, double centre) {
    const double w = c.strip_hi - c.strip_lo;
    double lo = 1e300, hi = -1e300;
    for (double frac : {0.02, 0.25, 0.5, 0.75, 0.98}) {
      const double u = c.strip_lo + frac * w;
      for (const auto& iv : material_intervals(c.radial_strip ? 1 : 0, u))
        if (iv.first <= centre + eps && iv.second >= centre - eps) { lo = std::min(lo, iv.first); hi = std::max(hi, iv.second); }
    }
    if (lo > hi) return false;
    c.ext_lo = lo;
    c.ext_hi = hi;
    return true;
  };
  // Widens a column's strip by a margin into material on both sides, so that its features lie
  // strictly inside the cross-section (a feature tangent to a linking side cannot be meshed):
  // margin max(H/2, 10 % of the strip width), never past the end of material on the line
  // through the feature's centre, and snapped onto an arrangement vertex coordinate within
  // H/4 near the column (no sliver against a nearby edge). Lines at the end of material stay
  // there (that linking side is then free surface).
  // `neighbours`: the (unwidened) columns beside it: its strip stops halfway to theirs when
  // that leaves H/2 of clearance (both then share that linking line exactly), so features of
  // different orders keep their own columns instead of merging into one of order gcd.
  auto widen_strip = [&](ColumnBuild& c, double centre, const std::vector<ColumnBuild>& neighbours) {
    const double width = c.strip_hi - c.strip_lo;
    // Radial strips (ports through a wall) get a whole H: the cross-section's quads between the
    // port and a linking side are then not squeezed (half an H left slivers round the port).
    const double margin = std::max((c.radial_strip ? 1.0 : 0.5) * H, 0.1 * width);
    double lim_lo = c.strip_lo, lim_hi = c.strip_hi;
    for (const auto& iv : material_intervals(c.radial_strip ? 0 : 1, centre))
      if (iv.first <= c.strip_lo + eps && iv.second >= c.strip_hi - eps) { lim_lo = iv.first; lim_hi = iv.second; }
    if (!c.radial_strip) lim_lo = std::max(lim_lo, 0.5 * c.strip_lo);  // never onto the axis
    bool half_lo = false, half_hi = false;
    for (const ColumnBuild& o : neighbours) {
      if (o.radial_strip != c.radial_strip) continue;
      if (std::min(o.ext_hi, c.ext_hi) - std::max(o.ext_lo, c.ext_lo) <= eps) continue;  // not beside it
      // Only when the half gap leaves H/2 of clearance; nearer features merge (one column of
      // order gcd: a thinner strip squeezes the cross-section's quads round the features).
      if (o.strip_lo >= c.strip_hi - eps) {
        const double mid = 0.5 * (c.strip_hi + o.strip_lo);
        if (mid < lim_hi && mid - c.strip_hi >= 0.5 * H) { lim_hi = mid; half_hi = true; }
      } else if (o.strip_hi <= c.strip_lo + eps) {
        const double mid = 0.5 * (o.strip_hi + c.strip_lo);
        if (mid > lim_lo && c.strip_lo - mid >= 0.5 * H) { lim_lo = mid; half_lo = true; }
      }
    }
    const double snap_d = 0.25 * H;
    auto snap_to_vertex = [&](double v, double keep_out_lo, double keep_out_hi) {
      double best = v, bd = snap_d;
      for (const Vec2& p : arr.vertices) {
        const double s = c.radial_strip ? p.y : p.x, e = c.radial_strip ? p.x : p.y;
        if (e < c.ext_lo - snap_d || e > c.ext_hi + snap_d) continue;  // vertices near the column only
        if (s > keep_out_lo - eps && s < keep_out_hi + eps) continue;
        const double d = std::abs(s - v);
        if (d < bd) { bd = d; best = s; }
      }
      return best;
    };
    double lo = std::max(lim_lo, c.strip_lo - margin), hi = std::min(lim_hi, c.strip_hi + margin);
    if (lo > lim_lo + eps || !half_lo) lo = std::max(lim_lo, snap_to_vertex(lo, c.strip_lo, 1e300));
    if (hi < lim_hi - eps || !half_hi) hi = std::min(lim_hi, snap_to_vertex(hi, -1e300, c.strip_hi));
    c.strip_lo = std::min(lo, c.strip_lo);
    c.strip_hi = std::max(hi, c.strip_hi);
  };
  std::vector<ColumnBuild> cols;
  std::vector<double> centres;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const Feature& ft = features[i];
    ColumnBuild c;
    c.features = {static_cast<std::int32_t>(i)};
    c.radial_strip = ft.radial_strip;
    c.sweep = ft.sweep;
    c.strip_lo = ft.strip_lo;
    c.strip_hi = ft.strip_hi;
    c.order = ft.order;
    const double centre = 0.5 * (ft.other_lo + ft.other_hi);
    if (!extent_of(c, centre)) { c.ext_lo = ft.other_lo; c.ext_hi = ft.other_hi; }
    cols.push_back(c);
    centres.push_back(centre);
  }
  // Does a free-surface or interface edge of the arrangement pass through the inside of the
  // column's (r, z) box? Then its segments would not be four-sided (material beside void).
  // `lines` (when given) gets the s value of every crossing edge that runs along the sweep at
  // constant s (within the contact tolerance); `straight` is cleared when one does not.
  auto crosses_labelled_edge = [&](const ColumnBuild& c, std::vector<double>* lines = nullptr, bool* straight = nullptr) {
    const double t = std::max(eps, tol.contact_abs());
    bool crossed = false;
    const double s0 = c.strip_lo + t, s1 = c.strip_hi - t, e0 = c.ext_lo + t, e1 = c.ext_hi - t;
    if (!(s0 < s1 && e0 < e1)) return false;
    for (const auto& e : arr.edges) {
      if (e.labels.empty()) continue;
      const Vec2 a = arr.vertices[e.vertices[0]], b = arr.vertices[e.vertices[1]];
      // Liang-Barsky clip of a -> b against the open box.
      double u0 = 0, u1 = 1;
      const double sa = c.radial_strip ? a.y : a.x, ea = c.radial_strip ? a.x : a.y;
      const double ds = (c.radial_strip ? b.y : b.x) - sa, de = (c.radial_strip ? b.x : b.y) - ea;
      if (std::abs(de) <= t) continue;  // across the sweep: a transverse side (interface, level)
      bool out = false;
      for (const auto& [p, q] : {std::pair<double, double>{-ds, sa - s0}, {ds, s1 - sa}, {-de, ea - e0}, {de, e1 - ea}}) {
        if (p == 0) { if (q <= 0) out = true; continue; }
        const double r = q / p;
        if (p < 0) u0 = std::max(u0, r);
        else u1 = std::min(u1, r);
      }
      if (!out && u0 < u1) {
        crossed = true;
        if (!lines) return true;
        if (std::abs(ds) <= t) lines->push_back(sa);
        else if (straight) *straight = false;
      }
    }
    return crossed;
  };
  // Side-by-side columns: the extent is the union of the material intervals on lines inside
  // every sub-strip that overlap the feature's own extent [lo, hi].
  auto extent_union = [&](ColumnBuild& c, double lo, double hi) {
    std::vector<double> edges{c.strip_lo};
    edges.insert(edges.end(), c.substrips.begin(), c.substrips.end());
    edges.push_back(c.strip_hi);
    double e0 = lo, e1 = hi;
    for (std::size_t k = 0; k + 1 < edges.size(); ++k)
      for (double frac : {0.1, 0.5, 0.9}) {
        const double u = edges[k] + frac * (edges[k + 1] - edges[k]);
        for (const auto& iv : material_intervals(c.radial_strip ? 1 : 0, u))
          if (iv.first < hi - eps && iv.second > lo + eps) { e0 = std::min(e0, iv.first); e1 = std::max(e1, iv.second); }
      }
    c.ext_lo = e0;
    c.ext_hi = e1;
  };
  {
    const std::vector<ColumnBuild> raw = cols;
    for (std::size_t i = 0; i < cols.size(); ++i) {
      std::vector<ColumnBuild> others;
      for (std::size_t j = 0; j < raw.size(); ++j)
        if (j != i) others.push_back(raw[j]);
      widen_strip(cols[i], centres[i], others);
      if (!extent_of(cols[i], centres[i])) { cols[i].ext_lo = raw[i].ext_lo; cols[i].ext_hi = raw[i].ext_hi; }
      std::vector<double> lines;
      bool straight = true;
      if (crosses_labelled_edge(cols[i], &lines, &straight)) {
        // Free surfaces or interfaces along the sweep inside the widened strip (material beside
        // void: the hub's pads meeting the ring, lugs, rim slots): when they all run at constant
        // s, they split the column into sub-strips (segments side by side); else the column
        // is kept as it was.
        std::sort(lines.begin(), lines.end());
        std::vector<double> sub;
        const double lt = std::max(eps, tol.contact_abs());
        for (double l : lines)
          if ((sub.empty() || l - sub.back() > lt) && l > cols[i].strip_lo + lt && l < cols[i].strip_hi - lt) sub.push_back(l);
        // A vertex near a sub-strip line but off it (a faceted surface united with a box: the
        // lugs' r 29.995 beside r = 30) would leave sliver pieces: not split.
        for (const Vec2& v : arr.vertices) {
          const double vs = cols[i].radial_strip ? v.y : v.x, ve = cols[i].radial_strip ? v.x : v.y;
          if (ve < cols[i].ext_lo - lt || ve > cols[i].ext_hi + lt) continue;
          for (double l : sub)
            if (std::abs(vs - l) > lt && std::abs(vs - l) < 0.25 * H) straight = false;
        }
        // Radial strips are not split yet (engine5's port column: not four-sided pieces).
        if (straight && !sub.empty() && !cols[i].radial_strip) {
          cols[i].substrips = sub;
          extent_union(cols[i], raw[i].ext_lo, raw[i].ext_hi);
          cols[i].note += "side-by-side segments (" + std::to_string(sub.size() + 1) + " sub-strips: free surfaces or interfaces run along the sweep); ";
        } else {
          cols[i] = raw[i];  // widening would put material beside void in the column: kept as it was
          cols[i].note += "strip not widened (a free surface or interface would pass through the column); ";
        }
      }
      // The first pass's sector cut crossed from material into void inside the strip (teeth
      // reaching a free tip circle, cut in a gap: the root circle): the crossing is a sub-strip
      // line, so every layer has a node where the section's walls meet the periodic sides.
      if (cut_lines && !cols[i].radial_strip) {
        const double lt = std::max(eps, tol.contact_abs());
        std::vector<double> add;
        for (auto fi : cols[i].features)
          if (const auto it = cut_lines->find(features[fi].footprint); it != cut_lines->end())
            for (double l : it->second) {
              bool known = !(l > cols[i].strip_lo + lt && l < cols[i].strip_hi - lt);
              for (double o : cols[i].substrips) known = known || std::abs(o - l) <= lt;
              for (double o : add) known = known || std::abs(o - l) <= lt;
              if (!known) add.push_back(l);
            }
        if (!add.empty()) {
          std::ostringstream n;
          n << "the sector cut runs through void beyond r";
          for (double l : add) n << " " << l;
          n << " (a gap reaching the free side): sub-strip line(s) there; ";
          cols[i].substrips.insert(cols[i].substrips.end(), add.begin(), add.end());
          std::sort(cols[i].substrips.begin(), cols[i].substrips.end());
          // The material between a strip line widened into material and the nearest cut line is
          // a ring the layers cross against the line's free nodes: at least H thick (H/2 left one
          // skewed row: the spur gear's ring at H = 1, 33 % >= 0.5), never past the material on
          // the centre line, snapped onto an arrangement vertex within H/4, not into another column.
          ColumnBuild w = cols[i];
          double mlo = w.strip_lo, mhi = w.strip_hi;
          for (const auto& iv : material_intervals(1, centres[i]))
            if (iv.first <= w.strip_lo + eps && iv.second >= w.strip_hi - eps) { mlo = iv.first; mhi = iv.second; }
          auto snap_near = [&](double v, double keep_lo, double keep_hi) {
            double best = v, bd = 0.25 * H;
            for (const Vec2& p : arr.vertices) {
              if (p.y < w.ext_lo - 0.25 * H || p.y > w.ext_hi + 0.25 * H || (p.x > keep_lo && p.x < keep_hi)) continue;
              if (std::abs(p.x - v) < bd) { bd = std::abs(p.x - v); best = p.x; }
            }
            return best;
          };
          const double l_lo = w.substrips.front(), l_hi = w.substrips.back();
          if (l_lo - w.strip_lo < H && w.strip_lo > mlo + eps)
            w.strip_lo = std::max({mlo, 0.5 * w.strip_lo, snap_near(l_lo - H, l_lo - 0.5 * H, 1e300)});
          if (w.strip_hi - l_hi < H && w.strip_hi < mhi - eps)
            w.strip_hi = std::min(mhi, snap_near(l_hi + H, -1e300, l_hi + 0.5 * H));
          bool clear = true;
          for (std::size_t j = 0; j < cols.size(); ++j) {
            if (j == i) continue;
            const ColumnBuild& o = j < i ? cols[j] : raw[j];
            if (o.radial_strip || std::min(o.ext_hi, w.ext_hi) - std::max(o.ext_lo, w.ext_lo) <= eps) continue;
            if (std::min(o.strip_hi, w.strip_hi) - std::max(o.strip_lo, w.strip_lo) > -0.5 * H) clear = false;
          }
          if (clear && (w.strip_lo != cols[i].strip_lo || w.strip_hi != cols[i].strip_hi)) {
            n << "strip widened to r " << w.strip_lo << " - " << w.strip_hi << " (H beyond the cut lines); ";
            cols[i].strip_lo = w.strip_lo;
            cols[i].strip_hi = w.strip_hi;
          }
          extent_union(cols[i], raw[i].ext_lo, raw[i].ext_hi);
          cols[i].note += n.str();
        }
      }
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < cols.size() && !changed; ++i)
      for (std::size_t j = i + 1; j < cols.size() && !changed; ++j) {
        ColumnBuild &a = cols[i], &b = cols[j];
        // Overlap of the (r, z) boxes of the two columns.
        auto box = [](const ColumnBuild& c) {
          return c.radial_strip ? std::array<double, 4>{c.ext_lo, c.ext_hi, c.strip_lo, c.strip_hi}
                                : std::array<double, 4>{c.strip_lo, c.strip_hi, c.ext_lo, c.ext_hi};
        };
        const auto ba = box(a), bb = box(b);
        const bool overlap = std::min(ba[1], bb[1]) - std::max(ba[0], bb[0]) > eps &&
                             std::min(ba[3], bb[3]) - std::max(ba[2], bb[2]) > eps;
        if (!overlap) continue;
        ColumnBuild m = a;
        m.features.insert(m.features.end(), b.features.begin(), b.features.end());
        m.order = std::gcd(a.order, b.order);
        if (a.radial_strip != b.radial_strip) {
          m.residual = true;
          m.residual_note = "an axial and a radial feature overlap (no single sweep direction)";
          m.sweep = SweepKind::kOblique;
        } else if (a.sweep != b.sweep) m.sweep = SweepKind::kOblique;
        m.strip_lo = std::min(a.strip_lo, b.strip_lo);
        m.strip_hi = std::max(a.strip_hi, b.strip_hi);
        m.residual = m.residual || b.residual;
        m.substrips.insert(m.substrips.end(), b.substrips.begin(), b.substrips.end());
        std::sort(m.substrips.begin(), m.substrips.end());
        m.substrips.erase(std::unique(m.substrips.begin(), m.substrips.end()), m.substrips.end());
        const double centre = 0.5 * (centres[i] + centres[j]);
        if (!extent_of(m, centre)) { m.ext_lo = std::min(a.ext_lo, b.ext_lo); m.ext_hi = std::max(a.ext_hi, b.ext_hi); }
        m.ext_lo = std::min(m.ext_lo, std::min(a.ext_lo, b.ext_lo));
        m.ext_hi = std::max(m.ext_hi, std::max(a.ext_hi, b.ext_hi));
        std::ostringstream note;
        note << "merged columns (C" << a.order << " and C" << b.order << " -> C" << m.order << "); ";
        m.note += note.str();
        cols[i] = m;
        centres[i] = centre;
        cols.erase(cols.begin() + j);
        centres.erase(centres.begin() + j);
        changed = true;
      }
  }
  // Ragged caps: a face of revolution pierced by the column's features (radial ports through a
  // casing wall: bore and outer face) has the holes' loops on its chord facets, so near the
  // features its (r, z) image is a band up to a chord sagitta wide (arrangement vertices off the
  // cap, labelled chains inside the column, material slivers beyond it) instead of a curve.
  // When every arrangement vertex near the cap inside the strip lies within the contact
  // tolerance of the straight line between the cap's ends on the two linking lines, the cap is
  // that line: the band beyond it is void, the band before it the column's material (a cap cut
  // in the cell graph, key_of). Stacked columns only.
  auto snap_ragged_caps = [&](ColumnBuild& c, double centre) {
    if (!c.substrips.empty() || c.residual) return;
    const double band = tol.contact_abs(), lt = 10 * eps;
    auto pt = [&](double s, double e) { return c.radial_strip ? Vec2{e, s} : Vec2{s, e}; };
    auto S = [&](const Vec2& v) { return c.radial_strip ? v.y : v.x; };
    auto Ecoord = [&](const Vec2& v) { return c.radial_strip ? v.x : v.y; };
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};  // material on the linking lines
    for (int k = 0; k < 2; ++k) {
      for (const auto& iv : material_intervals(c.radial_strip ? 1 : 0, k == 0 ? c.strip_lo : c.strip_hi))
        if (iv.first <= centre + eps && iv.second >= centre - eps) { lo[k] = iv.first; hi[k] = iv.second; }
      if (lo[k] > hi[k]) return;
    }
    const std::int32_t reg = region_at(pt(0.5 * (c.strip_lo + c.strip_hi), centre));
    if (reg < 0) return;
    const std::int32_t comp = rcomp[reg];
    // The cap's end next to linking line k: the chain vertex of `comp` where the material ends
    // on the line, or the inner end of the chain edge crossing the line there.
    auto cap_end = [&](int k, double e_line, Vec2& out) {
      const double u = k == 0 ? c.strip_lo : c.strip_hi, inward = k == 0 ? 1.0 : -1.0;
      for (const auto& e : arr.edges) {
        bool mine = false;
        for (const auto& l : e.labels) mine = mine || l[0] == comp;
        if (!mine) continue;
        const Vec2 a = arr.vertices[e.vertices[0]], b = arr.vertices[e.vertices[1]];
        for (const Vec2& v : {a, b})
          if (std::abs(S(v) - u) <= lt && std::abs(Ecoord(v) - e_line) <= lt) { out = v; return true; }
        if ((S(a) - u) * (S(b) - u) < 0) {
          const double ec = Ecoord(a) + (u - S(a)) * (Ecoord(b) - Ecoord(a)) / (S(b) - S(a));
          if (std::abs(ec - e_line) > lt) continue;
          out = (S(a) - u) * inward > 0 ? a : b;
          return std::abs(Ecoord(out) - e_line) <= band;
        }
      }
      return false;
    };
    for (int side = 0; side < 2; ++side) {
      RaggedCap cap;
      Vec2 p0, p1;
      if (!cap_end(0, side == 0 ? lo[0] : hi[0], p0) || !cap_end(1, side == 0 ? lo[1] : hi[1], p1)) continue;
      cap.s0 = S(p0); cap.e0 = Ecoord(p0); cap.s1 = S(p1); cap.e1 = Ecoord(p1);
      if (!(cap.s1 > cap.s0)) continue;
      const double ext = side == 0 ? c.ext_lo : c.ext_hi;
      if (std::abs(ext - (side == 0 ? std::min(cap.e0, cap.e1) : std::max(cap.e0, cap.e1))) > band) continue;
      bool ragged = false;  // vertices beside the line between its ends
      for (const Vec2& v : arr.vertices) {
        if (!(S(v) > cap.s0 + lt && S(v) < cap.s1 - lt)) continue;
        const double d = std::abs(Ecoord(v) - cap.at(S(v)));
        if (d > lt && d <= band) ragged = true;
      }
      if (!ragged) continue;
      for (const auto& e : arr.edges) {  // the labels of the face's chains along the cap
        bool near = true;
        for (auto vi : e.vertices) {
          const Vec2 v = arr.vertices[vi];
          near = near && S(v) >= c.strip_lo - lt && S(v) <= c.strip_hi + lt && std::abs(Ecoord(v) - cap.at(S(v))) <= band;
        }
        if (near)
          for (const auto& l : e.labels)
            if (l[0] == comp) cap.labels.push_back(l);
      }
      std::sort(cap.labels.begin(), cap.labels.end());
      cap.labels.erase(std::unique(cap.labels.begin(), cap.labels.end()), cap.labels.end());
      if (cap.labels.empty()) continue;
      cap.on = true;
      if (side == 0) c.ext_lo = std::min({lo[0], lo[1], cap.e0, cap.e1});
      else c.ext_hi = std::max({hi[0], hi[1], cap.e0, cap.e1});
      c.caps[side] = cap;
      c.cap_component = comp;
      std::ostringstream n;
      n << "cap (" << (c.radial_strip ? "r" : "z") << ") " << cap.e0 << " - " << cap.e1
        << " on a pierced face of revolution (its chord-sag band taken as the line); ";
      c.note += n.str();
    }
  };
  for (std::size_t i = 0; i < cols.size(); ++i) snap_ragged_caps(cols[i], centres[i]);
  // Levels, residual checks, notes.
  for (auto& c : cols) {
    for (auto fi : c.features) {
      const Feature& ft = features[fi];
      for (double l : ft.levels)
        if (l > c.ext_lo + eps && l < c.ext_hi - eps) c.levels.push_back(l);
      if (ft.twisted) {
        c.residual = true;
        std::ostringstream s;
        s << "feature of '" << assembly.components[ft.component].name << "' (C" << ft.order
          << ") is twisted: its angular position drifts by " << ft.drift_rad * 180 / M_PI << " deg along the sweep";
        c.residual_note = s.str();
      }
      c.note += ft.note + "; ";
    }
    if (!c.substrips.empty()) {  // side by side: where material starts or ends in a sub-strip
      std::vector<double> edges{c.strip_lo};
      edges.insert(edges.end(), c.substrips.begin(), c.substrips.end());
      edges.push_back(c.strip_hi);
      for (std::size_t k = 0; k + 1 < edges.size(); ++k)
        for (const auto& iv : material_intervals(c.radial_strip ? 1 : 0, 0.5 * (edges[k] + edges[k + 1])))
          for (double l : {iv.first, iv.second})
            if (l > c.ext_lo + eps && l < c.ext_hi - eps) c.levels.push_back(l);
    }
    std::sort(c.levels.begin(), c.levels.end());
    std::vector<double> lv;
    for (double l : c.levels)
      if (lv.empty() || l - lv.back() > std::max(eps, tol.contact_abs())) lv.push_back(l);
    c.levels = lv;
    std::ostringstream s;
    s << (c.radial_strip ? "z" : "r") << " in [" << c.strip_lo << ", " << c.strip_hi << "], " << (c.radial_strip ? "r" : "z")
      << " in [" << c.ext_lo << ", " << c.ext_hi << "] (extended to free caps)";
    c.note += s.str();
  }
  if (progress) progress("decompose", 0.3);

  // Snap strip lines and levels onto arrangement vertex coordinates within the contact
  // tolerance (footprint loops are stored before the meridian stage's snapping).
  auto snap = [&](double v, int coord) {
    double best = v, bd = tol.contact_abs();
    for (const Vec2& p : arr.vertices) {
      const double d = std::abs((coord == 0 ? p.x : p.y) - v);
      if (d < bd) { bd = d; best = coord == 0 ? p.x : p.y; }
    }
    return best;
  };
  for (auto& c : cols) {
    c.strip_lo = snap(c.strip_lo, c.radial_strip ? 1 : 0);
    c.strip_hi = snap(c.strip_hi, c.radial_strip ? 1 : 0);
    for (double& l : c.levels) l = snap(l, c.radial_strip ? 0 : 1);
    for (double& l : c.substrips) l = snap(l, c.radial_strip ? 1 : 0);
  }

  // ---- core radius --------------------------------------------------------------------------------
  double r_min_off_axis = std::numeric_limits<double>::infinity();
  bool needs_core = false;
  for (std::size_t r = 0; r < nr; ++r) {
    if (rcomp[r] < 0 || !rtouch[r]) continue;
    needs_core = true;
    for (const auto& Lp : rloops[r])
      for (const Vec2& p : Lp)
        if (p.x > 0) r_min_off_axis = std::min(r_min_off_axis, p.x);
  }
  for (const auto& c : cols)
    if (!c.radial_strip && c.strip_lo > 0) r_min_off_axis = std::min(r_min_off_axis, c.strip_lo);
  const double r_core = needs_core && std::isfinite(r_min_off_axis) ? options.core_radius_fraction * r_min_off_axis : 0.0;
  emr.core_radius_abs = r_core;

  // ---- cuts and the cell graph ----------------------------------------------------------------------
  std::vector<detail::CutSegment> cuts;
  for (const auto& c : cols) {
    const double m_ext = 0.05 * (c.ext_hi - c.ext_lo) + eps, m_strip = 0.05 * (c.strip_hi - c.strip_lo) + eps;
    auto pt = [&](double s, double e) { return c.radial_strip ? Vec2{e, s} : Vec2{s, e}; };
    std::vector<double> lines{c.strip_lo, c.strip_hi};
    lines.insert(lines.end(), c.substrips.begin(), c.substrips.end());
    for (double s : lines) {
      Vec2 a = pt(s, c.ext_lo - m_ext), b = pt(s, c.ext_hi + m_ext);
      a.x = std::max(a.x, 0.0);
      b.x = std::max(b.x, 0.0);
      cuts.push_back({a, b, CellEdgeRole::kLinking});
    }
    for (double l : c.levels) {
      Vec2 a = pt(c.strip_lo - m_strip, l), b = pt(c.strip_hi + m_strip, l);
      a.x = std::max(a.x, 0.0);
      cuts.push_back({a, b, CellEdgeRole::kTransverse});
    }
    for (const RaggedCap& cap : c.caps)  // ragged caps: the face's line across the strip
      if (cap.on) cuts.push_back({pt(cap.s0, cap.e0), pt(cap.s1, cap.e1), CellEdgeRole::kBoundary, cap.labels});
  }
  if (r_core > 0)
    for (std::size_t r = 0; r < nr; ++r)
      if (rcomp[r] >= 0 && rtouch[r]) {
        const double m = 0.01 * (rbox[r].max.y - rbox[r].min.y) + eps;
        cuts.push_back({{r_core, rbox[r].min.y - m}, {r_core, rbox[r].max.y + m}, CellEdgeRole::kCoreRim});
      }
  detail::append_band_cuts(bands, cuts);
  // Where a cut runs along an arrangement edge (within the contact tolerance), the edge
  // serves as that piece of the cut: only the uncovered pieces are inserted, ending on the
  // edge's own vertices (no sliver between two nearly coincident lines).
  {
    std::vector<detail::CutSegment> pieces;
    for (const auto& cut : cuts) {
      const double ct = cut.labels.empty() ? tol.contact_abs() : 10 * eps;  // a cap line: only edges on it
      const Vec2 d = cut.b - cut.a;
      const double len = norm(d);
      if (!(len > 0)) continue;
      const Vec2 u = d * (1.0 / len);
      auto dist = [&](const Vec2& p) { return std::abs(cross(u, p - cut.a)); };
      std::vector<std::pair<std::pair<double, Vec2>, std::pair<double, Vec2>>> cov;
      for (const auto& e : arr.edges) {
        Vec2 p = arr.vertices[e.vertices[0]], q = arr.vertices[e.vertices[1]];
        if (dist(p) > ct || dist(q) > ct) continue;
        double tp = dot(p - cut.a, u), tq = dot(q - cut.a, u);
        if (tp > tq) { std::swap(tp, tq); std::swap(p, q); }
        if (tq <= 0 || tp >= len || tq - tp <= ct) continue;
        cov.push_back({{tp, p}, {tq, q}});
      }
      std::sort(cov.begin(), cov.end(), [](const auto& x, const auto& y) { return x.first.first < y.first.first; });
      double t = 0;
      Vec2 at = cut.a;
      for (const auto& c : cov) {
        if (c.first.first > t + ct) pieces.push_back({at, c.first.second, cut.role, cut.labels});
        if (c.second.first > t) { t = c.second.first; at = c.second.second; }
      }
      if (t < len - ct) pieces.push_back({at, cut.b, cut.role, cut.labels});
    }
    cuts = pieces;
  }
  auto key_of = [&](const Vec2& p) {
    detail::FaceKey k;
    std::int32_t r = region_at(p);
    // Ragged caps: the chord-sag band beyond the cap line is void, the band before it material.
    std::int32_t band_component = -1;
    for (const ColumnBuild& col : cols) {
      if (!col.has_ragged_cap()) continue;
      const double s = col.radial_strip ? p.y : p.x, e = col.radial_strip ? p.x : p.y, band = tol.contact_abs();
      if (!(s > col.strip_lo && s < col.strip_hi)) continue;
      for (int side = 0; side < 2; ++side) {
        if (!col.caps[side].on) continue;
        const double d = (e - col.caps[side].at(s)) * (side == 0 ? 1 : -1);  // > 0: before
        if (d < 0 && d >= -band && r >= 0 && rcomp[r] == col.cap_component) return k;
        if (d >= 0 && d <= band && r < 0) band_component = col.cap_component;
      }
    }
    if (r < 0 && band_component < 0) return k;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const ColumnBuild& col = cols[c];
      const double s = col.radial_strip ? p.y : p.x, e = col.radial_strip ? p.x : p.y;
      if (s > col.strip_lo && s < col.strip_hi && e > col.ext_lo - eps && e < col.ext_hi + eps) {
        k.component = r >= 0 ? rcomp[r] : band_component;
        k.absorbs_labels = col.has_ragged_cap();
        k.kind = 1;
        k.column = static_cast<std::int32_t>(c);
        k.level = static_cast<std::int32_t>(std::upper_bound(col.levels.begin(), col.levels.end(), e) - col.levels.begin());
        k.sub = static_cast<std::int32_t>(std::upper_bound(col.substrips.begin(), col.substrips.end(), s) - col.substrips.begin());
        return k;
      }
    }
    if (r < 0) return k;
    k.component = rcomp[r];
    for (std::size_t b = 0; b < bands.size(); ++b)
      if (detail::band_contains(bands[b], p)) { k.kind = 3; k.column = static_cast<std::int32_t>(b); return k; }
    k.may_be_sliver = rfoot_only[r];  // footprint material outside every column: a sliver unless it is thick
    if (r_core > 0 && p.x < r_core && rtouch[r]) k.kind = 2;
    return k;
  };
  // Vertices within the contact tolerance of each other on a sub-strip line are one vertex
  // (merge_line_vertices: the lugs' corner a chord sagitta off the line would leave a kinked
  // linking side). The arrangement is copied only when something moves.
  std::vector<detail::MergeLine> merge_lines;
  for (const auto& c : cols)
    for (double l : c.substrips)
      if (options.merge_substrip_vertices) merge_lines.push_back({c.radial_strip, l, c.ext_lo, c.ext_hi});
  MeridianArrangement merged;
  std::vector<Vec2> merged_vertices = arr.vertices;
  const bool any_merged =
      detail::merge_line_vertices(merged_vertices, cuts, merge_lines, std::max(eps, tol.contact_abs())) > 0;
  if (any_merged) {
    merged.vertices = std::move(merged_vertices);
    merged.edges = arr.edges;
  }
  detail::CellGraphBuild built =
      detail::build_cell_graph(any_merged ? merged : arr, cuts, key_of, 0.5236, 2 * tol.contact_abs());
  emr.graph = std::move(built.graph);
  if (progress) progress("decompose", 0.6);

  // ---- cells ------------------------------------------------------------------------------------------
  CellGraph& g = emr.graph;
  const auto& keys = built.region_keys;
  // Revolve: one cell per component; core: one per region; sector: one per column segment region.
  std::map<std::int32_t, std::int32_t> revolve_cell;
  // Coarse intent, passes with bands: one revolve cell per connected piece of a component's
  // revolve regions (plan_transition_bands.h), so the material beyond a band can be coarse
  // while another piece of the component, beside a column without a band, stays fine.
  std::vector<std::int32_t> revolve_piece(g.regions.size(), -1);
  if (!bands.empty()) {
    std::vector<char> revolve(g.regions.size(), 0);
    std::vector<std::int32_t> comp(g.regions.size(), -1);
    for (std::size_t r = 0; r < g.regions.size(); ++r) {
      revolve[r] = keys[r].kind == 0;
      comp[r] = keys[r].component;
    }
    revolve_piece = detail::find_revolve_pieces(g, revolve, comp);
  }
  auto new_cell = [&](CellKind kind, std::int32_t comp) {
    EmrCell c;
    c.id = static_cast<std::int32_t>(emr.cells.size());
    c.kind = kind;
    c.component = comp;
    emr.cells.push_back(c);
    return c.id;
  };
  for (std::size_t r = 0; r < g.regions.size(); ++r) {
    const auto& k = keys[r];
    std::int32_t cell = -1;
    if (k.kind == 0) {
      const std::int32_t key = revolve_piece[r] >= 0 ? revolve_piece[r] : k.component;  // pieces or components, never both
      auto it = revolve_cell.find(key);
      if (it == revolve_cell.end()) it = revolve_cell.emplace(key, new_cell(CellKind::kRevolve, k.component)).first;
      cell = it->second;
    } else if (k.kind == 3) {
      cell = new_cell(CellKind::kTransition, k.component);
      emr.cells[cell].transition = k.column;
    } else if (k.kind == 2) {
      cell = new_cell(CellKind::kCore, k.component);
    } else {
      cell = new_cell(cols[k.column].residual ? CellKind::kResidual : CellKind::kSector, k.component);
      emr.cells[cell].column = k.column;
      emr.cells[cell].order = cols[k.column].residual ? 0 : cols[k.column].order;
      if (cols[k.column].residual) emr.cells[cell].note = cols[k.column].residual_note;
    }
    g.regions[r].cell = cell;
    emr.cells[cell].regions.push_back(static_cast<std::int32_t>(r));
  }
  // Sliver revolve and core cells: every region thinner than the contact tolerance (twice its
  // area over its perimeter: kurbelwelle's revolve cell of regions ~1e-4 thick) is no cell to
  // mesh (its hexes would be degenerate). It is left as a residual cell, its volume accounted
  // and warned about (a revolve cell is its component's only one: nothing to merge it into).
  for (EmrCell& cell : emr.cells) {
    if ((cell.kind != CellKind::kRevolve && cell.kind != CellKind::kCore) || cell.regions.empty()) continue;
    double thickest = 0, area = 0;
    for (auto r : cell.regions) {
      double a = 0, perimeter = 0;
      for (const auto& Lp : g.regions[r].loops) {
        const auto pts = detail::loop_points(g, Lp);
        a += detail::loop_area(pts);
        for (std::size_t i = 0; i < pts.size(); ++i) perimeter += norm(pts[(i + 1) % pts.size()] - pts[i]);
      }
      area += a;
      if (perimeter > 0) thickest = std::max(thickest, 2 * std::abs(a) / perimeter);
    }
    if (thickest >= tol.contact_abs()) continue;
    std::ostringstream why;
    why << "a sliver: its " << cell.regions.size() << " (r, z) region(s) of area " << area << " are at most " << thickest
        << " thick, thinner than the contact tolerance " << tol.contact_abs();
    cell.note = why.str();
    cell.kind = CellKind::kResidual;
    cell.order = 0;
  }

  // ---- columns: segments and their four sides -----------------------------------------------------------
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const ColumnBuild& cb = cols[c];
    Column col;
    col.id = static_cast<std::int32_t>(c);
    col.order = cb.order;
    col.sweep = cb.sweep;
    for (auto fi : cb.features) col.footprints.insert(col.footprints.end(), feature_footprints[fi].begin(), feature_footprints[fi].end());
    col.note = cb.note;
    col.substrip_lines = cb.substrips;
    col.strip_lo = cb.strip_lo;
    col.strip_hi = cb.strip_hi;
    col.radial_strip = cb.radial_strip;
    col.level_lines.push_back(cb.ext_lo);
    col.level_lines.insert(col.level_lines.end(), cb.levels.begin(), cb.levels.end());
    col.level_lines.push_back(cb.ext_hi);
    // (position along the sweep, sub-strip, region): stacked segments by position, side-by-side
    // ones by (level, sub-strip).
    std::vector<std::tuple<double, std::int32_t, std::int32_t>> segs;
    for (std::size_t r = 0; r < g.regions.size(); ++r) {
      if (keys[r].kind != 1 || keys[r].column != static_cast<std::int32_t>(c)) continue;
      double mn = 1e300;
      for (const Vec2& p : detail::loop_points(g, g.regions[r].loops[0])) mn = std::min(mn, cb.radial_strip ? p.x : p.y);
      segs.push_back({cb.substrips.empty() ? mn : static_cast<double>(keys[r].level), keys[r].sub, static_cast<std::int32_t>(r)});
    }
    std::sort(segs.begin(), segs.end());
    bool four_sided = true;
    std::string problem;
    for (const auto& [pos, sub, r] : segs) {
      const CellRegion& R = g.regions[r];
      ColumnSegment s;
      s.region = r;
      s.component = R.component;
      s.cell = R.cell;
      s.level = cb.substrips.empty() ? static_cast<std::int32_t>(col.segments.size()) : keys[r].level;
      s.substrip = sub;
      col.components.push_back(R.component);
      if (R.loops.size() != 1) { four_sided = false; problem = "a segment region has holes"; }
      // Linking runs: uses lying on the strip lines (sides[1] on the far line for axial: r = hi;
      // radial: sides[1] on z = lo).
      const auto& loop = R.loops[0];
      // The sub-strip's own lines (the strip's when there is one).
      const double sub_lo = sub > 0 ? cb.substrips[sub - 1] : cb.strip_lo;
      const double sub_hi = sub < static_cast<std::int32_t>(cb.substrips.size()) ? cb.substrips[sub] : cb.strip_hi;
      const double line1 = cb.radial_strip ? sub_lo : sub_hi, line3 = cb.radial_strip ? sub_hi : sub_lo;
      const double ltol = std::max(eps, tol.contact_abs());
      auto on_line = [&](const EdgeUse& u, double line) {
        for (const Vec2& p : detail::edge_use_points(g, u))
          if (std::abs((cb.radial_strip ? p.y : p.x) - line) > ltol) return false;
        return true;
      };
      const std::size_t n = loop.size();
      std::vector<int> tag(n, 0);  // 1 or 3 for linking uses, 0 otherwise
      for (std::size_t i = 0; i < n; ++i) tag[i] = on_line(loop[i], line1) ? 1 : on_line(loop[i], line3) ? 3 : 0;
      // Rotate so that the loop starts right after the last use of a sides[3] run.
      std::size_t start = n;
      for (std::size_t i = 0; i < n; ++i)
        if (tag[i] == 3 && tag[(i + 1) % n] != 3) { start = (i + 1) % n; break; }
      if (start == n) { four_sided = false; problem = "a segment region does not reach both linking sides"; }
      else {
        int phase = 0;  // 0: sides[0], 1: sides[1], 2: sides[2], 3: sides[3]
        bool ok = true;
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t i = (start + k) % n;
          const int t = tag[i];
          if (phase == 0 && t == 1) phase = 1;
          else if (phase == 1 && t != 1) phase = 2;
          if (phase == 2 && t == 3) phase = 3;
          if ((phase == 0 && t == 3) || (phase == 2 && t == 1) || (phase == 3 && t != 3)) ok = false;
          s.sides[phase].push_back(loop[i]);
        }
        if (!ok || s.sides[0].empty() || s.sides[1].empty() || s.sides[2].empty() || s.sides[3].empty()) {
          four_sided = false;
          problem = "a segment region is not four-sided (caps, linking sides)";
        }
      }
      col.segments.push_back(s);
    }
    std::sort(col.components.begin(), col.components.end());
    col.components.erase(std::unique(col.components.begin(), col.components.end()), col.components.end());
    if (!four_sided && !cb.residual) {
      for (const auto& s : col.segments) {
        emr.cells[s.cell].kind = CellKind::kResidual;
        emr.cells[s.cell].order = 0;
        emr.cells[s.cell].note = "column " + std::to_string(c) + ": " + problem;
      }
      emr.warnings.push_back("column " + std::to_string(c) + " left as residual: " + problem);
    }
    if (cb.residual) emr.warnings.push_back("column " + std::to_string(c) + " left as residual: " + cb.residual_note);
    emr.columns.push_back(col);
  }

  // ---- angular groups: regions connected through shared edges ----------------------------------------------
  std::vector<std::int32_t> parent(emr.cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<std::int32_t(std::int32_t)> find = [&](std::int32_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  std::vector<std::vector<std::int32_t>> edge_regions(g.edges.size());
  for (std::size_t r = 0; r < g.regions.size(); ++r)
    for (const auto& Lp : g.regions[r].loops)
      for (const auto& u : Lp) edge_regions[u.edge].push_back(static_cast<std::int32_t>(r));
  std::vector<std::int32_t> band_of_region(g.regions.size(), -1);
  for (std::size_t r = 0; r < g.regions.size(); ++r)
    if (keys[r].kind == 3) band_of_region[r] = keys[r].column;
  const auto band_coarse = detail::find_band_coarse_edges(g, band_of_region, bands, std::max(eps, tol.contact_abs()));
  for (std::size_t e = 0; e < edge_regions.size(); ++e)
    for (std::size_t i = 1; i < edge_regions[e].size() && !band_coarse[e]; ++i) {
      const auto& er = edge_regions[e];
      const auto a = find(g.regions[er[0]].cell), b = find(g.regions[er[i]].cell);
      if (a != b) parent[a] = b;
    }
  for (const auto& col : emr.columns)  // a column's segments are one group
    for (std::size_t i = 1; i < col.segments.size(); ++i) {
      const auto a = find(col.segments[0].cell), b = find(col.segments[i].cell);
      if (a != b) parent[a] = b;
    }
  std::map<std::int32_t, std::int32_t> group_of_root;
  for (std::size_t c = 0; c < emr.cells.size(); ++c) {
    const auto root = find(static_cast<std::int32_t>(c));
    auto it = group_of_root.find(root);
    if (it == group_of_root.end()) {
      AngularGroup ag;
      ag.id = static_cast<std::int32_t>(emr.groups.size());
      emr.groups.push_back(ag);
      it = group_of_root.emplace(root, ag.id).first;
    }
    emr.cells[c].angular_group = it->second;
    emr.groups[it->second].cells.push_back(static_cast<std::int32_t>(c));
  }
  for (auto& col : emr.columns)
    if (!col.segments.empty()) col.angular_group = emr.cells[col.segments[0].cell].angular_group;
  for (auto& ag : emr.groups) {
    double r_max = 0;
    bool core = false, reflected = false;
    std::set<std::int32_t> orders;
    for (auto c : ag.cells) {
      const EmrCell& cell = emr.cells[c];
      core = core || cell.kind == CellKind::kCore;
      if (cell.kind == CellKind::kSector && cell.order >= 1) orders.insert(cell.order);
      for (auto r : cell.regions)
        for (const auto& Lp : g.regions[r].loops)
          for (const Vec2& p : detail::loop_points(g, Lp)) r_max = std::max(r_max, p.x);
    }
    ag.orders.assign(orders.begin(), orders.end());
    ag.lcm = 1;
    for (auto o : ag.orders) ag.lcm = std::lcm(ag.lcm, o);
    ag.multiplier = (reflected ? 2 : 1) * (core ? 4 : 1);
    const int base = std::max(8, 4 * static_cast<int>(std::ceil(kTwoPi * r_max / H / 4.0)));
    const int unit = angular_division_unit(ag);
    const int k = std::max(1, static_cast<int>(std::ceil(static_cast<double>(base) / unit)));
    ag.divisions = k * unit;
    if (ag.divisions > options.max_lcm_ratio * base && ag.lcm > 1) {
      std::ostringstream msg;
      msg << "angular group " << ag.id << ": lcm of the column orders {";
      for (std::size_t i = 0; i < ag.orders.size(); ++i) msg << (i ? ", " : "") << ag.orders[i];
      msg << "} = " << ag.lcm << " gives " << ag.divisions << " divisions, more than " << options.max_lcm_ratio
          << " times the size-based count " << base << " (components:";
      std::set<std::int32_t> comps;
      for (auto c : ag.cells) comps.insert(emr.cells[c].component);
      for (auto c : comps) msg << " '" << assembly.components[c].name << "'";
      msg << ")";
      if (options.intent == SimulationIntent::kFine)
        throw GeometryError(msg.str() + "; use --intent coarse (transition rings) or a smaller --size");
      emr.warnings.push_back(msg.str() + ": transition rings needed");
    }
    ag.phase_rad = 0;
  }
  // How far (radians) θ lies from every facet arc of the column's features (and their
  // rotations by 2π/order): <= 0 when θ is strictly inside one (the cut crosses a feature);
  // a large value when no feature tells its facets. z = const facets do not count for axial
  // columns (the cut is a θ = const plane along z: it crosses such a face as a level does).
  auto cut_clearance = [&](const Column& col, double theta) {
    double clear = 1e300;
    for (auto fp : col.footprints)
      for (const auto& ft : features) {
        if (ft.footprint != fp) continue;
        const double step = kTwoPi / std::max(1, ft.order);
        for (std::size_t a = 0; a < ft.facet_arcs.size(); ++a) {
          // A z = const facet (a slot's bottom, a tooth's top) does not stop an axial cut.
          if (!col.radial_strip && ft.facet_is_cap[a]) continue;
          const auto [lo, w] = ft.facet_arcs[a];
          for (int j = 0; j < ft.order; ++j) {
            const double d = wrap_2pi(theta - (lo + j * step));
            clear = std::min(clear, d < w ? -std::min(d, w - d) : std::min(d - w, kTwoPi - d));
          }
        }
      }
    return clear;
  };
  // Sector cuts: theta0 on a list node inside an angular gap common to every feature of the column.
  for (auto& col : emr.columns) {
    if (col.angular_group < 0) continue;
    AngularGroup& ag = emr.groups[col.angular_group];
    const double period = kTwoPi / col.order;
    // Covered intervals within one period [0, period).
    std::vector<std::pair<double, double>> cov;
    for (auto fp : col.footprints)
      for (const auto& ft : features)
        if (ft.footprint == fp) {
          const double step = kTwoPi / ft.order;
          for (int j = 0; j < ft.order; ++j) {
            double a = std::fmod(wrap_2pi(ft.theta_lo + j * step), period);
            const double w = std::min(ft.theta_width, period);
            cov.push_back({a, a + w});
            if (a + w > period) cov.push_back({a - period, a + w - period});
          }
        }
    std::sort(cov.begin(), cov.end());
    double best_lo = 0, best_w = -1, cur = -1e300;
    std::vector<std::pair<double, double>> merged;
    for (const auto& iv : cov) {
      if (!merged.empty() && iv.first <= merged.back().second) merged.back().second = std::max(merged.back().second, iv.second);
      else merged.push_back(iv);
    }
    (void)cur;
    if (merged.empty()) { best_lo = 0; best_w = period; }
    // The widest gap; among gaps as wide within the angular tolerance (the discs' C10 + C4
    // pattern has three), the one whose sequence of widths going counter-clockwise (gap,
    // covered arc, gap, ...) is largest, compared with the same tolerance. That choice depends
    // on the pattern only, not on where θ = 0 lies, so a turned copy is cut at the same place;
    // gaps whose sequences agree are images of each other under the pattern's symmetry.
    std::vector<std::pair<double, double>> gaps;  // (lo, width), counter-clockwise
    for (std::size_t i = 0; i < merged.size(); ++i) {
      const double lo = merged[i].second, hi = i + 1 < merged.size() ? merged[i + 1].first : merged[0].first + period;
      if (hi - lo > 0) gaps.push_back({lo, hi - lo});
    }
    const double r_out = col.radial_strip ? std::max(std::abs(col.strip_lo), std::abs(col.strip_hi)) : col.strip_hi;
    const double atol = tol.contact_abs() / std::max(r_out, tol.contact_abs());
    auto sequence = [&](std::size_t k) {
      std::vector<double> seq;
      const std::size_t m = gaps.size();
      for (std::size_t q = 0; q < m; ++q) {
        const auto& g0 = gaps[(k + q) % m];
        const auto& g1 = gaps[(k + q + 1) % m];
        seq.push_back(g0.second);
        double covered = std::fmod(g1.first - (g0.first + g0.second), period);
        if (covered < 0) covered += period;
        seq.push_back(covered);
      }
      return seq;
    };
    auto larger = [&](const std::vector<double>& a, const std::vector<double>& b) {
      for (std::size_t q = 0; q < a.size() && q < b.size(); ++q)
        if (std::abs(a[q] - b[q]) > atol) return a[q] > b[q];
      return false;
    };
    std::vector<double> best_seq;
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      std::vector<double> seq = sequence(k);
      if (best_w < 0 || larger(seq, best_seq)) { best_w = gaps[k].second; best_lo = gaps[k].first; best_seq = std::move(seq); }
    }
    const double dth = kTwoPi / ag.divisions;
    double mid = best_lo + 0.5 * best_w;
    if (best_w <= 0) {
      // The covering arcs fill the period (a castellated ring: the teeth's tops and the slots'
      // bottoms are one instance). The gaps between the facet arcs that stop the cut (walls, not
      // z = const caps for an axial column): the angle of one period farthest from them.
      double best_c = 0;
      const int samples = 720;
      for (int q = 0; q < samples; ++q) {
        const double t = (q + 0.5) * period / samples, c = cut_clearance(col, t);
        if (c > best_c + 1e-12) { best_c = c; mid = t; }
      }
      if (best_c > 0 && best_c < 1e299) {
        std::ostringstream n;
        n << "no angular gap common to its features' covering arcs: cut between their walls at " << mid << " (" << best_c * 180 / M_PI
          << " deg clear); ";
        col.note += n.str();
      } else {
        emr.warnings.push_back("column " + std::to_string(col.id) + ": no angular gap common to its features; the sector cut crosses a feature");
      }
    }
    // Phase of the group from the first column; the others snap to a list node.
    if (col.id == emr.groups[col.angular_group].cells.empty() ? false : false) {}
    static_cast<void>(mid);
    col.theta0_rad = mid;
    col.reflected = false;
    (void)dth;
  }
  // Mirror test at the gaps' middles (test_mirror_symmetry.h): reflected columns, multiplier × 2.
  detail::SurfaceDistanceCache mirror_surfaces(assembly);
  std::vector<double> mirror_theta0;
  if (options.allow_reflection)
    detail::reflect_symmetric_columns(assembly, frame, emr, tol.contact_abs(), false, options.reflection_may_raise_divisions, mirror_surfaces, mirror_theta0);
  for (auto& ag : emr.groups) {
    bool phased = false;
    const double dth = kTwoPi / std::max(1, ag.divisions);
    for (auto& col : emr.columns) {
      if (col.angular_group != ag.id) continue;
      if (!phased) {
        ag.phase_rad = wrap_2pi(col.theta0_rad);
        col.theta0_rad = ag.phase_rad;
        phased = true;
      } else {
        const double j = std::round((col.theta0_rad - ag.phase_rad) / dth);
        const double mid = col.theta0_rad;
        col.theta0_rad = wrap_2pi(ag.phase_rad + j * dth);
        // The nearest list node may lie on the feature when its gap is narrower than a list
        // step (the spur gear's C30 teeth: the gap between the flanks of one instance's U is a
        // 1.5 deg tip land, the list steps 4 deg, and the node 2 deg off is on a flank). Then
        // the list node of one period round the gap's middle that is farthest from every facet
        // of the column's features (ties: nearest the middle, then lowest index). Also when that
        // node is more than 1.25 x as clear as the nearest one (the spur gear at H = 1: the 12
        // deg tip land, 0.76 deg clear, is a node, the root land 1.09 deg clear: a cut through
        // the teeth's void gap gets a root line, one through a tooth leaves thin U-shaped gaps).
        const double clear0 = cut_clearance(col, col.theta0_rad);
        if (clear0 < 1e299) {
          const std::int32_t per_period = std::max(1, ag.divisions / std::max(1, col.order));
          double best_c = 0, best_d = 1e300, best_t = col.theta0_rad;
          for (std::int32_t q = -per_period; q <= per_period; ++q) {
            const double t = ag.phase_rad + (j + q) * dth, c = cut_clearance(col, t), d = std::abs(t - mid);
            if (c > best_c + 1e-12 || (c > 0 && std::abs(c - best_c) <= 1e-12 && d < best_d - 1e-12)) {
              best_c = c;
              best_d = d;
              best_t = t;
            }
          }
          if (best_c > 0 && (clear0 <= 0 || best_c > 1.25 * clear0)) {
            std::ostringstream n;
            n << "sector cut moved from the list node " << col.theta0_rad << " ("
              << (clear0 <= 0 ? std::string("on a facet of a feature") : std::to_string(clear0 * 180 / M_PI) + " deg clear") << ") to "
              << wrap_2pi(best_t) << " (" << best_c * 180 / M_PI << " deg clear of every facet); ";
            col.note += n.str();
            col.theta0_rad = wrap_2pi(best_t);
          }
        }
      }
    }
  }
  if (options.allow_reflection)  // the snapped cuts: re-tested where they moved; mirror planes set
    detail::reflect_symmetric_columns(assembly, frame, emr, tol.contact_abs(), true, options.reflection_may_raise_divisions, mirror_surfaces, mirror_theta0);

  // ---- volumes --------------------------------------------------------------------------------------------
  for (auto& cell : emr.cells) {
    double pappus = 0;
    for (auto r : cell.regions)
      for (const auto& Lp : g.regions[r].loops) {
        const auto pts = detail::loop_points(g, Lp);
        for (std::size_t i = 0; i < pts.size(); ++i) {
          const Vec2 a = pts[i], b = pts[(i + 1) % pts.size()];
          // ∮ r²/2 dz = ∫∫ r dr dz (Green), times 2π.
          pappus += (b.y - a.y) * (a.x * a.x + a.x * b.x + b.x * b.x) / 6.0;
        }
      }
    cell.revolved_volume = kTwoPi * pappus;
  }
  detail::measure_cell_volumes(assembly, emr, master_of);
  double total = 0, axi = 0, cyc = 0, tra = 0, res = 0;
  for (const auto& cell : emr.cells) {
    total += cell.volume;
    switch (cell.kind) {
      case CellKind::kRevolve:
      case CellKind::kCore: axi += cell.volume; break;
      case CellKind::kSector: cyc += cell.volume; break;
      case CellKind::kTransition: tra += cell.volume; break;
      case CellKind::kResidual: res += cell.volume; break;
    }
    if (cell.kind == CellKind::kResidual) {
      std::ostringstream w;
      w << "residual cell " << cell.id << " of '" << assembly.components[cell.component].name << "' (volume " << cell.volume
        << ") is not hex-meshed: " << cell.note;
      emr.warnings.push_back(w.str());
    }
  }
  if (total > 0) emr.volume_fractions = {axi / total, cyc / total, tra / total, res / total};
  // A component without any cell (its footprint thinner than the slivers the cell graph drops)
  // is never left out silently.
  std::vector<char> has_cell(assembly.components.size(), 0);
  for (const auto& cell : emr.cells)
    if (cell.component >= 0) has_cell[cell.component] = 1;
  for (std::size_t c = 0; c < assembly.components.size(); ++c) {
    if (has_cell[c] || master_of[c] != static_cast<std::int32_t>(c)) continue;
    std::ostringstream w;
    w << "component '" << assembly.components[c].name << "' (volume " << assembly.components[c].mesh.volume()
      << ") has no cell: its meridian footprint is thinner than twice the contact tolerance, so it is left out";
    emr.warnings.push_back(w.str());
  }
  if (progress) progress("decompose", 1.0);
  return emr;
}

}  // namespace

Emr decompose_assembly(const Assembly& assembly, const ClassifyResult& cls, const MeridianArrangement& arr,
                       const DecomposeOptions& options, const ProgressFn& progress) {
  Emr emr = decompose_pass(assembly, cls, arr, options, progress, {});
  const Tolerance tol = make_axis_tolerance(assembly, cls.axis, options.tolerance);
  // Sector cuts that cross from material into void inside a column (teeth cut in a gap):
  // decomposed again with those crossings as sub-strip lines (same features, orders and cuts).
  std::map<std::int32_t, std::vector<double>> cut_lines;
  {
    const double lt = std::max({tol.contact_abs(), tol.floor_abs() * 10, 1e-9 * tol.diagonal()});
    const auto crossings = detail::find_cut_crossings(assembly, emr, tol.contact_abs());
    bool fresh = false;
    for (std::size_t c = 0; c < crossings.size(); ++c)
      for (double r : crossings[c]) {
        bool known = false;
        for (double o : emr.columns[c].substrip_lines) known = known || std::abs(o - r) <= lt;
        if (known) continue;
        fresh = true;
        for (auto fp : emr.columns[c].footprints) cut_lines[fp].push_back(r);
      }
    if (!fresh) cut_lines.clear();
  }
  const auto* lines = cut_lines.empty() ? nullptr : &cut_lines;
  if (lines) emr = decompose_pass(assembly, cls, arr, options, progress, {}, lines);
  if (options.intent != SimulationIntent::kCoarse) return emr;
  return detail::insert_transition_bands(
      std::move(emr),
      [&](const std::vector<detail::BandPlan>& b) { return decompose_pass(assembly, cls, arr, options, progress, b, lines); },
      std::max({tol.contact_abs(), tol.floor_abs() * 10, 1e-9 * tol.diagonal()}));
}

}  // namespace symhex
