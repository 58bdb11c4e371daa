#pragma once
/// @file attach_imprints.h  Imprints tracked through decomposition (issue 7 item 3, paper §4.2):
/// each interface's boundary curves (InterfaceResult, the master sector's 3D polylines and
/// their (r, z) images) attached to the EMR cells of both sides that hold them: the sector
/// cell of the column whose footprint holds the contact (the curves rotated by a multiple of
/// the interface's period into the column's master sector θ ∈ [theta0, theta0 + 2π/order]),
/// and the revolve / core cell of the other side (the casing bore under the hub's pads).
/// The result is Emr::imprints (CellImprint, emr.h), written to emr.json (docs/emr.md).
#include <string>
#include <vector>

#include "symhex/decompose/emr.h"
#include "symhex/interfaces/find_interfaces.h"

namespace symhex {

/// Options of attach_imprints.
struct AttachImprintsOptions {
  /// Distance (model units) within which an imprint point is held by a cell's (r, z) region
  /// and counts as on its boundary; 0: InterfaceResult::contact_tolerance_abs.
  double tolerance_abs = 0;
  /// Attach the meridian's axisymmetric interfaces too (their (r, z) chains; no θ-range).
  bool include_meridian = true;
};

/// Fills emr.imprints (replacing what it held) from the interfaces: for each interface and
/// each side, one CellImprint per cell of that side's component whose (r, z) regions hold
/// points of the imprint, with the curves that touch the cell. Returns one warning per
/// problem (also appended to emr.warnings), naming the interface's components: a side
/// without a cell holding its imprint, an imprint that does not fit in the column's master
/// sector (cut by θ0: `on_sector_cut`, interface θ0 not in a gap), a curve off the cell's
/// region boundary by more than the tolerance.
/// @param component_names for the warnings (may be empty: indices are used)
std::vector<std::string> attach_imprints(Emr& emr, const InterfaceResult& interfaces,
                                         const std::vector<std::string>& component_names,
                                         const AttachImprintsOptions& options = {});

}  // namespace symhex
