#include "symhex/core/tolerance.h"

#include <cmath>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"

namespace symhex {

Tolerance::Tolerance(const BBox& box, const ToleranceOptions& options)
    : options_(options), diagonal_(box.diagonal()) {
  floor_abs_ = std::max(options_.floor_rel * diagonal_, options_.float32_rel * box.max_abs_coordinate());
}

Tolerance::Tolerance(double diagonal_abs, double max_abs_coordinate, const ToleranceOptions& options)
    : options_(options), diagonal_(diagonal_abs) {
  floor_abs_ = std::max(options_.floor_rel * diagonal_, options_.float32_rel * max_abs_coordinate);
}

double measure_axis_diagonal(const Assembly& assembly, const Axis& axis) {
  double r2_max = 0, z_min = 1e300, z_max = -1e300;
  for (const Component& c : assembly.components)
    for (const Vec3& v : c.mesh.vertices) {
      const Vec3 q = v - axis.point;
      const double z = dot(q, axis.direction);
      const Vec3 rad = q - axis.direction * z;
      r2_max = std::max(r2_max, dot(rad, rad));
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
    }
  if (!(z_max >= z_min)) return 0;
  return std::sqrt(8 * r2_max + (z_max - z_min) * (z_max - z_min));
}

Tolerance make_axis_tolerance(const Assembly& assembly, const Axis& axis, const ToleranceOptions& options) {
  const BBox box = assembly.bbox();
  const double diag = measure_axis_diagonal(assembly, axis);
  if (!(diag > 0)) return Tolerance(box, options);
  return Tolerance(diag, box.max_abs_coordinate(), options);
}

double chord_sagitta(double chord_abs, double normal_angle_rad) {
  return 0.5 * chord_abs * std::tan(0.25 * std::abs(normal_angle_rad));
}

}  // namespace symhex
