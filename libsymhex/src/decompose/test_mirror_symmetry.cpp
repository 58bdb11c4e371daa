// test_mirror_symmetry: the mirror test of a sector column (decompose docs, "Reflection").
#include "decompose/test_mirror_symmetry.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "classify/surface_distance.h"

namespace symhex::detail {

SurfaceDistanceCache::SurfaceDistanceCache(const Assembly& assembly)
    : assembly_(assembly), trees_(assembly.components.size()) {}

SurfaceDistanceCache::~SurfaceDistanceCache() = default;

const SurfaceDistance& SurfaceDistanceCache::of(std::int32_t component) {
  auto& t = trees_.at(static_cast<std::size_t>(component));
  if (!t) t = std::make_unique<SurfaceDistance>(assembly_.components[component].mesh);
  return *t;
}

MirrorTestResult test_mirror_symmetry(const Assembly& assembly, const CylindricalFrame& frame, const Column& column,
                                      double theta_rad, double tol_abs, SurfaceDistanceCache& surfaces) {
  constexpr double kTwoPi = 2 * M_PI;
  MirrorTestResult res;
  res.theta_rad = theta_rad;
  const Vec3 o = frame.axis().point, ez = frame.e_z();
  const Vec3 m = frame.e_x() * std::cos(theta_rad) + frame.e_y() * std::sin(theta_rad);
  auto reflect = [&](const Vec3& p) {
    const Vec3 d = p - o;
    const double dz = dot(d, ez);
    const Vec3 dp = d - ez * dz;
    return o + m * (2 * dot(dp, m)) - dp + ez * dz;
  };
  // The column's (r, z) box: strip across s, extent from the first level line to the last.
  if (column.level_lines.size() < 2) {
    res.note = "no extent";
    return res;
  }
  const double e_lo = column.level_lines.front(), e_hi = column.level_lines.back();
  const double s_lo = column.strip_lo, s_hi = column.strip_hi;
  const double sector = kTwoPi / std::max(1, column.order);
  std::int32_t worst_comp = -1;
  Vec3 worst_at{0, 0, 0};
  for (std::int32_t c : column.components) {
    if (c < 0 || c >= static_cast<std::int32_t>(assembly.components.size())) continue;
    const TriangleMesh& mesh = assembly.components[c].mesh;
    const SurfaceDistance& surface = surfaces.of(c);
    for (const auto& T : mesh.triangles) {
      const Vec3 a = mesh.vertices[T[0]], b = mesh.vertices[T[1]], cc = mesh.vertices[T[2]];
      const Vec3 g = (a + b + cc) / 3.0;
      const Cylindrical cg = frame.to_cylindrical(g);
      const double s = column.radial_strip ? cg.z : cg.r, e = column.radial_strip ? cg.r : cg.z;
      if (s < s_lo - tol_abs || s > s_hi + tol_abs || e < e_lo - tol_abs || e > e_hi + tol_abs) continue;
      if (column.order > 1) {
        double u = std::fmod(cg.theta - column.theta0_rad, kTwoPi);
        if (u < 0) u += kTwoPi;
        if (u > sector) continue;
      }
      for (const Vec3& p : {a, b, cc, g}) {
        const double d = surface.closest(reflect(p)).distance;
        ++res.samples;
        if (d > res.worst_abs) {
          res.worst_abs = d;
          worst_comp = c;
          worst_at = p;
        }
      }
    }
  }
  res.passed = res.samples > 0 && res.worst_abs <= tol_abs;
  std::ostringstream note;
  note << "mirror test at theta " << theta_rad << " rad: " << res.samples << " reflected points, worst distance "
       << res.worst_abs;
  if (worst_comp >= 0) {
    const Cylindrical w = frame.to_cylindrical(worst_at);
    note << " (component '" << assembly.components[worst_comp].name << "', from (r, theta, z) = (" << w.r << ", " << w.theta
         << ", " << w.z << "))";
  }
  note << (res.passed ? " <= " : " > ") << "tolerance " << tol_abs << (res.passed ? ": symmetric" : ": not symmetric");
  res.note = note.str();
  return res;
}

}  // namespace symhex::detail

namespace symhex::detail {

void reflect_symmetric_columns(const Assembly& assembly, const CylindricalFrame& frame, Emr& emr, double tol_abs,
                               bool after_phase, bool may_raise_divisions, SurfaceDistanceCache& surfaces,
                               std::vector<double>& theta0_tested) {
  constexpr double kTwoPi = 2 * M_PI;
  theta0_tested.resize(emr.columns.size(), 0.0);
  auto eligible = [&](const Column& col) {
    if (col.order < 1 || col.angular_group < 0 || col.segments.empty() || col.level_lines.size() < 2) return false;
    for (const ColumnSegment& s : col.segments)
      if (s.cell < 0 || emr.cells[s.cell].kind != CellKind::kSector) return false;
    return true;
  };
  auto run = [&](Column& col) {
    const double half = M_PI / col.order;
    const MirrorTestResult mid = test_mirror_symmetry(assembly, frame, col, col.theta0_rad + half, tol_abs, surfaces);
    col.note += "; " + mid.note;
    bool ok = mid.passed;
    if (ok) {
      const MirrorTestResult cut = test_mirror_symmetry(assembly, frame, col, col.theta0_rad, tol_abs, surfaces);
      col.note += "; " + cut.note;
      ok = cut.passed;
    }
    return ok;
  };
  if (!after_phase) {
    std::vector<std::int32_t> unit_extra(emr.groups.size(), 1);
    std::vector<char> touched(emr.groups.size(), 0);
    for (std::size_t c = 0; c < emr.columns.size(); ++c) {
      Column& col = emr.columns[c];
      col.reflected = false;
      if (!eligible(col)) continue;
      theta0_tested[c] = col.theta0_rad;
      if (!run(col)) continue;
      col.reflected = true;
      col.note += "; reflected: master half sector [theta0, theta0 + pi/" + std::to_string(col.order) + "]";
      unit_extra[col.angular_group] = std::lcm(unit_extra[col.angular_group], 2 * col.order);
      touched[col.angular_group] = 1;
    }
    for (std::size_t gi = 0; gi < emr.groups.size(); ++gi) {
      if (!touched[gi]) continue;
      AngularGroup& ag = emr.groups[gi];
      // Without raising M_g: only a group without a core whose list already holds every mirror
      // plane (M_g a multiple of 2·lcm, the base the mesher derives from multiplier 2).
      if (!may_raise_divisions && (ag.multiplier != 1 || ag.divisions % (2 * std::max(1, ag.lcm)) != 0)) {
        for (Column& col : emr.columns)
          if (col.reflected && col.angular_group == static_cast<std::int32_t>(gi)) {
            col.reflected = false;
            col.note += "; symmetric but not reflected: the group's M_g = " + std::to_string(ag.divisions) +
                        (ag.multiplier != 1 ? " (with a core)" : "") + " is not a multiple of 2 x lcm " +
                        std::to_string(2 * std::max(1, ag.lcm)) + " and raising it would change the group's mesh";
          }
        continue;
      }
      const int unit_old = angular_division_unit(ag);
      ag.multiplier *= 2;
      const int unit = std::lcm(std::lcm(unit_old, unit_extra[gi]), angular_division_unit(ag));
      const int m_old = std::max(ag.divisions, unit);
      ag.divisions = (m_old + unit - 1) / unit * unit;
    }
  } else {
    for (std::size_t c = 0; c < emr.columns.size(); ++c) {
      Column& col = emr.columns[c];
      if (!col.reflected) continue;
      double d = std::fmod(col.theta0_rad - theta0_tested[c], kTwoPi);
      if (d > M_PI) d -= kTwoPi;
      if (d < -M_PI) d += kTwoPi;
      const double r_out = col.radial_strip ? 0.0 : col.strip_hi;
      double arc = std::abs(d) * r_out;
      if (col.radial_strip)
        for (double e : col.level_lines) arc = std::max(arc, std::abs(d) * e);
      if (arc > tol_abs && !run(col)) {
        col.reflected = false;
        col.note += "; not reflected: the sector cut moved onto a list node and the mirror test fails there";
        emr.warnings.push_back("column " + std::to_string(col.id) +
                               ": symmetric at its angular gap's middle but not at the list node its sector cut snapped to: "
                               "not reflected");
      }
      if (col.reflected) {
        const double m = std::fmod(col.theta0_rad + M_PI / col.order, kTwoPi);
        col.mirror_theta_rad = m < 0 ? m + kTwoPi : m;
      }
    }
  }
}

}  // namespace symhex::detail
