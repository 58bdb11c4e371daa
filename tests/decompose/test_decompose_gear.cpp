// Gears whose faces of revolution are interrupted by their teeth: the hub, the bore, the web and
// the rim are material regions of the meridian arrangement (closed by the teeth's envelope), so
// every cell's volume is its own material's, not a neighbour's flux.
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/fixtures.h"
#include "support/decompose_run.h"
#include "support/test_support.h"

using namespace symhex;

namespace {

/// Each cell's volume is positive and the component's cells add up to its volume within 1e-4.
void check_cell_volumes(const test::DecomposeRun& r, const Emr& e) {
  const double volume = r.assembly.components[0].mesh.volume();
  double sum = 0;
  for (const auto& c : e.cells) {
    INFO("cell " << c.id << " " << cell_kind_name(c.kind) << " order " << c.order << ": volume " << c.volume
                 << ", revolved " << c.revolved_volume);
    CHECK(c.volume > 0);
    sum += c.volume;
  }
  CHECK(sum == Approx(volume).epsilon(1e-4));
}

int count_kind(const Emr& e, CellKind k) {
  int n = 0;
  for (const auto& c : e.cells) n += c.kind == k ? 1 : 0;
  return n;
}

/// The share of the volume in revolve cells (and the coarse intent's transition cells, which
/// take revolve cells' place next to a column).
double revolve_share(const test::DecomposeRun& r, const Emr& e) {
  double v = 0;
  for (const auto& c : e.cells)
    if (c.kind == CellKind::kRevolve || c.kind == CellKind::kTransition) v += c.volume;
  return v / r.assembly.components[0].mesh.volume();
}

}  // namespace

/// The teeth's column: C12, axial, from about the root (its strip may reach into the flat ring
/// between the hub and the root) to the tip.
bool has_teeth_column(const Emr& e) {
  for (const auto& col : e.columns)
    if (col.order == 12 && col.sweep == SweepKind::kAxial && col.strip_lo >= 18 && col.strip_lo <= 20.05 &&
        col.strip_hi == Approx(24).margin(0.05))
      return true;
  return false;
}

// Before the envelope chains, the disc's flat face between the hub and the teeth (cyclic: the
// teeth's star outline is one of its loops) gave no chain: the arrangement held only the teeth's
// footprint, the bore's and hub's triangles fell outside every cell, and their flux went to the
// teeth's cell (tests/meridian/test_material_regions.cpp shows the arrangement without them).
TEST_CASE("toothed disc: the hub, the bore and the disc are revolve cells and every cell volume is positive", "[decompose][gear]") {
  const models::Fixture f = models::make_toothed_disc(12, 48);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "toothed_disc"), {}, true, true);
  REQUIRE(f.mesh.volume() == Approx(f.faceted_volume).epsilon(1e-9));
  for (const Emr* e : {&r.fine, &r.coarse}) {
    INFO((e == &r.fine ? "fine" : "coarse"));
    check_cell_volumes(r, *e);
    CHECK(count_kind(*e, CellKind::kRevolve) >= 1);
    CHECK(has_teeth_column(*e));
    // The hub and disc r 5-20 are revolved: (π(20² - 5²) · 6 + π(18² - 5²) · 6) / volume = 0.86,
    // less the flat ring the teeth's column takes.
    CHECK(revolve_share(r, *e) > 0.8);
  }
}

// The teeth's column is a sector cell: its walls are parallel to the axis (since ae25c1b the twist
// is the walls' own dθ/dz; before, the flat ring face of the teeth's group, fanned differently
// round the turn, read as a 1.24 deg drift of the upper half against the lower one).
TEST_CASE("toothed disc: the teeth are a C12 sector cell, nothing residual", "[decompose][gear]") {
  const models::Fixture f = models::make_toothed_disc(12, 48);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "toothed_disc"), {}, true, false);
  CHECK(count_kind(r.fine, CellKind::kResidual) == 0);
  CHECK(count_kind(r.fine, CellKind::kSector) == 1);
}

TEST_CASE("mcad spur gear: its cells add up to its volume within 1e-4 and every cell volume is positive", "[decompose][gear][real]") {
  const test::DecomposeRun r =
      test::run_decompose_file(test::shared_data("mcad_spur_gear/spur_gear.stl").string(), {}, true, true);
  for (const Emr* e : {&r.fine, &r.coarse}) {
    INFO((e == &r.fine ? "fine" : "coarse"));
    for (const auto& c : e->cells)
      std::printf("spur gear %s: cell %d %s C%d volume %.2f revolved %.2f\n", e == &r.fine ? "fine" : "coarse", c.id,
                  cell_kind_name(c.kind), c.order, c.volume, c.revolved_volume);
    check_cell_volumes(r, *e);
    CHECK(count_kind(*e, CellKind::kRevolve) >= 1);
    CHECK(count_kind(*e, CellKind::kResidual) == 0);
    // Hub, bore, web and rim outside the holes' and teeth's zones: about half of the gear.
    CHECK(revolve_share(r, *e) > 0.4);
  }
}

// How far symhex mesh gets on the spur gear: the revolve cell (hub, bore, web rings, rim) and the
// C6 holes' column mesh (before the envelope chains the C6 column was left out, "a feature loop
// touches the boundary of the master sector's cross-section", and 900 hexes were all there was);
// the C30 teeth are left out and named (their walls reach the free tip circle: free linking
// sides with walls, docs/emr.md).
TEST_CASE("mcad spur gear: symhex mesh meshes the hub, web and rim and the C6 column, the C30 teeth left out and named", "[decompose][gear][real][cli]") {
  using Json = nlohmann::json;
  const auto out = test::fresh_dir("mesh_spur_gear") / "out";
  const auto r = test::run_symhex(
      {"mesh", test::shared_data("mcad_spur_gear/spur_gear.stl").string(), "--quiet", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json rep = Json::parse(test::read_text(out / "report.json"));
  const Json& check = rep["check"];
  std::printf("spur gear mesh: %d hexes, min SJ %.3f, %.1f %% >= 0.5, volume %.4f\n", check["hexahedra"].get<int>(),
              check["min_scaled_jacobian"].get<double>(), 100 * check["share_scaled_jacobian_ge_0_5"].get<double>(),
              check["volume_deviation_rel"].get<double>());
  CHECK(check["hexahedra"].get<int>() >= 5000);
  CHECK(check["inverted"].get<int>() == 0);
  CHECK(check["duplicate_nodes"].get<int>() == 0);
  CHECK(check["overused_faces"].get<int>() == 0);
  CHECK(check["open_boundary_edges"].get<int>() == 0);
  CHECK(check["min_scaled_jacobian"].get<double>() > 0.3);
  CHECK(check["share_scaled_jacobian_ge_0_5"].get<double>() >= 0.95);
  // Left out: exactly the C30 sector cell; the mesh holds the other cells' volume (1 %).
  REQUIRE(rep["mesh"]["unmeshed_cells"].size() == 1);
  const int left_out = rep["mesh"]["unmeshed_cells"][0].get<int>();
  double meshed = 0;
  for (const auto& c : rep["cells"]) {
    if (c["id"].get<int>() == left_out) {
      CHECK(c["kind"] == "sector");
      CHECK(c["order"].get<int>() == 30);
    } else {
      meshed += c["volume"].get<double>();
    }
  }
  CHECK(rep["mesh"]["volume"].get<double>() == Approx(meshed).epsilon(0.01));
}
