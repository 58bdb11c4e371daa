#pragma once
/// @file make_meridian_inputs.h  From the classification to the meridian stage's input.
#include <vector>

#include "symhex/classify/classify_result.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex {

/// One input per component: axisymmetric and pseudo-axisymmetric faces are faces of
/// revolution; cyclic and non-axisymmetric faces make footprints, with their group orders.
std::vector<MeridianComponentInput> make_meridian_inputs(const ClassifyResult& classification);

}  // namespace symhex
