// symhex baseline INPUT... [--size H] [--keep-boundary] [--out DIR]
// The TetGen baseline: one quality tet mesh per component, report.json `baseline` and
// DIR/baseline.vtu (tets with a component_id cell array).
#include <cstdio>

#include "cli.h"
#include "load_input.h"
#include "symhex/baseline/run_tet_baseline.h"
#include "symhex/io/write_tet_mesh.h"

namespace symhex::cli {
namespace {

int run_baseline(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out", "size"};
  spec.flags = {"keep-boundary", "quiet"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "baseline");

  BaselineOptions options;
  options.size_abs = args.positive_number("size", 0.0);  // UsageError for a bad value
  options.keep_boundary = args.flags.count("keep-boundary") > 0;
  options.keep_tetrahedra = true;
  if (!tet_baseline_available())
    throw UsageError("symhex was built without TetGen (configure with -DSYMHEX_WITH_TETGEN=ON)");

  OutputDir out(args.value("out"), args.positional);
  Timings timings;
  Progress progress(args.flags.count("quiet") > 0);
  LoadedInput input = timings.measure("read", [&] { return load_input(args); });
  options.progress = [&](std::size_t, double fraction) { progress("baseline", fraction); };
  const bool default_size = options.size_abs == 0;
  BaselineResult result = timings.measure("baseline", [&] { return run_tet_baseline(input.assembly, options); });

  timings.measure("write", [&] { write_tet_mesh(out.path_for("baseline.vtu"), result.mesh); });

  Json components = Json::array();
  for (const BaselineComponentResult& c : result.components)
    components.push_back({{"name", c.name},
                          {"tetrahedra", c.tetrahedra},
                          {"nodes", c.nodes},
                          {"edges", c.edges},
                          {"mean_edge_length", c.mean_edge_length},
                          {"volume", c.volume},
                          {"input_volume", c.input_volume},
                          {"seconds", c.seconds}});
  Json report;
  report["components"] = components_json(input.assembly);
  if (!input.repairs.empty()) report["repairs"] = input.repairs;
  report["baseline"] = {{"tetrahedra", result.tetrahedra},
                        {"nodes", result.nodes},
                        {"size", result.size},
                        {"mean_edge_length", result.mean_edge_length},
                        {"edges", result.edges},
                        {"volume", result.volume},
                        {"input_volume", result.input_volume},
                        {"seconds", result.seconds},
                        {"size_source", default_size ? "default: assembly diagonal / 40" : "--size"},
                        {"tetgen_switches", result.switches},
                        {"components", components},
                        {"files", Json::array({(out.dir() / "baseline.vtu").string()})}};
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();
  return 0;
}

static const bool registered = register_command(
    {"baseline", "baseline INPUT... [--size H] [--keep-boundary] [--out DIR]",
     "TetGen tet mesh of each component at size H (default: diagonal/40): counts for comparison",
     run_baseline});

}  // namespace
}  // namespace symhex::cli
