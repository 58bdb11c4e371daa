#pragma once
// The mirror test of a sector column (DESIGN.md §2: "reflection is an optimisation used only
// after a mirror test passes"): is the column's material symmetric under reflection in a
// half-plane through the axis? Internal to the decompose stage.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/decompose/emr.h"

namespace symhex::detail {

class SurfaceDistance;

/// Surface-distance trees of the assembly's components, built on first use (one per component).
class SurfaceDistanceCache {
 public:
  explicit SurfaceDistanceCache(const Assembly& assembly);
  ~SurfaceDistanceCache();
  const SurfaceDistance& of(std::int32_t component);

 private:
  const Assembly& assembly_;
  std::vector<std::unique_ptr<SurfaceDistance>> trees_;
};

/// What the mirror test found for one plane.
struct MirrorTestResult {
  bool passed = false;
  double theta_rad = 0;       ///< the plane tested (absolute θ)
  double worst_abs = 0;       ///< largest distance of a reflected sample to its component's surface
  std::size_t samples = 0;    ///< reflected points tested
  std::string note;           ///< the verdict in words (worst point's component, distance, tolerance)
};

/// Reflects in the half-plane θ = `theta_rad` (and its opposite θ + π: the whole plane through
/// the axis) every vertex and centroid of the column's input triangles: the triangles of every
/// component the column passes through whose centroid's (r, z) lies in the column's box (strip
/// × extent, widened by `tol_abs`) and whose centroid's θ lies in the master sector
/// [theta0, theta0 + 2π/order]. Passed when every reflected point lies on its own component's
/// surface within `tol_abs`. Reflection is an involution and the samples cover the sector, so
/// this is the two-sided test (A -> R·A and R·A -> A) on the vertices.
MirrorTestResult test_mirror_symmetry(const Assembly& assembly, const CylindricalFrame& frame, const Column& column,
                                      double theta_rad, double tol_abs, SurfaceDistanceCache& surfaces);

}  // namespace symhex::detail

namespace symhex::detail {

/// The decomposition's use of the mirror test, in two steps around the sector-cut phasing:
///   * `after_phase == false` (each column's theta0 in the middle of its widest angular gap,
///     before the group's phase and the snap onto list nodes): every sector column (order >= 1,
///     all its cells sectors) is tested at its mid-plane theta0 + π/n and at its cut theta0
///     (both are mirror planes of a dihedral pattern: the stricter two-plane check); when both
///     pass, it is reflected (master: half a sector [theta0, theta0 + π/n], mirror_theta_rad =
///     theta0 + π/n) and its angular group gets multiplier × 2 and divisions a multiple of 2n
///     (so theta0 + π/n is a list node; M_g the smallest such multiple not below the old one).
///     Unless `may_raise_divisions`, a group is only reflected when that changes nothing: no
///     core and M_g already a multiple of 2·lcm (else its columns stay unreflected, the note
///     saying why).
///   * `after_phase == true`: a reflected column whose theta0 the snap moved by more than
///     `tol_abs` (in arc length at its strip's outer line) is tested again at its new planes and
///     un-reflected when it fails (the group keeps its divisions); mirror_theta_rad is set from
///     the final theta0.
/// Each verdict is appended to the column's note.
void reflect_symmetric_columns(const Assembly& assembly, const CylindricalFrame& frame, Emr& emr, double tol_abs,
                               bool after_phase, bool may_raise_divisions, SurfaceDistanceCache& surfaces,
                               std::vector<double>& theta0_tested);

}  // namespace symhex::detail
