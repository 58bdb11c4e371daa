#include "symhex/classify/classify_assembly.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "classify/classify_detail.h"
#include "symhex/classify/detect_axis.h"
#include "symhex/core/tolerance.h"

namespace symhex {

const char* to_string(SymmetryClass c) {
  switch (c) {
    case SymmetryClass::kAxisymmetric: return "axisymmetric";
    case SymmetryClass::kPseudoAxisymmetric: return "pseudo-axisymmetric";
    case SymmetryClass::kCyclic: return "cyclic";
    case SymmetryClass::kNonAxisymmetric: return "non-axisymmetric";
  }
  return "non-axisymmetric";
}

namespace {
// The assembly tolerance, its floor raised to the input's coordinate precision: files written
// with few significant digits (OpenSCAD's STL: 6) are noisier than float32.
//
// L, the scale of every `_rel` tolerance, is the diagonal of the box circumscribing the
// assembly's enclosing cylinder about the axis, sqrt(8 r_max² + (z_max − z_min)²): the
// bounding-box diagonal of an axisymmetric assembly whose axis is a coordinate axis, and
// unchanged by any rigid motion of the input with the axis moved along (the world bounding
// box of a turned assembly is not: DESIGN.md §4, local beats global, and classification is
// invariant under rigid motions). Only the float32 noise, a property of where the
// coordinates are, stays tied to the largest |coordinate|.
Tolerance make_input_tolerance(const Assembly& assembly, const Axis& axis, const ClassifyOptions& options) {
  const BBox box = assembly.bbox();
  std::vector<double> quanta;
  for (const Component& c : assembly.components) {
    const std::size_t step = std::max<std::size_t>(1, c.mesh.vertices.size() / 200);
    for (std::size_t i = 0; i < c.mesh.vertices.size(); i += step) {
      for (int k = 0; k < 3; ++k) {
        const double v = c.mesh.vertices[i][k];
        if (v == 0 || !std::isfinite(v)) continue;
        // Smallest decimal step the value is a multiple of (within double rounding).
        double q = std::pow(10.0, std::floor(std::log10(std::abs(v))));
        for (int d = 0; d < 12; ++d, q /= 10) {
          const double x = v / q;
          if (std::abs(x - std::round(x)) <= 1e-6 * std::abs(x) + 1e-9) break;
        }
        quanta.push_back(q);
      }
    }
  }
  const double diag = measure_axis_diagonal(assembly, axis);
  // The median: round values (z = 10) are exact at any precision and must not decide.
  double quantum = 0;
  if (!quanta.empty()) {
    std::nth_element(quanta.begin(), quanta.begin() + quanta.size() / 2, quanta.end());
    quantum = quanta[quanta.size() / 2];
  }
  ToleranceOptions to = options.tolerance;
  if (!(diag > 0)) return make_tolerance(box, to);
  double floor_rel = to.floor_rel;
  if (quantum > 0) floor_rel = std::max(floor_rel, std::min(1e-4, quantum / diag));
  floor_rel = std::max(floor_rel, to.float32_rel * box.max_abs_coordinate() / diag);
  to.floor_rel = floor_rel;
  to.float32_rel = 0;  // folded into the floor above
  BBox scale;
  scale.extend({0, 0, 0});
  scale.extend({diag, 0, 0});
  return make_tolerance(scale, to);
}
}  // namespace

ClassifyResult classify_assembly(const Assembly& assembly, const std::optional<Axis>& axis,
                                 const ClassifyOptions& options, const ProgressFn& progress) {
  ClassifyResult res;
  res.delta_theta_max_rad = options.delta_theta_max_rad;
  if (axis) {
    res.axis = make_axis(axis->point, axis->direction);
  } else {
    if (progress) progress("classify: axis", 0.0);
    const AxisDetection det = detect_axis(assembly, options);
    res.axis = det.axis;
    res.axis_detected = true;
    res.axis_support = det.support;
  }
  const Tolerance tol = make_input_tolerance(assembly, res.axis, options);
  res.floor_abs = tol.floor_abs();
  const std::size_t nc = assembly.components.size();
  std::vector<detail::ComponentGeometry> geometry(nc);
  std::vector<std::unique_ptr<detail::SurfaceDistance>> surfaces(nc);
  for (std::size_t c = 0; c < nc; ++c) surfaces[c] = std::make_unique<detail::SurfaceDistance>(assembly.components[c].mesh);
  double rev_area = 0, all_area = 0;
  // A detected axis is refined once on the facets the first pass found on full surfaces of
  // revolution (a clean inlier set: no blades, no hole walls), then everything is redone.
  for (int round = 0; round < (res.axis_detected ? 2 : 1); ++round) {
    const CylindricalFrame frame(res.axis);
    res.components.clear();
    rev_area = 0, all_area = 0;
    std::vector<std::vector<std::uint32_t>> inliers(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      if (progress) progress("classify", static_cast<double>(c) / static_cast<double>(nc));
      const TriangleMesh& mesh = assembly.components[c].mesh;
      geometry[c] = detail::make_component_geometry(mesh, frame, tol, options);
      detail::FaceSplit split = detail::split_faces(geometry[c], *surfaces[c], frame, tol, options);
      ComponentSymmetry cs;
      for (int pass = 0; pass < 3; ++pass) {
        cs = ComponentSymmetry{};
        cs.name = assembly.components[c].name;
        cs.triangle_face = split.face;
        cs.faces = detail::describe_faces(geometry[c], split, tol, options);
        std::vector<std::uint32_t> promote;
        detail::detect_cyclic_groups(geometry[c], split, promote, *surfaces[c], frame, options, cs);
        if (promote.empty()) break;
        // Features that survive an arbitrary rotation lie on a surface of revolution after all.
        for (std::uint32_t t : promote) split.revolution[t] = 1;
        detail::regrow_faces(geometry[c], frame, options, split);
      }
      double ra = 0, aa = 0;
      for (std::size_t t = 0; t < geometry[c].size(); ++t) {
        aa += geometry[c].area[t];
        if (split.revolution[t]) ra += geometry[c].area[t];
        const ClassifiedFace& f = cs.faces[split.face[t]];
        if (split.revolution[t] && !split.perpendicular[t] && f.full_extent) inliers[c].push_back(static_cast<std::uint32_t>(t));
      }
      cs.revolution_area_fraction = aa > 0 ? ra / aa : 0;
      rev_area += ra, all_area += aa;
      res.components.push_back(std::move(cs));
    }
    if (round == 0 && res.axis_detected) res.axis = detail::refine_axis(assembly, inliers, res.axis, options);
  }
  const CylindricalFrame frame(res.axis);
  if (!res.axis_detected) res.axis_support = all_area > 0 ? rev_area / all_area : 0;
  if (options.find_congruent && nc >= 2) {
    std::vector<const detail::SurfaceDistance*> sp(nc);
    for (std::size_t c = 0; c < nc; ++c) sp[c] = surfaces[c].get();
    res.congruent = detail::find_congruent_components(assembly, geometry, sp, frame, tol, options);
  }
  if (progress) progress("classify", 1.0);
  return res;
}

}  // namespace symhex
