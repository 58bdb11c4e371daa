// find_cut_crossings: where a column's sector cut passes from material into void inside its
// strip (teeth whose gaps reach a free tip circle: the cut runs through a gap, so the plane
// θ = θ0 is material from the strip's inner line up to the root circle and void beyond it).
#include <algorithm>
#include <cmath>

#include "decompose/decompose_detail.h"
#include "symhex/core/axis.h"

namespace symhex::detail {

namespace {

// The parameter in [0, 1] at which the segment p0 -> p1 meets the triangle (a, b, c), or -1
// (Möller-Trumbore; a hit on an edge or vertex of the triangle counts).
double intersect_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 d = p1 - p0, e1 = b - a, e2 = c - a;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  const double scale = norm(d) * norm(e1) * norm(e2);
  if (!(std::abs(det) > 1e-14 * scale)) return -1;  // parallel to the triangle's plane
  const double inv = 1.0 / det;
  const Vec3 s = p0 - a;
  const double u = dot(s, h) * inv;
  if (u < -1e-12 || u > 1 + 1e-12) return -1;
  const Vec3 q = cross(s, e1);
  const double v = dot(d, q) * inv;
  if (v < -1e-12 || u + v > 1 + 1e-12) return -1;
  const double t = dot(e2, q) * inv;
  return t >= 0 && t <= 1 ? t : -1;
}

// The radii in (r_lo + tol, r_hi - tol) at which the radial segment at (θ, z) meets `mesh`,
// ascending, those within `tol` of each other counted once.
std::vector<double> crossing_radii(const TriangleMesh& mesh, const Axis& axis, const CylindricalFrame& frame, double theta,
                                   double z, double r_lo, double r_hi, double tol) {
  const Vec3 dir = frame.e_x() * std::cos(theta) + frame.e_y() * std::sin(theta);
  const Vec3 base = axis.point + axis.direction * z;
  const Vec3 p0 = base + dir * r_lo, p1 = base + dir * r_hi;
  std::vector<double> rs;
  for (const auto& T : mesh.triangles) {
    const double t = intersect_segment_triangle(p0, p1, mesh.vertices[T[0]], mesh.vertices[T[1]], mesh.vertices[T[2]]);
    if (t < 0) continue;
    const double r = r_lo + t * (r_hi - r_lo);
    if (r > r_lo + tol && r < r_hi - tol) rs.push_back(r);
  }
  std::sort(rs.begin(), rs.end());
  std::vector<double> out;
  for (double r : rs)
    if (out.empty() || r - out.back() > tol) out.push_back(r);
  return out;
}

// Merges the components' crossings within `tol`; keeps those of exactly one component (a
// material / void boundary; two coincident crossings are an interface).
std::vector<double> keep_single_crossings(std::vector<std::pair<double, int>> rs, double tol) {
  std::sort(rs.begin(), rs.end());
  std::vector<double> out;
  for (std::size_t i = 0; i < rs.size();) {
    std::size_t j = i + 1;
    while (j < rs.size() && rs[j].first - rs[j - 1].first <= tol) ++j;
    bool one = true;
    for (std::size_t k = i + 1; k < j; ++k) one = one && rs[k].second == rs[i].second;
    if (one) out.push_back(rs[i].first);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<std::vector<double>> find_cut_crossings(const Assembly& assembly, const Emr& emr, double tol_abs) {
  const CylindricalFrame frame(emr.axis);
  std::vector<std::vector<double>> out(emr.columns.size());
  for (std::size_t c = 0; c < emr.columns.size(); ++c) {
    const Column& col = emr.columns[c];
    if (col.radial_strip || col.sweep != SweepKind::kAxial || col.level_lines.size() < 2 || col.segments.empty()) continue;
    bool residual = false;
    for (const ColumnSegment& s : col.segments)
      residual = residual || s.cell < 0 || s.cell >= static_cast<std::int32_t>(emr.cells.size()) ||
                 emr.cells[s.cell].kind == CellKind::kResidual;
    if (residual) continue;
    const double z0 = col.level_lines.front(), z1 = col.level_lines.back();
    // The same crossings at a quarter, the middle and three quarters of the column's length
    // (walls parallel to the axis); else none are reported.
    // Crossings within 2 % of the width of the strip's lines are the faceted surface the strip
    // ends on (a rim's chords: the column mesher takes them as that line).
    const double end_gap = std::max(tol_abs, 0.02 * (col.strip_hi - col.strip_lo));
    std::vector<double> first;
    bool same = true;
    for (int k = 1; k <= 3 && same; ++k) {
      std::vector<std::pair<double, int>> hits;
      for (std::int32_t comp : col.components) {
        if (comp < 0 || comp >= static_cast<std::int32_t>(assembly.components.size())) continue;
        const auto r = crossing_radii(assembly.components[comp].mesh, emr.axis, frame, col.theta0_rad, z0 + 0.25 * k * (z1 - z0),
                                      col.strip_lo, col.strip_hi, tol_abs);
        for (double x : r)
          if (x > col.strip_lo + end_gap && x < col.strip_hi - end_gap) hits.push_back({x, comp});
      }
      const std::vector<double> rs = keep_single_crossings(hits, tol_abs);
      if (k == 1) {
        first = rs;
        continue;
      }
      same = rs.size() == first.size();
      for (std::size_t i = 0; same && i < rs.size(); ++i) same = std::abs(rs[i] - first[i]) <= tol_abs;
    }
    if (same) out[c] = first;
  }
  return out;
}

}  // namespace symhex::detail
