#pragma once
// Transition bands of the coarse intent (DESIGN.md §2 Transitions, docs/transitions.md):
// where they go in the revolve material next to a column, and what the EMR records of
// them. Internal to the decompose stage; not installed.
//
// The decomposition runs in passes: a first pass without bands gives the columns, the
// angular groups and their divisions; plan_transition_bands proposes bands from it; a
// second pass inserts them (cuts, face keys, transition cells, no group union across a
// band's coarse side); finish_transition_bands checks what came out and fills the
// TransitionBand entries, or names the bands to drop (then a pass runs without them).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "decompose/decompose_detail.h"
#include "symhex/core/assembly.h"
#include "symhex/decompose/emr.h"

namespace symhex::detail {

/// One planned band: the slab between `fine_line` and `far_line` (r = const lines for an
/// axial column, z = const for a radial one) intersected with the material interval
/// [lo, hi] of the other coordinate.
struct BandPlan {
  std::int32_t column = -1;        ///< first-pass column it serves
  bool across_z = false;           ///< false: lines r = const (axial column); true: z = const (radial)
  double fine_line = 0, far_line = 0;
  double lo = 0, hi = 0;           ///< extent along the lines (z for r-lines, r for z-lines)
  std::int32_t fine_divisions = 0, coarse_divisions = 0;  ///< as planned (finish may change the coarse one)
  std::string note;                ///< where and why, for messages
};

/// Whether p (an interior point of a face) lies in the band's slab.
bool band_contains(const BandPlan& band, const Vec2& p);

/// Cut segments bounding the bands (the far line and the fine line, with a margin).
void append_band_cuts(const std::vector<BandPlan>& bands, std::vector<CutSegment>& cuts);

/// Per cell-graph edge: 1 when it lies on the coarse side of a band (the angular groups
/// are not joined across it). `band_of_region`: per region its band (-1: none).
std::vector<char> find_band_coarse_edges(const CellGraph& graph, const std::vector<std::int32_t>& band_of_region,
                                         const std::vector<BandPlan>& bands, double tol_abs);

/// Coarse intent, passes with bands: per region of the cell graph, the connected piece of its
/// component's revolve material it belongs to (regions with `revolve[r]` joined through shared
/// edges when they are of one component), numbered from 0 in region order; -1 for the others.
/// Each piece becomes its own revolve cell, so the material beyond a band can join a coarse
/// group while another piece of the same component, beside a column without a band, stays fine.
std::vector<std::int32_t> find_revolve_pieces(const CellGraph& graph, const std::vector<char>& revolve,
                                              const std::vector<std::int32_t>& component_of_region);

/// Bands proposed from a first-pass (band-free) EMR of the coarse intent: next to every
/// axial or radial column of a group whose divisions exceed the size-based count of the
/// revolve material beside the column. Where a band cannot be placed the reason is added
/// to `warnings` (the group then stays fine there).
std::vector<BandPlan> plan_transition_bands(const Emr& first_pass, double size_abs, double tol_abs,
                                            std::vector<std::string>& warnings);

/// After a pass with `bands`: fills emr.transitions, each transition cell's `transition`,
/// the coarse groups' divisions (M_fine / 2^b 3^a) and phase (the fine group's). Returns the
/// indices of bands that failed (and adds a warning for each); when it returns any, the
/// caller runs another pass without them and calls this again. Bands that came out right
/// are left in place only when nothing failed.
std::vector<std::int32_t> finish_transition_bands(Emr& emr, const std::vector<BandPlan>& bands, double size_abs,
                                                  double tol_abs, std::vector<std::string>& warnings);

/// The passes: plans bands from the band-free `first_pass`, runs `pass(bands)` and checks
/// it, dropping failed bands until every remaining one came out right (or none is left:
/// then the first pass is returned). Warnings go into the returned EMR.
Emr insert_transition_bands(Emr first_pass, const std::function<Emr(const std::vector<BandPlan>&)>& pass,
                            double tol_abs);

/// Row boundaries of a band across its thickness (0 at the fine side .. 1 at the coarse side).
/// At full grading: one buffer row of one fine edge, template rows of 1.5 of their own fine
/// edge, a coarse buffer row of half a coarse edge (docs/transitions.md: the templates want rows
/// about 1.5 fine edges high), each edge measured where its row starts: `fine_edge` is the arc
/// length of one fine division at the fine side, `growth` its relative change per unit distance
/// across the band (±1/r_fine for a band across r, outward +, 0 across z). When `thickness`
/// (> 0) is less than the graded thickness, the buffer rows give way first (down to 0.35 of
/// their height), then the template rows (down to one fine edge), then all rows alike.
std::vector<double> grade_band_rows(const std::vector<std::int32_t>& steps, double fine_edge, double thickness = 0,
                                    double growth = 0);

/// Thickness of the graded band: the sum of the rows of grade_band_rows at full grading.
double measure_band_thickness(const std::vector<std::int32_t>& steps, double fine_edge, double growth = 0);

/// The least thickness a band may be shrunk to when room is short: template rows one fine edge
/// high (min SJ about 0.59 flat), buffer rows 0.35 of their graded height.
double measure_min_band_thickness(const std::vector<std::int32_t>& steps, double fine_edge, double growth = 0);

}  // namespace symhex::detail
