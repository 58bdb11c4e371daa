#pragma once
// The bounded faces of a planar graph of quad-mesher curves (used by the column mesher's
// traced cross-sections and by the half cross-section of a reflected column).
#include <string>
#include <vector>

#include "symhex/quadmesh/quad_mesh_input.h"

namespace symhex::detail {

/// The bounded faces of the graph of curves `use` (polylines between `points`; closed curves
/// excluded), traced with the face on the left: counter-clockwise loops of (curve, reversed),
/// in the order of their first dart (deterministic).
/// @throws InternalError naming `name` when the graph is broken (a dart without its twin, a
///         face that does not close).
std::vector<std::vector<CurveRef>> trace_curve_faces(const std::vector<Vec2>& points, const std::vector<Curve>& curves,
                                                     const std::vector<int>& use, const std::string& name);

/// The closed polyline of a face traced by trace_curve_faces (first point not repeated).
std::vector<Vec2> face_polygon(const std::vector<Vec2>& points, const std::vector<Curve>& curves,
                               const std::vector<CurveRef>& face);

}  // namespace symhex::detail
