// symhex interfaces INPUT... [--axis ...] [--out DIR]
// The axisymmetric interfaces revealed by the meridian arrangement, and DIR/meridian.svg.
#include <optional>

#include "cli.h"
#include "load_input.h"
#include "meridian_report.h"
#include "symhex/io/write_meridian_svg.h"
#include "symhex/meridian/make_meridian_inputs.h"

namespace symhex::cli {
namespace {

int run_interfaces(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out", "axis", "delta-theta-max"};
  spec.flags = {"quiet"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "interfaces");
  std::optional<Axis> axis;
  if (axis_given(args)) axis = axis_from_args(args);
  const ClassifyOptions classify_options = classify_options_from_args(args);
  OutputDir out(args.value("out"), args.positional);
  Timings timings;
  Progress progress(args.flags.count("quiet") > 0);
  LoadedInput input = timings.measure("read", [&] { return load_input(args); });
  const ClassifyResult cls = timings.measure("classify", [&] {
    return classify_assembly(input.assembly, axis, classify_options, [&](const std::string& s, double f) { progress(s, f); });
  });
  const MeridianArrangement m = timings.measure("meridian", [&] {
    return build_meridian_arrangement(input.assembly, cls.axis, make_meridian_inputs(cls));
  });
  std::vector<std::string> names;
  for (const auto& c : input.assembly.components) names.push_back(c.name);
  out.write_text("meridian.svg", meridian_svg(m, names));

  Json report;
  report["axis"] = axis_json(cls.axis);
  Json comps = components_json(input.assembly);
  for (std::size_t c = 0; c < comps.size(); ++c) comps[c]["order"] = cls.components[c].order;
  report["components"] = comps;
  report["interfaces"] = interfaces_json(m);
  report["meridian"] = meridian_json(m, input.assembly);
  Json warnings = Json::array();
  if (!m.footprints.empty())
    warnings.push_back("contacts inside cyclic and non-axisymmetric zones (3D interfaces) are not computed yet: "
                       "only axisymmetric interfaces are listed");
  for (const auto& n : m.near_contacts) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "components '%s' and '%s' face each other at a gap of %.6g (beyond the contact tolerance %.6g) "
                  "near (r, z) = (%.6g, %.6g): not taken as an interface",
                  names[n.components[0]].c_str(), names[n.components[1]].c_str(), n.gap_abs, m.tolerance_abs,
                  n.witness.x, n.witness.y);
    warnings.push_back(line);
  }
  report["warnings"] = warnings;
  report["files"] = Json::array({(out.dir() / "meridian.svg").string()});
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();
  std::printf("%zu components, %zu axisymmetric interfaces\n", input.assembly.components.size(), m.interfaces.size());
  for (const auto& i : m.interfaces)
    std::printf("  %s - %s: %s, %s, area %.6g%s\n", names[i.components[0]].c_str(), names[i.components[1]].c_str(),
                i.kind.c_str(), to_string(i.match), i.area, i.exact ? ", exact" : ", tolerant");
  for (const auto& w : warnings) std::fprintf(stderr, "symhex interfaces: warning: %s\n", w.get<std::string>().c_str());
  return 0;
}

const bool registered = register_command(
    {"interfaces", "interfaces INPUT... [--axis ...] [--out DIR]",
     "interfaces between components (axisymmetric ones from the meridian arrangement) and meridian.svg",
     run_interfaces});

}  // namespace
}  // namespace symhex::cli
