#pragma once
// Internals of the decompose stage: the cell-graph builder (CGAL, one TU) and the helpers
// the other decompose sources share. Not installed.
#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/decompose/emr.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex::detail {

/// A cut through material inserted into the meridian arrangement (linking sides, transverse
/// cuts, the core rim). Pieces of it that end up between two faces of equal key are removed.
struct CutSegment {
  CutSegment() = default;
  CutSegment(Vec2 a_, Vec2 b_, CellEdgeRole role_ = CellEdgeRole::kCut, std::vector<std::array<std::int32_t, 2>> labels_ = {})
      : a(a_), b(b_), role(role_), labels(std::move(labels_)) {}
  Vec2 a, b;
  CellEdgeRole role = CellEdgeRole::kCut;
  /// A cap line laid on a face of revolution (snap_ragged_caps, decompose_assembly.cpp): its
  /// labels, and only arrangement edges ON the line (not merely near it) serve as pieces of it.
  std::vector<std::array<std::int32_t, 2>> labels;
};

/// What a face of the refined arrangement is: faces of equal key are merged across
/// unlabelled edges. component -1: void (not emitted).
struct FaceKey {
  std::int32_t component = -1;
  std::int32_t kind = 0;     ///< 0 revolve, 1 column segment, 2 core, 3 transition band (column = band index)
  std::int32_t column = -1;  ///< column index (kind 1)
  std::int32_t level = -1;   ///< level interval inside the column (kind 1)
  std::int32_t sub = 0;      ///< sub-strip inside the column (kind 1, side-by-side columns)
  /// The face lies in a footprint region outside every column: dropped when it is a sliver
  /// (area below `sliver_width` × half its perimeter) after merging. Not part of equality.
  bool may_be_sliver = false;
  /// Labelled edges between two faces of equal key that both absorb labels are removed too
  /// (a column whose cap is a pierced face of revolution: its image's chord-sag band inside
  /// the column). Not part of equality.
  bool absorbs_labels = false;
  bool operator==(const FaceKey& o) const {
    return component == o.component && kind == o.kind && column == o.column && level == o.level && sub == o.sub;
  }
  bool operator!=(const FaceKey& o) const { return !(*this == o); }
};

struct CellGraphBuild {
  CellGraph graph;
  std::vector<FaceKey> region_keys;  ///< per graph region
};

/// The meridian arrangement refined by `cuts`, faces keyed by `key_of(interior point)`,
/// unlabelled edges between faces of equal key removed, void faces dropped; cell-graph edges
/// are maximal chains between break vertices (degree ≠ 2, label or role change, a turn
/// sharper than `feature_angle_rad`).
CellGraphBuild build_cell_graph(const MeridianArrangement& arrangement, const std::vector<CutSegment>& cuts,
                                const std::function<FaceKey(const Vec2&)>& key_of, double feature_angle_rad,
                                double sliver_width);

/// A line along which nearby cell-graph vertices are merged (merge_line_vertices): s = `s`
/// (r when `radial` is false, z when true) for the other coordinate e in [e_lo, e_hi].
struct MergeLine {
  bool radial = false;
  double s = 0, e_lo = 0, e_hi = 0;
};

/// Arrangement vertices and cut ends within `tol_abs` of a line that lie within `tol_abs` of
/// each other along it (clusters spanning at most `tol_abs` in e) are moved onto one of them,
/// the one nearest the line (ties: lowest e, then lowest s): a box united with a faceted
/// surface leaves its corner a chord sagitta off the sub-strip line, and the short piece between
/// the two would be a kinked linking side. Returns the number of points moved.
int merge_line_vertices(std::vector<Vec2>& vertices, std::vector<CutSegment>& cuts, const std::vector<MergeLine>& lines,
                        double tol_abs);

/// Per column of `emr` (axial sweep, no residual segment): the radii inside its strip (farther
/// than max(tol_abs, 2 % of the strip width) from its lines) at which the radial line of its
/// sector cut θ0 crosses the surface of exactly one of its components (material beside void),
/// the same within tol_abs at 1/4, 1/2 and 3/4 of its length; empty when there are none or
/// they differ along it. Teeth reaching a free tip circle, cut in a gap: the root circle.
std::vector<std::vector<double>> find_cut_crossings(const Assembly& assembly, const Emr& emr, double tol_abs);

/// Even-odd point-in-loops test.
bool point_in_loops(const std::vector<std::vector<Vec2>>& loops, const Vec2& p);

/// Signed area of a loop.
double loop_area(const std::vector<Vec2>& loop);

/// The points of a region loop walked along its edge uses (first point not repeated).
std::vector<Vec2> loop_points(const CellGraph& graph, const std::vector<EdgeUse>& loop);

/// The points of one edge use, from its start vertex to its end vertex.
std::vector<Vec2> edge_use_points(const CellGraph& graph, const EdgeUse& use);

}  // namespace symhex::detail

namespace symhex::detail {

/// Fills EmrCell::volume from the input tessellation (decompose docs, "Volume accounting"):
/// the divergence theorem with F = (x, y, 0)/2 in the axis frame (F = r/2 e_r: no flux through
/// θ-planes nor z-planes). Each triangle's flux goes to the cell whose (r, z) region holds it
/// (triangles straddling cells are subdivided, pieces by centroid; outside every region: the
/// nearest one); each cut edge r = c between two cells adds ±(c²/2)∫Θ(c, z) dz (Θ the material's
/// angular coverage on the cut, by Gauss points on z-sections), so a component's cells add up
/// to its mesh volume exactly up to rounding. `master_of` maps congruent members to their master.
void measure_cell_volumes(const Assembly& assembly, Emr& emr, const std::vector<std::int32_t>& master_of);

}  // namespace symhex::detail
