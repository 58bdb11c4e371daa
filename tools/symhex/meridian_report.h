#pragma once
// Shared by `symhex interfaces`, `symhex mesh`: classification -> meridian arrangement, and
// the report's `interfaces` and `meridian` entries.
#include <optional>

#include "cli.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex::cli {

/// ClassifyOptions from --delta-theta-max DEG (facets wider than this make a polygon, not a circle).
ClassifyOptions classify_options_from_args(const Args& args);

/// report.json `interfaces`: [{components, faces, area, class, order, exact, match, length, max_deviation}].
Json interfaces_json(const MeridianArrangement& arrangement);
/// report.json `meridian`: counts of the arrangement and each component's profile state.
Json meridian_json(const MeridianArrangement& arrangement, const Assembly& assembly);

}  // namespace symhex::cli
