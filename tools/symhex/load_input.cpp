#include "load_input.h"

#include "symhex/io/read_assembly.h"

namespace symhex::cli {

void add_input_options(ArgSpec& spec) {
  spec.flags.insert("repair");
  spec.flags.insert("no-self-intersection-check");
}

LoadedInput load_input(const Args& args) {
  if (args.positional.empty()) throw UsageError("missing input (see 'symhex help')");
  LoadedInput in;
  in.assembly = read_assembly(args.positional);
  ValidateOptions options;
  options.repair = args.flags.count("repair") > 0;
  options.check_self_intersection = args.flags.count("no-self-intersection-check") == 0;
  in.validation = validate_assembly(in.assembly, options);
  in.repairs = in.validation.repairs();
  return in;
}

static Json vec_json(const Vec3& v) { return Json::array({v.x, v.y, v.z}); }

Json components_json(const Assembly& assembly) {
  Json arr = Json::array();
  for (const Component& c : assembly.components) {
    const BBox b = c.mesh.bbox();
    Json j;
    j["name"] = c.name;
    j["triangles"] = c.mesh.triangles.size();
    j["vertices"] = c.mesh.vertices.size();
    j["volume"] = c.mesh.volume();
    j["area"] = c.mesh.area();
    j["bbox"] = {{"min", vec_json(b.min)}, {"max", vec_json(b.max)}};
    j["source"] = c.source;
    arr.push_back(std::move(j));
  }
  return arr;
}

}  // namespace symhex::cli
