// The `symhex detect` command: report.json keys, classified.vtp readable as VTK XML PolyData,
// exit codes of the error paths.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "classify/classify_fixtures.h"
#include "models/models.h"
#include "support/test_support.h"

using namespace symhex;
using namespace symhex::test;

TEST_CASE("symhex detect writes report.json and a classified.vtp ParaView reads", "[classify][cli]") {
  const auto dir = fresh_dir("detect");
  const std::string input = (dir / "star_ring.obj").string();
  models::write_obj(input, {make_component("star", make_star_prism(7, 7 * 13 + 3, 40, 2, 10)),
                            make_component("ring", models::revolve_profile({{45, 2}, {60, 2}, {60, 8}, {45, 8}}, 120))});
  const auto out = dir / "out";
  const RunResult r = run_symhex({"detect", input, "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto report = nlohmann::json::parse(read_text(out / "report.json"));
  REQUIRE(report.contains("axis"));
  CHECK(report["axis"]["direction"][2].get<double>() == Approx(1.0).margin(1e-6));
  REQUIRE(report["components"].size() == 2);
  const auto& star = report["components"][0];
  CHECK(star["order"] == 7);
  REQUIRE(star["groups"].size() == 1);
  CHECK(star["groups"][0]["order"] == 7);
  CHECK(star["groups"][0]["faces"].size() >= 1);
  for (const auto& f : star["faces"]) {
    CHECK(f.contains("id"));
    CHECK(f.contains("class"));
    CHECK(f.contains("area"));
    CHECK(f.contains("group"));
  }
  CHECK(report["components"][1]["order"] == 0);
  CHECK(report["components"][1]["faces"][0]["class"] == "axisymmetric");
  CHECK(report.contains("thresholds"));

  // The .vtp: parsed as XML, arrays of the right lengths (meshio 5.0 has no VTP reader).
  const std::string script = (dir / "check_vtp.py").string();
  {
    std::ofstream py(script);
    py << "import sys, xml.etree.ElementTree as ET\n"
          "root = ET.parse(sys.argv[1]).getroot()\n"
          "assert root.get('type') == 'PolyData'\n"
          "piece = root.find('PolyData/Piece')\n"
          "n = int(piece.get('NumberOfPolys')); p = int(piece.get('NumberOfPoints'))\n"
          "pts = piece.find('Points/DataArray').text.split(); assert len(pts) == 3 * p\n"
          "conn = [int(x) for x in piece.find(\"Polys/DataArray[@Name='connectivity']\").text.split()]\n"
          "assert len(conn) == 3 * n and max(conn) < p\n"
          "arrays = {a.get('Name'): a.text.split() for a in piece.find('CellData')}\n"
          "for name in ('component', 'face', 'class', 'group', 'instance'): assert len(arrays[name]) == n, name\n"
          "assert len(arrays['colour']) == 3 * n\n"
          "cls = set(arrays['class'])\n"
          "print(n, sorted(cls))\n";
  }
  const RunResult py = run_python(script, {(out / "classified.vtp").string()});
  INFO(py.err);
  CHECK(py.exit_code == 0);
  CHECK(py.out.find("'0'") != std::string::npos);  // axisymmetric ring
  CHECK(py.out.find("'2'") != std::string::npos);  // cyclic star walls
}

TEST_CASE("symhex detect: several axes exit 1 naming components and bad options exit 2", "[classify][cli]") {
  const auto dir = fresh_dir("detect_axes");
  const std::string input = (dir / "two_axes.obj").string();
  const RigidMotion tilt = make_motion({0, 1, 0}, M_PI / 2, {100, 0, 0});
  models::write_obj(input, {make_component("along_z", models::revolve_profile({{5, 0}, {20, 0}, {20, 10}, {5, 10}}, 96)),
                            make_component("along_x", move(models::revolve_profile({{5, 0}, {20, 0}, {20, 10}, {5, 10}}, 80), tilt))});
  const RunResult r = run_symhex({"detect", input, "--out", (dir / "out").string()});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("no common axis") != std::string::npos);
  CHECK(r.err.find("along_") != std::string::npos);
  // Given an axis, the off-axis component is reported (order 1), never an error.
  const RunResult g = run_symhex({"detect", input, "--axis", "0,0,0,0,0,1", "--out", (dir / "given").string()});
  CHECK(g.exit_code == 0);
  const auto report = nlohmann::json::parse(read_text(dir / "given" / "report.json"));
  CHECK(report["components"][1]["order"] == 1);
  CHECK(run_symhex({"detect", input, "--delta-theta-max", "abc"}).exit_code == 2);
  CHECK(run_symhex({"detect", input, "--axis", "0,0,0,0,0,0"}).exit_code == 2);
}
