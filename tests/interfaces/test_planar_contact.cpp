// The exact contact without Nef (InterfaceOptions::planar_contact, compute_planar_contact in
// planar_contact.cpp) against Nef_polyhedron_3 (planar_contact = false, the reference): on every
// bundled example, the lug contact and presse_asm (without the nut) every interface is the same
// (method, classes, orders, θ0, patches, loops, imprinted faces, area_nef and every imprint point bit
// for bit), the planar path takes every exact zone (none goes to Nef) and gives Nef nothing.
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "models/models.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;
namespace m = symhex::models;

namespace {

// Both exact paths on one assembly; returns the exact (method "nef") interfaces seen.
int check_planar_against_nef(const Assembly& a, const Axis& axis = Axis{}) {
  const ClassifyResult cls = classify_assembly(a, axis);
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  InterfaceOptions o;
  const InterfaceResult planar = find_interfaces(a, cls, arr, o);
  o.planar_contact = false;
  const InterfaceResult nef = find_interfaces(a, cls, arr, o);
  REQUIRE(planar.interfaces.size() == nef.interfaces.size());
  int exact = 0;
  for (std::size_t k = 0; k < nef.interfaces.size(); ++k) {
    const Interface3D& x = planar.interfaces[k];
    const Interface3D& y = nef.interfaces[k];
    INFO("interface " << k << ": " << a.components[y.components[0]].name << " - "
                      << a.components[y.components[1]].name);
    CHECK(x.components == y.components);
    CHECK(x.faces == y.faces);
    CHECK(x.cls == y.cls);
    CHECK(x.order == y.order);
    CHECK(x.exact == y.exact);
    CHECK(x.method == y.method);
    CHECK(x.area == y.area);
    CHECK(x.area_nef == y.area_nef);
    CHECK(x.theta0_rad == y.theta0_rad);
    CHECK(x.patches_per_sector == y.patches_per_sector);
    CHECK(x.loops_per_sector == y.loops_per_sector);
    CHECK(x.imprinted_faces == y.imprinted_faces);
    REQUIRE(x.imprints.size() == y.imprints.size());
    for (std::size_t c = 0; c < x.imprints.size(); ++c) {
      CHECK(x.imprints[c].points == y.imprints[c].points);
      CHECK(x.imprints[c].closed == y.imprints[c].closed);
      CHECK(x.imprints[c].on_sector_cut == y.imprints[c].on_sector_cut);
    }
    if (y.method != "nef") continue;
    ++exact;
    CHECK(y.nef_polyhedra);
    CHECK(y.nef_facets > 0);
    CHECK_FALSE(x.nef_polyhedra);  // the planar path took the zone
    CHECK(x.nef_facets == 0);      // nothing given to Nef
  }
  return exact;
}

Assembly bundled(const char* name) { return read_assembly({test::bundled_example(name).string()}); }

}  // namespace

TEST_CASE("planar contact: hub_casing's pads give Nef's interface without Nef", "[interfaces]") {
  CHECK(check_planar_against_nef(bundled("hub_casing.obj")) >= 1);
}

TEST_CASE("planar contact: engine5 gives Nef's interfaces without Nef (zones cut at the sector)", "[interfaces]") {
  CHECK(check_planar_against_nef(bundled("engine5.obj")) == 2);
}

TEST_CASE("planar contact: stack and flange give Nef's interfaces", "[interfaces]") {
  check_planar_against_nef(bundled("stack.obj"));
  check_planar_against_nef(bundled("flange.obj"));
}

TEST_CASE("planar contact: lug tips on a casing bore give Nef's interface without Nef", "[interfaces]") {
  CHECK(check_planar_against_nef(m::make_lug_contact(180, 18)) == 1);
}

TEST_CASE("planar contact: discs_c10_c4 gives Nef's interface without Nef", "[interfaces][slow]") {
  CHECK(check_planar_against_nef(bundled("discs_c10_c4.obj")) >= 1);
}

TEST_CASE("planar contact: presse_asm without the nut gives Nef's interfaces without Nef", "[interfaces][slow]") {
  const Assembly all = read_assembly({test::shared_data("presse_asm/presse_assembly.obj").string()});
  REQUIRE(all.components.size() == 16);
  Assembly a;
  for (const auto& c : all.components)
    if (c.name != "presse_15") a.components.push_back(c);
  CHECK(check_planar_against_nef(a, Axis{{0, 0, 0}, {0, 1, 0}}) >= 1);
}
