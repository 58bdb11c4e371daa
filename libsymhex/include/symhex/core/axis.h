#pragma once
/// @file axis.h  The axis of rotation and cylindrical coordinates (r, θ, z) about it.
#include <string>
#include <string_view>

#include "symhex/core/vec3.h"

namespace symhex {

/// The global axis of rotation: a point on it and a unit direction.
struct Axis {
  Vec3 point{0, 0, 0};
  Vec3 direction{0, 0, 1};  ///< unit length
};

/// Builds an axis, normalising the direction.
/// @throws UsageError when the direction is zero or any value is non-finite.
Axis make_axis(const Vec3& point, const Vec3& direction);

/// Parses `PX,PY,PZ,DX,DY,DZ` (the `--axis` option).
/// @throws UsageError naming the text when it is not six finite numbers or the direction is zero.
Axis parse_axis(std::string_view text);

/// Cylindrical coordinates: r ≥ 0 (model units), θ ∈ (-π, π] (radians), z along the axis
/// direction from the axis point (model units).
struct Cylindrical {
  double r = 0, theta = 0, z = 0;
};

/// Converts between Cartesian and cylindrical coordinates about one axis. The reference
/// direction (θ = 0) is fixed deterministically from the axis alone: the projection onto
/// the plane ⟂ axis of the world basis vector least aligned with the direction.
class CylindricalFrame {
 public:
  explicit CylindricalFrame(const Axis& axis);

  const Axis& axis() const { return axis_; }
  const Vec3& e_z() const { return axis_.direction; }
  const Vec3& e_x() const { return e_x_; }  ///< θ = 0
  const Vec3& e_y() const { return e_y_; }  ///< θ = π/2

  Cylindrical to_cylindrical(const Vec3& p) const;
  Vec3 to_cartesian(const Cylindrical& c) const;
  /// Unit radial direction at p (e_x for a point on the axis).
  Vec3 e_r(const Vec3& p) const;
  /// Unit circumferential direction at p (e_y for a point on the axis).
  Vec3 e_theta(const Vec3& p) const;
  /// p rotated by angle (radians, right-handed about the direction).
  Vec3 rotate(const Vec3& p, double angle) const;

 private:
  Axis axis_;
  Vec3 e_x_, e_y_;
};

}  // namespace symhex
