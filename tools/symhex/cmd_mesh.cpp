// symhex mesh INPUT... [--axis ...] [--intent fine|coarse] [--size H] [--format vtu,msh,inp] [--out DIR]
// The all-hex mesh. This version meshes assemblies whose components are all axisymmetric
// (revolve cells and cores); an input with cyclic or non-axisymmetric faces is refused with
// a message naming the components, never meshed wrongly.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cli.h"
#include "load_input.h"
#include "meridian_report.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/io/write_hex_mesh.h"
#include "symhex/io/write_meridian_svg.h"
#include "symhex/meridian/make_meridian_inputs.h"
#include "symhex/sweep/mesh_axisymmetric_assembly.h"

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

void require_axisymmetric(const Assembly& assembly, const ClassifyResult& cls) {
  std::ostringstream msg;
  int bad = 0;
  for (std::size_t c = 0; c < cls.components.size(); ++c) {
    int cyclic = 0, pseudo = 0, non = 0;
    for (const auto& f : cls.components[c].faces) {
      cyclic += f.cls == SymmetryClass::kCyclic;
      pseudo += f.cls == SymmetryClass::kPseudoAxisymmetric;
      non += f.cls == SymmetryClass::kNonAxisymmetric;
    }
    if (cyclic + pseudo + non == 0) continue;
    msg << (bad++ ? "; " : "") << "component '" << assembly.components[c].name << "' has " << cyclic << " cyclic, "
        << pseudo << " pseudo-axisymmetric and " << non << " non-axisymmetric faces";
  }
  if (bad)
    throw GeometryError(msg.str() + ": swept-sector, transition and residual cells are not meshed yet "
                                    "(this version meshes fully axisymmetric assemblies only); nothing written");
}

int run_mesh(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out", "axis", "delta-theta-max", "intent", "size", "format", "angle-divisions"};
  spec.flags = {"quiet", "no-check"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "mesh");
  const std::string intent = args.value("intent", "fine");
  if (intent != "fine" && intent != "coarse") throw UsageError("--intent '" + intent + "': expected fine or coarse");
  const std::vector<std::string> formats = parse_formats(args.value("format", "vtu"));
  std::optional<Axis> axis;
  if (axis_given(args)) axis = axis_from_args(args);
  const ClassifyOptions classify_options = classify_options_from_args(args);
  AxisymmetricMeshOptions options;
  options.size_abs = args.positive_number("size", 0.0);
  options.angle_divisions = args.positive_integer("angle-divisions", 0);
  if (options.angle_divisions % 4 != 0) throw UsageError("--angle-divisions must be a multiple of 4");

  OutputDir out(args.value("out"), args.positional);
  Timings timings;
  Progress progress(args.flags.count("quiet") > 0);
  auto report_progress = [&](const std::string& s, double f) { progress(s, f); };
  LoadedInput input = timings.measure("read", [&] { return load_input(args); });
  const ClassifyResult cls = timings.measure("classify", [&] {
    return classify_assembly(input.assembly, axis, classify_options, report_progress);
  });
  require_axisymmetric(input.assembly, cls);
  const MeridianArrangement m = timings.measure("meridian", [&] {
    return build_meridian_arrangement(input.assembly, cls.axis, make_meridian_inputs(cls));
  });
  const AxisymmetricMeshResult r = timings.measure("quadmesh+revolve", [&] {
    return mesh_axisymmetric_assembly(input.assembly, cls.axis, m, options, report_progress);
  });
  // The independent check (DESIGN.md §3 step 9) runs on every mesh unless --no-check (benchmarks).
  const bool run_check = !args.flags.count("no-check");
  CheckAgainstResult chk;
  if (run_check) chk = timings.measure("check", [&] { return check_hex_mesh_against(r.mesh, input.assembly, {}); });
  std::vector<std::string> names;
  for (const auto& c : input.assembly.components) names.push_back(c.name);
  timings.measure("write", [&] {
    for (const auto& f : formats) {
      const std::string name = "mesh." + f;
      if (f == "vtu") write_vtu(out.path_for(name), r.mesh);
      if (f == "msh") write_msh(out.path_for(name), r.mesh);
      if (f == "inp") write_inp(out.path_for(name), r.mesh);
    }
    out.write_text("meridian.svg", meridian_svg(m, names));
  });

  Json report;
  report["axis"] = axis_json(cls.axis);
  Json comps = components_json(input.assembly);
  for (std::size_t c = 0; c < comps.size(); ++c) {
    comps[c]["order"] = cls.components[c].order;
    if (c < chk.against.components.size()) comps[c]["mesh_volume"] = chk.against.components[c].mesh_volume;
  }
  report["components"] = comps;
  report["interfaces"] = interfaces_json(m);
  report["intent"] = intent;
  // Both intents differ only where cyclic cells meet revolve cells (transitions); a fully
  // axisymmetric assembly has none, so its fine and coarse meshes are the same.
  report["intent_note"] = "axisymmetric assembly: the fine and coarse intents give the same mesh";
  Json files = Json::array();
  for (const auto& f : formats) files.push_back((out.dir() / ("mesh." + f)).string());
  files.push_back((out.dir() / "meridian.svg").string());
  const CheckResult& c = chk.check;
  report["mesh"] = {{"hexahedra", r.mesh.hexes.size()},
                    {"nodes", r.mesh.nodes.size()},
                    {"direct_hexahedra", r.direct_hexahedra},
                    {"direct_quadrilaterals", r.direct_quadrilaterals},
                    {"direct_share", r.mesh.hexes.empty() ? 0.0 : double(r.direct_quadrilaterals + r.direct_hexahedra) / r.mesh.hexes.size()},
                    {"volume", run_check ? Json(c.volume) : Json(nullptr)},
                    {"min_scaled_jacobian", run_check ? Json(c.min_scaled_jacobian) : Json(nullptr)},
                    {"mean_edge_length", run_check ? Json(c.mean_edge_length) : Json(nullptr)},
                    {"size", r.size_abs},
                    {"requested_size", options.size_abs > 0 ? Json(options.size_abs) : Json(nullptr)},
                    {"profile_refinements", r.profile_refinements},
                    {"angle_divisions", r.angle_divisions},
                    {"core_radius", r.core_radius_abs},
                    {"core_cells", r.core_cells},
                    {"region_methods", r.region_methods},
                    {"files", files}};
  if (run_check) report["check"] = {{"hexahedra", c.hexahedra},
                     {"nodes", c.nodes},
                     {"volume", c.volume},
                     {"boundary_area", c.boundary_area},
                     {"duplicate_nodes", c.duplicate_nodes},
                     {"overused_faces", c.overused_faces},
                     {"open_boundary_edges", c.open_boundary_edges},
                     {"pieces", c.pieces},
                     {"inverted", c.inverted},
                     {"min_scaled_jacobian", c.min_scaled_jacobian},
                     {"mean_scaled_jacobian", c.mean_scaled_jacobian},
                     {"share_scaled_jacobian_ge_0_5", c.share_scaled_jacobian_ge_0_5},
                     {"interface_quads", chk.against.interface_quads},
                     {"max_boundary_distance", chk.against.max_boundary_distance},
                     {"input_volume", chk.against.input_volume},
                     {"volume_deviation_rel", chk.against.volume_deviation_rel}};
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();
  if (!run_check) {
    std::printf("%zu hexahedra, %zu nodes (M = %d, %zu core cells); not checked (--no-check)\n", r.mesh.hexes.size(),
                r.mesh.nodes.size(), r.angle_divisions, r.core_cells);
    return 0;
  }
  std::printf("%zu hexahedra, %zu nodes (M = %d, %zu core cells), min scaled Jacobian %.3f, volume %.6g "
              "(input %.6g, %+.3f %%), %zu interface quads\n",
              r.mesh.hexes.size(), r.mesh.nodes.size(), r.angle_divisions, r.core_cells, c.min_scaled_jacobian,
              c.volume, chk.against.input_volume, 100 * chk.against.volume_deviation_rel, chk.against.interface_quads);
  return 0;
}

const bool registered = register_command(
    {"mesh", "mesh INPUT... [--axis ...] [--intent fine|coarse] [--size H] [--format vtu,msh,inp] [--out DIR]",
     "the conformal all-hex mesh (axisymmetric assemblies: revolve cells and cores)", run_mesh});

}  // namespace
}  // namespace symhex::cli
