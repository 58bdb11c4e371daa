#pragma once
// Internal steps of the meridian stage (plain arrays; the CGAL part is in build_meridian_arrangement.cpp).
#include <vector>

#include "symhex/core/axis.h"
#include "symhex/core/tolerance.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex::detail {

/// Chains of every face of revolution of one component (one chain per connected patch).
/// A chain whose face covers the axis ends with a point on r = 0.
std::vector<ProfileChain> extract_profile_chains(const TriangleMesh& mesh, std::int32_t component,
                                                 const CylindricalFrame& frame,
                                                 const MeridianComponentInput& input,
                                                 const Tolerance& tolerance, double simplify_factor);

/// Chains of the footprint faces (cyclic, non-axisymmetric) whose (r, z) image is a curve
/// (they lie on a surface of revolution: a gear's flat web and rim faces, whose outline runs
/// round the teeth), cut to the parts that are neither inside or along one of the component's
/// `footprints` nor along one of its `chains` (within the contact tolerance); oriented with
/// the material on their left, marked `envelope`. With them the component's revolved profile,
/// closed by its footprints, bounds a region (DESIGN.md §3).
std::vector<ProfileChain> extract_envelope_chains(const TriangleMesh& mesh, std::int32_t component,
                                                  const CylindricalFrame& frame, const MeridianComponentInput& input,
                                                  const std::vector<Footprint>& footprints,
                                                  const std::vector<ProfileChain>& chains, const Tolerance& tolerance,
                                                  double simplify_factor);

/// Joins a component's chains into closed loops (outer CCW, holes CW), closing on r = 0.
ComponentProfile assemble_component_profile(const std::vector<ProfileChain>& chains, std::int32_t component,
                                            bool all_faces_revolution, const Tolerance& tolerance);

/// Douglas-Peucker simplification within tol_abs keeping the end points.
std::vector<Vec2> simplify_polyline(const std::vector<Vec2>& points, double tol_abs);

/// Finds coinciding chains of different components (within the contact tolerance) with the
/// material on opposite sides. Pieces with the material on the same side are not contacts;
/// real overlaps are caught (with their area) by the arrangement's overlap check.
std::vector<AxisymmetricInterface> find_axisymmetric_interfaces(const std::vector<ComponentProfile>& profiles,
                                                                const std::vector<ProfileChain>& chains,
                                                                const std::vector<std::string>& names,
                                                                const Tolerance& tolerance,
                                                                std::vector<NearContact>* near_contacts = nullptr);

/// Near contacts are looked for out to this multiple of the contact tolerance.
inline constexpr double kNearContactFactor = 10.0;

/// Distance from p to the segment ab.
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace symhex::detail
