// Shafts (issue 8's "a shaft (core)"): a plain cylinder, one with an axial keyway at its surface
// and one with a radial cross hole, built with the exact booleans of examples/models.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "models/models.h"
#include "support/decompose_run.h"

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
