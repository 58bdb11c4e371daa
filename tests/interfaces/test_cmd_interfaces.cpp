// `symhex interfaces`: report keys, imprinted.vtp, exit codes.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "models/models.h"
#include "support/test_support.h"

using namespace symhex;
using Json = nlohmann::json;

TEST_CASE("symhex interfaces on hub_casing reports the 3D interface and writes imprinted.vtp", "[interfaces][cli]") {
  const auto dir = test::fresh_dir("cmd_interfaces");
  const auto r = test::run_symhex({"interfaces", test::bundled_example("hub_casing.obj").string(), "--axis", "0,0,0,0,0,1",
                                   "--out", dir.string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json report = Json::parse(test::read_text(dir / "report.json"));
  REQUIRE(report.contains("interfaces"));
  REQUIRE(report["interfaces"].size() == 1);
  const Json& i = report["interfaces"][0];
  for (const char* key : {"components", "area", "class", "order", "exact", "faces", "method", "imprinted_faces"})
    CHECK(i.contains(key));
  CHECK(i["components"] == Json::array({0, 1}));
  CHECK(i["class"] == "axisymmetric-cyclic");
  CHECK(i["order"] == 10);
  CHECK(i["exact"] == true);
  CHECK(i["imprinted_faces"][1] == 20);
  CHECK(report.contains("meridian"));
  CHECK(report["timings"].contains("interfaces"));
  for (const auto& w : report["warnings"]) CHECK(w.get<std::string>().find("not computed") == std::string::npos);
  const std::string vtp = test::read_text(dir / "imprinted.vtp");
  CHECK(vtp.find("Name=\"interface\"") != std::string::npos);
  CHECK(vtp.find("Name=\"triangle\"") != std::string::npos);
  // The split triangles keep each surface's area; the pieces of interface 0 on each side add
  // up to the interface's area.
  const auto py = test::run_python((test::source_dir() / "tests/interfaces/vtp_areas.py").string(),
                                   {(dir / "imprinted.vtp").string()});
  INFO(py.err);
  REQUIRE(py.exit_code == 0);
  const Json areas = Json::parse(py.out);
  const double area = i["area"].get<double>();
  CHECK(areas["0,0"].get<double>() == Approx(area).epsilon(1e-9));
  CHECK(areas["1,0"].get<double>() == Approx(area).epsilon(1e-9));
  const double casing = models::faceting_factor(180) * M_PI * (60 * 60 - 50 * 50) * 2 +
                        180 * 30 * (2 * 50 * std::sin(M_PI / 180) + 2 * 60 * std::sin(M_PI / 180));
  CHECK(areas["1,-1"].get<double>() + areas["1,0"].get<double>() == Approx(casing).epsilon(1e-9));
}

TEST_CASE("symhex interfaces keeps the meridian's axisymmetric interfaces (stack)", "[interfaces][cli]") {
  const auto dir = test::fresh_dir("cmd_interfaces_stack");
  const auto r = test::run_symhex({"interfaces", test::bundled_example("stack.obj").string(), "--out", dir.string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json report = Json::parse(test::read_text(dir / "report.json"));
  REQUIRE(report["interfaces"].size() == 2);
  for (const auto& i : report["interfaces"]) {
    CHECK(i["class"] == "axisymmetric-axisymmetric");
    CHECK(i["order"] == 0);
    CHECK(i.contains("match"));
    CHECK(i.contains("length"));
  }
}

TEST_CASE("symhex interfaces exit codes", "[interfaces][cli]") {
  SECTION("bad --method: 2") {
    const auto r = test::run_symhex({"interfaces", test::bundled_example("hub_casing.obj").string(), "--method", "magic",
                                     "--out", test::fresh_dir("cmd_if_bad").string()});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--method") != std::string::npos);
  }
  SECTION("interpenetrating components: 1, naming both") {
    const auto dir = test::fresh_dir("cmd_if_pen");
    models::CylindricalGrid g(180, {20, 40, 52}, {0, 6, 24, 30});
    g.set(0, 180, 0, 1, 0, 3, true);
    for (int j = 0; j < 6; ++j) g.set(j * 30 - 5, 10, 1, 2, 1, 2, true);
    const std::string path = (dir / "pen.obj").string();
    models::write_obj(path, {{"hub", "", 0, models::mesh_cylindrical_grid(g)},
                             {"casing", "", 0, models::make_annulus(50, 60, 0, 30, 180)}});
    const auto r = test::run_symhex({"interfaces", path, "--axis", "0,0,0,0,0,1", "--out", (dir / "out").string(), "--quiet"});
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("'hub'") != std::string::npos);
    CHECK(r.err.find("'casing'") != std::string::npos);
  }
}

// Determinism (the Nef path once chained its loops in the order of handle addresses): two runs
// give the same report.json (timings and output paths aside) and the same imprinted.vtp, byte
// for byte.
TEST_CASE("symhex interfaces on hub_casing twice: identical report.json and imprinted.vtp", "[interfaces][cli]") {
  std::string reports[2], vtps[2];
  for (int k = 0; k < 2; ++k) {
    const auto dir = test::fresh_dir(k == 0 ? "cmd_if_twice_a" : "cmd_if_twice_b");
    const auto r = test::run_symhex({"interfaces", test::bundled_example("hub_casing.obj").string(), "--axis",
                                     "0,0,0,0,0,1", "--out", dir.string(), "--quiet"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    Json report = Json::parse(test::read_text(dir / "report.json"));
    REQUIRE(report["interfaces"].size() == 1);
    CHECK(report["interfaces"][0]["method"] == "nef");  // the path that used address-keyed maps
    CHECK(report["interfaces"][0]["imprints"].size() > 0);
    report.erase("timings");
    report.erase("files");
    reports[k] = report.dump(1);
    vtps[k] = test::read_text(dir / "imprinted.vtp");
  }
  CHECK(reports[0] == reports[1]);
  CHECK(vtps[0].size() == vtps[1].size());
  CHECK(vtps[0] == vtps[1]);
}

TEST_CASE("symhex interfaces reports every imprint as an (r, z) chain", "[interfaces][cli]") {
  const auto dir = test::fresh_dir("cmd_if_rz");
  const auto r = test::run_symhex({"interfaces", test::bundled_example("hub_casing.obj").string(), "--axis", "0,0,0,0,0,1",
                                   "--out", dir.string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json report = Json::parse(test::read_text(dir / "report.json"));
  const Json& imprints = report["interfaces"][0]["imprints"];
  REQUIRE(imprints.size() == 2);  // the pad outline and its pocket, in the master sector
  for (const auto& c : imprints) {
    REQUIRE(c["rz"].size() == c["points"].size());
    for (std::size_t k = 0; k < c["rz"].size(); ++k) {
      const auto& p = c["points"][k];
      const double rr = std::hypot(p[0].get<double>(), p[1].get<double>());
      CHECK(c["rz"][k][0].get<double>() == Approx(rr).epsilon(1e-9));
      CHECK(c["rz"][k][1].get<double>() == Approx(p[2].get<double>()).margin(1e-9));
      CHECK(rr == Approx(50).margin(1e-6));  // on the casing bore
    }
  }
}
