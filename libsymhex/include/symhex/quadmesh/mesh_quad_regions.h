#pragma once
/// @file mesh_quad_regions.h  The 2D all-quad mesher: one QuadMesh over every region of a
/// planar graph, with every prescribed boundary node kept exactly.
///
/// A region with Region::corners is always "mapped" between those corners (hard opposite
/// sides, no fallback; see quad_mesh_input.h). Otherwise, per region, in order of
/// preference (QuadMeshOptions::allow_*):
///   - "mapped": one loop with 4 corners (angle ≈ 90°), all other points sides (≈ 180°),
///     opposite sides with equal counts → transfinite interpolation with the boundary's
///     own spacing;
///   - "submapped": one loop whose corners classify as end/side/corner/reversal
///     (Whiteley et al. 1996) with the loop equations met → a structured grid in the
///     integer (i, j) plane, interior nodes by a harmonic map;
///   - "ogrid": (QuadMeshInput::meridian) a one-loop region with one straight run on the
///     axis r = 0: a half O-grid (core block on the axis, three blocks to the rim), then
///     smoothing;
///   - "free": any loops, each with an even count → CGAL constrained Delaunay triangulation
///     on every other boundary node (no boundary node added), each triangle split into 3
///     quads (the skipped node is the split point of its boundary edge), then smoothing
///     that never moves a boundary node and never inverts a quad.
/// A mapped/submapped result with an inverted quad, or worse than the free mesh would be,
/// falls back to "free" (so every loop is kept even by interval assignment).
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/error.h"
#include "symhex/core/quad_mesh.h"
#include "symhex/quadmesh/interval_assignment.h"
#include "symhex/quadmesh/measure_quad_quality.h"
#include "symhex/quadmesh/quad_mesh_input.h"

namespace symhex {

/// One region that cannot be meshed (an inverted or degenerate quad whatever the method):
/// a GeometryError that also carries the region's Region::label, so that a caller meshing
/// many cells in one graph can leave that region's cell out and mesh the rest again.
class QuadRegionError : public GeometryError {
 public:
  QuadRegionError(std::int32_t region_label, const std::string& message) : GeometryError(message), label_(region_label) {}
  std::int32_t region_label() const { return label_; }

 private:
  std::int32_t label_;
};

struct QuadMeshOptions {
  bool allow_mapped = true;
  bool allow_submapped = true;
  /// A corner classifies as end/side/corner/reversal when its interior angle is within
  /// this of 90°/180°/270°/360° (radians); otherwise the region is not (sub)mappable.
  double corner_tolerance_rad = 0.7854;
  /// Free regions: a junction turning more than this (radians) is a sharp corner; interval
  /// assignment softly asks for an even count between consecutive sharp corners so all of
  /// them become triangle vertices of the split (a skipped reflex corner makes poor quads).
  double sharp_corner_rad = 0.6109;
  int smoothing_iterations = 30;   ///< free regions: passes of constrained smoothing
  /// The quality bounds of a mesh (those of the swept hexes, which inherit their quad's
  /// quality): min scaled Jacobian and share of quads with scaled Jacobian >= 0.5.
  double accept_min_scaled_jacobian = 0.3;
  double accept_share_ge_0_5 = 0.95;
  /// A result outside the bounds, with a free region below scaled Jacobian 0.5 and at most
  /// this many quads, is meshed again with the poor free regions' sizes (and their own free
  /// curves' sizes) scaled by each of retry_size_factors in turn. Kept: the fewest quads
  /// among the meshes within the bounds (then the better quality); when none is, the best
  /// quality (min SJ, then share >= 0.5). A result within the bounds is kept unchanged.
  std::size_t max_retry_quads = 20000;
  std::vector<double> retry_size_factors{0.8, 0.65, 1.25, 0.5};
  /// One more retried mesh (same sizes) with soft_weight times this: the (sub)map loop
  /// equations nearly hard, so a face the interval costs left free is tried structured.
  /// <= 1: not tried.
  double retry_soft_weight_scale = 25.0;
  /// A kFree curve (named by no periodic pair or count link) whose polyline turns more
  /// than this (radians) at a shape vertex is meshed as pieces split there, so the corner
  /// is a node and a junction of the corner classification (a slot's U-shaped wall traced
  /// as one curve: the region becomes submappable). 0 = never split. curve_nodes and
  /// curve_counts are always per input curve.
  double shape_corner_rad = 0.6109;
  double soft_weight = 4.0;        ///< cost of one interval of violated loop equation (a curve
                                   ///< doubling its target count costs 2)
  IntervalOptions intervals;
};

struct RegionMeshReport {
  std::string name;
  std::string method;              ///< "mapped", "submapped", "ogrid" or "free"
  std::size_t quads = 0;
  double min_scaled_jacobian = 0;
  double min_corner_angle_rad = 0; ///< smallest boundary corner angle α_min of the region
  /// Boundary corners sharper than asin(1/3) ≈ 19.5°, where the quality bound
  /// min(0.3, 0.9 sin α_min) falls below 0.3: the exempt corners, with their angles.
  std::vector<Vec2> exempt_corners;
  std::vector<double> exempt_corner_angles_rad;
};

struct QuadMeshResult {
  /// All regions; region_ids[q] = Region::label of the region of quad q.
  QuadMesh mesh;
  /// Per curve, its node indices into mesh.nodes from start to end, endpoints included
  /// (size = count + 1; a closed curve repeats its first node last).
  std::vector<std::vector<std::uint32_t>> curve_nodes;
  std::vector<int> curve_counts;   ///< interval count per curve
  std::vector<RegionMeshReport> regions;
  QuadQuality quality;
};

/// Meshes every region of `input`. Throws InputError on a malformed input (bad index,
/// an open loop, an outer loop not counter-clockwise, a hole not clockwise, a
/// self-intersecting or crossing boundary, fewer than 3 points in a loop, a prescribed
/// node list on a periodic target), GeometryError when interval assignment is infeasible
/// (the conflicting curves named; e.g. an odd prescribed loop count in a region that
/// needs the all-quad split) or a region cannot be meshed without an inverted quad.
QuadMeshResult mesh_quad_regions(const QuadMeshInput& input, const QuadMeshOptions& options = {});

}  // namespace symhex
