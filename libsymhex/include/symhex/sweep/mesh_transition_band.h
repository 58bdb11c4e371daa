#pragma once
/// @file mesh_transition_band.h  Transition bands of the coarse intent (DESIGN.md §2
/// Transitions): the circumferential divisions step from M_fine to M_coarse across a
/// four-sided (r, z) band by rows of 2D templates in the plane of θ and the direction
/// across the band, swept cap to cap along the band's linking direction:
///
///   3:1  one coarse edge against three fine: 4 quads, 2 interior nodes;
///   4:2  four fine edges against two coarse: 6 quads, 3 interior nodes (the two 2:1
///        halves meet on the template's mirror line at an interior node; the 5-quad
///        4:2 with 2 interior nodes exists but cannot be mirror-symmetric, see
///        docs/transitions.md, and has no better quality).
///
/// so M_fine = 2^b · 3^a · M_coarse. A template is mirror-symmetric about its middle
/// θ-line: its left half is placed and reflected. Buffer rows (plain structured rows)
/// separate templates from neighbours. Drawings, node positions and quality figures:
/// docs/transitions.md.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "symhex/core/axis.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/core/vec3.h"

namespace symhex {

/// The rows of templates taking m_fine divisions down to m_coarse, fine side first
/// (each 3 or 2); empty when m_fine == m_coarse. Order: all 4:2 rows (2) first, then the
/// 3:1 rows (3). Sorting the factors ascending minimises every partial product, so every
/// row has the narrowest fine edges possible against a given row height, and both
/// templates lose quality as their rows get flat (height / fine edge below about 1.5).
/// @throws GeometryError when m_coarse < 3, m_fine is not a multiple of m_coarse, the
/// ratio is not of the form 2^b · 3^a, or the ratio has a factor 2 and m_coarse is odd
/// (a 4:2 row needs a multiple of 4 on its fine side, so its coarse count is even).
std::vector<std::int32_t> plan_transition_steps(std::int32_t m_fine, std::int32_t m_coarse);

/// Quads of one template of a row with this step: 4 (3:1) or 6 (4:2).
/// @throws GeometryError for a step other than 2 or 3.
std::int32_t count_template_quads(std::int32_t step);

struct TransitionMeshInput {
  /// Lines across the band from the fine side (sides[0]) to the coarse side (sides[2]),
  /// one per node of the linking sides (cap to cap), each with the same node count:
  /// EXACTLY the nodes of the band's mapped (r, z) mesh ((r, z) = (x, y), r > 0). Template
  /// row t occupies the interval between line nodes t + buffer and t + buffer + 1 (buffer
  /// rows before and after the templates: count = steps.size() + 2 · buffer_rows intervals
  /// per line). At least 2 lines. Template rows are best about 1.5 fine edges high
  /// (docs/transitions.md has the quality against this aspect ratio).
  std::vector<std::vector<Vec2>> lines;
  std::vector<std::int32_t> steps;  ///< from plan_transition_steps (any order of 2s and 3s is accepted)
  std::int32_t buffer_rows = 1;     ///< ≥ 0
  std::int32_t fine_divisions = 0;  ///< angle list on the fine side: θ_j = fine_phase + 2πj/M_fine
  double fine_phase_rad = 0;
  /// The coarse side's list is every (M_fine / M_coarse)-th fine node: its phase is
  /// fine_phase_rad (so both lists share their nodes exactly). A level with M divisions
  /// places node j at fine_phase_rad + 2πj/M, computed as revolve_quad_mesh computes it
  /// (bit for bit when the phase is 0).
  std::int32_t component = 0;
  std::int32_t cell = 0;
  /// Per interval between consecutive lines (lines.size() - 1 values, or empty): the
  /// component and cell of the hexes swept through it, for bands of stacked components
  /// meshed as one (their shared caps are one line, so one placement serves both sides).
  /// Intervals without a value take `component` / `cell`.
  std::vector<std::int32_t> interval_components, interval_cells;
};

/// The placement chosen for one template row (docs/transitions.md names the parameters).
struct TransitionRowReport {
  std::int32_t step = 0;            ///< 3 (3:1) or 2 (4:2)
  std::int32_t fine_divisions = 0;  ///< divisions on the row's fine side
  std::int32_t templates = 0;       ///< templates around the full turn
  /// Interior node A of the template's left half: x_a (in fine edges from the template's
  /// left end), t_a (fraction of the row interval); for 4:2 also t_c, the height of the
  /// node on the mirror line. The right half is the reflection.
  double x_a = 0, t_a = 0, t_c = 0;
  double min_scaled_jacobian = 0;   ///< over this row's hexes
};

struct TransitionMeshResult {
  HexMesh mesh;                      ///< kind kTransition, component and cell from the input
  std::size_t direct_hexahedra = 0;  ///< half of one template of each row, swept (the rest reflected/rotated)
  double min_scaled_jacobian = 0;    ///< over all hexes
  double share_scaled_jacobian_ge_0_5 = 0;  ///< fraction of hexes, in [0, 1]
  std::vector<TransitionRowReport> rows;    ///< one per template row, fine side first
};

/// Number of hexes mesh_transition_band makes: (lines − 1) · [buffer_rows · (M_fine + M_coarse)
/// + Σ_rows count_template_quads(step) · M_row / fine_edges(step)], fine_edges 3 (3:1) or 4 (4:2).
/// @throws GeometryError as mesh_transition_band does for inconsistent divisions or steps.
std::size_t count_transition_hexahedra(const TransitionMeshInput& input);

/// Meshes a whole transition band (all 360°). Node ids by index arithmetic: line l's block
/// holds its levels (line nodes) k = 0..K, M_k nodes each in angle order, then each template
/// row's interior nodes, template by template; blocks follow in line order. Hex (quad, l) is
/// the 2D quad swept from line l to l + 1. Node positions on the fine and coarse faces and on
/// the caps are computed as revolve_quad_mesh computes them, so they merge with the
/// neighbouring revolve cells by a spatial hash. Interior template nodes are placed per row
/// to maximise the row's minimum scaled Jacobian (a deterministic Nelder–Mead over x_a, t_a
/// [, t_c]), the same placement on every line of the row.
/// @throws GeometryError when there are fewer than 2 lines, lines differ in node count or do
/// not have steps.size() + 2·buffer_rows intervals, a node has r ≤ 0, a step is not 2 or 3,
/// a row's fine count is not a multiple of 3 (3:1) or 4 (4:2), or the coarse count is < 3.
TransitionMeshResult mesh_transition_band(const Axis& axis, const TransitionMeshInput& input);

}  // namespace symhex
