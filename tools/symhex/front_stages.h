#pragma once
// The front of every geometric subcommand (decompose, mesh, interfaces): read -> classify ->
// meridian, each timed ("read", "classify", "meridian") and reporting progress.
#include <optional>

#include "cli.h"
#include "load_input.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex::cli {

/// What the front stages take from the command line: --axis ... and --delta-theta-max.
struct FrontOptions {
  std::optional<Axis> axis;  ///< empty: the axis is detected
  ClassifyOptions classify;
};

/// The front stages' results: the validated input, its classification and the meridian arrangement.
struct FrontStages {
  LoadedInput input;
  ClassifyResult classification;
  MeridianArrangement meridian;
};

/// Parses --axis and --delta-theta-max (the caller's spec lists them; UsageError on bad values).
/// Call before creating the OutputDir, as usage errors come first.
FrontOptions front_options_from_args(const Args& args);

/// Reads and validates args.positional, classifies it and builds its meridian arrangement,
/// timing the stages "read", "classify", "meridian" into `timings`; classification progress goes
/// to `progress`. Throws what load_input, classify_assembly and build_meridian_arrangement throw.
FrontStages run_front_stages(const Args& args, const FrontOptions& options, Timings& timings, Progress& progress);

}  // namespace symhex::cli
