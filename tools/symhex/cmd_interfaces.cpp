// symhex interfaces INPUT... [--axis ...] [--method nef|predicates] [--out DIR]
// Every interface: the axisymmetric ones revealed by the meridian arrangement and the 3D
// ones inside cyclic and non-axisymmetric zones (find_interfaces); DIR/meridian.svg and
// DIR/imprinted.vtp (the surfaces split along the imprints, interface id per polygon).
#include <optional>

#include "cli.h"
#include "front_stages.h"
#include "load_input.h"
#include "meridian_report.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/write_meridian_svg.h"

namespace symhex::cli {
namespace {

int run_interfaces(const std::vector<std::string>& argv) {
  ArgSpec spec;
  spec.with_value = {"out", "axis", "delta-theta-max", "method"};
  spec.flags = {"quiet"};
  spec.min_positional = 1;
  add_input_options(spec);
  const Args args = parse_args(argv, spec, "interfaces");
  const FrontOptions front_options = front_options_from_args(args);
  InterfaceOptions interface_options;
  const std::string method = args.value("method", "nef");
  if (method == "nef") interface_options.method = InterfaceMethod::kNef;
  else if (method == "predicates") interface_options.method = InterfaceMethod::kPredicates;
  else throw UsageError("--method '" + method + "': expected nef or predicates");
  OutputDir out(args.value("out"), args.positional);
  Timings timings;
  Progress progress(args.flags.count("quiet") > 0);
  const FrontStages front = run_front_stages(args, front_options, timings, progress);
  const LoadedInput& input = front.input;
  const ClassifyResult& cls = front.classification;
  const MeridianArrangement& m = front.meridian;
  const InterfaceResult found = timings.measure("interfaces", [&] {
    return find_interfaces(input.assembly, cls, m, interface_options);
  });
  std::vector<std::string> names;
  for (const auto& c : input.assembly.components) names.push_back(c.name);
  out.write_text("meridian.svg", meridian_svg(m, names));
  timings.measure("imprinted.vtp", [&] {
    write_imprinted_vtp(out.path_for("imprinted.vtp"), input.assembly, cls, found);
  });

  Json report;
  report["axis"] = axis_json(cls.axis);
  Json comps = components_json(input.assembly);
  for (std::size_t c = 0; c < comps.size(); ++c) comps[c]["order"] = cls.components[c].order;
  report["components"] = comps;
  report["interfaces"] = interfaces_json(found, m);
  // The imprints as curves for decomposition (issue 7 item 3): (r, z) for every interface,
  // beside the master sector's 3D polylines of the 3D ones.
  for (std::size_t k = 0; k < found.interfaces.size(); ++k) {
    const Interface3D& i = found.interfaces[k];
    Json& j = report["interfaces"][k];
    if (!j.contains("imprints")) j["imprints"] = Json::array();
    for (std::size_t c = 0; c < i.imprints.size(); ++c) {
      Json rz = Json::array();
      for (const Vec2& p : i.imprints[c].rz) rz.push_back({p.x, p.y});
      if (c < j["imprints"].size()) {
        j["imprints"][c]["rz"] = rz;
      } else {
        j["imprints"].push_back({{"closed", i.imprints[c].closed}, {"rz", rz}});
      }
    }
  }
  report["contact_tolerance"] = found.contact_tolerance_abs;
  report["contact_triangles"] = found.contact_triangles;
  report["meridian"] = meridian_json(m, input.assembly);
  Json warnings = Json::array();
  for (const auto& i : found.interfaces) {
    if (i.method == "meridian" || i.theta0_in_gap || i.cls.find("cyclic") == std::string::npos) continue;
    char line[512];
    std::snprintf(line, sizeof line,
                  "interface '%s' - '%s' (%s): no angular gap between its patches, the master sector cuts through "
                  "them (loops per sector counted with the cut)",
                  names[i.components[0]].c_str(), names[i.components[1]].c_str(), i.cls.c_str());
    warnings.push_back(line);
  }
  for (const auto& note : found.notes) warnings.push_back(note);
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
  report["files"] = Json::array({(out.dir() / "meridian.svg").string(), (out.dir() / "imprinted.vtp").string()});
  report["timings"] = timings.to_json();
  out.write_json("report.json", report);
  out.commit();
  std::printf("%zu components, %zu interfaces\n", input.assembly.components.size(), found.interfaces.size());
  for (const auto& i : found.interfaces)
    std::printf("  %s - %s: %s, order %d, area %.6g%s (%s)\n", names[i.components[0]].c_str(),
                names[i.components[1]].c_str(), i.cls.c_str(), i.order, i.area, i.exact ? ", exact" : ", tolerant",
                i.method.c_str());
  for (const auto& w : warnings) std::fprintf(stderr, "symhex interfaces: warning: %s\n", w.get<std::string>().c_str());
  return 0;
}

const bool registered = register_command(
    {"interfaces", "interfaces INPUT... [--axis ...] [--method nef|predicates] [--out DIR]",
     "interfaces between components (axisymmetric and 3D), meridian.svg and imprinted.vtp",
     run_interfaces});

}  // namespace
}  // namespace symhex::cli
