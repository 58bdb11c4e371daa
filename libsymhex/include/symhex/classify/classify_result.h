#pragma once
/// @file classify_result.h  What the classify stage finds: per-triangle classes, faces,
/// cyclic groups G_n, orders, congruent components and the axis (DESIGN.md §1, §5).
#include <string>
#include <vector>

#include "symhex/core/axis.h"

namespace symhex {

/// The symmetry class of a face (DESIGN.md §1).
enum class SymmetryClass : int {
  kAxisymmetric = 0,        ///< on a surface of revolution, every loop a circle about the axis
  kPseudoAxisymmetric = 1,  ///< on a surface of revolution, some loop is not a circle
  kCyclic = 2,              ///< one of n ≥ 2 congruent faces repeated by rotations of 2π/n
  kNonAxisymmetric = 3,     ///< none of the above
};

/// "axisymmetric", "pseudo-axisymmetric", "cyclic", "non-axisymmetric".
const char* to_string(SymmetryClass c);

/// A boundary loop of a face on a surface of revolution that is not a circle about the axis.
struct NonCircularLoop {
  std::string reason;            ///< "inner loop", "partial angular extent", "polygon (facets wider than Δθ_max)", "not at one (r, z)"
  int vertices = 0;              ///< vertices along the loop
  double r_min = 0, r_max = 0;   ///< (r, z) range of the loop, model units
  double z_min = 0, z_max = 0;
  double winding = 0;            ///< turns about the axis (±1 for a loop around it)
};

/// A face: a patch of triangles of one class between sharp edges and class changes.
struct ClassifiedFace {
  int id = 0;
  SymmetryClass cls = SymmetryClass::kNonAxisymmetric;
  double area = 0;                       ///< model units²
  int group = -1;                        ///< cyclic group id, -1 when none
  int instance = -1;                     ///< instance within its group (0 = master), -1 when none
  bool full_extent = false;              ///< covers every angle θ (for faces of revolution)
  std::vector<NonCircularLoop> loops;    ///< the loops that are not circles (pseudo-axisymmetric)
};

/// Faces repeated together with n-fold symmetry (a hole wall plus its chamfer): one band.
struct CyclicGroup {
  int id = 0;
  int order = 1;                         ///< n ≥ 2
  std::vector<int> faces;                ///< face ids, every instance
  std::vector<double> instance_angles;   ///< θ_j = θ_0 + 2πj/n (radians), j = 0..n−1; instance 0 is the master
  double r_min = 0, r_max = 0, z_min = 0, z_max = 0;  ///< the band's (r, z) box
  double residual_abs = 0;               ///< worst verification distance found (model units)
  double threshold_abs = 0;              ///< the local tolerance at that worst sample
  double correlation = 0;                ///< normalised angular autocorrelation at 2π/n
};

/// A band whose pattern is incomplete (one odd hole, a missing lug): reported, never silent.
struct IncompletePattern {
  int expected_order = 0;               ///< the order the band's angular spectrum suggested
  int found_order = 1;                  ///< the order verified instead
  double correlation = 0;               ///< autocorrelation at 2π/expected_order
  double residual_abs = 0;              ///< worst distance of the failed rotation
  double r_min = 0, r_max = 0, z_min = 0, z_max = 0;
  std::string note;
};

/// The symmetry of one component about the axis.
struct ComponentSymmetry {
  std::string name;
  std::vector<int> triangle_face;       ///< face id per triangle
  std::vector<ClassifiedFace> faces;    ///< indexed by id
  std::vector<CyclicGroup> groups;      ///< indexed by id
  std::vector<IncompletePattern> incomplete;
  /// Global order: the largest n mapping the whole component onto itself; 0 when axisymmetric,
  /// 1 when none.
  int order = 1;
  double residual_abs = 0;              ///< worst verification residual over all accepted rotations
  double threshold_abs = 0;             ///< its local tolerance
  double revolution_area_fraction = 0;  ///< area share on surfaces of revolution
};

/// Components that are rotations of one another about the axis.
struct CongruentSet {
  int master = 0;                       ///< component index
  std::vector<int> members;             ///< component indices, master first
  std::vector<double> rotations;        ///< rotation (radians, about the axis) mapping the master onto each member
  double residual_abs = 0;              ///< worst two-sided distance found
  double threshold_abs = 0;             ///< the tolerance there: max(local, contact tolerance), model units
};

/// The whole result.
struct ClassifyResult {
  Axis axis;
  bool axis_detected = false;           ///< true when found by detect_axis (`--axis auto`)
  double axis_support = 0;              ///< area share of the assembly explained by the axis
  std::vector<ComponentSymmetry> components;  ///< in assembly order
  std::vector<CongruentSet> congruent;  ///< sets of ≥ 2 members
  double floor_abs = 0;                 ///< tolerance floor used (model units)
  double delta_theta_max_rad = 0;       ///< Δθ_max used
};

}  // namespace symhex
