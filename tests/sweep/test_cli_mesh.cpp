#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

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
  // Boundary nodes lie on the true circles; the input is a 180-gon, so they are within its
  // chord error R (1 - cos(π/180)) at the largest radius R = 60.
  CHECK(rep["check"]["max_boundary_distance"].get<double>() <= 1.01 * 60 * (1 - std::cos(M_PI / 180)));
  CHECK(rep["interfaces"].size() == 2);
  for (const char* f : {"mesh.vtu", "mesh.msh", "mesh.inp", "meridian.svg"}) CHECK(std::filesystem::exists(out / f));
  // The written mesh passes the independent check command.
  const auto out2 = fresh_dir("mesh_stack_check");
  const auto c = run_symhex({"check", (out / "mesh.vtu").string(), "--against", bundled_example("stack.obj").string(),
                             "--out", out2.string()});
  INFO(c.err);
  CHECK(c.exit_code == 0);
}

TEST_CASE("symhex mesh no longer refuses cyclic features: the flange goes through the EMR", "[sweep][cli]") {
  // Formerly refused ("not meshed yet"); now decomposed into revolve and sector cells. Any cell
  // left out is named in the warnings and in mesh.unmeshed_cells, never a silent gap.
  const auto out = fresh_dir("mesh_flange") / "out";
  const auto r = run_symhex({"mesh", bundled_example("flange.obj").string(), "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  REQUIRE(rep.contains("cells"));
  bool sector = false;
  for (const auto& c : rep["cells"]) sector = sector || (c["kind"] == "sector" && c["order"] == 8);
  CHECK(sector);
  CHECK(rep["check"]["inverted"].get<int>() == 0);
  CHECK(rep["check"]["duplicate_nodes"].get<int>() == 0);
  CHECK(rep["check"]["overused_faces"].get<int>() == 0);
  CHECK(rep["check"]["open_boundary_edges"].get<int>() == 0);
  CHECK(rep["mesh"]["unmeshed_cells"].size() <= rep["warnings"].size());
}

TEST_CASE("symhex mesh usage errors exit 2", "[sweep][cli]") {
  const std::string in = bundled_example("stack.obj").string();
  CHECK(run_symhex({"mesh", in, "--intent", "medium"}).exit_code == 2);
  CHECK(run_symhex({"mesh", in, "--format", "stl"}).exit_code == 2);
  CHECK(run_symhex({"mesh", in, "--size", "-1"}).exit_code == 2);
  CHECK(run_symhex({"mesh", in, "--angle-divisions", "10"}).exit_code == 2);
}

TEST_CASE("symhex mesh --angle-divisions forces M on every angular group, or names the group it cannot", "[sweep][cli]") {
  const auto out = fresh_dir("mesh_angle_divisions");
  const auto r = run_symhex({"mesh", bundled_example("stack.obj").string(), "--angle-divisions", "48", "--quiet",
                             "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  REQUIRE(rep["mesh"]["group_divisions"].size() == 1);
  CHECK(rep["mesh"]["group_divisions"][0].get<int>() == 48);
  CHECK(rep["check"]["inverted"].get<int>() == 0);
  // hub_casing's group carries the C10 pads: 44 is not a multiple of 10.
  const auto bad = fresh_dir("mesh_angle_divisions_bad");
  const auto e = run_symhex({"mesh", bundled_example("hub_casing.obj").string(), "--angle-divisions", "44", "--quiet",
                             "--out", bad.string()});
  CHECK(e.exit_code == 2);
  CHECK_THAT(e.err, Catch::Contains("orders {10}") && Catch::Contains("needs a multiple of 10"));
  CHECK_FALSE(std::filesystem::exists(bad / "report.json"));
}

TEST_CASE("symhex interfaces lists the axisymmetric contacts of the five-component assembly", "[meridian][cli]") {
  const auto out = fresh_dir("interfaces_engine5");
  const auto r = run_symhex({"interfaces", bundled_example("engine5.obj").string(), "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  CHECK(rep["interfaces"].size() == 4);
  for (const auto& i : rep["interfaces"]) {
    // The flange ring's face has bolt holes: pseudo-axisymmetric against the casing.
    CHECK_THAT(i["class"].get<std::string>(), Catch::StartsWith("axisymmetric-"));
    CHECK(i["area"].get<double>() > 0);
    CHECK(i.contains("exact"));
  }
  CHECK(rep["meridian"]["material_regions"].get<int>() >= 5);
  CHECK(std::filesystem::exists(out / "meridian.svg"));
  // The 3D contacts are computed now (issue 7): no "not computed" warning is left.
  for (const auto& w : rep["warnings"]) CHECK(w.get<std::string>().find("not computed") == std::string::npos);
}

// The STEP file models no thread: the screw presse_13 (a cylinder of radius 12) runs through
// the nut presse_15's bore (radius 9.646875) over the nut's height, a real 2.35 overlap (see
// docs/interfaces.md). With the nut the assembly is refused, naming both; without it the
// axisymmetric contacts of the central stack are reported.
TEST_CASE("presse_asm: the nut overlapping its screw is refused, and without it the contacts of the central stack are found", "[meridian][cli][slow]") {
  // Independent reference: PROVENANCE.txt lists the coincident-face contacts found by a
  // separate 3D analysis at 5e-4 x diagonal: 1-10, 6-7, 6-8, 7-8, 8-9, 9-14, 10-11, 11-12,
  // 13-14, 13-15, 13-16, 14-15. Part 08 has non-manifold edges and is left out (its error is
  // asserted below). Those among the rest whose two faces are both faces of revolution, at
  // least one of them full, must be found; 13-14 is a contact of partial faces.
  auto presse_args = [](bool with_nut, const std::filesystem::path& out) {
    std::vector<std::string> args{"interfaces"};
    for (int i = 1; i <= 16; ++i) {
      if (i == 8 || (i == 15 && !with_nut)) continue;
      char name[64];
      std::snprintf(name, sizeof name, "presse_asm/presse_%02d.stl", i);
      args.push_back(shared_data(name).string());
    }
    for (const char* a : {"--axis", "0,0,0,0,1,0", "--quiet", "--out"}) args.push_back(a);
    args.push_back(out.string());
    return args;
  };
  const auto refused_out = fresh_dir("presse_nut");
  const auto refused = run_symhex(presse_args(true, refused_out));
  CHECK(refused.exit_code == 1);
  CHECK_THAT(refused.err, Catch::Contains("presse_13") && Catch::Contains("presse_15"));
  CHECK_FALSE(std::filesystem::exists(refused_out / "report.json"));
  const auto out = fresh_dir("presse");
  const auto r = run_symhex(presse_args(false, out));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  std::set<std::pair<std::string, std::string>> found;
  for (const auto& i : rep["interfaces"]) {
    const std::string a = rep["components"][i["components"][0].get<int>()]["name"];
    const std::string b = rep["components"][i["components"][1].get<int>()]["name"];
    found.insert({a, b});
    CHECK(i["area"].get<double>() > 0);
  }
  for (auto [a, b] : std::vector<std::pair<int, int>>{{1, 10}, {6, 7}, {9, 14}, {10, 11}, {11, 12}, {13, 16}}) {
    char na[32], nb[32];
    std::snprintf(na, sizeof na, "presse_%02d", a);
    std::snprintf(nb, sizeof nb, "presse_%02d", b);
    INFO(na << " - " << nb);
    CHECK(found.count({na, nb}) == 1);
  }
  const auto bad = run_symhex({"interfaces", shared_data("presse_asm/presse_08.stl").string(), "--out", fresh_dir("p08").string()});
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Catch::Contains("presse_08") && Catch::Contains("non-manifold"));
}

TEST_CASE("pump_topcover (axisymmetric, axis off the origin) is meshed and checked", "[sweep][cli][real]") {
  // Its bore is tessellated with ~45 degree facets, so Δθ_max 50° is needed for the bore to be
  // a circle (classify's borderline case); the axis is the hand-checked one of PROVENANCE.txt.
  const auto out = fresh_dir("topcover");
  const std::string in = shared_data("pump_topcover/pump_topcover.stl").string();
  // At --size 8 the dome is one or two cells thick: the mapped profile misses the quality
  // bounds and the free mesher's profile is kept.
  const auto r = run_symhex({"mesh", in, "--axis", "81.3,0,0,0,1,0", "--delta-theta-max", "50", "--size", "8",
                             "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  const auto& c = rep["check"];
  CHECK(c["inverted"].get<int>() == 0);
  CHECK(c["pieces"].get<int>() == 1);
  CHECK(c["open_boundary_edges"].get<int>() == 0);
  CHECK(c["overused_faces"].get<int>() == 0);
  CHECK(c["duplicate_nodes"].get<int>() == 0);
  CHECK(c["min_scaled_jacobian"].get<double>() >= 0.3);
  CHECK(c["share_scaled_jacobian_ge_0_5"].get<double>() >= 0.95);
  CHECK(std::abs(c["volume_deviation_rel"].get<double>()) <= 0.01);
  CHECK(rep["mesh"]["region_methods"][0] == "free");
  // Boundary nodes within the input's own meridional chord error (about 1 model unit here).
  CHECK(c["max_boundary_distance"].get<double>() <= 1.0);
}

TEST_CASE("hub_casing: the C10 pads make a footprint against the casing, no axisymmetric contact", "[meridian][cli]") {
  // The pads' tips touch the casing bore: a 3D (axisymmetric-cyclic) contact, not a shared
  // chain of two faces of revolution; the meridian shows the pads as a C10 footprint.
  const auto out = fresh_dir("interfaces_hub_casing");
  const auto r = run_symhex({"interfaces", bundled_example("hub_casing.obj").string(), "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(read_text(out / "report.json"));
  // No axisymmetric contact; the one interface is the 3D axisymmetric-cyclic one of order 10.
  REQUIRE(rep["interfaces"].size() == 1);
  CHECK(rep["interfaces"][0]["class"] == "axisymmetric-cyclic");
  CHECK(rep["interfaces"][0]["order"] == 10);
  REQUIRE(rep["meridian"]["footprints"].size() == 1);
  CHECK(rep["meridian"]["footprints"][0]["order"] == 10);
  CHECK(rep["meridian"]["footprints"][0]["component"] == 0);
  CHECK(rep["meridian"]["material_regions"].get<int>() == 3);  // hub, pad footprint, casing
  for (const auto& w : rep["warnings"]) CHECK(w.get<std::string>().find("not computed") == std::string::npos);
}
