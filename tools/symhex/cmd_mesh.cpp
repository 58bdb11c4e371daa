// symhex mesh INPUT... [--axis ...] [--intent fine|coarse] [--size H] [--format vtu,msh,inp]
//                      [--threads N] [--require-complete] [--out DIR]
// The conformal all-hex mesh of any assembly: read -> classify -> meridian -> decompose (EMR)
// -> mesh_emr -> check (against the input) -> write. Cells that cannot be swept (residual)
// are reported with their volume fraction and left out, or refused with --require-complete.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <sstream>

#include "cli.h"
#include "front_stages.h"
#include "load_input.h"
#include "meridian_report.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/decompose/decompose_assembly.h"
#include "symhex/io/write_hex_mesh.h"
#include "symhex/io/write_meridian_svg.h"
#include "symhex/sweep/mesh_emr.h"

namespace symhex::cli {
namespace {

std::vector<std::string> parse_formats(const std::string& text) {
  std::vector<std::string> f;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item != "vtu" && item != "msh" && item != "inp")
      throw UsageError("--format '" + text + "': expected a comma-separated list of vtu, msh, inp");
    if (std::find(f.begin(), f.end(), item) == f.end()) f.push_back(item);
  }
  if (f.empty()) throw UsageError("--format '" + text + "': expected vtu, msh or inp");
  return f;
}

/// --angle-divisions M: every angular group gets M divisions (a band's fine group its ratio
/// times M). M must be a multiple of each group's lcm of orders times its multiplier.
void force_angle_divisions(Emr& emr, int M) {
  std::vector<int> ratio(emr.groups.size(), 1);
  for (const TransitionBand& b : emr.transitions)
    if (b.fine_group >= 0 && b.fine_group < static_cast<std::int32_t>(ratio.size()) && b.coarse_divisions > 0)
      ratio[b.fine_group] = std::max(1, b.fine_divisions / b.coarse_divisions);
  for (std::size_t g = 0; g < emr.groups.size(); ++g) {
    AngularGroup& ag = emr.groups[g];
    const int unit = std::lcm(std::max(1, ag.lcm), std::max(1, ag.multiplier));
    if ((M * ratio[g]) % unit != 0) {
      std::ostringstream msg;
      msg << "--angle-divisions " << M << ": angular group " << g << " (orders {";
      for (std::size_t i = 0; i < ag.orders.size(); ++i) msg << (i ? ", " : "") << ag.orders[i];
      msg << "}, lcm " << ag.lcm << ", multiplier " << ag.multiplier << ") needs a multiple of " << unit;
      throw UsageError(msg.str());
    }
    ag.divisions = M * ratio[g];
  }
}

Json check_json(const CheckAgainstResult& chk) {
  const CheckResult& c = chk.check;
  return {{"hexahedra", c.hexahedra},
          {"nodes", c.nodes},
          {"volume", c.volume},
          {"boundary_area", c.boundary_area},
          {"duplicate_nodes", c.duplicate_nodes},
          {"overused_faces", c.overused_faces},
          {"open_boundary_edges", c.open_boundary_edges},
          {"misoriented_faces", c.misoriented_faces},
          {"pieces", c.pieces},
          {"inverted", c.inverted},
          {"min_scaled_jacobian", c.min_scaled_jacobian},
          {"mean_scaled_jacobian", c.mean_scaled_jacobian},
          {"share_scaled_jacobian_ge_0_5", c.share_scaled_jacobian_ge_0_5},
          {"interface_quads", chk.against.interface_quads},
          {"max_boundary_distance", chk.against.max_boundary_distance},
          {"input_volume", chk.against.input_volume},
          {"volume_deviation_rel", chk.against.volume_deviation_rel}};
}

int run_mesh(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out", "axis", "delta-theta-max", "intent", "size", "format", "angle-divisions", "threads"};
  spec.flags = {"quiet", "no-check", "require-complete", "all-solid"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "mesh");
  const std::string intent = args.value("intent", "fine");
  if (intent != "fine" && intent != "coarse") throw UsageError("--intent '" + intent + "': expected fine or coarse");
  const std::vector<std::string> formats = parse_formats(args.value("format", "vtu"));
  const FrontOptions front_options = front_options_from_args(args);
  const double size = args.positive_number("size", 0.0);
  const int angle_divisions = args.positive_integer("angle-divisions", 0);
  if (angle_divisions % 4 != 0) throw UsageError("--angle-divisions must be a multiple of 4");
  const int threads = args.positive_integer("threads", 1);
  const bool require_complete = args.flags.count("require-complete") > 0;
  if (args.flags.count("all-solid") && intent != "fine") throw UsageError("--all-solid is an EMR of the fine intent");

  OutputDir out(args.value("out"), args.positional);
  Timings timings;
  Progress progress(args.flags.count("quiet") > 0);
  auto report_progress = [&](const std::string& s, double f) { progress(s, f); };
  const FrontStages front = run_front_stages(args, front_options, timings, progress);
  const LoadedInput& input = front.input;
  const ClassifyResult& cls = front.classification;
  const MeridianArrangement& m = front.meridian;

  HexMesh mesh_storage;
  const HexMesh* mesh = nullptr;
  Json mesh_extra = Json::object();
  Json report;
  std::vector<std::string> warnings;
  std::size_t direct_hexahedra = 0, direct_quadrilaterals = 0;
  std::size_t core_cells = 0;
  double used_size = 0;
  std::string summary;
  EmrMeshResult er;
  {
    DecomposeOptions dopt;
    dopt.intent = intent == "coarse" ? SimulationIntent::kCoarse : SimulationIntent::kFine;
    dopt.variant = args.flags.count("all-solid") ? EmrVariant::kAllSolid : EmrVariant::kMixedDimensional;
    dopt.size_abs = size;
    Emr emr = timings.measure("decompose", [&] {
      return decompose_assembly(input.assembly, cls, m, dopt, report_progress);
    });
    if (angle_divisions > 0) force_angle_divisions(emr, angle_divisions);
    EmrMeshOptions mopt;
    mopt.size_abs = size > 0 ? size : emr.size_abs;
    mopt.threads = threads;
    mopt.require_complete = require_complete;
    er = timings.measure("mesh", [&] { return mesh_emr(input.assembly, emr, mopt, report_progress); });
    mesh = &er.mesh;
    direct_hexahedra = er.direct_hexahedra;
    direct_quadrilaterals = er.direct_quadrilaterals;
    used_size = er.size_abs;
    warnings = emr.warnings;
    warnings.insert(warnings.end(), er.warnings.begin(), er.warnings.end());
    if (!args.flags.count("quiet"))
      for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (er.mesh.hexes.empty()) {
      // An empty mesh is no result: say why (the first cells left out and their notes) and
      // write nothing, rather than a mesh file without elements and exit 0.
      std::ostringstream msg;
      msg << "nothing could be meshed: all " << emr.cells.size() << " cells are residual or left out";
      int listed = 0;
      for (const EmrCell& c : emr.cells) {
        if (listed == 3) { msg << "; ..."; break; }
        msg << (listed ? "; " : " (") << "cell " << c.id << " " << cell_kind_name(c.kind) << " of '"
            << (c.component >= 0 && c.component < static_cast<int>(input.assembly.components.size())
                    ? input.assembly.components[c.component].name
                    : std::string("?"))
            << "'";
        std::string why = c.note;
        if (why.empty())  // a cell mesh_emr left out: its warning says why
          for (const std::string& w : er.warnings)
            if (w.rfind("cell " + std::to_string(c.id) + " (", 0) == 0) { why = w; break; }
        if (!why.empty()) msg << ": " << why.substr(0, 240);
        ++listed;
      }
      if (listed) msg << ")";
      msg << "; `symhex decompose` shows the cells";
      throw GeometryError(msg.str());
    }
    Json cells = Json::array();
    for (const EmrCell& c : emr.cells) {
      core_cells += c.kind == CellKind::kCore;
      const bool meshed = std::find(er.unmeshed_cells.begin(), er.unmeshed_cells.end(), c.id) == er.unmeshed_cells.end();
      Json j = {{"id", c.id}, {"component", c.component}, {"kind", cell_kind_name(c.kind)}, {"order", c.order},
                {"volume", c.volume}, {"angular_group", c.angular_group}, {"meshed", meshed}};
      if (!c.note.empty()) j["note"] = c.note;
      cells.push_back(j);
    }
    report["cells"] = cells;
    report["volume_fractions"] = {{"axisymmetric", emr.volume_fractions.axisymmetric},
                                  {"cyclic", emr.volume_fractions.cyclic},
                                  {"transition", emr.volume_fractions.transition},
                                  {"residual", emr.volume_fractions.residual}};
    Json groups = Json::array();
    for (std::size_t g = 0; g < emr.groups.size(); ++g)
      groups.push_back({{"id", emr.groups[g].id},
                        {"orders", emr.groups[g].orders},
                        {"lcm", emr.groups[g].lcm},
                        {"divisions", g < er.group_divisions.size() ? er.group_divisions[g] : 0},
                        {"phase", emr.groups[g].phase_rad}});
    mesh_extra["angular_groups"] = groups;
    mesh_extra["group_divisions"] = er.group_divisions;
    mesh_extra["angle_divisions"] = er.group_divisions.empty() ? 0 : *std::max_element(er.group_divisions.begin(), er.group_divisions.end());
    mesh_extra["unmeshed_cells"] = er.unmeshed_cells;
    mesh_extra["profile_refinements"] = er.profile_refinements;
    mesh_extra["region_methods"] = er.region_methods;
    mesh_extra["merged_nodes"] = er.merged_nodes;
    mesh_extra["variant"] = dopt.variant == EmrVariant::kAllSolid ? "all-solid" : "mixed-dimensional";
    mesh_extra["core_radius"] = emr.core_radius_abs;
    std::ostringstream s;
    s << "M = [";
    for (std::size_t g = 0; g < er.group_divisions.size(); ++g) s << (g ? ", " : "") << er.group_divisions[g];
    s << "], " << core_cells << " core cells, " << emr.cells.size() << " cells";
    if (!er.unmeshed_cells.empty()) s << ", " << er.unmeshed_cells.size() << " left out";
    summary = s.str();
  }

  // The independent check (DESIGN.md §3 step 9) runs on every mesh unless --no-check (benchmarks).
  const bool run_check = !args.flags.count("no-check");
  CheckAgainstResult chk;
  if (run_check) chk = timings.measure("check", [&] { return check_hex_mesh_against(*mesh, input.assembly, {}); });
  std::vector<std::string> names;
  for (const auto& c : input.assembly.components) names.push_back(c.name);
  timings.measure("write", [&] {
    for (const auto& f : formats) {
      const std::string name = "mesh." + f;
      if (f == "vtu") write_vtu(out.path_for(name), *mesh);
      if (f == "msh") write_msh(out.path_for(name), *mesh);
      if (f == "inp") write_inp(out.path_for(name), *mesh);
    }
    out.write_text("meridian.svg", meridian_svg(m, names));
  });

  report["axis"] = axis_json(cls.axis);
  Json comps = components_json(input.assembly);
  for (std::size_t c = 0; c < comps.size(); ++c) {
    comps[c]["order"] = cls.components[c].order;
    if (c < chk.against.components.size()) comps[c]["mesh_volume"] = chk.against.components[c].mesh_volume;
  }
  report["components"] = comps;
  report["interfaces"] = interfaces_json(m);
  report["intent"] = intent;
  report["warnings"] = warnings;
  Json files = Json::array();
  for (const auto& f : formats) files.push_back((out.dir() / ("mesh." + f)).string());
  files.push_back((out.dir() / "meridian.svg").string());
  const CheckResult& c = chk.check;
  const std::size_t nh = mesh->hexes.size();
  Json mj = {{"hexahedra", nh},
             {"nodes", mesh->nodes.size()},
             {"direct_hexahedra", direct_hexahedra},
             {"direct_quadrilaterals", direct_quadrilaterals},
             {"direct_share", nh == 0 ? 0.0 : double(direct_quadrilaterals + direct_hexahedra) / nh},
             {"volume", run_check ? Json(c.volume) : Json(nullptr)},
             {"min_scaled_jacobian", run_check ? Json(c.min_scaled_jacobian) : Json(nullptr)},
             {"mean_edge_length", run_check ? Json(c.mean_edge_length) : Json(nullptr)},
             {"size", used_size},
             {"requested_size", size > 0 ? Json(size) : Json(nullptr)},
             {"core_cells", core_cells},
             {"threads", threads},
             {"files", files}};
  for (auto it = mesh_extra.begin(); it != mesh_extra.end(); ++it) mj[it.key()] = it.value();
  report["mesh"] = mj;
  if (run_check) report["check"] = check_json(chk);
  report["timings"] = timings.to_json();
  for (const auto& [stage, seconds] : er.stage_seconds) report["timings"]["mesh." + stage] = seconds;
  out.write_json("report.json", report);
  out.commit();
  if (!run_check) {
    std::printf("%zu hexahedra, %zu nodes (%s); not checked (--no-check)\n", nh, mesh->nodes.size(), summary.c_str());
    return 0;
  }
  std::printf("%zu hexahedra, %zu nodes (%s), min scaled Jacobian %.3f, volume %.6g (input %.6g, %+.3f %%), "
              "%zu interface quads\n",
              nh, mesh->nodes.size(), summary.c_str(), c.min_scaled_jacobian, c.volume, chk.against.input_volume,
              100 * chk.against.volume_deviation_rel, chk.against.interface_quads);
  return 0;
}

const bool registered = register_command(
    {"mesh",
     "mesh INPUT... [--axis ...] [--intent fine|coarse] [--size H] [--format vtu,msh,inp] [--threads N] "
     "[--require-complete] [--all-solid] [--out DIR]",
     "the conformal all-hex mesh of the assembly (revolve, core, swept-sector and transition cells)", run_mesh});

}  // namespace
}  // namespace symhex::cli
