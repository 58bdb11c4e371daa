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
                    const std::vector<std::uint8_t>& perp, const std::vector<std::uint8_t>& coarse,
                    const ClassifyOptions& o, std::vector<std::uint8_t>& smooth) {
  const std::size_t nt = g.size();
  smooth.assign(3 * nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int32_t u = g.neighbour[t][k];
      if (u < 0) continue;
      const double ang = g.dihedral[t][k];
      bool s = ang <= o.sharp_angle_rad;
      // Facets of a coarse circle (wider than Δθ_max, irregular) meet at up to their spans.
      const double limit = coarse[t] || coarse[u] ? std::max({o.delta_theta_max_rad, g.span(t), g.span(u)})
                                                  : o.delta_theta_max_rad;
      if (!s && rev[t] && rev[u] && !perp[t] && !perp[u] && ang <= limit + o.normal_eps_rad) {
        // Facets of one revolution surface whose normals differ only by a rotation about
        // the axis (a coarse circle within Δθ_max): not a feature edge.
        const double nz0 = g.n_z[t], nz1 = g.n_z[u];
        const double nr0 = g.n_r[t], nr1 = g.n_r[u];
        const double half = 0.5 * std::max(g.span(t), g.span(static_cast<std::size_t>(u)));
        s = std::abs(nz0 - nz1) <= 0.01 + std::sin(o.normal_eps_rad) &&
            std::abs(nr0 - nr1) <= 0.01 + (1 - std::cos(half)) && nr0 * nr1 > 0;
      }
      smooth[3 * t + k] = s ? 1 : 0;
    }
  }
}

// Faces of the non-needle triangles: connected over smooth edges with the same class, and
// through chains of needles (whose edges' angles say nothing) to a triangle of the same class
// whose normal is within the sharp angle of the one the chain was entered from.
int grow_over_needles(const ComponentGeometry& g, const std::vector<std::uint8_t>& cls,
                      const std::vector<std::uint8_t>& smooth, const std::vector<std::uint8_t>& needle,
                      const ClassifyOptions& o, std::vector<int>& label) {
  const std::size_t nt = g.size();
  label.assign(nt, -1);
  std::vector<std::uint32_t> stamp(nt, 0);  // needles visited from one entry
  std::uint32_t visit = 0;
  int count = 0;
  std::vector<std::uint32_t> stack, chain;
  const double cos_sharp = std::cos(o.sharp_angle_rad);
  for (std::size_t s = 0; s < nt; ++s) {
    if (label[s] >= 0 || needle[s]) continue;
    label[s] = count;
    stack.assign(1, static_cast<std::uint32_t>(s));
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const std::int32_t u = g.neighbour[t][k];
        if (u < 0 || label[u] >= 0) continue;
        if (!needle[u]) {
          if (!smooth[3 * t + k] || cls[u] != cls[t]) continue;
          label[u] = count;
          stack.push_back(static_cast<std::uint32_t>(u));
          continue;
        }
        ++visit;
        stamp[u] = visit;
        chain.assign(1, static_cast<std::uint32_t>(u));
        while (!chain.empty()) {
          const std::uint32_t n = chain.back();
          chain.pop_back();
          for (int j = 0; j < 3; ++j) {
            const std::int32_t v = g.neighbour[n][j];
            if (v < 0 || label[v] >= 0 || stamp[v] == visit) continue;
            if (needle[v]) {
              stamp[v] = visit;
              chain.push_back(static_cast<std::uint32_t>(v));
            } else if (cls[v] == cls[t] && dot(g.normal[v], g.normal[t]) >= cos_sharp) {
              label[v] = count;
              stack.push_back(static_cast<std::uint32_t>(v));
            }
          }
        }
      }
    }
    ++count;
  }
  return count;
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


// The angular span of each triangle's coplanar patch: triangles joined across edges whose
// dihedral angle is within ε. A chord facet of a surface of revolution that was split (a
// boolean retriangulates a cylinder facet around a hole cut into it: slivers over the facet's
// whole height, each narrow in θ and away from the facet's middle) is judged as the facet it
// is part of: its normal is the facet's, radial at the facet's middle, so its own centroid's
// |n·e_θ| reaches sin(Δθ_facet/2), not sin(Δθ_T/2).
std::vector<double> coplanar_spans(const ComponentGeometry& g, const std::vector<std::uint8_t>& needle,
                                   const ClassifyOptions& o) {
  const double cos_eps = std::cos(o.normal_eps_rad);
  const std::size_t nt = g.size();
  std::vector<double> out(nt, 0.0);
  std::vector<int> label(nt, -1);
  std::vector<std::uint32_t> stack, tris;
  for (std::size_t s = 0; s < nt; ++s) {
    if (label[s] >= 0) continue;
    if (g.area[s] <= 0 || needle[s]) {
      out[s] = g.span(s);
      continue;
    }
    tris.clear();
    label[s] = static_cast<int>(s);
    stack.assign(1, static_cast<std::uint32_t>(s));
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      tris.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const std::int32_t u = g.neighbour[t][k];
        if (u < 0 || label[u] >= 0 || g.area[u] <= 0) continue;
        // Needles (whose angles say nothing) are passed through to triangles of the plane.
        const bool join = needle[u] || (needle[t] ? dot(g.normal[u], g.normal[s]) >= cos_eps
                                                  : g.dihedral[t][k] <= o.normal_eps_rad);
        if (!join) continue;
        label[u] = static_cast<int>(s);
        stack.push_back(static_cast<std::uint32_t>(u));
      }
    }
    double lo = 1e300, hi = -1e300;
    for (std::uint32_t t : tris) {
      if (needle[t]) continue;
      const double d = wrap_angle(g.theta[t] - g.theta[s]);
      lo = std::min(lo, d + g.span_lo[t]);
      hi = std::max(hi, d + g.span_hi[t]);
    }
    const double sp = std::min(hi - lo, 2 * M_PI);
    for (std::uint32_t t : tris)
      if (!needle[t]) out[t] = std::max(sp, g.span(t));
  }
  return out;
}

double span_sagitta(const ComponentGeometry& g, std::size_t t) {
  double rmax = 0;
  for (int k = 0; k < 3; ++k) rmax = std::max(rmax, g.vertex_cyl[g.mesh->triangles[t][k]].r);
  return rmax * (1 - std::cos(0.5 * std::min(g.span(t), M_PI)));
}

// Facets wider than Δθ_max make a polygon C_k only when they are k equal facets: a patch of
// wide chord facets whose vertices lie on one (r, z) curve but whose spans differ (an
// unstructured mesh of a cylinder, a cone tessellated with 14 segments at one end and more
// at the other) is a coarsely tessellated circle, and its facets are revolution candidates
// (the decisive probe test still follows). A regular polygon (every facet of the patch the
// same span) stays a polygon, and Δθ_max decides as before.
void mark_coarse_circles(const ComponentGeometry& g, const Tolerance& tol, const ClassifyOptions& o, FaceSplit& fs) {
  const std::size_t nt = g.size();
  fs.coarse.assign(nt, 0);
  std::vector<std::uint8_t> wide(nt, 0), member(nt, 0);
  bool any = false;
  for (std::size_t t = 0; t < nt; ++t) {
    if (g.area[t] <= 0 || fs.perpendicular[t]) continue;
    const double sp = g.span(t);
    if (fs.revolution[t]) {
      member[t] = 1;
      continue;
    }
    if (sp <= o.delta_theta_max_rad || sp >= M_PI) continue;
    double bend = 0;
    for (int k = 0; k < 3; ++k)
      if (g.neighbour[t][k] >= 0 && g.dihedral[t][k] <= o.sharp_angle_rad) bend = std::max<double>(bend, g.dihedral[t][k]);
    if (std::abs(g.n_theta[t]) <= std::sin(0.5 * sp) + std::sin(0.5 * bend) + noise_eps(g, t, tol, o))
      wide[t] = member[t] = 1, any = true;
  }
  if (!any) return;
  std::vector<int> label(nt, -1);
  std::vector<std::uint32_t> stack, tris;
  for (std::size_t s = 0; s < nt; ++s) {
    if (!wide[s] || label[s] >= 0) continue;
    // The patch: wide and narrow revolution facets joined across edges no sharper than the
    // facets' own spans (chord facets of one circle meet at about their span).
    tris.clear();
    label[s] = static_cast<int>(s);
    stack.assign(1, static_cast<std::uint32_t>(s));
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      tris.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const std::int32_t u = g.neighbour[t][k];
        if (u < 0 || !member[u] || label[u] >= 0) continue;
        const double limit = std::max(o.sharp_angle_rad, std::max(g.span(t), g.span(static_cast<std::size_t>(u))));
        if (g.dihedral[t][k] > limit + o.normal_eps_rad) continue;
        label[u] = static_cast<int>(s);
        stack.push_back(static_cast<std::uint32_t>(u));
      }
    }
    // Judged on the wide facets and their edge neighbours in the patch (the patch itself may
    // run smoothly over other surfaces of revolution whose vertices share no one curve).
    {
      std::vector<std::uint32_t> local;
      for (std::uint32_t t : tris) {
        bool keep = wide[t] != 0;
        for (int k = 0; k < 3 && !keep; ++k) {
          const std::int32_t u = g.neighbour[t][k];
          keep = u >= 0 && wide[u] && label[u] == static_cast<int>(s);
        }
        if (keep) local.push_back(t);
      }
      tris.swap(local);
    }
    // Regular: every facet of the patch spans the same angle (a k-gon).
    double sp_min = 1e300, sp_max = 0, r_min = 1e300, ptol = tol.floor_abs();
    for (std::uint32_t t : tris) {
      sp_min = std::min(sp_min, g.span(t)), sp_max = std::max(sp_max, g.span(t));
      r_min = std::min(r_min, g.r[t]);
      ptol = std::max(ptol, g.local_tol[t]);
    }
    const double ang_tol = std::max(0.02 * sp_max, r_min > 0 ? 2 * ptol / r_min : 0.0);
    if (sp_max - sp_min <= ang_tol) continue;
    // One (r, z) curve: the vertices sorted along the longer of their r and z ranges, each
    // within the tolerance of the chord between its neighbours in that order.
    std::vector<std::pair<double, double>> su;
    double r0 = 1e300, r1 = -1e300, z0 = 1e300, z1 = -1e300;
    for (std::uint32_t t : tris)
      for (int k = 0; k < 3; ++k) {
        const Cylindrical& c = g.vertex_cyl[g.mesh->triangles[t][k]];
        r0 = std::min(r0, c.r), r1 = std::max(r1, c.r), z0 = std::min(z0, c.z), z1 = std::max(z1, c.z);
      }
    const bool by_z = z1 - z0 >= r1 - r0;
    for (std::uint32_t t : tris)
      for (int k = 0; k < 3; ++k) {
        const Cylindrical& c = g.vertex_cyl[g.mesh->triangles[t][k]];
        su.push_back(by_z ? std::make_pair(c.z, c.r) : std::make_pair(c.r, c.z));
      }
    std::sort(su.begin(), su.end());
    su.erase(std::unique(su.begin(), su.end()), su.end());
    bool on_curve = true;
    for (std::size_t i = 1; on_curve && i + 1 < su.size(); ++i) {
      const auto &a = su[i - 1], &b = su[i], &c = su[i + 1];
      const double ds = c.first - a.first;
      const double pred = ds > 0 ? a.second + (c.second - a.second) * (b.first - a.first) / ds : 0.5 * (a.second + c.second);
      on_curve = std::abs(b.second - pred) <= 2 * ptol;
    }
    if (!on_curve) continue;
    for (std::uint32_t t : tris)
      if (wide[t]) fs.coarse[t] = 1, fs.revolution[t] = 1;
  }
}

}  // namespace

FaceSplit split_faces(const ComponentGeometry& g, const SurfaceDistance& surface, const CylindricalFrame& frame,
                      const Tolerance& tol, const ClassifyOptions& o) {
  const std::size_t nt = g.size();
  FaceSplit fs;
  // Needles (a boolean leaves slivers of width ~1e-13 where a cut passes through a vertex of
  // the other solid): their normals say nothing, so they form no face of their own.
  fs.negligible.assign(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    double longest = 0;
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, norm(g.mesh->vertices[g.mesh->triangles[t][(k + 1) % 3]] -
                                       g.mesh->vertices[g.mesh->triangles[t][k]]));
    if (longest > 0 && 2 * g.area[t] / longest <= 1e-9 * tol.diagonal()) fs.negligible[t] = 1;
  }
  fs.revolution.assign(nt, 0);
  fs.perpendicular.assign(nt, 0);
  const std::vector<double> plane_span = coplanar_spans(g, fs.negligible, o);
  // 1. Per triangle: |n·e_θ(c)| ≤ sin(Δθ_P/2) + ε, Δθ_P the span of the triangle's coplanar patch
  //    (its chord facet); facets wider than Δθ_max are polygon facets.
  for (std::size_t t = 0; t < nt; ++t) {
    if (g.area[t] <= 0) {
      fs.revolution[t] = 1;  // degenerate: takes no area, blocks nothing
      continue;
    }
    const double eps = noise_eps(g, t, tol, o);
    if (std::abs(g.n_z[t]) >= std::cos(eps)) {
      fs.revolution[t] = 1;
      fs.perpendicular[t] = 1;
      continue;
    }
    const double sp = plane_span[t];
    if (sp > o.delta_theta_max_rad) continue;
    // A chord facet's normal deviates from the surface normal by up to half its angle to its
    // smooth neighbours (Delaunay facets of a fillet tilt circumferentially by their
    // meridional bending): that deviation may show in e_θ too.
    double bend = 0;
    for (int k = 0; k < 3; ++k)
      if (g.neighbour[t][k] >= 0 && g.dihedral[t][k] <= o.sharp_angle_rad) bend = std::max<double>(bend, g.dihedral[t][k]);
    const double nt_theta = std::abs(g.n_theta[t]);
    if (nt_theta <= std::sin(0.5 * sp) + std::sin(0.5 * bend) + eps) fs.revolution[t] = 1;
  }
  mark_coarse_circles(g, tol, o, fs);
  const std::vector<std::uint8_t> candidate = fs.revolution;
  // Probe tolerance: a coarse circle's facets carry their own span's sagitta.
  std::vector<double> ptol(g.local_tol);
  for (std::size_t t = 0; t < nt; ++t)
    if (fs.coarse[t]) ptol[t] = std::max(ptol[t], tol.local(span_sagitta(g, t)));

  // 2. The decisive test per candidate patch: rotated probes must stay on revolution facets
  //    of the component (a hole wall's strip facing the axis passes the per-triangle test,
  //    but its probes, rotated off the strip, land on the wall's other facets or nowhere).
  //    Patches in a plane ⟂ axis are tested too: the facet of a radial port's wall that
  //    happens to be horizontal is a strip of that plane, not a face of revolution.
  std::vector<std::uint8_t> smooth;
  compute_smooth(g, fs.revolution, fs.perpendicular, fs.coarse, o, smooth);
  std::vector<std::uint8_t> probe_member(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) probe_member[t] = fs.revolution[t] && g.area[t] > 0;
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
        if (candidate[u] && h.distance <= std::max(ptol[t], ptol[u])) {
          centroid_ok = true;
          break;
        }
      }
      bool vertices_ok = centroid_ok;
      // In a plane ⟂ axis a rotated vertex stays in the plane: the centroid decides (a
      // polygonal boundary's corner rotated by half a fan facet leaves the face, and the
      // face is still one of revolution, pseudo-axisymmetric by its loop).
      const double half = fs.perpendicular[t] ? 0.0 : 0.5 * g.span(t);
      for (int k = 0; k < 3 && vertices_ok && half > 0; ++k) {
        const Vec3& v = g.mesh->vertices[g.mesh->triangles[t][k]];
        bool ok = false;
        for (double sgn : {1.0, -1.0}) {
          const SurfaceDistance::Hit h = surface.closest(frame.rotate(v, sgn * half));
          if (h.triangle >= 0 && h.distance <= std::max(ptol[t], ptol[static_cast<std::size_t>(h.triangle)])) {
            ok = true;
            break;
          }
        }
        vertices_ok = ok;
      }
      if (centroid_ok && vertices_ok) pass_area += g.area[t];
    }
    if (total_area > 0 && pass_area < o.probe_pass_fraction * total_area)
      for (std::uint32_t t : members[p]) fs.revolution[t] = 0, fs.perpendicular[t] = 0;
  }

  // 3. Faces: triangles of one class between sharp edges.
  regrow_faces(g, frame, o, fs);
  return fs;
}

void regrow_faces(const ComponentGeometry& g, const CylindricalFrame& frame, const ClassifyOptions& o, FaceSplit& fs) {
  (void)frame;
  if (fs.coarse.size() != g.size()) fs.coarse.assign(g.size(), 0);
  compute_smooth(g, fs.revolution, fs.perpendicular, fs.coarse, o, fs.smooth);
  if (fs.negligible.size() != g.size()) fs.negligible.assign(g.size(), 0);
  // Faces of the other triangles first (through needles); each needle then joins the face
  // most of its labelled neighbours have (ties: the first), in rounds from the labelled ones
  // (deterministic), and takes its class; needles with no labelled neighbour at all make
  // faces of their own.
  fs.face_count = grow_over_needles(g, fs.revolution, fs.smooth, fs.negligible, o, fs.face);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::pair<std::uint32_t, int>> assign;
    for (std::size_t t = 0; t < g.size(); ++t) {
      if (fs.face[t] >= 0) continue;
      int best = -1, best_votes = 0;
      for (int k = 0; k < 3; ++k) {
        const std::int32_t u = g.neighbour[t][k];
        if (u < 0 || fs.face[u] < 0) continue;
        int votes = 0;
        for (int j = 0; j < 3; ++j) {
          const std::int32_t v = g.neighbour[t][j];
          votes += v >= 0 && fs.face[v] == fs.face[u];
        }
        if (votes > best_votes) best = u, best_votes = votes;
      }
      if (best >= 0) assign.push_back({static_cast<std::uint32_t>(t), best});
    }
    for (const auto& [t, u] : assign) {
      fs.face[t] = fs.face[u];
      fs.revolution[t] = fs.revolution[u];
      fs.perpendicular[t] = fs.perpendicular[u];
      changed = true;
    }
  }
  std::vector<std::uint8_t> rest(g.size(), 0);
  bool left = false;
  for (std::size_t t = 0; t < g.size(); ++t) rest[t] = fs.face[t] < 0, left |= fs.face[t] < 0;
  if (left) {
    std::vector<int> label;
    grow(g, fs.revolution, fs.smooth, label, &rest);
    for (std::size_t t = 0; t < g.size(); ++t)
      if (label[t] >= 0) fs.face[t] = fs.face_count + label[t];
    fs.face_count = *std::max_element(fs.face.begin(), fs.face.end()) + 1;
  }
}

}  // namespace symhex::detail
