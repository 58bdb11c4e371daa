#pragma once
// Internal: the footprints of one component, the (r, z) union of the images of its
// cyclic and non-axisymmetric faces' triangles.
#include <array>
#include <cstdint>
#include <vector>

#include "symhex/core/axis.h"
#include "symhex/core/tolerance.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex::detail {

/// The (r, z) images of a component's footprint triangles, counter-clockwise; triangles
/// whose image has an area within 16 floor² are left out (as they always were).
struct FootprintTriangles {
  std::vector<std::array<Vec2, 3>> images;
  std::vector<std::int32_t> face;  ///< face id per image
};
FootprintTriangles collect_footprint_triangles(const TriangleMesh& mesh, const CylindricalFrame& frame,
                                               const MeridianComponentInput& input, const Tolerance& tolerance);

/// Footprints from the outline: the union of the images is bounded by the images of the
/// edges across which the number of covering images changes (the footprint faces'
/// boundary edges and the fold edges, where the (r, z) map's orientation flips; edges
/// of images that coincide are summed first). Only those segments go into one exact
/// arrangement; its faces get their cover count by a walk from the unbounded face, and
/// the union is the faces of positive count. Cost near-linear in the triangles plus
/// the crossings of the outline segments. Same regions as the join of every image.
std::vector<Footprint> compute_footprints(const TriangleMesh& mesh, std::int32_t component,
                                          const CylindricalFrame& frame, const MeridianComponentInput& input,
                                          const Tolerance& tolerance);

/// The reference: one Polygon_set_2 join of every image (exact, but minutes and gigabytes
/// on fine meshes whose images nearly coincide). For tests and as the fallback.
std::vector<Footprint> compute_footprints_by_join(const TriangleMesh& mesh, std::int32_t component,
                                                  const CylindricalFrame& frame, const MeridianComponentInput& input,
                                                  const Tolerance& tolerance);

}  // namespace symhex::detail
