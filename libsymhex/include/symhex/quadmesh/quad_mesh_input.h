#pragma once
/// @file quad_mesh_input.h  The planar-graph input of the 2D quad mesher (DESIGN.md §3 step 7).
///
/// One input describes a whole arrangement: points, curves between points, and regions
/// bounded by loops of curves. A curve shared by two regions is discretised ONCE, so the
/// two regions' meshes share its nodes exactly; this is how the meridian arrangement of
/// several components is meshed together, and how sub-regions (material masks, cells,
/// components) are kept: an interior constraint curve is simply a curve used by the two
/// regions on either side of it.
///
///     points[0] ---- curve 0 ----> points[1]
///         ^                            |
///      curve 3   region 0 (CCW loop)  curve 1
///         |                            v
///     points[3] <--- curve 2 ----- points[2]
///
/// Coordinates are model units in the plane: (r, z) for a meridian region, (x, y) for a
/// sector cross-section ⟂ the axis, (θ·r, z) or (u, v) for an unrolled section.
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex {

/// How the nodes of a curve are chosen.
enum class CurveMode {
  kFree,       ///< interval count chosen by interval assignment from the target size
  kIntervals,  ///< interval count prescribed (Curve::intervals); nodes spaced by arc length
  kNodes,      ///< interior nodes prescribed (Curve::nodes), kept bitwise; count = nodes + 1
};

/// A polyline from points[start] to points[end] (start == end makes a closed curve, e.g.
/// a circular hole; it then needs at least 3 intervals).
struct Curve {
  int start = -1;                 ///< index into QuadMeshInput::points
  int end = -1;                   ///< index into QuadMeshInput::points
  /// Interior polyline vertices in start → end order (geometry only; empty = straight
  /// segment). Free and kIntervals nodes are placed by arc length along this polyline, so
  /// its vertices are not necessarily nodes.
  std::vector<Vec2> shape;
  CurveMode mode = CurveMode::kFree;
  int intervals = 0;              ///< kIntervals: the count, >= 1
  std::vector<Vec2> nodes;        ///< kNodes: interior nodes, start → end order, kept exactly
  double size = 0;                ///< kFree: target edge length (0 = QuadMeshInput::size)
  std::string name;               ///< shown in messages (default "curve <index>")
};

/// One use of a curve in a loop; reversed walks it from end to start.
struct CurveRef {
  int curve = -1;
  bool reversed = false;
};

/// A region: loops[0] is the outer boundary, counter-clockwise; loops[1..] are holes,
/// clockwise. Consecutive uses must share a point (end of one = start of the next, after
/// orientation), and each loop must close.
struct Region {
  std::vector<std::vector<CurveRef>> loops;
  std::int32_t label = 0;         ///< copied to QuadMesh::region_ids for every quad of the region
  double size = 0;                ///< target size inside the region (0 = QuadMeshInput::size)
  std::string name;               ///< shown in messages (default "region <index>")
};

/// Two curves constrained to carry identical nodes after a rotation about `centre` by
/// `angle_rad` (counter-clockwise): the periodic sides of a sector cross-section. The
/// target curve's nodes are the rotated source nodes (start → start, end → end), so
/// rotating the source node list reproduces the target node list to rounding.
struct PeriodicPair {
  int source_curve = -1;
  int target_curve = -1;
  Vec2 centre{0, 0};
  double angle_rad = 0;
};

/// Extra interval constraints between curves of the input (beyond the automatic ones:
/// prescribed counts, periodic pairs, loop parity, mapped/submapped loop equations).
struct CurveCountLink {
  enum class Kind {
    kEqual,      ///< all curves carry the same count (linking sides of a swept cell)
    kDivisible,  ///< each curve's count is a multiple of `value` (θ divisions M_g = k·lcm)
    kRatio,      ///< count(curves[0]) = value · count(curves[1]) (transition templates 3:1, 4:2)
    kEvenSum,    ///< the sum of the counts is even
  };
  Kind kind = Kind::kEqual;
  std::vector<int> curves;
  int value = 0;
};

/// The planar-graph input.
struct QuadMeshInput {
  std::vector<Vec2> points;
  std::vector<Curve> curves;
  std::vector<Region> regions;
  std::vector<PeriodicPair> periodic;
  std::vector<CurveCountLink> links;
  double size = 0;                ///< global target edge length, model units, > 0
};

/// The planar graph of one polygon with holes (DESIGN.md §5 POLYGON.json): every vertex
/// a point, every edge a straight free curve; outer counter-clockwise, holes clockwise;
/// curve ids run along the outer loop first, then each hole in order.
QuadMeshInput make_polygon_input(const std::vector<Vec2>& outer,
                                 const std::vector<std::vector<Vec2>>& holes, double size);

}  // namespace symhex
