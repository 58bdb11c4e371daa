// `symhex info` on the real models of ../shared/data and on the bundled examples: triangle
// counts and volumes against an independent computation (meshio + numpy; admesh for a few
// STL files), the pump_nut repair case and the presse_asm part 08 failure.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "support/test_support.h"

using namespace symhex::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json run_info(const std::vector<std::string>& files, const std::vector<std::string>& extra = {}) {
  const fs::path out = fresh_dir("info");
  std::vector<std::string> args{"info"};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--out");
  args.push_back(out.string());
  const RunResult r = run_symhex(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("wrote "));
  return json::parse(read_text(out / "report.json"));
}

json independent(const std::vector<std::string>& files) {
  const RunResult r = run_python((source_dir() / "tests/io/mesh_volume.py").string(), files);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

std::vector<std::string> files_in(const std::string& folder, const std::string& ext,
                                  const std::vector<std::string>& skip = {}) {
  std::vector<std::string> r;
  for (const auto& name : list_dir(shared_data(folder))) {
    if (fs::path(name).extension() != ext) continue;
    bool skipped = false;
    for (const auto& s : skip) skipped |= name == s;
    if (!skipped) r.push_back(shared_data(folder + "/" + name).string());
  }
  return r;
}

// One component per STL file: triangles equal, volumes within float32-input round-off.
void check_stl_folder(const std::string& folder, const std::vector<std::string>& skip = {},
                      const std::vector<std::string>& extra = {}) {
  const std::vector<std::string> files = files_in(folder, ".stl", skip);
  REQUIRE(!files.empty());
  const json report = run_info(files, extra);
  const json ref = independent(files);
  REQUIRE(report["components"].size() == files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const json& c = report["components"][i];
    const json& e = ref[files[i]];
    INFO(files[i]);
    CHECK(c["name"] == fs::path(files[i]).stem().string());
    CHECK(c["source"] == files[i]);
    CHECK(c["triangles"] == e["triangles"]);
    CHECK(c["volume"].get<double>() > 0);
    CHECK(c["volume"].get<double>() == Approx(std::abs(e["volume"].get<double>())).epsilon(1e-9));
    CHECK(c["area"].get<double>() == Approx(e["area"].get<double>()).epsilon(1e-9));
    CHECK(c["vertices"].get<int>() > 0);
    CHECK(c["bbox"]["min"].size() == 3);
  }
}

double admesh_volume(const std::string& file) {
  const RunResult r = run_command("admesh '" + file + "' 2>&1");
  std::smatch m;
  static const std::regex re("Volume\\s*:\\s*([-0-9.eE+]+)");
  if (!std::regex_search(r.out, m, re)) FAIL("admesh printed no volume for " << file << ": " << r.out);
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("info: single-part models match meshio, volumes also match admesh", "[io][info]") {
  for (const char* folder : {"laufrad_impeller", "pump_topcover", "mcad_spur_gear", "kurbelwelle_crankshaft"}) {
    INFO(folder);
    check_stl_folder(folder);
  }
  for (const char* f : {"pump_topcover/pump_topcover.stl", "mcad_spur_gear/spur_gear.stl"}) {
    const std::string file = shared_data(f).string();
    const json report = run_info({file});
    CHECK(report["components"][0]["volume"].get<double>() == Approx(admesh_volume(file)).epsilon(1e-5));
  }
}

TEST_CASE("info: multi-part assemblies, one component per STL, and their OBJ files", "[io][info]") {
  check_stl_folder("turbo3d_impeller");
  check_stl_folder("occt_ball_socket");
  check_stl_folder("occt_motor", {}, {"--no-self-intersection-check"});
  check_stl_folder("presse_asm", {"presse_08.stl"});
  // The assembly OBJ: one component per `o` group, named like the STL files, same volumes.
  for (const char* folder : {"turbo3d_impeller", "occt_motor"}) {
    INFO(folder);
    const std::vector<std::string> objs = files_in(folder, ".obj");
    REQUIRE(objs.size() == 1);
    const json obj = run_info(objs, {"--no-self-intersection-check"});
    const json ref = independent(objs)[objs[0]];
    const std::vector<std::string> stls = files_in(folder, ".stl");
    const json parts = run_info(stls, {"--no-self-intersection-check"});
    REQUIRE(obj["components"].size() == parts["components"].size());
    double total = 0, largest = 0;
    for (const json& b : parts["components"]) largest = std::max(largest, b["volume"].get<double>());
    for (std::size_t i = 0; i < stls.size(); ++i) {
      const json& a = obj["components"][i];
      const json& b = parts["components"][i];
      CHECK(a["name"] == b["name"]);
      CHECK(a["triangles"] == b["triangles"]);
      CHECK(a["volume"].get<double>() == Approx(b["volume"].get<double>()).epsilon(1e-5).margin(1e-6 * largest));
      total += a["volume"].get<double>();
    }
    CHECK(obj["triangles"] == ref["triangles"]);
    CHECK(total == Approx(ref["volume"].get<double>()).epsilon(1e-9));
  }
}

TEST_CASE("info: pump_nut has 4 locally flipped edges, --repair re-orients them", "[io][info]") {
  const std::string file = shared_data("pump_nut/pump_nut.stl").string();
  const fs::path out = fresh_dir("pump_nut");
  const RunResult r = run_symhex({"info", file, "--out", out.string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("pump_nut.stl: component 'pump_nut': inconsistent orientation: triangles ") &&
                        Catch::Contains("in the same direction (4 such edges)"));
  CHECK(list_dir(out).empty());

  const json report = run_info({file}, {"--repair"});
  const json& c = report["components"][0];
  REQUIRE(c["validation"].is_object());
  CHECK(c["validation"]["repaired"] == json::array({"re-oriented 2 triangles to agree with their neighbours"}));
  CHECK(report["repairs"] == json::array({"component 'pump_nut': re-oriented 2 triangles to agree with their neighbours"}));
  CHECK(c["triangles"] == 18288);
  // admesh fixes normal directions itself before it measures.
  CHECK(c["volume"].get<double>() == Approx(admesh_volume(file)).epsilon(1e-5));
}

TEST_CASE("info: presse_asm part 08 has non-manifold edges, --repair cannot fix them", "[io][info]") {
  const std::string file = shared_data("presse_asm/presse_08.stl").string();
  for (bool repair : {false, true}) {
    const fs::path out = fresh_dir("presse_08");
    std::vector<std::string> args{"info", file, "--out", out.string()};
    if (repair) args.push_back("--repair");
    const RunResult r = run_symhex(args);
    INFO("repair " << repair);
    CHECK(r.exit_code == 1);
    CHECK(r.err == "symhex info: " + file +
                       ": component 'presse_08': edge (125, 127) is shared by 4 triangles (non-manifold) at "
                       "triangle 188 (14 non-manifold edges)\n");
    CHECK(list_dir(out).empty());
  }
  // In the assembly OBJ the same failure names the line of the face.
  const std::string obj = shared_data("presse_asm/presse_assembly.obj").string();
  const RunResult r = run_symhex({"info", obj, "--out", fresh_dir("presse_obj").string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("presse_assembly.obj:60777: component 'presse_08': edge (125, 127) is shared by 4"));
}

TEST_CASE("info: bundled examples match meshio and print a table", "[io][info]") {
  for (const char* name : {"stack.obj", "flange.obj", "hub_casing.obj", "discs_c10_c4.obj", "engine5.obj"}) {
    INFO(name);
    const std::string file = bundled_example(name).string();
    const json report = run_info({file});
    const json ref = independent({file})[file];
    double total = 0;
    for (const json& c : report["components"]) {
      CHECK(c["validation"] == "ok");
      CHECK(c["volume"].get<double>() > 0);
      total += c["volume"].get<double>();
    }
    CHECK(report["triangles"] == ref["triangles"]);
    CHECK(total == Approx(ref["volume"].get<double>()).epsilon(1e-9));
  }
  const RunResult r = run_symhex({"info", bundled_example("stack.obj").string(), "--out", fresh_dir("table").string()});
  CHECK_THAT(r.out, Catch::StartsWith("component ") && Catch::Contains("components, ") && Catch::Contains(" ok\n"));
}
