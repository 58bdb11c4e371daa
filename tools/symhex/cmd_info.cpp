// symhex info INPUT... [--out DIR] [--repair] [--no-self-intersection-check]
// Reads and validates the assembly; writes DIR/report.json with the components and prints
// a short table.
#include <cstdio>

#include "cli.h"
#include "load_input.h"

namespace symhex::cli {

namespace {

int run_info(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out"};
  spec.flags = {"quiet"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "info");
  OutputDir out(args.value("out"), args.positional);

  Timings timings;
  LoadedInput in = timings.measure("read_validate", [&] { return load_input(args); });

  Json report;
  Json components = components_json(in.assembly);
  for (std::size_t i = 0; i < components.size(); ++i) {
    const auto& rep = in.validation.components[i].repairs;
    if (rep.empty()) {
      components[i]["validation"] = "ok";
    } else {
      Json lines = Json::array();
      for (const auto& l : rep) lines.push_back(l);
      components[i]["validation"] = {{"repaired", lines}};
    }
  }
  const BBox box = in.assembly.bbox();
  report["components"] = std::move(components);
  report["triangles"] = in.assembly.triangle_count();
  report["bbox"] = {{"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}};
  report["repairs"] = in.repairs;
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();

  std::printf("%-28s %10s %10s %14s %14s  %s\n", "component", "triangles", "vertices", "volume", "area", "validation");
  double total_volume = 0;
  for (std::size_t i = 0; i < in.assembly.components.size(); ++i) {
    const Component& c = in.assembly.components[i];
    const double v = c.mesh.volume();
    total_volume += v;
    const auto& rep = in.validation.components[i].repairs;
    std::printf("%-28s %10zu %10zu %14.6g %14.6g  %s\n", c.name.c_str(), c.mesh.triangles.size(),
                c.mesh.vertices.size(), v, c.mesh.area(),
                rep.empty() ? "ok" : ("repaired (" + std::to_string(rep.size()) + ")").c_str());
  }
  std::printf("%zu component%s, %zu triangles, volume %.6g\n", in.assembly.components.size(),
              in.assembly.components.size() == 1 ? "" : "s", in.assembly.triangle_count(), total_volume);
  for (const auto& l : in.repairs) std::printf("repaired: %s\n", l.c_str());
  std::printf("wrote %s\n", (out.dir() / "report.json").string().c_str());
  return 0;
}

const bool registered = register_command(
    {"info", "info INPUT... [--out DIR] [--repair] [--no-self-intersection-check]",
     "read and validate an assembly; report components, triangles, volume, area, bbox", run_info});

}  // namespace

}  // namespace symhex::cli
