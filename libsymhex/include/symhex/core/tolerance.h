#pragma once
/// @file tolerance.h  Tolerances tied to the model's scale (DESIGN.md §4). No bare eps elsewhere.
#include <algorithm>

#include "symhex/core/bbox.h"

namespace symhex {

/// Every tolerance knob, with its unit in the suffix: `_rel` fraction of the assembly
/// diagonal L, `_abs` model units, `_rad` radians, plain factors unitless.
struct ToleranceOptions {
  double floor_rel = 1e-7;      ///< absolute floor, as a fraction of L
  double float32_rel = 6e-8;    ///< float32 rounding noise, as a fraction of the largest |coordinate|
  double chord_factor = 2.0;    ///< local tolerance = max(floor, chord_factor · chord sagitta)
  double weld_rel = 1e-6;       ///< `--repair` welds vertices closer than this (fraction of L)
  double contact_rel = 1e-3;    ///< deepest gap/overlap still taken as contact (fraction of L)
};

/// The tolerance object made once per assembly from its bounding box.
class Tolerance {
 public:
  Tolerance() = default;
  Tolerance(const BBox& assembly_box, const ToleranceOptions& options = {});
  /// From L itself (model units) and the largest |coordinate| of the input (its float32 noise).
  Tolerance(double diagonal_abs, double max_abs_coordinate, const ToleranceOptions& options = {});

  const ToleranceOptions& options() const { return options_; }
  double diagonal() const { return diagonal_; }           ///< L, model units
  double floor_abs() const { return floor_abs_; }         ///< max(floor_rel·L, float32 noise), model units
  double weld_abs() const { return options_.weld_rel * diagonal_; }
  double contact_abs() const { return std::max(options_.contact_rel * diagonal_, floor_abs_); }
  /// Local tolerance where the surface's chord sagitta is `sagitta_abs` (model units).
  double local(double sagitta_abs) const {
    return std::max(floor_abs_, options_.chord_factor * sagitta_abs);
  }

 private:
  ToleranceOptions options_;
  double diagonal_ = 0;
  double floor_abs_ = 0;
};

/// Sagitta of a chord of length `chord_abs` whose end normals differ by `normal_angle_rad`
/// (the dihedral angle of two facets, or the angular span of a facet on a circle):
/// s = c/2 · tan(φ/4), exact for a circular arc.
double chord_sagitta(double chord_abs, double normal_angle_rad);

struct Assembly;
struct Axis;

/// L of an assembly about its axis: the diagonal of the box circumscribing the assembly's
/// enclosing cylinder, sqrt(8 r_max² + (z_max − z_min)²), r and z about `axis`. It is the
/// bounding-box diagonal of an axisymmetric assembly whose axis is a coordinate axis, and unlike
/// the world bounding box it does not change when the input is turned or moved (a tilted axis):
/// every stage after axis detection scales its tolerances and its default size (L / 40) by it,
/// so the same part gives the same mesh however it is placed. 0 for an assembly with no vertex.
double measure_axis_diagonal(const Assembly& assembly, const Axis& axis);

/// The tolerance of an assembly about its axis: L from measure_axis_diagonal, the float32 floor
/// from the largest world |coordinate| (a property of where the coordinates are). Falls back to
/// the bounding box when L is 0.
Tolerance make_axis_tolerance(const Assembly& assembly, const Axis& axis, const ToleranceOptions& options = {});

/// Makes the assembly tolerance (same as the constructor; reads better at call sites).
inline Tolerance make_tolerance(const BBox& assembly_box, const ToleranceOptions& options = {}) {
  return Tolerance(assembly_box, options);
}

}  // namespace symhex
