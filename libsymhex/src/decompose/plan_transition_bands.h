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

/// Row boundaries of a band across its thickness (0 at the fine side .. 1 at the coarse side):
/// one buffer row of one fine edge, template rows of 1.5 of their own fine edge, a coarse
/// buffer row of half a coarse edge (docs/transitions.md: the templates want rows about 1.5
/// fine edges high). `fine_edge` is the arc length of one fine division at the band.
std::vector<double> grade_band_rows(const std::vector<std::int32_t>& steps, double fine_edge);

/// The least fraction of the graded thickness a band may be shrunk to when room is short:
/// 0.5 with one template row, 0.75 with more (measured: 60 -> 10 at r 30 has min SJ 0.287 at
/// 0.5, tests/sweep/test_transition_band.cpp).
double find_min_band_scale(const std::vector<std::int32_t>& steps);

/// Thickness of the graded band: the sum of the rows of grade_band_rows.
double measure_band_thickness(const std::vector<std::int32_t>& steps, double fine_edge);

}  // namespace symhex::detail
