// Zone symmetry (InterfaceOptions::use_zone_symmetry): the pair test on one window of 2π/n
// gives what the whole turn gives (classes, orders, faces, θ0, imprints, pieces; areas to
// 1e-9) on hub_casing, discs_c10_c4 (zone order 2) and lug contacts; a zone with a face that
// is not invariant runs on the whole turn; the coplanar merge before Nef (fewer facets, the
// same area).
#include <catch2/catch.hpp>
#include <cmath>

#include "models/models.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;
namespace m = symhex::models;

namespace {

struct Both {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arrangement;
  InterfaceResult window, whole;
};

Both run_both(const Assembly& a, InterfaceMethod method = InterfaceMethod::kNef) {
  Both b;
  b.assembly = a;
  b.cls = classify_assembly(b.assembly, Axis{});
  b.arrangement = build_meridian_arrangement(b.assembly, b.cls.axis, make_meridian_inputs(b.cls));
  InterfaceOptions o;
  o.method = method;
  b.window = find_interfaces(b.assembly, b.cls, b.arrangement, o);
  o.use_zone_symmetry = false;
  b.whole = find_interfaces(b.assembly, b.cls, b.arrangement, o);
  return b;
}

// Every field equal, areas to 1e-9; pieces equal once the window's are completed.
// Returns the largest window order seen.
int check_equal(Both& b) {
  REQUIRE(b.window.interfaces.size() == b.whole.interfaces.size());
  int window_order = 0;
  for (std::size_t k = 0; k < b.whole.interfaces.size(); ++k) {
    const Interface3D& x = b.window.interfaces[k];
    const Interface3D& y = b.whole.interfaces[k];
    CHECK(y.window_order == 0);
    window_order = std::max(window_order, x.window_order);
    CHECK(x.components == y.components);
    CHECK(x.faces == y.faces);
    CHECK(x.cls == y.cls);
    CHECK(x.order == y.order);
    CHECK(x.side_orders == y.side_orders);
    CHECK(x.exact == y.exact);
    CHECK(x.method == y.method);
    CHECK(x.area == Approx(y.area).epsilon(1e-9));
    CHECK(x.area_predicates == Approx(y.area_predicates).epsilon(1e-9));
    CHECK(x.area_nef == Approx(y.area_nef).epsilon(1e-9));
    CHECK(x.theta0_rad == y.theta0_rad);
    CHECK(x.theta0_in_gap == y.theta0_in_gap);
    CHECK(x.patches_per_sector == y.patches_per_sector);
    CHECK(x.loops_per_sector == y.loops_per_sector);
    CHECK(x.imprinted_faces == y.imprinted_faces);
    REQUIRE(x.imprints.size() == y.imprints.size());
    for (std::size_t c = 0; c < x.imprints.size(); ++c) CHECK(x.imprints[c].points == y.imprints[c].points);
  }
  CHECK(b.window.notes == b.whole.notes);
  CHECK(b.window.contact_triangles == b.whole.contact_triangles);
  complete_contact_pieces(b.assembly, b.cls, b.window);
  CHECK(b.window.partial_zones.empty());
  REQUIRE(b.window.pieces.size() == b.whole.pieces.size());
  for (std::size_t k = 0; k < b.whole.pieces.size(); ++k) {
    CHECK(b.window.pieces[k].interface == b.whole.pieces[k].interface);
    CHECK(b.window.pieces[k].triangle == b.whole.pieces[k].triangle);
    CHECK(b.window.pieces[k].polygon == b.whole.pieces[k].polygon);
  }
  return window_order;
}

Assembly bundled(const char* name) { return read_assembly({test::bundled_example(name).string()}); }

// The bench's lug contact: a hub with 10 lugs (half the turn) whose tips touch a casing bore
// (r 50); `shifted` turns lug 3 by 3° (the lugs are then no cyclic group).
Assembly lug_contact(int div, int nz, bool shifted = false) { return m::make_lug_contact(div, nz, shifted); }

}  // namespace

TEST_CASE("zone symmetry: hub_casing's C10 pads on one window equal the whole turn", "[interfaces]") {
  Both b = run_both(bundled("hub_casing.obj"));
  CHECK(check_equal(b) == 10);
}

TEST_CASE("zone symmetry: discs_c10_c4 (C10 against C4, zone order 2) equal the whole turn", "[interfaces]") {
  Both b = run_both(bundled("discs_c10_c4.obj"));
  const int window_order = check_equal(b);
  CHECK((window_order == 0 || window_order == 2));
  for (const auto& i : b.window.interfaces)
    if (i.method != "meridian") CHECK(i.order == 2);
}

TEST_CASE("zone symmetry: lug tips on a casing bore equal the whole turn, both methods", "[interfaces]") {
  for (const InterfaceMethod method : {InterfaceMethod::kNef, InterfaceMethod::kPredicates}) {
    Both b = run_both(lug_contact(180, 18), method);
    CHECK(check_equal(b) == 10);
  }
}

TEST_CASE("zone symmetry: one lug turned by 3 degrees is no cyclic group, the whole turn runs", "[interfaces]") {
  Both b = run_both(lug_contact(360, 4, true));
  CHECK(check_equal(b) == 0);
  double area = 0;
  for (const auto& i : b.window.interfaces)
    if (i.method != "meridian") area += i.area;
  // Ten tips of 18 divisions of 1° at r 50 (chords), 18 high: unchanged by the shift.
  CHECK(area == Approx(10 * 18 * 2 * 50 * std::sin(M_PI / 360) * 18).epsilon(1e-9));
}

TEST_CASE("coplanar merge before Nef: far fewer Nef facets, the same area", "[interfaces]") {
  Assembly a = lug_contact(360, 46);
  const ClassifyResult cls = classify_assembly(a, Axis{});
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  InterfaceOptions o;
  o.planar_contact = false;  // the merge is the Nef path's (by default the planar path needs no Nef)
  const InterfaceResult merged = find_interfaces(a, cls, arr, o);
  o.merge_coplanar_facets = false;
  const InterfaceResult plain = find_interfaces(a, cls, arr, o);
  REQUIRE(merged.interfaces.size() == plain.interfaces.size());
  bool nef = false;
  for (std::size_t k = 0; k < merged.interfaces.size(); ++k) {
    const Interface3D& x = merged.interfaces[k];
    const Interface3D& y = plain.interfaces[k];
    if (y.method != "nef") continue;
    nef = true;
    CHECK(x.method == "nef");
    CHECK(x.area_nef == y.area_nef);  // exact arithmetic on the same solids
    CHECK(x.imprints.size() == y.imprints.size());
    CHECK(x.patches_per_sector == y.patches_per_sector);
    CHECK(x.loops_per_sector == y.loops_per_sector);
    CHECK(y.nef_facets > 1000);
    CHECK(x.nef_facets * 20 < y.nef_facets);  // 4,096 -> 42 here
  }
  CHECK(nef);
}
