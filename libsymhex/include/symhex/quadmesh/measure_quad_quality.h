#pragma once
/// @file measure_quad_quality.h  Scaled Jacobian of 2D quads: min / mean / histogram.
#include <array>
#include <vector>

#include "symhex/core/quad_mesh.h"

namespace symhex {

/// Scaled Jacobian of quad q: the minimum over its 4 corners of
/// cross(next - corner, prev - corner) / (|next - corner| · |prev - corner|), in [-1, 1];
/// 1 for a rectangle, <= 0 for an inverted or degenerate corner (a zero-length edge gives -1).
double compute_scaled_jacobian(const QuadMesh& mesh, std::size_t q);

struct QuadQuality {
  std::size_t quads = 0;
  std::size_t inverted = 0;                 ///< quads with scaled Jacobian <= 0
  double min_scaled_jacobian = 0;           ///< 0 quads -> 0
  double mean_scaled_jacobian = 0;
  double share_ge_0_5 = 0;                  ///< fraction of quads with SJ >= 0.5
  /// Counts per bin [k/10, (k+1)/10) for k = 0..9 (SJ = 1 in bin 9; SJ < 0 in bin 0).
  std::array<std::size_t, 10> histogram{};
  double area = 0;                          ///< sum of quad areas (shoelace), model units²
};

/// Quality of all quads, or of the quads whose region_ids equal `region_label` when
/// `only_label` is true.
QuadQuality measure_quad_quality(const QuadMesh& mesh, bool only_label = false,
                                 int region_label = 0);

}  // namespace symhex
