// The sector cross-sections that held the bundled examples' worst hexes (issue 9 item 5):
// dumped from `symhex mesh` (the column mesher's QuadMeshInput, written in the planar-graph
// form of docs/quadmesh.md, coordinates to 12 digits) and meshed here on their own. Each is
// a coarse prescribed boundary (the layer and angle-list nodes, 2-11 intervals per side,
// much coarser than the size) around bolt-hole loops whose counts are free: the plain
// free mesher gave min SJ 0.29 / 0.44 / 0.34 / 0.38 on them.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

using namespace symhex::test;
namespace fs = std::filesystem;

namespace {

nlohmann::json mesh_section(const std::string& file) {
  const fs::path in = source_dir() / "tests" / "quadmesh" / "data" / file;
  const fs::path out = fresh_dir("quadmesh_section_" + in.stem().string());
  RunResult r = run_symhex({"quadmesh", in.string(), "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(read_text(out / "report.json"))["quadmesh"];
}

// The issue-9 bounds, and the prescribed boundary kept (every region meshed, nothing inverted).
void check_bounds(const nlohmann::json& q, double min_sj, double share = 0.95) {
  INFO(q.dump());
  CHECK(q["inverted"].get<int>() == 0);
  CHECK(q["min_scaled_jacobian"].get<double>() >= min_sj);
  CHECK(q["share_scaled_jacobian_ge_0_5"].get<double>() >= share);
}

}  // namespace

TEST_CASE("quadmesh: engine5 flange_ring sector section (2 x 7 prescribed intervals, one bolt hole)", "[quadmesh][quality]") {
  const auto q = mesh_section("engine5_column2_section.json");
  // measured 0.493, 93 % >= 0.5 of its 60-odd quads (plain free mesher 0.285, 91 %); the
  // swept mesh's share is over every cell (99.7 % on engine5 fine).
  check_bounds(q, 0.45, 0.9);
  // The prescribed sides keep their counts (nodes given): 2, 7, 2, 7.
  CHECK(q["curves"][0]["intervals"] == 2);
  CHECK(q["curves"][1]["intervals"] == 7);
  CHECK(q["curves"][2]["intervals"] == 2);
  CHECK(q["curves"][3]["intervals"] == 7);
  CHECK(q["area"].get<double>() == Approx(15.020421152411465 * 2 * 30.761428066400022).epsilon(1e-9));
}

TEST_CASE("quadmesh: flange sector section (3 x 11 prescribed intervals, one bolt hole)", "[quadmesh][quality]") {
  const auto q = mesh_section("flange_column0_section.json");
  check_bounds(q, 0.45);  // measured 0.503 (plain 0.441)
  CHECK(q["curves"][1]["intervals"] == 11);
}

TEST_CASE("quadmesh: discs_c10_c4 sector section (7 holes of two sizes)", "[quadmesh][quality]") {
  const auto q = mesh_section("discs_c10_c4_column0_section.json");
  check_bounds(q, 0.45);  // measured 0.457 (plain 0.344)
  CHECK(q["regions"].size() == 8);
}

TEST_CASE("quadmesh: hub_casing side-by-side section (walls and sub-strip lines, 6 faces)", "[quadmesh][quality]") {
  const auto q = mesh_section("hub_casing_column0_section.json");
  check_bounds(q, 0.45);  // measured 0.496 (plain 0.380)
  CHECK(q["regions"].size() == 6);
}
