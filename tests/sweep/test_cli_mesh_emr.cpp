// `symhex mesh` through the EMR on every bundled example, both intents; threads; residuals;
// the all-solid EMR; hole fixtures; shared models.
//
// Two levels per example:
//   * "what is meshed is clean" — always asserted: exit 0, no inverted / duplicate / overused /
//     open / misoriented, every left-out cell named in the warnings;
//   * "complete" — the bounds on the whole mesh (nothing left out, no boundary quad on
//     an interface, volume within max(1 %, (2π/M)²/6), min SJ >= 0.3, 95 % >= 0.5). Tagged
//     [!mayfail] where a cell kind it needs (columns, transitions, extended columns) is still
//     being written by another stage: the run reports them without failing.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "models/fixtures.h"
#include "models/models.h"
#include "support/test_support.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/io/read_hex_mesh.h"

using namespace symhex::test;
using Json = nlohmann::json;

namespace {

Json mesh_model(const std::string& input, const std::string& intent, const std::string& tag,
                std::vector<std::string> extra = {}) {
  const auto out = fresh_dir(tag);
  std::vector<std::string> args{"mesh", input, "--intent", intent, "--quiet", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run_symhex(args);
  INFO(input << " --intent " << intent << ": " << r.err);
  REQUIRE(r.exit_code == 0);
  Json rep = Json::parse(read_text(out / "report.json"));
  rep["_out"] = out.string();
  return rep;
}

void check_meshed_part_clean(const Json& rep) {
  const auto& c = rep["check"];
  INFO(rep["warnings"].dump());
  CHECK(rep["mesh"]["hexahedra"].get<long>() > 0);
  CHECK(c["inverted"].get<int>() == 0);
  CHECK(c["duplicate_nodes"].get<int>() == 0);
  CHECK(c["overused_faces"].get<int>() == 0);
  CHECK(c["open_boundary_edges"].get<int>() == 0);
  CHECK(c["misoriented_faces"].get<int>() == 0);
  // Never a silent gap: every cell not meshed is flagged and warned about.
  std::size_t not_meshed = 0;
  for (const auto& cell : rep["cells"]) not_meshed += !cell["meshed"].get<bool>();
  CHECK(not_meshed == rep["mesh"]["unmeshed_cells"].size());
  if (not_meshed > 0) CHECK(rep["warnings"].size() > 0);
}

void check_complete(const Json& rep) {
  const auto& c = rep["check"];
  INFO(rep["warnings"].dump());
  CHECK(rep["mesh"]["unmeshed_cells"].empty());
  CHECK(c["interface_quads"].get<int>() == 0);
  int M = 1 << 30;
  for (const auto& m : rep["mesh"]["group_divisions"]) M = std::min(M, m.get<int>());
  const double bound = std::max(0.01, std::pow(2 * M_PI / M, 2) / 6);
  CHECK(std::abs(c["volume_deviation_rel"].get<double>()) <= bound);
  CHECK(c["min_scaled_jacobian"].get<double>() >= 0.3);
  CHECK(c["share_scaled_jacobian_ge_0_5"].get<double>() >= 0.95);
  CHECK(c["pieces"].get<int>() >= 1);
}

}  // namespace

TEST_CASE("symhex mesh: the stack through the EMR is complete and clean in both intents", "[sweep][cli][emr]") {
  for (const char* intent : {"fine", "coarse"}) {
    const Json rep = mesh_model(bundled_example("stack.obj").string(), intent, std::string("emr_stack_") + intent);
    check_meshed_part_clean(rep);
    check_complete(rep);
    CHECK(rep["check"]["pieces"].get<int>() == 1);
    CHECK(rep["mesh"]["core_cells"].get<int>() == 1);
    for (const char* k : {"hexahedra", "nodes", "direct_hexahedra", "direct_quadrilaterals", "direct_share", "volume",
                          "min_scaled_jacobian", "mean_edge_length", "files"})
      CHECK(rep["mesh"].contains(k));
    CHECK(rep.contains("volume_fractions"));
    CHECK(rep["volume_fractions"]["axisymmetric"].get<double>() == Approx(1.0).epsilon(1e-6));
    CHECK(rep["timings"].contains("decompose"));
    CHECK(rep["timings"].contains("mesh"));
  }
}

// engine5 used to stop with "quadmesh: component 'casing' cell 5 region 7: cannot mesh without
// an inverted quad" (the casing column's slanted side); with the widened strips it completes.
TEST_CASE("symhex mesh: every bundled example, both intents: what is meshed is clean", "[sweep][cli][emr][slow]") {
  for (const char* model : {"flange", "hub_casing", "discs_c10_c4", "engine5"})
    for (const char* intent : {"fine", "coarse"}) {
      INFO(model << " " << intent);
      const Json rep = mesh_model(bundled_example(std::string(model) + ".obj").string(), intent,
                                  std::string("emr_") + model + "_" + intent);
      check_meshed_part_clean(rep);
    }
}

TEST_CASE("symhex mesh: flange complete (bolt-hole column)", "[sweep][cli][emr]") {
  for (const char* intent : {"fine", "coarse"}) check_complete(mesh_model(bundled_example("flange.obj").string(), intent, "emr_flange_c"));
}

TEST_CASE("symhex mesh: hub_casing complete and conformal across the C10 interface", "[sweep][cli][emr]") {
  for (const char* intent : {"fine", "coarse"})
    check_complete(mesh_model(bundled_example("hub_casing.obj").string(), intent, "emr_hub_c"));
}

TEST_CASE("symhex mesh: discs C10/C4 complete and conformal across the mismatched interface", "[sweep][cli][emr]") {
  for (const char* intent : {"fine", "coarse"})
    check_complete(mesh_model(bundled_example("discs_c10_c4.obj").string(), intent, "emr_discs_c"));
}

// The rim-slot column (walls on the free rim side) and the casing's radial port column (ragged
// caps) both mesh since session 5.
TEST_CASE("symhex mesh: engine5 complete", "[sweep][cli][emr][slow]") {
  for (const char* intent : {"fine", "coarse"})
    check_complete(mesh_model(bundled_example("engine5.obj").string(), intent, "emr_engine5_c"));
}

// Known failure (end of session 2): on a clean clone the flange's files differ between
// --threads 1 and 2, each a separate process: nothing may depend on addresses (the cell
// graph used to be traced in the order of CGAL handles, which changed from run to run).
TEST_CASE("symhex mesh: --threads 1 and 2 write identical files", "[sweep][cli][emr]") {
  for (const char* model : {"stack", "flange", "hub_casing", "discs_c10_c4"}) {
    const std::string in = bundled_example(std::string(model) + ".obj").string();
    const Json a = mesh_model(in, "fine", "emr_t1", {"--threads", "1", "--format", "vtu,inp"});
    const Json b = mesh_model(in, "fine", "emr_t2", {"--threads", "2", "--format", "vtu,inp"});
    for (const char* f : {"mesh.vtu", "mesh.inp"}) {
      INFO(model << " " << f);
      CHECK(read_text(std::filesystem::path(a["_out"].get<std::string>()) / f) ==
            read_text(std::filesystem::path(b["_out"].get<std::string>()) / f));
    }
  }
}

TEST_CASE("symhex mesh: the Abaqus file has one element set per component", "[sweep][cli][emr]") {
  const Json rep = mesh_model(bundled_example("stack.obj").string(), "fine", "emr_inp", {"--format", "inp"});
  const std::string inp = read_text(std::filesystem::path(rep["_out"].get<std::string>()) / "mesh.inp");
  for (const char* name : {"ELSET=shaft", "ELSET=sleeve", "ELSET=disc"}) CHECK_THAT(inp, Catch::Contains(name));
}

TEST_CASE("symhex mesh: --all-solid gives the mixed-dimensional mesh", "[sweep][cli][emr]") {
  const std::string in = bundled_example("stack.obj").string();
  const Json a = mesh_model(in, "fine", "emr_mixed");
  const Json b = mesh_model(in, "fine", "emr_solid", {"--all-solid"});
  CHECK(b["mesh"]["variant"] == "all-solid");
  CHECK(a["mesh"]["hexahedra"] == b["mesh"]["hexahedra"]);
  CHECK(a["mesh"]["nodes"] == b["mesh"]["nodes"]);
  CHECK(b["check"]["volume"].get<double>() == Approx(a["check"]["volume"].get<double>()).epsilon(1e-9));
  // Same nodes within rounding, same hexes up to renumbering: merge the two read meshes.
  const symhex::HexMesh ma = symhex::read_hex_mesh(a["_out"].get<std::string>() + "/mesh.vtu");
  const symhex::HexMesh mb = symhex::read_hex_mesh(b["_out"].get<std::string>() + "/mesh.vtu");
  REQUIRE(ma.nodes.size() == mb.nodes.size());
  symhex::HexMesh both = ma;
  const auto off = static_cast<std::uint32_t>(ma.nodes.size());
  both.nodes.insert(both.nodes.end(), mb.nodes.begin(), mb.nodes.end());
  for (auto h : mb.hexes) {
    for (auto& v : h) v += off;
    both.hexes.push_back(h);
  }
  both.component_ids.clear();
  both.cell_ids.clear();
  both.kind_ids.clear();
  CHECK(symhex::merge_coincident_nodes(both, 1e-6) == mb.nodes.size());
  auto keys = [&](std::size_t from, std::size_t to) {
    std::vector<std::array<std::uint32_t, 8>> k;
    for (std::size_t h = from; h < to; ++h) {
      auto x = both.hexes[h];
      std::sort(x.begin(), x.end());
      k.push_back(x);
    }
    std::sort(k.begin(), k.end());
    return k;
  };
  CHECK(keys(0, ma.hexes.size()) == keys(ma.hexes.size(), both.hexes.size()));
}

// turbo3d_impeller's master blade is twisted (its angular position drifts by 4.85 deg along the
// sweep), so its column is a residual cell: --require-complete refuses it by name, exits 1 and
// writes nothing (without the option the residual is reported and left out).
TEST_CASE("symhex mesh: --require-complete fails on a residual cell and writes nothing", "[sweep][cli][emr][real]") {
  const auto out = fresh_dir("emr_require") / "out";
  const std::string in = shared_data("turbo3d_impeller/t3d_impeller_assembly.obj").string();
  const auto r = run_symhex({"mesh", in, "--require-complete", "--quiet", "--out", out.string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("--require-complete") && Catch::Contains("residual") &&
                        Catch::Contains("twisted") && Catch::Contains("t3d_impeller_01"));
  CHECK(list_dir(out).empty());
  CHECK_FALSE(std::filesystem::exists(out));
}

// kurbelwelle_crankshaft decomposes into residual cells only (order-1 twisted or not
// four-sided columns, and its sliver revolve cell): there is nothing to mesh. That is an error
// naming the cells (exit 1, nothing written), not an empty mesh file and exit 0.
TEST_CASE("symhex mesh: an input with no meshable cell fails and writes nothing", "[sweep][cli][emr][real]") {
  const auto out = fresh_dir("emr_nothing") / "out";
  const std::string in = shared_data("kurbelwelle_crankshaft/Kurbelwelle.stl").string();
  const auto r = run_symhex({"mesh", in, "--quiet", "--out", out.string()});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("nothing could be meshed") && Catch::Contains("residual") &&
                        Catch::Contains("Kurbelwelle"));
  CHECK_FALSE(std::filesystem::exists(out));
}

namespace {
void check_fixture_complete(const std::string& name, const symhex::models::Fixture& f) {
  const auto dir = fresh_dir("emr_fixtures");
  const std::string path = (dir / (name + ".obj")).string();
  symhex::models::write_obj(path, {symhex::Component{name, "", 0, f.mesh}});
  const Json rep = mesh_model(path, "fine", "emr_fx_" + name, {"--size", "3"});
  check_meshed_part_clean(rep);
  check_complete(rep);
  CHECK(rep["check"]["volume"].get<double>() == Approx(f.faceted_volume).epsilon(0.01));
}
}  // namespace

// The hole bottom (z = 4) is a feature level: the column is two segments, the hole's quads
// masked in the drilled one only.
TEST_CASE("symhex mesh: a flange with blind holes", "[sweep][cli][emr]") {
  check_fixture_complete("blind", symhex::models::make_blind_holes(8, 180, 24, 6.0));
}

// The counterbore step is a level (two segments). Its line in the profile is one curve (the
// step's footprint vertices on it do not piece it), so both segments' layers carry the same
// spacing, and on the through hole's layers the counterbore's loop follows the blend.
TEST_CASE("symhex mesh: a flange with counterbored holes", "[sweep][cli][emr]") {
  check_fixture_complete("counterbored", symhex::models::make_counterbored_holes(8, 180, 24, 6.0, 4.0));
}
