// Components that are rotations of one another about the axis (blades as separate solids,
// a ring of bolts): matched by area, volume and (r, z) box, the angle from the first angular
// moment of their area (refined), verified two-sided at max(local tolerance, contact
// tolerance): separate solids are placed only to within the contact tolerance.
#include <algorithm>
#include <cmath>
#include <complex>

#include "classify/classify_detail.h"

namespace symhex::detail {

namespace {

struct Signature {
  double area = 0, volume = 0, r_min = 1e300, r_max = -1e300, z_min = 1e300, z_max = -1e300, tol = 0;
  std::complex<double> moment;
};

double rms_distance(const ComponentGeometry& a, const std::vector<std::uint32_t>& s, double angle,
                    const CylindricalFrame& frame, const SurfaceDistance& b) {
  double sum = 0;
  for (std::uint32_t t : s) {
    const double d = b.closest(frame.rotate(a.centroid[t], angle)).distance;
    sum += d * d;
  }
  return std::sqrt(sum / std::max<std::size_t>(s.size(), 1));
}

}  // namespace

std::vector<CongruentSet> find_congruent_components(const Assembly& assembly,
                                                    const std::vector<ComponentGeometry>& geometry,
                                                    const std::vector<const SurfaceDistance*>& surfaces,
                                                    const CylindricalFrame& frame, const Tolerance& tol,
                                                    const ClassifyOptions& o) {
  const double placement = tol.contact_abs();
  const std::size_t nc = geometry.size();
  std::vector<Signature> sig(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const ComponentGeometry& g = geometry[c];
    Signature& s = sig[c];
    s.volume = assembly.components[c].mesh.volume();
    for (std::size_t t = 0; t < g.size(); ++t) {
      s.area += g.area[t];
      s.moment += g.area[t] * std::polar(1.0, g.theta[t]);
      s.tol = std::max(s.tol, g.local_tol[t]);
    }
    for (const Cylindrical& v : g.vertex_cyl) {
      s.r_min = std::min(s.r_min, v.r), s.r_max = std::max(s.r_max, v.r);
      s.z_min = std::min(s.z_min, v.z), s.z_max = std::max(s.z_max, v.z);
    }
  }
  std::vector<int> owner(nc, -1);
  std::vector<CongruentSet> sets;
  for (std::size_t i = 0; i < nc; ++i) {
    if (owner[i] >= 0 || geometry[i].size() == 0) continue;
    const Signature& a = sig[i];
    if (std::abs(a.moment) < 1e-3 * a.area) continue;  // nearly axisymmetric: no copies at the same (r, z)
    CongruentSet set;
    set.master = static_cast<int>(i);
    set.members.push_back(static_cast<int>(i));
    set.rotations.push_back(0.0);
    std::vector<std::uint32_t> all_i;
    for (std::uint32_t t = 0; t < geometry[i].size(); ++t)
      if (geometry[i].area[t] > 0) all_i.push_back(t);
    const auto samples_i = pick_evenly(all_i, 2000), coarse_i = pick_evenly(all_i, 200);
    for (std::size_t j = i + 1; j < nc; ++j) {
      if (owner[j] >= 0) continue;
      const Signature& b = sig[j];
      const double diag = std::hypot(std::max(a.r_max, b.r_max) - std::min(a.r_min, b.r_min),
                                     std::max(a.z_max, b.z_max) - std::min(a.z_min, b.z_min));
      const double tm = std::max(4 * std::max(a.tol, b.tol), 0.01 * diag);
      if (std::abs(a.area - b.area) > 0.02 * std::max(a.area, b.area) ||
          std::abs(a.volume - b.volume) > 0.02 * std::max(std::abs(a.volume), std::abs(b.volume)) ||
          std::abs(a.r_min - b.r_min) > tm || std::abs(a.r_max - b.r_max) > tm || std::abs(a.z_min - b.z_min) > tm ||
          std::abs(a.z_max - b.z_max) > tm || std::abs(b.moment) < 1e-3 * b.area)
        continue;
      // Angle from the moments, refined on a coarse sample (instances are tessellated differently).
      double phi = std::arg(b.moment) - std::arg(a.moment);
      double best = rms_distance(geometry[i], coarse_i, phi, frame, *surfaces[j]);
      for (double h = 4e-3; h > 1e-6; h *= 0.5) {
        bool moved = true;
        while (moved) {
          moved = false;
          for (double s : {-1.0, 1.0}) {
            const double e = rms_distance(geometry[i], coarse_i, phi + s * h, frame, *surfaces[j]);
            if (e < best) best = e, phi += s * h, moved = true;
          }
        }
      }
      std::vector<std::uint32_t> all_j;
      for (std::uint32_t t = 0; t < geometry[j].size(); ++t)
        if (geometry[j].area[t] > 0) all_j.push_back(t);
      RotationCheck rc =
          check_rotation(geometry[i], samples_i, phi, frame, geometry[j], *surfaces[j], o.outlier_factor, placement);
      if (!rc.passed(o)) continue;
      rc.merge(check_rotation(geometry[j], pick_evenly(all_j, 2000), -phi, frame, geometry[i], *surfaces[i],
                              o.outlier_factor, placement));
      if (!rc.passed(o)) continue;
      owner[j] = static_cast<int>(i);
      set.members.push_back(static_cast<int>(j));
      set.rotations.push_back(wrap_angle(phi));
      if (rc.worst_abs > set.residual_abs) set.residual_abs = rc.worst_abs, set.threshold_abs = rc.worst_threshold;
    }
    if (set.members.size() >= 2) {
      owner[i] = static_cast<int>(i);
      sets.push_back(std::move(set));
    }
  }
  return sets;
}

}  // namespace symhex::detail
