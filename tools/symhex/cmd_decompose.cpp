// symhex decompose INPUT... [--axis ...] [--intent fine|coarse] [--size H] [--all-solid] [--out DIR]
// Symmetry-based decomposition: report.json (cells, volume fractions), emr.json, cells.vtp,
// profiles.svg.
#include <cstdio>
#include <optional>

#include "cli.h"
#include "front_stages.h"
#include "load_input.h"
#include "meridian_report.h"
#include "symhex/core/error.h"
#include "symhex/decompose/attach_imprints.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/write_emr.h"

namespace symhex::cli {
namespace {

int run_decompose(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out", "axis", "delta-theta-max", "intent", "size", "max-lcm-ratio"};
  spec.flags = {"quiet", "all-solid"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "decompose");
  const std::string intent = args.value("intent", "fine");
  if (intent != "fine" && intent != "coarse") throw UsageError("--intent '" + intent + "': expected fine or coarse");
  if (args.flags.count("all-solid") && intent != "fine") throw UsageError("--all-solid is an EMR of the fine intent");
  const FrontOptions front_options = front_options_from_args(args);
  DecomposeOptions dopt;
  dopt.intent = intent == "coarse" ? SimulationIntent::kCoarse : SimulationIntent::kFine;
  dopt.variant = args.flags.count("all-solid") ? EmrVariant::kAllSolid : EmrVariant::kMixedDimensional;
  dopt.size_abs = args.positive_number("size", 0.0);
  dopt.max_lcm_ratio = args.positive_number("max-lcm-ratio", dopt.max_lcm_ratio);

  OutputDir out(args.value("out"), args.positional);
  Timings timings;
  Progress progress(args.flags.count("quiet") > 0);
  auto report_progress = [&](const std::string& s, double f) { progress(s, f); };
  const FrontStages front = run_front_stages(args, front_options, timings, progress);
  const LoadedInput& input = front.input;
  const ClassifyResult& cls = front.classification;
  const MeridianArrangement& m = front.meridian;
  Emr emr = timings.measure("decompose", [&] {
    return decompose_assembly(input.assembly, cls, m, dopt, report_progress);
  });
  std::vector<std::string> names;
  for (const auto& c : input.assembly.components) names.push_back(c.name);
  // Interface imprints tracked through decomposition (issue 7 item 3): the predicate path's
  // curves attached to the cells of both sides (emr.json `imprints`). An interpenetration is
  // `symhex interfaces`'s error; here it only leaves the imprints out, with a warning.
  timings.measure("imprints", [&] {
    InterfaceOptions iopt;
    iopt.method = InterfaceMethod::kPredicates;
    try {
      attach_imprints(emr, find_interfaces(input.assembly, cls, m, iopt), names);
    } catch (const GeometryError& e) {
      emr.warnings.push_back(std::string("imprints not attached: ") + e.what());
    }
    return 0;
  });
  timings.measure("write", [&] {
    out.write_text("emr.json", emr_json(emr, names));
    write_cells_vtp(out.path_for("cells.vtp"), input.assembly, emr);
    out.write_text("profiles.svg", profiles_svg(emr, names));
    return 0;
  });

  Json report;
  report["axis"] = axis_json(cls.axis);
  Json comps = components_json(input.assembly);
  for (std::size_t c = 0; c < comps.size(); ++c) comps[c]["order"] = cls.components[c].order;
  report["components"] = comps;
  report["interfaces"] = interfaces_json(m);
  Json cells = Json::array();
  for (const auto& c : emr.cells) {
    Json cj = {{"id", c.id},           {"component", c.component}, {"kind", cell_kind_name(c.kind)},
               {"order", c.order},     {"volume", c.volume},       {"revolved_volume", c.revolved_volume},
               {"angular_group", c.angular_group}};
    if (c.column >= 0) cj["column"] = c.column;
    if (c.transition >= 0 && c.transition < static_cast<std::int32_t>(emr.transitions.size())) {
      const TransitionBand& t = emr.transitions[c.transition];
      cj["transition"] = {{"fine_group", t.fine_group},         {"coarse_group", t.coarse_group},
                          {"fine_divisions", t.fine_divisions}, {"coarse_divisions", t.coarse_divisions},
                          {"steps", t.steps}};
    }
    if (!c.note.empty()) cj["note"] = c.note;
    cells.push_back(cj);
  }
  report["cells"] = cells;
  const auto& vf = emr.volume_fractions;
  report["volume_fractions"] = {{"axisymmetric", vf.axisymmetric}, {"cyclic", vf.cyclic},
                                {"transition", vf.transition}, {"residual", vf.residual}};
  Json groups = Json::array();
  for (const auto& g : emr.groups)
    groups.push_back({{"id", g.id}, {"orders", g.orders}, {"lcm", g.lcm}, {"divisions", g.divisions}, {"phase", g.phase_rad}});
  Json columns = Json::array();
  for (const auto& c : emr.columns)
    columns.push_back({{"id", c.id}, {"order", c.order}, {"sweep", to_string(c.sweep)}, {"theta0", c.theta0_rad},
                       {"components", c.components}, {"segments", c.segments.size()}, {"note", c.note}});
  report["decompose"] = {{"intent", intent},
                         {"variant", dopt.variant == EmrVariant::kAllSolid ? "all-solid" : "mixed-dimensional"},
                         {"size", emr.size_abs},
                         {"core_radius", emr.core_radius_abs},
                         {"regions", emr.graph.regions.size()},
                         {"columns", columns},
                         {"angular_groups", groups},
                         {"transitions", emr.transitions.size()}};
  report["warnings"] = emr.warnings;
  report["files"] = Json::array({(out.dir() / "emr.json").string(), (out.dir() / "cells.vtp").string(),
                                 (out.dir() / "profiles.svg").string()});
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();
  std::printf("%zu cells (%zu columns, %zu angular groups); volume fractions: axisymmetric %.1f%%, cyclic %.1f%%, "
              "transition %.1f%%, residual %.1f%%\n",
              emr.cells.size(), emr.columns.size(), emr.groups.size(), 100 * vf.axisymmetric, 100 * vf.cyclic,
              100 * vf.transition, 100 * vf.residual);
  for (const auto& w : emr.warnings) std::fprintf(stderr, "symhex decompose: warning: %s\n", w.c_str());
  return 0;
}

const bool registered = register_command(
    {"decompose", "decompose INPUT... [--axis ...] [--intent fine|coarse] [--size H] [--all-solid] [--out DIR]",
     "symmetry-based decomposition into cells and columns: report.json, emr.json, cells.vtp, profiles.svg",
     run_decompose});

}  // namespace
}  // namespace symhex::cli
