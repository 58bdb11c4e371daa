#pragma once
// The graded nodes of a transition band's caps (its linking sides in the profile mesh):
// template rows want to be about 1.5 of their own fine edge high (docs/transitions.md), so
// the rows across the band are graded, not equal.
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex::detail {

/// Interior nodes of the polyline `line` (first point to last), at the arc-length fractions
/// `fractions` (0 .. 1, measured from the fine end; first 0 and last 1 are the ends and not
/// returned), in the polyline's own order. `fine_at_start`: the fine side is line.front().
std::vector<Vec2> place_band_cap_nodes(const std::vector<Vec2>& line, bool fine_at_start,
                                       const std::vector<double>& fractions);

}  // namespace symhex::detail
