#pragma once
/// @file progress.h  Progress reporting from stages (the CLI prints it on stderr).
#include <functional>
#include <string>

namespace symhex {

/// Called with a stage name and a fraction in [0, 1]. Stages call it sparingly (at most a
/// few hundred times per run); an empty function disables reporting.
using ProgressFn = std::function<void(const std::string& stage, double fraction)>;

}  // namespace symhex
