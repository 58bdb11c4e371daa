#pragma once
/// @file classify_assembly.h  The classify stage's entry: symmetry of every component.
#include <optional>

#include "symhex/classify/classify_options.h"
#include "symhex/classify/classify_result.h"
#include "symhex/core/assembly.h"
#include "symhex/core/progress.h"

namespace symhex {

/// Classifies every triangle and face of every component about `axis` (detected with
/// detect_axis when absent), finds cyclic groups, global orders and congruent components.
/// A component with no symmetry about the axis gets order 1 and non-axisymmetric faces.
/// @throws GeometryError when the axis is absent and the assembly has no common axis or
///         several (the message names the components that disagree).
ClassifyResult classify_assembly(const Assembly& assembly, const std::optional<Axis>& axis,
                                 const ClassifyOptions& options = {}, const ProgressFn& progress = {});

}  // namespace symhex
