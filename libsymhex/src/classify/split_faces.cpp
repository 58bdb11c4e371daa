// Per-triangle classification first (the surface-of-revolution test with a tolerance that
// grows with the facet's angular span), then the decisive test per candidate patch, then
// faces grown over triangles of one class between sharp edges.
#include <algorithm>
#include <cmath>

#include "classify/classify_detail.h"

namespace symhex::detail {

namespace {

double noise_eps(const ComponentGeometry& g, std::size_t t, const Tolerance& tol, const ClassifyOptions& o) {
  const double e = g.min_edge[t] > 0 ? 4 * tol.floor_abs() / g.min_edge[t] : 1.0;
  return o.normal_eps_rad + std::min(e, 0.1);
}

void compute_smooth(const ComponentGeometry& g, const std::vector<std::uint8_t>& rev,
                    const std::vector<std::uint8_t>& perp, const CylindricalFrame& frame,
                    const ClassifyOptions& o, std::vector<std::uint8_t>& smooth) {
  const std::size_t nt = g.size();
  smooth.assign(3 * nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int32_t u = g.neighbour[t][k];
      if (u < 0) continue;
      const double ang = g.dihedral[t][k];
      bool s = ang <= o.sharp_angle_rad;
      if (!s && rev[t] && rev[u] && !perp[t] && !perp[u] && ang <= o.delta_theta_max_rad + o.normal_eps_rad) {
        // Facets of one revolution surface whose normals differ only by a rotation about
        // the axis (a coarse circle within Δθ_max): not a feature edge.
        const Vec3 &n0 = g.normal[t], &n1 = g.normal[u];
        const double nz0 = dot(n0, frame.e_z()), nz1 = dot(n1, frame.e_z());
        const double nr0 = dot(n0, frame.e_r(g.centroid[t])), nr1 = dot(n1, frame.e_r(g.centroid[u]));
        const double half = 0.5 * std::max(g.span(t), g.span(static_cast<std::size_t>(u)));
        s = std::abs(nz0 - nz1) <= 0.01 + std::sin(o.normal_eps_rad) &&
            std::abs(nr0 - nr1) <= 0.01 + (1 - std::cos(half)) && nr0 * nr1 > 0;
      }
      smooth[3 * t + k] = s ? 1 : 0;
    }
  }
}

// Connected components of triangles with `member` over smooth edges (same class only).
int grow(const ComponentGeometry& g, const std::vector<std::uint8_t>& cls, const std::vector<std::uint8_t>& smooth,
         std::vector<int>& label, const std::vector<std::uint8_t>* member) {
  const std::size_t nt = g.size();
  label.assign(nt, -1);
  int count = 0;
  std::vector<std::uint32_t> stack;
  for (std::size_t s = 0; s < nt; ++s) {
    if (label[s] >= 0 || (member && !(*member)[s])) continue;
    label[s] = count;
    stack.assign(1, static_cast<std::uint32_t>(s));
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const std::int32_t u = g.neighbour[t][k];
        if (u < 0 || !smooth[3 * t + k] || label[u] >= 0 || cls[u] != cls[t]) continue;
        if (member && !(*member)[u]) continue;
        label[u] = count;
        stack.push_back(static_cast<std::uint32_t>(u));
      }
    }
    ++count;
  }
  return count;
}

}  // namespace

FaceSplit split_faces(const ComponentGeometry& g, const SurfaceDistance& surface, const CylindricalFrame& frame,
                      const Tolerance& tol, const ClassifyOptions& o) {
  const std::size_t nt = g.size();
  FaceSplit fs;
  fs.revolution.assign(nt, 0);
  fs.perpendicular.assign(nt, 0);
  // 1. Per triangle: |n·e_θ(c)| ≤ sin(Δθ_T/2) + ε; facets wider than Δθ_max are polygon facets.
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3& n = g.normal[t];
    if (g.area[t] <= 0) {
      fs.revolution[t] = 1;  // degenerate: takes no area, blocks nothing
      continue;
    }
    const double eps = noise_eps(g, t, tol, o);
    if (std::abs(dot(n, frame.e_z())) >= std::cos(eps)) {
      fs.revolution[t] = 1;
      fs.perpendicular[t] = 1;
      continue;
    }
    const double sp = g.span(t);
    if (sp > o.delta_theta_max_rad) continue;
    // A chord facet's normal deviates from the surface normal by up to half its angle to its
    // smooth neighbours (Delaunay facets of a fillet tilt circumferentially by their
    // meridional bending): that deviation may show in e_θ too.
    double bend = 0;
    for (int k = 0; k < 3; ++k)
      if (g.neighbour[t][k] >= 0 && g.dihedral[t][k] <= o.sharp_angle_rad) bend = std::max<double>(bend, g.dihedral[t][k]);
    const double nt_theta = std::abs(dot(n, frame.e_theta(g.centroid[t])));
    if (nt_theta <= std::sin(0.5 * sp) + std::sin(0.5 * bend) + eps) fs.revolution[t] = 1;
  }
  const std::vector<std::uint8_t> candidate = fs.revolution;

  // 2. The decisive test per candidate patch: rotated probes must stay on revolution facets
  //    of the component (a hole wall's strip facing the axis passes the per-triangle test,
  //    but its probes, rotated off the strip, land on the wall's other facets or nowhere).
  std::vector<std::uint8_t> smooth;
  compute_smooth(g, fs.revolution, fs.perpendicular, frame, o, smooth);
  std::vector<std::uint8_t> probe_member(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) probe_member[t] = fs.revolution[t] && !fs.perpendicular[t] && g.area[t] > 0;
  std::vector<int> patch;
  const int npatch = grow(g, fs.revolution, smooth, patch, &probe_member);
  std::vector<std::vector<std::uint32_t>> members(npatch);
  for (std::size_t t = 0; t < nt; ++t)
    if (patch[t] >= 0) members[patch[t]].push_back(static_cast<std::uint32_t>(t));
  const std::size_t kProbes = 48;
  for (int p = 0; p < npatch; ++p) {
    const std::vector<std::uint32_t> probes = pick_evenly(members[p], kProbes);
    double pass_area = 0, total_area = 0;
    for (std::uint32_t t : probes) {
      total_area += g.area[t];
      const double delta = std::max(g.span(t), o.probe_angle_rad);
      bool centroid_ok = false;
      for (double sgn : {1.0, -1.0}) {
        const SurfaceDistance::Hit h = surface.closest(frame.rotate(g.centroid[t], sgn * delta));
        if (h.triangle < 0) continue;
        const std::size_t u = static_cast<std::size_t>(h.triangle);
        if (candidate[u] && h.distance <= std::max(g.local_tol[t], g.local_tol[u])) {
          centroid_ok = true;
          break;
        }
      }
      bool vertices_ok = centroid_ok;
      const double half = 0.5 * g.span(t);
      for (int k = 0; k < 3 && vertices_ok && half > 0; ++k) {
        const Vec3& v = g.mesh->vertices[g.mesh->triangles[t][k]];
        bool ok = false;
        for (double sgn : {1.0, -1.0}) {
          const SurfaceDistance::Hit h = surface.closest(frame.rotate(v, sgn * half));
          if (h.triangle >= 0 && h.distance <= std::max(g.local_tol[t], g.local_tol[static_cast<std::size_t>(h.triangle)])) {
            ok = true;
            break;
          }
        }
        vertices_ok = ok;
      }
      if (centroid_ok && vertices_ok) pass_area += g.area[t];
    }
    if (total_area > 0 && pass_area < o.probe_pass_fraction * total_area)
      for (std::uint32_t t : members[p]) fs.revolution[t] = 0;
  }

  // 3. Faces: triangles of one class between sharp edges.
  regrow_faces(g, frame, o, fs);
  return fs;
}

void regrow_faces(const ComponentGeometry& g, const CylindricalFrame& frame, const ClassifyOptions& o, FaceSplit& fs) {
  compute_smooth(g, fs.revolution, fs.perpendicular, frame, o, fs.smooth);
  fs.face_count = grow(g, fs.revolution, fs.smooth, fs.face, nullptr);
}

}  // namespace symhex::detail
