#include "symhex/core/tolerance.h"

#include <cmath>

namespace symhex {

Tolerance::Tolerance(const BBox& box, const ToleranceOptions& options)
    : options_(options), diagonal_(box.diagonal()) {
  floor_abs_ = std::max(options_.floor_rel * diagonal_, options_.float32_rel * box.max_abs_coordinate());
}

double chord_sagitta(double chord_abs, double normal_angle_rad) {
  return 0.5 * chord_abs * std::tan(0.25 * std::abs(normal_angle_rad));
}

}  // namespace symhex
