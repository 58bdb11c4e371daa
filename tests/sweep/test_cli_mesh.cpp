#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

using namespace symhex::test;
using Json = nlohmann::json;

TEST_CASE("symhex mesh meshes the bundled axisymmetric stack and checks it", "[sweep][cli]") {
  const auto out = fresh_dir("mesh_stack");
  const auto r = run_symhex({"mesh", bundled_example("stack.obj").string(), "--size", "4", "--format", "vtu,msh,inp",
                             "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  for (const char* k : {"hexahedra", "nodes", "direct_hexahedra", "direct_quadrilaterals", "volume",
                        "min_scaled_jacobian", "mean_edge_length", "files"})
    CHECK(rep["mesh"].contains(k));
  CHECK(rep["mesh"]["hexahedra"].get<long>() > 10000);
  CHECK(rep["mesh"]["core_cells"].get<int>() == 1);
  CHECK(rep["check"]["inverted"].get<int>() == 0);
  CHECK(rep["check"]["pieces"].get<int>() == 1);
  CHECK(rep["check"]["open_boundary_edges"].get<int>() == 0);
  CHECK(rep["check"]["interface_quads"].get<int>() == 0);
  CHECK(rep["check"]["min_scaled_jacobian"].get<double>() >= 0.3);
  CHECK(std::abs(rep["check"]["volume_deviation_rel"].get<double>()) < 0.01);
  CHECK(rep["interfaces"].size() == 2);
  for (const char* f : {"mesh.vtu", "mesh.msh", "mesh.inp", "meridian.svg"}) CHECK(std::filesystem::exists(out / f));
  // The written mesh passes the independent check command.
  const auto out2 = fresh_dir("mesh_stack_check");
  const auto c = run_symhex({"check", (out / "mesh.vtu").string(), "--against", bundled_example("stack.obj").string(),
                             "--out", out2.string()});
  INFO(c.err);
  CHECK(c.exit_code == 0);
}

TEST_CASE("symhex mesh refuses cyclic features clearly and writes nothing", "[sweep][cli]") {
  const auto out = fresh_dir("mesh_flange") / "out";
  const auto r = run_symhex({"mesh", bundled_example("flange.obj").string(), "--quiet", "--out", out.string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("component 'flange' has") && Catch::Contains("cyclic") &&
                        Catch::Contains("not meshed yet"));
  CHECK(list_dir(out).empty());
}

TEST_CASE("symhex mesh usage errors exit 2", "[sweep][cli]") {
  const std::string in = bundled_example("stack.obj").string();
  CHECK(run_symhex({"mesh", in, "--intent", "medium"}).exit_code == 2);
  CHECK(run_symhex({"mesh", in, "--format", "stl"}).exit_code == 2);
  CHECK(run_symhex({"mesh", in, "--size", "-1"}).exit_code == 2);
  CHECK(run_symhex({"mesh", in, "--angle-divisions", "10"}).exit_code == 2);
}

TEST_CASE("symhex interfaces lists the axisymmetric contacts of the five-component assembly", "[meridian][cli]") {
  const auto out = fresh_dir("interfaces_engine5");
  const auto r = run_symhex({"interfaces", bundled_example("engine5.obj").string(), "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  CHECK(rep["interfaces"].size() == 4);
  for (const auto& i : rep["interfaces"]) {
    CHECK(i["class"] == "axisymmetric-axisymmetric");
    CHECK(i["area"].get<double>() > 0);
    CHECK(i.contains("exact"));
  }
  CHECK(rep["meridian"]["material_regions"].get<int>() >= 5);
  CHECK(std::filesystem::exists(out / "meridian.svg"));
  // Three 3D contact zones exist (slots, ports, bolt holes): the report says they are not computed yet.
  CHECK(rep["warnings"].size() == 1);
}
