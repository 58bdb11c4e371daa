#pragma once
// The one way every subcommand reads its INPUT... : read_assembly + validate_assembly with
// the shared options (--repair, --no-self-intersection-check), and the report's
// `components` array.
#include <string>
#include <vector>

#include "cli.h"
#include "symhex/core/assembly.h"
#include "symhex/io/validate_assembly.h"

namespace symhex::cli {

struct LoadedInput {
  Assembly assembly;
  std::vector<std::string> repairs;  ///< "component 'x': what changed", one line each (--repair)
  ValidateResult validation;         ///< per component, in assembly order
};

/// Adds the flags --repair and --no-self-intersection-check to a subcommand's spec.
void add_input_options(ArgSpec& spec);

/// Reads args.positional as the assembly and validates it (repairing with --repair).
/// Throws InputError (exit 1) on an unreadable or invalid input, UsageError without inputs.
LoadedInput load_input(const Args& args);

/// [{name, triangles, vertices, volume, area, bbox: {min, max}, source}] per component.
Json components_json(const Assembly& assembly);

}  // namespace symhex::cli
