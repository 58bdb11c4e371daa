// symhex check MESH [--against INPUT...] [--out DIR] [--quiet]
// Reads a .vtu / .msh hex mesh, runs the independent check (and, with --against, compares it
// with the input assembly), writes DIR/report.json and prints a short summary. Exit 0 whenever
// the mesh could be read and checked: the verdict is in the report, not the exit code.
#include <cstdio>
#include <filesystem>

#include "cli.h"
#include "load_input.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/io/read_hex_mesh.h"

namespace symhex::cli {

namespace {

Json point_json(const Vec3& p) { return Json::array({p.x, p.y, p.z}); }

Json check_json(const CheckResult& r, const HexMesh& mesh) {
  Json j;
  j["hexahedra"] = r.hexahedra;
  j["nodes"] = r.nodes;
  j["volume"] = r.volume;
  j["boundary_area"] = r.boundary_area;
  j["duplicate_nodes"] = r.duplicate_nodes;
  j["overused_faces"] = r.overused_faces;
  j["open_boundary_edges"] = r.open_boundary_edges;
  j["pieces"] = r.pieces;
  j["inverted"] = r.inverted;
  j["min_scaled_jacobian"] = r.min_scaled_jacobian;
  j["mean_scaled_jacobian"] = r.mean_scaled_jacobian;
  j["share_scaled_jacobian_ge_0_5"] = r.share_scaled_jacobian_ge_0_5;
  j["ok"] = r.ok();
  j["boundary_faces"] = r.boundary_faces;
  j["interior_faces"] = r.interior_faces;
  j["misoriented_faces"] = r.misoriented_faces;
  j["degenerate_hexahedra"] = r.degenerate_hexes;
  j["unused_nodes"] = r.unused_nodes;
  j["duplicate_tolerance"] = r.duplicate_tolerance_abs;
  j["min_edge_length"] = r.min_edge_length;
  j["mean_edge_length"] = r.mean_edge_length;
  j["max_edge_length"] = r.max_edge_length;
  if (!r.bbox.empty()) j["bbox"] = {{"min", point_json(r.bbox.min)}, {"max", point_json(r.bbox.max)}};
  Json comps = Json::array();
  for (std::size_t c = 0; c < r.component_volumes.size(); ++c)
    comps.push_back({{"id", c},
                     {"name", c < mesh.component_names.size() ? mesh.component_names[c] : "component_" + std::to_string(c)},
                     {"volume", r.component_volumes[c]}});
  j["components"] = comps;
  j["scaled_jacobian_histogram"] = {{"min", -1.0}, {"max", 1.0}, {"counts", r.histogram}};
  j["examples"] = {{"inverted_hexahedra", r.inverted_examples},
                   {"overused_face_hexahedra", r.overused_examples},
                   {"duplicate_nodes", r.duplicate_examples}};
  return j;
}

Json against_json(const AgainstResult& a) {
  Json j;
  j["interface_quads"] = a.interface_quads;
  j["max_boundary_distance"] = a.max_boundary_distance;
  j["max_boundary_distance_rel"] = a.max_boundary_distance_rel;
  j["mean_boundary_distance"] = a.mean_boundary_distance;
  j["worst_boundary_node"] = point_json(a.worst_boundary_node);
  j["assembly_diagonal"] = a.assembly_diagonal;
  j["input_volume"] = a.input_volume;
  j["volume_deviation_rel"] = a.volume_deviation_rel;
  j["component_mapping"] = a.component_mapping;
  Json comps = Json::array();
  for (const auto& c : a.components) {
    Json cj = {{"name", c.name}, {"input_volume", c.input_volume}, {"mapped", c.mapped}};
    if (c.mapped) cj["mesh_volume"] = c.mesh_volume;
    comps.push_back(cj);
  }
  j["components"] = comps;
  j["examples"] = {{"interface_quad_hexahedra", a.interface_examples}};
  return j;
}

std::vector<std::string> problems_of(const CheckResult& r, const AgainstResult* a) {
  std::vector<std::string> p;
  auto add = [&](std::size_t n, const char* what) {
    if (n) p.push_back(std::to_string(n) + " " + what);
  };
  add(r.duplicate_nodes, "duplicate nodes");
  add(r.overused_faces, "faces in more than two hexahedra");
  add(r.open_boundary_edges, "open boundary edges");
  add(r.inverted, "inverted hexahedra");
  add(r.misoriented_faces, "misoriented shared faces");
  add(r.degenerate_hexes, "degenerate hexahedra (repeated node)");
  if (a) add(a->interface_quads, "boundary quadrilaterals on an input interface (non-conformal)");
  return p;
}

int run_check(const std::vector<std::string>& argv_in) {
  // --against takes every following word up to the next option.
  std::vector<std::string> argv, against;
  bool against_given = false;
  for (std::size_t i = 0; i < argv_in.size(); ++i) {
    const std::string& s = argv_in[i];
    if (s == "--against" || s.rfind("--against=", 0) == 0) {
      against_given = true;
      if (s.size() > 10) against.push_back(s.substr(10));
      while (i + 1 < argv_in.size() && argv_in[i + 1].rfind("--", 0) != 0) against.push_back(argv_in[++i]);
    } else {
      argv.push_back(s);
    }
  }
  ArgSpec spec;
  spec.with_value = {"out"};
  spec.flags = {"quiet"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "check");
  if (args.positional.size() != 1)
    throw UsageError("check: expected one MESH (.vtu or .msh), got " + std::to_string(args.positional.size()) +
                     " (put INPUT files after --against)");
  if (against_given && against.empty()) throw UsageError("check: --against needs at least one INPUT file");
  const std::string mesh_path = args.positional[0];
  std::vector<std::string> inputs = against;
  inputs.push_back(mesh_path);
  OutputDir out(args.value("out"), inputs);

  Timings timings;
  ReadHexMeshInfo info;
  const HexMesh mesh = timings.measure("read_mesh", [&] { return read_hex_mesh(mesh_path, &info); });
  LoadedInput input;
  if (against_given) {
    Args input_args = args;
    input_args.positional = against;
    input = timings.measure("read_input", [&] { return load_input(input_args); });
  }
  CheckOptions options;
  CheckAgainstResult result;
  if (against_given) {
    result = timings.measure("check", [&] { return check_hex_mesh_against(mesh, input.assembly, options); });
  } else {
    result.check = timings.measure("check", [&] { return check_hex_mesh(mesh, options); });
  }
  const CheckResult& r = result.check;
  const std::vector<std::string> problems = problems_of(r, against_given ? &result.against : nullptr);

  Json report;
  report["mesh"] = {{"file", mesh_path},
                    {"format", info.format},
                    {"skipped_lower_dimensional_elements", info.skipped_lower_dimensional},
                    {"component_names", mesh.component_names}};
  report["check"] = check_json(r, mesh);
  if (against_given) {
    report["against"] = against_json(result.against);
    report["against"]["inputs"] = against;
    report["components"] = components_json(input.assembly);
  }
  report["verdict"] = problems.empty() ? "ok" : "problems";
  report["problems"] = problems;
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();

  const std::string name = std::filesystem::path(mesh_path).filename().string();
  std::printf("%s: %zu hexahedra, %zu nodes, %zu piece%s, volume %.6g, boundary area %.6g\n", name.c_str(), r.hexahedra,
              r.nodes, r.pieces, r.pieces == 1 ? "" : "s", r.volume, r.boundary_area);
  std::printf("  conformity: %zu duplicate nodes, %zu faces in > 2 hexahedra, %zu open boundary edges\n", r.duplicate_nodes,
              r.overused_faces, r.open_boundary_edges);
  std::printf("  quality: %zu inverted, scaled Jacobian min %.4f mean %.4f, %.1f%% >= 0.5\n", r.inverted,
              r.min_scaled_jacobian, r.mean_scaled_jacobian, 100.0 * r.share_scaled_jacobian_ge_0_5);
  if (against_given) {
    const AgainstResult& a = result.against;
    std::printf("  against %zu component%s: %zu interface quads, max boundary distance %.3g (%.2g of L), volume %+.3g%%\n",
                input.assembly.components.size(), input.assembly.components.size() == 1 ? "" : "s", a.interface_quads,
                a.max_boundary_distance, a.max_boundary_distance_rel, 100.0 * a.volume_deviation_rel);
  }
  if (problems.empty()) {
    std::printf("verdict: ok\n");
  } else {
    std::printf("verdict: problems:");
    for (std::size_t i = 0; i < problems.size(); ++i) std::printf("%s %s", i ? ";" : "", problems[i].c_str());
    std::printf("\n");
  }
  std::printf("wrote %s\n", (out.dir() / "report.json").string().c_str());
  return 0;
}

const bool registered = register_command(
    {"check", "check MESH [--against INPUT...] [--out DIR]",
     "check a .vtu/.msh hex mesh: conformity, inverted elements, scaled Jacobian; with --against, interfaces and distances",
     run_check});

}  // namespace

}  // namespace symhex::cli
