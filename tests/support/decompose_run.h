#pragma once
// The decomposition fixture shared by the decompose and sweep tests: an assembly, its
// classification, its meridian arrangement and its EMR(s), each stage run as the CLI runs it.
#include <optional>
#include <string>
#include <utility>

#include "symhex/classify/classify_assembly.h"
#include "symhex/core/assembly.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

namespace symhex::test {

/// One assembly decomposed in the fine and (when asked) the coarse intent.
struct DecomposeRun {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arr;
  Emr fine;    ///< options.intent forced to kFine
  Emr coarse;  ///< options.intent forced to kCoarse (empty unless `coarse_too`)
};

/// Classifies `a` (about the z axis when `axis_known`, else the axis is detected), builds the
/// meridian arrangement and decomposes it in the fine intent, and in the coarse one too when
/// `coarse_too`. Everything else comes from `o`.
inline DecomposeRun run_decompose(Assembly a, DecomposeOptions o = {}, bool axis_known = true, bool coarse_too = true) {
  DecomposeRun r;
  r.assembly = std::move(a);
  std::optional<Axis> axis;
  if (axis_known) axis = Axis{};
  r.cls = classify_assembly(r.assembly, axis, {}, {});
  r.arr = build_meridian_arrangement(r.assembly, r.cls.axis, make_meridian_inputs(r.cls));
  o.intent = SimulationIntent::kFine;
  r.fine = decompose_assembly(r.assembly, r.cls, r.arr, o);
  if (coarse_too) {
    o.intent = SimulationIntent::kCoarse;
    r.coarse = decompose_assembly(r.assembly, r.cls, r.arr, o);
  }
  return r;
}

/// run_decompose on the assembly read from `path`.
inline DecomposeRun run_decompose_file(const std::string& path, const DecomposeOptions& o = {}, bool axis_known = true,
                                       bool coarse_too = true) {
  return run_decompose(read_assembly({path}), o, axis_known, coarse_too);
}

/// A one-component assembly of `mesh`.
inline Assembly make_single_assembly(const TriangleMesh& mesh, const std::string& name = "part") {
  Assembly a;
  a.components.push_back(Component{name, "", 0, mesh});
  return a;
}

}  // namespace symhex::test
