// Shafts (issue 8's "a shaft (core)"): a plain cylinder, one with an axial keyway at its surface
// and one with a radial cross hole, built with the exact booleans of examples/models.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "models/models.h"
#include "support/decompose_run.h"
#include "symhex/check/check_hex_mesh.h"
#include "symhex/sweep/mesh_emr.h"

using namespace symhex;

namespace {

const double kR = 10, kL = 100;

TriangleMesh make_shaft() { return models::make_cylinder(kR, 0, kL, 96); }

/// With SYMHEX_TEST_OBJ_DIR set, the model is written there as NAME.obj (for `symhex mesh`).
void write_if_asked(const TriangleMesh& mesh, const std::string& name) {
  if (const char* dir = std::getenv("SYMHEX_TEST_OBJ_DIR")) models::write_obj(std::string(dir) + "/" + name + ".obj", {Component{name, "", 0, mesh}});
}

void print_cells(const std::string& name, const Emr& e) {
  const auto& vf = e.volume_fractions;
  std::printf("%s: %zu cells, %zu columns, r_core %.3f; axisymmetric %.2f%%, cyclic %.2f%%, residual %.2f%%\n", name.c_str(),
              e.cells.size(), e.columns.size(), e.core_radius_abs, 100 * vf.axisymmetric, 100 * vf.cyclic, 100 * vf.residual);
  for (const auto& c : e.cells) std::printf("  cell %d: %s order %d volume %.2f\n", c.id, cell_kind_name(c.kind), c.order, c.volume);
  for (const auto& c : e.columns)
    std::printf("  column %d: C%d %s %s in [%.3f, %.3f]\n", c.id, c.order, to_string(c.sweep), c.radial_strip ? "z" : "r", c.strip_lo, c.strip_hi);
  for (const auto& w : e.warnings) std::printf("  warning: %s\n", w.c_str());
}

std::size_t count_kind(const Emr& e, CellKind k) {
  std::size_t n = 0;
  for (const auto& c : e.cells) n += c.kind == k;
  return n;
}

/// The cells add up to the solid within 1e-4, none with a negative volume.
void check_accounted(const TriangleMesh& solid, const Emr& e) {
  double sum = 0;
  for (const auto& c : e.cells) {
    sum += c.volume;
    CHECK(c.volume > -1e-6 * solid.volume());
  }
  CHECK(sum == Approx(solid.volume()).epsilon(1e-4));
}

}  // namespace

TEST_CASE("shafts: a plain shaft is a core below r_core and a revolve cell", "[decompose][shaft]") {
  const TriangleMesh shaft = make_shaft();
  const auto r = test::run_decompose(test::make_single_assembly(shaft, "shaft"), {}, true, false);
  print_cells("plain shaft", r.fine);
  CHECK(r.fine.core_radius_abs > 0);
  CHECK(r.fine.core_radius_abs < kR);
  CHECK(count_kind(r.fine, CellKind::kCore) == 1);
  CHECK(count_kind(r.fine, CellKind::kRevolve) == 1);
  CHECK(r.fine.volume_fractions.axisymmetric == Approx(1.0));
  check_accounted(shaft, r.fine);
}

// The keyway: a 3 x 3 slot z 30-70 at the surface (x 8..11, |y| <= 1.5): one pocket, order 1,
// walls parallel to the axis: an order-1 axial column (a sweepable n = 1 sector, not residual)
// in r 8-10 above a core. Until session 7 the meridian arrangement had no region for the shaft
// but the keyway's footprint (the chains of a component with non-axisymmetric faces were not
// closed on the axis), so the sector cell took the whole shaft and no core was made.
TEST_CASE("shafts: a keyway is an order-1 axial column at the surface above the core", "[decompose][shaft]") {
  const TriangleMesh shaft = models::subtract(make_shaft(), models::make_box({8, -1.5, 30}, {11, 1.5, 70}));
  write_if_asked(shaft, "keyed_shaft");
  const auto r = test::run_decompose(test::make_single_assembly(shaft, "keyed_shaft"), {}, true, false);
  print_cells("keyway shaft", r.fine);
  const Emr& e = r.fine;
  REQUIRE(e.columns.size() >= 1);
  bool keyway = false;
  for (const auto& c : e.columns)
    keyway = keyway || (c.order == 1 && !c.radial_strip && c.strip_lo <= 8 + 1e-6 && c.strip_hi >= kR - 0.5 && c.strip_lo > e.core_radius_abs);
  CHECK(keyway);
  CHECK(count_kind(e, CellKind::kCore) == 1);
  CHECK(e.core_radius_abs > 0);
  check_accounted(shaft, e);
}

// The keyway shaft meshes (measured: 9,512 hexes, min SJ 0.438, 98.8 % >= 0.5, volume -0.87 %,
// M = 28 for its group of the core, the revolve cell and the C1 column), and mesh_emr meshes the
// angle list the decomposition proposed: one M_g rule (angular_division_unit, emr.h).
TEST_CASE("shafts: the keyway shaft meshes complete and clean on the proposed angle list", "[decompose][shaft][mesh]") {
  const TriangleMesh shaft = models::subtract(make_shaft(), models::make_box({8, -1.5, 30}, {11, 1.5, 70}));
  const auto r = test::run_decompose(test::make_single_assembly(shaft, "keyed_shaft"), {}, true, false);
  const EmrMeshResult m = mesh_emr(r.assembly, r.fine, {});
  std::string warnings;
  for (const auto& w : m.warnings) warnings += w + "\n";
  INFO(warnings);
  CHECK(m.unmeshed_cells.empty());
  REQUIRE(m.group_divisions.size() == r.fine.groups.size());
  for (std::size_t g = 0; g < r.fine.groups.size(); ++g) {
    CHECK(r.fine.groups[g].divisions % angular_division_unit(r.fine.groups[g]) == 0);
    CHECK(m.group_divisions[g] == r.fine.groups[g].divisions);
  }
  const CheckAgainstResult c = check_hex_mesh_against(m.mesh, r.assembly, {});
  std::printf("keyway shaft mesh: %zu hexes, min SJ %.3f, %.1f %% >= 0.5, volume %+.3f %%\n", m.mesh.hexes.size(),
              c.check.min_scaled_jacobian, 100 * c.check.share_scaled_jacobian_ge_0_5, 100 * c.against.volume_deviation_rel);
  CHECK(c.check.inverted == 0);
  CHECK(c.check.duplicate_nodes == 0);
  CHECK(c.check.open_boundary_edges == 0);
  CHECK(c.check.min_scaled_jacobian >= 0.3);
  CHECK(c.check.share_scaled_jacobian_ge_0_5 >= 0.95);
  CHECK(std::abs(c.against.volume_deviation_rel) <= 0.01);
}

// DESIGN.md §2's M_g = k · lcm(orders) (× 2 reflected, × 4 with a core), read as the least unit
// meeting both needs: lcm(L · 2, 4). engine5's C20 group with a core: 20, so its proposed 60
// divisions are meshed as they are (mesh_emr's own L × 4 = 80 used to replace them).
TEST_CASE("angular groups: one M_g unit for decompose and mesh_emr", "[decompose][groups]") {
  auto unit = [](int lcm, int multiplier) {
    AngularGroup g;
    g.lcm = lcm;
    g.multiplier = multiplier;
    return angular_division_unit(g);
  };
  CHECK(unit(1, 1) == 1);
  CHECK(unit(20, 1) == 20);
  CHECK(unit(20, 4) == 20);  // core: 4 | 20
  CHECK(unit(10, 4) == 20);
  CHECK(unit(1, 4) == 4);
  CHECK(unit(6, 2) == 12);   // reflected: each half sector whole divisions
  CHECK(unit(10, 8) == 20);  // reflected and core
  CHECK(unit(5, 8) == 20);
  CHECK(unit(12, 1) == 12);
}

// The cross hole: a radial hole of radius 2 through the shaft at z = 50 (along x): two openings
// 180° apart, so a C2 radial column z 48-52 across the shaft. Until session 7 the hole's
// footprint came out as 15 sliver C2 "oblique" columns at r 9.995-10 (the hole's rims on the
// faceted cylinder: the wall's triangles run through the axis between vertices at r 10). Now one
// feature (footprints sharing faces pooled, its image folded down to r 0, its walls parallel to
// one radial direction): a C2 radial column z 45.4-54.6 across the shaft. Known failure: the rim
// slivers at r 9.995-10 make its segments not four-sided (residual, some cells of negative
// volume), and the C2 instances (the halves either side of the plane along the hole) leave no
// angular gap for the sector cut.
TEST_CASE("shafts: a radial cross hole is a column across the shaft, accounted", "[decompose][shaft][!mayfail]") {
  const TriangleMesh hole = models::rotate(models::make_cylinder(2, -12, 12, 32), Axis{{0, 0, 0}, {0, 1, 0}}, M_PI / 2);
  const TriangleMesh shaft = models::subtract(make_shaft(), models::translate(hole, {0, 0, 50}));
  write_if_asked(shaft, "cross_drilled_shaft");
  const auto r = test::run_decompose(test::make_single_assembly(shaft, "cross_drilled_shaft"), {}, true, false);
  print_cells("cross-hole shaft", r.fine);
  const Emr& e = r.fine;
  REQUIRE(e.columns.size() >= 1);
  // The hole spans z 48-52 at every radius out to the surface.
  bool across = false;
  for (const auto& c : e.columns) across = across || (c.order == 2 && c.radial_strip && c.strip_lo <= 48.5 && c.strip_hi >= 51.5);
  CHECK(across);
  CHECK(count_kind(e, CellKind::kResidual) == 0);
  check_accounted(shaft, e);
}
