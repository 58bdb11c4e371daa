#pragma once
/// @file decompose_assembly.h  Symmetry-based decomposition into columns and cells, and the
/// EMR for a simulation intent (DESIGN.md §2, §3 steps 5-6).
#include "symhex/classify/classify_result.h"
#include "symhex/core/assembly.h"
#include "symhex/core/progress.h"
#include "symhex/core/tolerance.h"
#include "symhex/decompose/emr.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex {

struct DecomposeOptions {
  SimulationIntent intent = SimulationIntent::kFine;
  EmrVariant variant = EmrVariant::kMixedDimensional;
  double size_abs = 0;                ///< target size H, model units (0: assembly diagonal / 40)
  double core_radius_fraction = 0.5;  ///< r_core as a fraction of the smallest off-axis profile radius near the axis
  /// When lcm(orders) makes M_g more than this times the size-based count, transition
  /// rings are inserted, or (fine intent) decomposition fails naming the orders.
  double max_lcm_ratio = 3.0;
  /// Sector columns that pass the mirror test are reflected (half a sector plus a reflection,
  /// group multiplier × 2; docs/emr.md "Reflection"). false: never (the test's internal switch).
  bool allow_reflection = true;
  /// Reflection raises M_g to a multiple of 2n where needed (× 2 multiplier). false: a group is
  /// reflected only when its M_g already is one and it has no core (the column mesher meshes whole
  /// sectors yet, so raising M_g only costs: +9 to +29 % hexes on the bundled examples, and
  /// hub_casing's coarse band no longer fits).
  bool reflection_may_raise_divisions = false;
  /// Cell-graph vertices within the contact tolerance of each other on a sub-strip line are
  /// merged into one (a box united with a faceted surface leaves its corner a chord sagitta off
  /// the line: without the merge, a short kinked piece of linking side). false: the old graph
  /// (tests of per-cell failure handling).
  bool merge_substrip_vertices = true;
  ToleranceOptions tolerance;
};

/// Decomposes the assembly. Never silently drops material: what cannot be swept becomes a
/// residual cell with a warning.
/// @throws GeometryError when the angular divisions cannot be reconciled (lcm blow-up in
///         the fine intent; the message names the orders and components).
Emr decompose_assembly(const Assembly& assembly, const ClassifyResult& classification,
                       const MeridianArrangement& arrangement, const DecomposeOptions& options = {},
                       const ProgressFn& progress = {});

}  // namespace symhex
