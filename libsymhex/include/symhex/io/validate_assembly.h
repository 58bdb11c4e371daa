#pragma once
/// @file validate_assembly.h  Checks (and with `repair`, fixes) every component of an assembly.
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/tolerance.h"

namespace symhex {

/// What is checked and whether it is repaired.
struct ValidateOptions {
  /// Fix what can be fixed before checking: weld vertices closer than Tolerance::weld_abs()
  /// (of the assembly's bounding box), drop degenerate triangles (repeated vertex, zero area),
  /// re-orient triangles that disagree with their neighbours, and reverse inside-out shells.
  bool repair = false;
  /// CGAL's does_self_intersect per component (the slowest check; off for speed).
  bool check_self_intersection = true;
  ToleranceOptions tolerance;  ///< for the weld distance and the zero-volume threshold
};

/// The outcome for one component.
struct ComponentValidation {
  std::string name;
  std::vector<std::string> repairs;  ///< one human line per change; empty when nothing changed
};

struct ValidateResult {
  std::vector<ComponentValidation> components;  ///< in assembly order
  /// Every repair line of every component, each prefixed by `component 'name': `.
  std::vector<std::string> repairs() const;
};

/// Validates every component: non-empty; finite coordinates; no degenerate triangle
/// (repeated vertex or zero area, exact predicate); every edge in exactly two triangles
/// (closed and edge-manifold); consistently oriented; outward (enclosed volume positive and
/// larger than floor_abs · area); no self-intersection (optional). Vertex and triangle
/// numbers in messages are 0-based within the component.
/// @throws InputError on the first failure, one line
///   `file[:line]: component 'name': what (element index)`, e.g.
///   `part.off: component 'part': mesh is open: 12 boundary edges, first (3, 9) at triangle 5`.
ValidateResult validate_assembly(Assembly& assembly, const ValidateOptions& options = {});

}  // namespace symhex
