#pragma once
/// @file write_meridian_svg.h  The picture a user checks first: the meridian arrangement as SVG.
#include <string>
#include <vector>

#include "symhex/meridian/meridian_arrangement.h"

namespace symhex {

/// SVG text of the arrangement in the (r, z) half-plane (r to the right, z up): each
/// component's regions filled in its own colour with its name, footprints hatched and
/// labelled with their orders, interfaces drawn bold, the axis dashed.
std::string meridian_svg(const MeridianArrangement& arrangement, const std::vector<std::string>& component_names);

}  // namespace symhex
