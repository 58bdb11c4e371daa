#pragma once
/// @file emr.h  The equivalent meshable representation (EMR, DESIGN.md §2, §3 steps 5-6):
/// what decomposition produces and meshing consumes, and what `emr.json` serialises
/// (schema: docs/emr.md).
///
/// Everything lives in the (r, z) half-plane of the axis plus angles θ about it (radians,
/// from CylindricalFrame::e_x, right-handed about the axis direction):
///
///   * the CELL GRAPH: the meridian arrangement refined by the columns' linking sides, the
///     transverse cuts of columns (interfaces, feature levels), the core rim r = r_core and
///     any cut that makes a cell's region mappable. It is quad-meshed ONCE for the whole
///     assembly (DESIGN.md conformity rule 1): vertices -> QuadMeshInput::points, edges ->
///     curves, regions -> regions.
///   * CELLS: revolve (regions revolved through the angular group's list), sector (one
///     column segment piece of one component), core (a region on the axis, r <= r_core),
///     transition (coarse intent), residual (not hex-meshed: reported).
///   * COLUMNS: stacks of four-sided regions swept from cap to cap, one master sector
///     θ ∈ [theta0, theta0 + 2π/order] plus order-1 rotations (plus a reflection when the
///     mirror test passed).
///   * ANGULAR GROUPS: the cells sharing one angle list θ_j = phase + 2πj/M_g.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/axis.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/core/vec3.h"

namespace symhex {

/// The simulation intent (DESIGN.md §1).
enum class SimulationIntent : std::int32_t {
  kFine = 0,    ///< paper case 1: cyclic divisions propagate through axisymmetric regions
  kCoarse = 1,  ///< paper case 2: transition regions step the circumferential divisions down
};
const char* to_string(SimulationIntent intent);

/// The two EMRs of the fine intent, which must give the same mesh (DESIGN.md §2).
enum class EmrVariant : std::int32_t {
  kMixedDimensional = 0,  ///< revolve cells are (r, z) profiles revolved through M_g
  kAllSolid = 1,          ///< each revolve cell is cut into n sectors of M_g / n divisions; one is meshed and patterned
};

/// How a column's layers run (DESIGN.md §2 swept sector).
enum class SweepKind : std::int32_t {
  kAxial = 0,    ///< linking sides r = const-ish, layers across r; nodes keep (r, θ) from layer to layer
  kRadial = 1,   ///< linking sides z = const-ish, layers across z (radial holes, ports)
  kOblique = 2,  ///< anything else (chamfers, tapers, blades): interior nodes blended per layer
};
const char* to_string(SweepKind kind);

/// "revolve", "sector", "core", "transition", "residual" (the report's cell kinds).
const char* cell_kind_name(CellKind kind);

/// One use of a cell-graph edge in a loop; reversed walks it from vertices[1] to vertices[0].
struct EdgeUse {
  std::int32_t edge = -1;
  bool reversed = false;
};

/// What a cell-graph edge is.
enum class CellEdgeRole : std::int32_t {
  kBoundary = 0,    ///< free surface of one component (one label)
  kInterface = 1,   ///< axisymmetric interface of two components (two labels)
  kAxis = 2,        ///< on r = 0 (closing a region touching the axis)
  kLinking = 3,     ///< a column's linking side through material
  kTransverse = 4,  ///< a column's transverse cut (between two segments)
  kCoreRim = 5,     ///< r = r_core: the rim of a core
  kCut = 6,         ///< any other cut through material (to make a region mappable)
};

/// An edge of the cell graph: a polyline between two vertices.
struct CellEdge {
  std::array<std::int32_t, 2> vertices{-1, -1};
  std::vector<Vec2> shape;  ///< interior polyline points (r, z), vertices[0] -> vertices[1]
  /// (component, face) pairs along it, as in MeridianEdge: one for free surface, two for an
  /// interface, none for a cut through material.
  std::vector<std::array<std::int32_t, 2>> labels;
  CellEdgeRole role = CellEdgeRole::kBoundary;
};

/// A bounded region of the cell graph.
struct CellRegion {
  std::vector<std::vector<EdgeUse>> loops;  ///< outer loop counter-clockwise in (r, z) first, holes clockwise
  std::int32_t component = -1;              ///< component whose material it is (-1: void, never meshed)
  std::int32_t cell = -1;                   ///< the cell it belongs to
  double area = 0;                          ///< (r, z) area
};

/// The planar graph of all cells in the (r, z) half-plane.
struct CellGraph {
  std::vector<Vec2> vertices;               ///< (r, z)
  std::vector<CellEdge> edges;
  std::vector<CellRegion> regions;
};

/// One four-sided piece of a column: a mapped (r, z) region of one component.
///
///   sides[0]: the transverse side towards the column's first cap (layer 0 side)
///   sides[1]: a linking side                      loop order is counter-clockwise:
///   sides[2]: the transverse side towards the      sides[0], sides[1], sides[2], sides[3]
///             column's last cap
///   sides[3]: the other linking side
///
/// The transverse coordinate s runs along sides[0] from sides[3] (s = 0) to sides[1]
/// (s = 1). Consecutive segments share a transverse side: segments[i].sides[2] is
/// segments[i+1].sides[0] walked the other way. Layer k of the segment is the k-th
/// transverse line of the segment's mapped mesh (its linking sides carry equal counts).
struct ColumnSegment {
  std::int32_t region = -1;     ///< cell-graph region
  std::int32_t component = -1;  ///< component whose material the segment is (masks refine it)
  std::int32_t cell = -1;       ///< the sector cell of that component in this segment
  std::array<std::vector<EdgeUse>, 4> sides;
  /// Side-by-side segments (Column::substrip_lines not empty): the level interval (0 = the
  /// first cap's) and the sub-strip (0 = the sides[3] end's) of this segment; the sides[1] /
  /// sides[3] runs then lie on the sub-strip's own lines. Stacked columns: level = index, 0.
  std::int32_t level = -1;
  std::int32_t substrip = 0;
};

/// A closed loop of the master sector's cross-section (a hole, a slot wall, a lug outline).
struct SectionLoop {
  std::int32_t component = -1;
  /// (s, θ): s in [0, 1] the normalised transverse coordinate of the column (see
  /// ColumnSegment), θ radians (absolute, inside [theta0, theta0 + 2π/order]).
  /// First point not repeated.
  std::vector<Vec2> points;
  std::vector<std::int32_t> segments;  ///< the column segments in which this loop bounds material
};

/// A swept column (DESIGN.md §2 Columns): footprints extended across interfaces until
/// both caps are free, overlapping columns merged (order = gcd).
struct Column {
  std::int32_t id = -1;
  std::int32_t order = 1;             ///< n: the master sector spans 2π/n (1: one 360° cell)
  SweepKind sweep = SweepKind::kAxial;
  /// Start of the master sector: a node of the angular group's list, in an angular gap
  /// common to every feature the column holds (no feature is cut by θ = theta0 + 2πk/n).
  double theta0_rad = 0;
  std::int32_t angular_group = -1;
  std::vector<std::int32_t> footprints;  ///< MeridianArrangement::footprints merged into it
  std::vector<std::int32_t> components;  ///< components it passes through
  std::vector<ColumnSegment> segments;   ///< from the first cap to the last
  std::vector<SectionLoop> section;      ///< the master sector's feature loops
  bool reflected = false;                ///< a mirror test passed: half a sector plus a reflection
  double mirror_theta_rad = 0;           ///< the mirror plane (when reflected)
  std::string note;                      ///< how it was built (merged footprints, extensions)
  /// Side-by-side columns: the free-surface / interface lines running along the sweep inside
  /// the strip (r for axial, z for radial; ascending), which split it into
  /// substrip_lines.size() + 1 sub-strips. Empty: one strip (segments stacked).
  std::vector<double> substrip_lines;
  /// The strip's bounding lines (r axial, z radial) and the level lines from the first cap to
  /// the last (both caps included): segments are the material (level, sub-strip) pieces of
  /// that grid; void pieces are swept through, masked out.
  double strip_lo = 0, strip_hi = 0;
  bool radial_strip = false;  ///< strip across z (linking sides z = const), else across r
  std::vector<double> level_lines;
};

/// The cells sharing one angle list θ_j = phase_rad + 2πj/divisions, j = 0..divisions-1.
struct AngularGroup {
  std::int32_t id = -1;
  std::vector<std::int32_t> cells;
  std::vector<std::int32_t> orders;    ///< distinct column orders in the group (ascending)
  std::int32_t lcm = 1;                ///< lcm of the orders (1 when none)
  std::int32_t multiplier = 1;         ///< ×2 where a sector is reflected, ×4 where a core is present
  std::int32_t divisions = 0;          ///< M_g = k · angular_division_unit(group), k from the target size
  double phase_rad = 0;
};

/// The unit every M_g of `group` is a multiple of, the one rule decompose and mesh_emr share:
/// lcm(orders) × 2 when a sector is reflected (each sector's half carries whole divisions),
/// made a multiple of 4 when a core is present (its O-grid rim has four sides): lcm(L·2, 4),
/// not L·2·4 (a C20 group with a core needs 20 | M and 4 | M: 60 divisions do, 80 are not needed).
/// `multiplier` is read as 2 (reflected), 4 (core) or 8 (both).
std::int32_t angular_division_unit(const AngularGroup& group);

/// A transition band of the coarse intent (DESIGN.md §2 Transitions): a four-sided region
/// across which the circumferential divisions step from `fine_divisions` (on the side
/// towards the fine group) to `coarse_divisions`, by rows of 3:1 and 4:2 templates.
struct TransitionBand {
  std::int32_t cell = -1;
  std::int32_t region = -1;            ///< four-sided cell-graph region (sides as in ColumnSegment)
  std::array<std::vector<EdgeUse>, 4> sides;  ///< sides[0] towards the fine group, sides[2] towards the coarse one
  std::int32_t fine_group = -1, coarse_group = -1;
  std::int32_t fine_divisions = 0, coarse_divisions = 0;
  std::vector<std::int32_t> steps;     ///< per template row: 3 (3:1) or 2 (4:2), fine side first
  /// Row boundaries across the band, 0 (fine side) .. 1 (coarse side), steps.size() + 3
  /// values (one buffer row each side); empty: rows of equal height.
  std::vector<double> row_fractions;
  /// Bands of stacked components sharing caps (interfaces), in line order (from the cap
  /// at sides[3] of the first to the cap at sides[1] of the last): meshed as one band by the
  /// first, so that both sides of a shared cap get the same template nodes. Empty: alone.
  std::vector<std::int32_t> stack;
};

/// One cell of the EMR.
struct EmrCell {
  std::int32_t id = -1;
  CellKind kind = CellKind::kRevolve;
  std::int32_t component = -1;
  std::vector<std::int32_t> regions;   ///< cell-graph regions
  std::int32_t column = -1;            ///< sector cells
  std::int32_t transition = -1;        ///< transition cells: index into Emr::transitions
  std::int32_t angular_group = -1;
  std::int32_t order = 0;              ///< 0 revolve and core, n sector (1: 360° cell)
  double volume = 0;                   ///< of the input tessellation clipped to the cell
  double revolved_volume = 0;          ///< of the cell's (r, z) regions swept through its angular extent
  std::string note;                    ///< residual: why it is not swept
};

/// An interface's imprint (its boundary curves, issue 7 item 3) attached to one cell holding
/// it (attach_imprints.h). Model units, radians.
struct CellImprint {
  std::int32_t interface = -1;        ///< index into InterfaceResult::interfaces (report.json `interfaces`)
  std::int32_t cell = -1;             ///< the cell whose (r, z) regions hold the curves
  std::int32_t component = -1;        ///< the cell's component (one side of the interface)
  std::int32_t other_component = -1;  ///< the other side
  std::int32_t column = -1;           ///< sector cells: the cell's column
  std::int32_t order = 0;             ///< the interface's order: the curves repeat every 2π/order (0: axisymmetric)
  std::string cls;                    ///< the interface's class (paper §4.1)
  /// The curves touching the cell, 3D (sector cells: rotated into the column's master sector
  /// θ ∈ [theta0, theta0 + 2π/order]; revolve cells: the interface's master sector) and (r, z).
  /// Closed curves do not repeat their first point.
  std::vector<std::vector<Vec3>> points;
  std::vector<std::vector<Vec2>> rz;
  std::vector<bool> closed;
  std::vector<double> rotations_rad;  ///< per curve: the rotation applied to the interface's curve
  double theta_lo_rad = 0, theta_hi_rad = 0;  ///< θ-range of the points (sector cells: from the column's theta0)
  bool in_sector = true;              ///< sector cells: every curve fits in the column's master sector
  bool on_sector_cut = false;         ///< a curve runs along the interface's own θ0 cut (no angular gap)
  double max_boundary_distance_abs = 0;  ///< largest distance of a held point to the cell's region boundary
};

/// Volume shares of the assembly by cell class (they add up to 1).
struct VolumeFractions {
  double axisymmetric = 0;  ///< revolve and core cells
  double cyclic = 0;        ///< sector cells
  double transition = 0;
  double residual = 0;
};

/// The whole EMR.
struct Emr {
  Axis axis;
  SimulationIntent intent = SimulationIntent::kFine;
  EmrVariant variant = EmrVariant::kMixedDimensional;
  double size_abs = 0;                 ///< target size H the divisions were chosen for
  double core_radius_abs = 0;          ///< 0 when no core
  CellGraph graph;
  std::vector<EmrCell> cells;
  std::vector<Column> columns;
  std::vector<AngularGroup> groups;
  std::vector<TransitionBand> transitions;
  /// Congruent components (from classification): master component index, members and the
  /// rotation mapping the master onto each member; members other than the master have no
  /// cells of their own (meshed as the master's rotation).
  struct Congruent {
    std::int32_t master = -1;
    std::vector<std::int32_t> members;
    std::vector<double> rotations_rad;
  };
  std::vector<Congruent> congruent;
  VolumeFractions volume_fractions;
  std::vector<std::string> warnings;   ///< residual cells, lcm blow-ups, skipped features
  /// Interface imprints attached to the cells of both sides (attach_imprints; empty when it was
  /// not run).
  std::vector<CellImprint> imprints;
};

}  // namespace symhex
