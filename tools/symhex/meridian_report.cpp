#include "meridian_report.h"

#include <cmath>

namespace symhex::cli {

ClassifyOptions classify_options_from_args(const Args& args) {
  ClassifyOptions options;
  options.delta_theta_max_rad = args.positive_number("delta-theta-max", options.delta_theta_max_rad * 180 / M_PI) * M_PI / 180;
  if (options.delta_theta_max_rad >= M_PI)
    throw UsageError("--delta-theta-max '" + args.value("delta-theta-max") + "': expected degrees below 180");
  return options;
}

Json interfaces_json(const MeridianArrangement& m) {
  Json list = Json::array();
  for (const auto& i : m.interfaces)
    list.push_back({{"components", {i.components[0], i.components[1]}},
                    {"faces", {i.faces[0], i.faces[1]}},
                    {"area", i.area},
                    {"class", i.kind},
                    {"order", 0},
                    {"exact", i.exact},
                    {"match", to_string(i.match)},
                    {"length", i.length},
                    {"max_deviation", i.max_deviation_abs}});
  return list;
}

Json meridian_json(const MeridianArrangement& m, const Assembly& assembly) {
  Json profiles = Json::array();
  for (const auto& p : m.profiles) {
    Json j = {{"component", p.component}, {"complete", p.complete}, {"loops", p.loops.size()},
              {"revolved_volume", p.revolved_volume}};
    if (!p.problem.empty()) j["problem"] = p.problem;
    profiles.push_back(j);
  }
  Json footprints = Json::array();
  for (const auto& f : m.footprints)
    footprints.push_back({{"component", f.component}, {"order", f.order}, {"area", f.area}, {"faces", f.faces}});
  Json near = Json::array();
  for (const auto& n : m.near_contacts)
    near.push_back({{"components", {n.components[0], n.components[1]}}, {"faces", {n.faces[0], n.faces[1]}},
                    {"gap", n.gap_abs}, {"witness_rz", {n.witness.x, n.witness.y}}});
  std::size_t labelled = 0;
  for (const auto& r : m.regions) labelled += r.component >= 0;
  return {{"vertices", m.vertices.size()}, {"edges", m.edges.size()}, {"regions", m.regions.size()},
          {"material_regions", labelled}, {"chains", m.chains.size()}, {"tolerance", m.tolerance_abs},
          {"profiles", profiles}, {"footprints", footprints}, {"near_contacts", near}};
}

}  // namespace symhex::cli
