// Gears whose faces of revolution are interrupted by their teeth: the hub, the bore, the web and
// the rim are material regions of the meridian arrangement (closed by the teeth's envelope), so
// every cell's volume is its own material's, not a neighbour's flux.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "models/fixtures.h"
#include "models/models.h"
#include "support/decompose_run.h"
#include "support/test_support.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/sweep/mesh_emr.h"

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
  // One C12 column of two sector cells: the ring below the root circle and the teeth (the root
  // circle is a sub-strip line, see below).
  REQUIRE(r.fine.columns.size() == 1);
  CHECK(r.fine.columns[0].order == 12);
  CHECK(count_kind(r.fine, CellKind::kSector) == 2);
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
    // Hub, bore, web and rim outside the holes' and teeth's zones: about 40 % of the gear (the
    // teeth column takes the rim down to H below the root circle: 0.392).
    CHECK(revolve_share(r, *e) > 0.35);
  }
}

// Teeth whose tips are a free circle (docs/emr.md "Free tip circles"): the sector cut runs
// through a gap between two teeth, void from the root circle to the tip circle, so the first
// decomposition pass's cut crosses the component's surface at the root radius; that radius is
// then a sub-strip line (every layer has a node where the tooth flanks meet the periodic
// sides) and the tip circle a free linking side whose arc the flanks split.
TEST_CASE("toothed disc: the teeth column has a sub-strip line on the root circle and its cut in a gap", "[decompose][gear]") {
  const models::Fixture f = models::make_toothed_disc(12, 48);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "toothed_disc"), {}, true, true);
  for (const Emr* e : {&r.fine, &r.coarse}) {
    INFO((e == &r.fine ? "fine" : "coarse"));
    const Column* teeth = nullptr;
    for (const auto& col : e->columns)
      if (col.order == 12) teeth = &col;
    REQUIRE(teeth != nullptr);
    REQUIRE(teeth->substrip_lines.size() == 1);
    CHECK(teeth->substrip_lines[0] == Approx(20).margin(1e-6));  // the root radius (a vertex radius)
    // The cut lies on the root arc (period 30 deg, root arc 0-15 deg of each period).
    const double deg = std::fmod(teeth->theta0_rad * 180 / M_PI, 30.0);
    CHECK(deg > 0.5);
    CHECK(deg < 14.5);
    CHECK(count_kind(*e, CellKind::kResidual) == 0);
  }
}

namespace {

/// mesh_emr on `e`, then the checks every complete mesh must pass; the hexes of each column are
/// a multiple of its order (the master sector patterned). Returns the hex count.
std::size_t check_complete_mesh(const char* what, const test::DecomposeRun& r, const Emr& e, bool quality = true,
                                CheckAgainstResult* out = nullptr) {
  const EmrMeshResult m = mesh_emr(r.assembly, e, {});
  std::string warnings;
  for (const auto& w : m.warnings) warnings += w + "\n";
  INFO(what << ": " << warnings);
  CHECK(m.unmeshed_cells.empty());
  const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
  std::printf("%s: %zu hexes, min SJ %.3f, %.1f %% >= 0.5, volume %+.3f %%\n", what, m.mesh.hexes.size(),
              c.check.min_scaled_jacobian, 100 * c.check.share_scaled_jacobian_ge_0_5, 100 * c.against.volume_deviation_rel);
  CHECK(c.check.inverted == 0);
  CHECK(c.check.duplicate_nodes == 0);
  CHECK(c.check.overused_faces == 0);
  CHECK(c.check.open_boundary_edges == 0);
  CHECK(c.check.pieces == 1);
  CHECK(c.check.min_scaled_jacobian > 0);
  if (quality) {
    CHECK(c.check.min_scaled_jacobian >= 0.3);
    CHECK(c.check.share_scaled_jacobian_ge_0_5 >= 0.95);
  }
  CHECK(std::abs(c.against.volume_deviation_rel) <= 0.01);
  if (out) *out = c;
  REQUIRE(m.mesh.cell_ids.size() == m.mesh.hexes.size());
  for (const auto& col : e.columns) {
    std::set<std::int32_t> cells;
    for (const auto& s : col.segments) cells.insert(s.cell);
    std::size_t n = 0;
    for (std::int32_t id : m.mesh.cell_ids) n += cells.count(id);
    INFO("column " << col.id << " C" << col.order << ": " << n << " hexes");
    CHECK(n > 0);
    CHECK(n % static_cast<std::size_t>(col.order) == 0);
  }
  return m.mesh.hexes.size();
}

}  // namespace

// Coarse: complete and conformal too; its quality is the next test's.
TEST_CASE("toothed disc: meshes complete, conformal and clean, the teeth included", "[decompose][gear][mesh]") {
  const models::Fixture f = models::make_toothed_disc(12, 48);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "toothed_disc"), {}, true, true);
  const std::size_t fine = check_complete_mesh("toothed disc fine", r, r.fine);
  check_complete_mesh("toothed disc coarse", r, r.coarse, false);
  // Deterministic: a second run gives the same mesh.
  const EmrMeshResult a = mesh_emr(r.assembly, r.fine, {}), b = mesh_emr(r.assembly, r.fine, {});
  CHECK(a.mesh.hexes.size() == fine);
  CHECK(a.mesh.hexes == b.mesh.hexes);
  CHECK(a.mesh.nodes == b.mesh.nodes);
}

// The coarse intent's transition band beside the teeth column (r 15.1-19.1) was L-shaped (the
// hub's step at r = 18, z 6-12 cut into it): "transition band 0: side 1 is not one curve; its
// row count is not fixed", min SJ 0.019. A band now stops where the material's extent steps
// (plan_transition_bands); here that leaves no room, so the group stays fine.
TEST_CASE("toothed disc: the coarse intent's mesh is clean", "[decompose][gear][mesh]") {
  const models::Fixture f = models::make_toothed_disc(12, 48);
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(f.mesh, "toothed_disc"), {}, true, true);
  check_complete_mesh("toothed disc coarse", r, r.coarse);
}

// The spur gear's C30 cut: the widest gap of the covering arc over one instance (a U: falling
// flank, root land, rising flank) is the 1.5 deg tip land, narrower than the 4 deg list step,
// and the node nearest it lay on a flank; the cut now goes to the list node farthest from every
// flank facet, the root land's middle (a gap through void down to the root circle).
TEST_CASE("mcad spur gear: the teeth's cut is in a gap, the root circle a sub-strip line", "[decompose][gear][real]") {
  const test::DecomposeRun r =
      test::run_decompose_file(test::shared_data("mcad_spur_gear/spur_gear.stl").string(), {}, true, false);
  const Column* teeth = nullptr;
  for (const auto& col : r.fine.columns)
    if (col.order == 30) teeth = &col;
  REQUIRE(teeth != nullptr);
  INFO(teeth->note);
  // Tooth middles at 0, 12, 24 deg, root lands 4.9-7.1 deg (+ 12 k).
  const double deg = std::fmod(teeth->theta0_rad * 180 / M_PI + 360, 12.0);
  CHECK(deg == Approx(6).margin(1.0));
  REQUIRE(teeth->substrip_lines.size() == 1);
  CHECK(teeth->substrip_lines[0] == Approx(23.11).margin(0.03));
}

// symhex mesh on the spur gear: the revolve cell (hub, bore, web rings, rim), the C6 holes'
// column and the C30 teeth (before: the teeth were left out, "a feature of the section leaves
// the master sector or crosses a linking side", volume -29.6 %).
TEST_CASE("mcad spur gear: symhex mesh meshes it complete, the C30 teeth included", "[decompose][gear][real][cli]") {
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
  CHECK(rep["mesh"]["unmeshed_cells"].empty());
  CHECK(check["inverted"].get<int>() == 0);
  CHECK(check["duplicate_nodes"].get<int>() == 0);
  CHECK(check["overused_faces"].get<int>() == 0);
  CHECK(check["open_boundary_edges"].get<int>() == 0);
  CHECK(check["pieces"].get<int>() == 1);
  CHECK(check["min_scaled_jacobian"].get<double>() >= 0.3);
  CHECK(check["share_scaled_jacobian_ge_0_5"].get<double>() >= 0.95);
  CHECK(std::abs(check["volume_deviation_rel"].get<double>()) <= 0.01);
}

// At H = 1 the list has 180 nodes and the tip land's middle (12 deg, 0.76 deg clear of the flanks)
// is one; the root land's middle (1.09 deg clear) is preferred, so the cut runs through a gap and
// the root circle is a line (through a tooth, the gaps were thin U walls: 93.1 % >= 0.5).
TEST_CASE("mcad spur gear at H = 1: the teeth's cut in a gap, the mesh complete and clean", "[decompose][gear][real][mesh]") {
  DecomposeOptions o;
  o.size_abs = 1.0;
  const test::DecomposeRun r =
      test::run_decompose_file(test::shared_data("mcad_spur_gear/spur_gear.stl").string(), o, true, false);
  const Column* teeth = nullptr;
  for (const auto& col : r.fine.columns)
    if (col.order == 30) teeth = &col;
  REQUIRE(teeth != nullptr);
  INFO(teeth->note);
  CHECK(std::fmod(teeth->theta0_rad * 180 / M_PI + 360, 12.0) == Approx(6).margin(1.0));
  CHECK(teeth->substrip_lines.size() == 1);
  // symhex mesh --size 1: the lowest hexes are the C6 holes' column's (0.305); in-process 0.298.
  CheckAgainstResult c;
  check_complete_mesh("spur gear H 1", r, r.fine, false, &c);
  CHECK(c.check.min_scaled_jacobian >= 0.25);
  CHECK(c.check.share_scaled_jacobian_ge_0_5 >= 0.95);
}

TEST_CASE("mcad spur gear: every column's hexes are a multiple of its order, both intents", "[decompose][gear][real][mesh]") {
  const test::DecomposeRun r =
      test::run_decompose_file(test::shared_data("mcad_spur_gear/spur_gear.stl").string(), {}, true, true);
  check_complete_mesh("spur gear fine", r, r.fine);
  check_complete_mesh("spur gear coarse", r, r.coarse);
}

namespace {

/// A castellated ring: r 20-30, z 0-10, with `n` rectangular teeth on its top face (z 10-14),
/// each half a period wide, on a cylindrical grid of 96 divisions.
TriangleMesh make_castellated_ring(int n, int divisions = 96) {
  models::CylindricalGrid g(divisions, {20, 30}, {0, 10, 14});
  g.set(0, divisions, 0, 1, 0, 1, true);
  const int period = divisions / n;
  for (int k = 0; k < n; ++k) g.set(k * period, period / 2, 0, 1, 1, 2, true);
  return models::mesh_cylindrical_grid(g);
}

}  // namespace

TEST_CASE("castellated ring: the teeth on its axial face (a free cap) mesh complete", "[decompose][gear][mesh]") {
  const TriangleMesh ring = make_castellated_ring(8);
  if (const char* out = std::getenv("SYMHEX_TEST_OBJ_DIR"))
    models::write_obj(std::string(out) + "/castellated_ring.obj", {Component{"castellated_ring", "", 0, ring}});
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(ring, "castellated_ring"), {}, true, true);
  for (const auto& c : r.fine.columns) std::printf("castellated ring: column C%d %s\n", c.order, c.note.c_str());
  CHECK(count_kind(r.fine, CellKind::kResidual) == 0);
  check_complete_mesh("castellated ring fine", r, r.fine);
  check_complete_mesh("castellated ring coarse", r, r.coarse);
}

namespace {

/// A ring r 20-30, z 0-10, with `n` rectangular teeth (half a period wide, over its height) on
/// its outer face (r 30-34) or, `internal`, on its bore (r 16-20): a 96-division cylindrical grid.
TriangleMesh make_ring_with_radial_teeth(int n, bool internal, int divisions = 96) {
  models::CylindricalGrid g(divisions, internal ? std::vector<double>{16, 20, 30} : std::vector<double>{20, 30, 34}, {0, 10});
  g.set(0, divisions, internal ? 1 : 0, internal ? 2 : 1, 0, 1, true);
  const int period = divisions / n;
  for (int k = 0; k < n; ++k) g.set(k * period, period / 2, internal ? 0 : 1, internal ? 1 : 2, 0, 1, true);
  return models::mesh_cylindrical_grid(g);
}

}  // namespace

// Rectangular teeth on a cylindrical grid, outside (free tip circle r = 34) and inside (free tip
// circle r = 16, the column's s = 0 side): the cut in a gap crosses the root circle.
TEST_CASE("ring with rectangular teeth outside or inside: the teeth mesh complete", "[decompose][gear][mesh]") {
  for (bool internal : {false, true}) {
    const TriangleMesh ring = make_ring_with_radial_teeth(8, internal);
    const char* what = internal ? "internal teeth" : "external teeth";
    INFO(what);
    if (const char* out = std::getenv("SYMHEX_TEST_OBJ_DIR"))
      models::write_obj(std::string(out) + "/" + (internal ? "internal" : "external") + "_teeth_ring.obj",
                        {Component{"teeth_ring", "", 0, ring}});
    const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(ring, "teeth_ring"), {}, true, true);
    for (const auto& c : r.fine.columns) std::printf("%s: column C%d %s\n", what, c.order, c.note.c_str());
    CHECK(count_kind(r.fine, CellKind::kResidual) == 0);
    check_complete_mesh(internal ? "internal teeth fine" : "external teeth fine", r, r.fine);
    check_complete_mesh(internal ? "internal teeth coarse" : "external teeth coarse", r, r.coarse);
  }
}

// A splined shaft: a solid shaft (r 0-8, z 0-20, a core near the axis) with 12 rectangular
// splines r 8-10 over its length; the splines' column is cut in a gap, void from r 8 out.
// Known failure (meridian stage): the shaft's body is no region. Its end faces' chains fold back
// at r 7.996 ("profile not closed near (0, 0)") and the faceted cylinder between the splines
// (r 7.996-8, cyclic) gives no envelope chain, so only the splines' footprint is material: the
// splines' column meshes (1,656 hexes, min SJ 0.994, 12 pieces) and the body is missing (-78 %).
TEST_CASE("splined shaft: the splines above the core mesh complete", "[decompose][gear][mesh][!mayfail]") {
  const int divisions = 96, n = 12, period = divisions / n;
  models::CylindricalGrid g(divisions, {7, 10}, {0, 20}, M_PI / divisions);  // walls mid-facet of the shaft
  for (int k = 0; k < n; ++k) g.set(k * period, period / 2, 0, 1, 0, 1, true);
  const TriangleMesh shaft = models::unite(models::make_cylinder(8, 0, 20, divisions), models::mesh_cylindrical_grid(g));
  if (const char* out = std::getenv("SYMHEX_TEST_OBJ_DIR"))
    models::write_obj(std::string(out) + "/splined_shaft.obj", {Component{"splined_shaft", "", 0, shaft}});
  const test::DecomposeRun r = test::run_decompose(test::make_single_assembly(shaft, "splined_shaft"), {}, true, true);
  for (const auto& c : r.fine.columns) std::printf("splined shaft: column C%d %s\n", c.order, c.note.c_str());
  CHECK(count_kind(r.fine, CellKind::kResidual) == 0);
  CHECK(count_kind(r.fine, CellKind::kCore) >= 1);
  check_complete_mesh("splined shaft fine", r, r.fine);
  check_complete_mesh("splined shaft coarse", r, r.coarse);
}
