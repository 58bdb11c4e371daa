#pragma once
/// @file bbox.h  Axis-aligned bounding box in model units.
#include <algorithm>
#include <limits>

#include "symhex/core/vec3.h"

namespace symhex {

struct BBox {
  Vec3 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};

  bool empty() const { return !(min.x <= max.x); }
  void extend(const Vec3& p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  void merge(const BBox& b) {
    if (!b.empty()) { extend(b.min); extend(b.max); }
  }
  /// Length of the diagonal (0 for an empty box).
  double diagonal() const { return empty() ? 0.0 : norm(max - min); }
  Vec3 center() const { return (min + max) * 0.5; }
  /// Largest absolute coordinate: drives the float32 noise floor.
  double max_abs_coordinate() const {
    if (empty()) return 0.0;
    return std::max({std::abs(min.x), std::abs(min.y), std::abs(min.z), std::abs(max.x),
                     std::abs(max.y), std::abs(max.z)});
  }
};

}  // namespace symhex
