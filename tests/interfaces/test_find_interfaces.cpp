// find_interfaces on procedural pairs (each class of the paper's §4.1, areas against closed
// forms), the bundled hub_casing and discs_c10_c4, non-touching and interpenetrating parts.
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "models/models.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "interfaces/interfaces_detail.h"
#include "symhex/core/error.h"
#include "symhex/interfaces/find_interfaces.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;
namespace m = symhex::models;

namespace {

struct Run {
  Assembly assembly;
  ClassifyResult cls;
  MeridianArrangement arrangement;
  InterfaceResult result;
};

Run run(std::vector<Component> comps, InterfaceMethod method = InterfaceMethod::kNef) {
  Run r;
  r.assembly.components = std::move(comps);
  r.cls = classify_assembly(r.assembly, Axis{});
  r.arrangement = build_meridian_arrangement(r.assembly, r.cls.axis, make_meridian_inputs(r.cls));
  InterfaceOptions o;
  o.method = method;
  r.result = find_interfaces(r.assembly, r.cls, r.arrangement, o);
  return r;
}

std::vector<const Interface3D*> of_method(const InterfaceResult& r, bool three_d) {
  std::vector<const Interface3D*> out;
  for (const auto& i : r.interfaces)
    if ((i.method != "meridian") == three_d) out.push_back(&i);
  return out;
}

double chord(double r, int divisions) { return 2 * r * std::sin(M_PI / divisions); }

// A hub ring r 20-40 with n lugs (`cells` divisions wide) reaching `tip` over z 6-24, and a
// casing ring r 50-60 (z 0-30) with `casing_segments` facets.
std::vector<Component> lugs_and_casing(int n, int cells, double tip, int casing_segments, int divisions = 180) {
  m::CylindricalGrid g(divisions, {20, 40, tip}, {0, 6, 24, 30});
  g.set(0, divisions, 0, 1, 0, 3, true);
  for (int j = 0; j < n; ++j) g.set(j * divisions / n - cells / 2, cells, 1, 2, 1, 2, true);
  return {{"hub", "", 0, m::mesh_cylindrical_grid(g)}, {"casing", "", 0, m::make_annulus(50, 60, 0, 30, casing_segments)}};
}

}  // namespace

TEST_CASE("axisymmetric-cyclic: lug tips on a casing bore, identical facets", "[interfaces]") {
  const Run r = run(lugs_and_casing(6, 10, 50, 180));
  const auto three = of_method(r.result, true);
  REQUIRE(three.size() == 1);
  const Interface3D& i = *three[0];
  CHECK(i.components == std::array<std::int32_t, 2>{0, 1});
  CHECK(i.cls == "axisymmetric-cyclic");
  CHECK(i.order == 6);
  CHECK(i.exact);
  CHECK(i.method == "nef");
  const double expected = 6 * 10 * chord(50, 180) * 18;
  CHECK(i.area == Approx(expected).epsilon(5e-3));
  CHECK(i.area_predicates == Approx(expected).epsilon(1e-9));
  CHECK(i.area_nef == Approx(i.area_predicates).epsilon(1e-9));
  CHECK(i.theta0_in_gap);
  CHECK(i.patches_per_sector == 1);
  CHECK(i.loops_per_sector == 1);
  CHECK(i.imprinted_faces[1] == 6);   // the casing bore gains one face per lug
  CHECK(i.imprinted_faces[0] == 0);   // the lug tips are the contact
  REQUIRE(i.imprints.size() == 1);
  CHECK(i.imprints[0].closed);
  for (const Vec2& p : i.imprints[0].rz) CHECK(p.x == Approx(50).margin(1e-6));
}

TEST_CASE("axisymmetric-cyclic, tolerant: lug tips (180 divisions) on a 144-facet bore", "[interfaces]") {
  const Run r = run(lugs_and_casing(6, 10, 50, 144));
  const auto three = of_method(r.result, true);
  REQUIRE(three.size() == 1);
  const Interface3D& i = *three[0];
  CHECK(i.cls == "axisymmetric-cyclic");
  CHECK(i.order == 6);
  CHECK_FALSE(i.exact);
  CHECK(i.method == "predicates");
  CHECK(i.max_deviation_abs > 0);
  CHECK(i.max_deviation_abs <= r.result.contact_tolerance_abs + 50 * (1 - std::cos(M_PI / 144)) * 3);
  // The smooth tip: 6 · r Δθ · h.
  CHECK(i.area == Approx(6 * 50 * (10 * 2 * M_PI / 180) * 18).epsilon(1e-2));
  CHECK(i.loops_per_sector == 1);
}

TEST_CASE("parts that do not touch have no interface, interpenetration is an error naming both", "[interfaces]") {
  SECTION("a gap of 1 (tolerance ~0.14)") {
    const Run r = run(lugs_and_casing(6, 10, 49, 180));
    CHECK(of_method(r.result, true).empty());
  }
  SECTION("lugs 2 deep into the casing") {
    Assembly a;
    a.components = lugs_and_casing(6, 10, 52, 180);
    const ClassifyResult cls = classify_assembly(a, Axis{});
    const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
    try {
      find_interfaces(a, cls, arr);
      FAIL("no error");
    } catch (const GeometryError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find("'hub'") != std::string::npos);
      CHECK(what.find("'casing'") != std::string::npos);
      CHECK(what.find("interpenetrate") != std::string::npos);
      CHECK(what.find("lies 2 inside") != std::string::npos);
    }
  }
}

TEST_CASE("bundled hub_casing: C10 pads with pockets give 20 imprinted faces on the casing", "[interfaces]") {
  const Assembly a = read_assembly({test::bundled_example("hub_casing.obj").string()});
  const ClassifyResult cls = classify_assembly(a, Axis{});
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  const InterfaceResult res = find_interfaces(a, cls, arr);
  REQUIRE(res.interfaces.size() == 1);
  const Interface3D& i = res.interfaces[0];
  CHECK(i.cls == "axisymmetric-cyclic");
  CHECK(i.order == 10);
  CHECK(i.exact);
  CHECK(i.method == "nef");
  const double c = chord(50, 180);
  const double expected = 10 * (8 * c * 18 - 4 * c * 8);
  CHECK(i.area == Approx(expected).epsilon(1e-9));
  CHECK(i.area_predicates == Approx(expected).epsilon(1e-9));
  CHECK(i.theta0_in_gap);
  CHECK(i.patches_per_sector == 1);
  CHECK(i.loops_per_sector == 2);    // the pad outline and the pocket's inner loop
  CHECK(i.imprinted_faces[1] == 20);
  // The predicate path's loops agree with Nef's.
  InterfaceOptions o;
  o.method = InterfaceMethod::kPredicates;
  const InterfaceResult pred = find_interfaces(a, cls, arr, o);
  REQUIRE(pred.interfaces.size() == 1);
  CHECK(pred.interfaces[0].loops_per_sector == 2);
  CHECK(pred.interfaces[0].imprinted_faces[1] == 20);
  CHECK(pred.interfaces[0].area == Approx(expected).epsilon(1e-9));
}

TEST_CASE("bundled discs_c10_c4: cyclic-cyclic of different orders (C10 against C4)", "[interfaces]") {
  const Assembly a = read_assembly({test::bundled_example("discs_c10_c4.obj").string()});
  const ClassifyResult cls = classify_assembly(a, Axis{});
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  const InterfaceResult res = find_interfaces(a, cls, arr);
  REQUIRE(res.interfaces.size() == 1);
  const Interface3D& i = res.interfaces[0];
  CHECK(i.cls == "cyclic-cyclic");
  CHECK(i.side_orders == std::array<std::int32_t, 2>{10, 4});
  CHECK(i.order == 2);
  CHECK(i.exact);
  const double expected = m::regular_polygon_area(80, 180) - m::regular_polygon_area(20, 180) -
                          10 * m::regular_polygon_area(5, 180) - 4 * m::regular_polygon_area(6, 180);
  CHECK(i.area == Approx(expected).epsilon(1e-9));
  CHECK(i.area_nef == Approx(i.area_predicates).epsilon(1e-9));
}

TEST_CASE("cyclic-cyclic of equal orders: two plates with the same 6 holes", "[interfaces]") {
  m::Polygon2 region;
  region.outer = m::make_regular_polygon({0, 0}, 60, 120);
  region.holes.push_back(m::make_regular_polygon({0, 0}, 15, 120));
  for (int j = 0; j < 6; ++j) {
    const double t = m::division_angle(j, 6);
    region.holes.push_back(m::make_regular_polygon({40 * std::cos(t), 40 * std::sin(t)}, 5, 48));
  }
  const Run r = run({{"lower", "", 0, m::extrude_polygon(region, 0, 10)}, {"upper", "", 0, m::extrude_polygon(region, 10, 18)}});
  const auto three = of_method(r.result, true);
  REQUIRE(three.size() == 1);
  const Interface3D& i = *three[0];
  CHECK(i.cls == "cyclic-cyclic");
  CHECK(i.order == 6);
  CHECK(i.side_orders == std::array<std::int32_t, 2>{6, 6});
  CHECK(i.exact);
  CHECK(i.area == Approx(m::polygon_area(region)).epsilon(1e-9));
}

TEST_CASE("axisymmetric-pseudo-axisymmetric: a plain ring under a ring with 8 holes beyond the contact", "[interfaces]") {
  m::Polygon2 top;
  top.outer = m::make_regular_polygon({0, 0}, 80, 180);
  top.holes.push_back(m::make_regular_polygon({0, 0}, 30, 180));
  for (int j = 0; j < 8; ++j) {
    const double t = m::division_angle(j, 8, M_PI / 8);
    top.holes.push_back(m::make_regular_polygon({70 * std::cos(t), 70 * std::sin(t)}, 4, 36));
  }
  const Run r = run({{"ring", "", 0, m::make_annulus(30, 60, 0, 10, 180)}, {"holed", "", 0, m::extrude_polygon(top, 10, 16)}});
  const auto three = of_method(r.result, true);
  REQUIRE(three.size() == 1);
  const Interface3D& i = *three[0];
  CHECK(i.cls == "axisymmetric-pseudo-axisymmetric");
  CHECK(i.order == 8);
  CHECK(i.exact);
  CHECK(i.area == Approx(m::regular_polygon_area(60, 180) - m::regular_polygon_area(30, 180)).epsilon(1e-9));
  CHECK(of_method(r.result, false).empty());  // the meridian's entry is replaced
}

TEST_CASE("axisymmetric-axisymmetric contacts stay the meridian's", "[interfaces]") {
  const Assembly a = read_assembly({test::bundled_example("stack.obj").string()});
  const ClassifyResult cls = classify_assembly(a, Axis{});
  const MeridianArrangement arr = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  const InterfaceResult res = find_interfaces(a, cls, arr);
  REQUIRE(res.interfaces.size() == 2);
  for (const auto& i : res.interfaces) {
    CHECK(i.method == "meridian");
    CHECK(i.cls == "axisymmetric-axisymmetric");
    CHECK(i.order == 0);
  }
  CHECK(res.interfaces[0].area == Approx(2 * M_PI * 10 * 60).epsilon(5e-3));
}

TEST_CASE("blade roots in rim slots: cyclic-cyclic of equal orders", "[interfaces]") {
  const int n = 8, cells = 4, div = 160;
  m::CylindricalGrid disc(div, {20, 80, 90, 110}, {60, 80});
  disc.set(0, div, 0, 2, 0, 1, true);
  m::CylindricalGrid blades(div, {20, 80, 90, 110}, {60, 80});
  for (int j = 0; j < n; ++j) {
    disc.set(j * div / n - cells / 2, cells, 1, 2, 0, 1, false);
    blades.set(j * div / n - cells / 2, cells, 1, 3, 0, 1, true);
  }
  const Run r = run({{"disc", "", 0, m::mesh_cylindrical_grid(disc)}, {"blades", "", 0, m::mesh_cylindrical_grid(blades)}});
  const auto three = of_method(r.result, true);
  REQUIRE(three.size() == 1);
  const Interface3D& i = *three[0];
  CHECK(i.cls == "cyclic-cyclic");
  CHECK(i.order == n);
  CHECK(i.exact);
  // Per slot: two radial walls 10 × 20 and the bottom, 4 chords of r 80 × 20.
  CHECK(i.area == Approx(n * (2 * 10 * 20 + cells * chord(80, div) * 20)).epsilon(1e-9));
  CHECK(i.loops_per_sector == 1);
  CHECK(i.patches_per_sector == 1);
}

// A plate with 6 holes (r 5, 24 facets) at radius 40 about the axis; the hole at θ = 0 holds
// `pin` (or has `column` under it).
namespace {
m::Polygon2 plate_with_holes() {
  m::Polygon2 region;
  region.outer = m::make_regular_polygon({0, 0}, 60, 120);
  region.holes.push_back(m::make_regular_polygon({0, 0}, 15, 120));
  for (int j = 0; j < 6; ++j) {
    const double t = m::division_angle(j, 6);
    region.holes.push_back(m::make_regular_polygon({40 * std::cos(t), 40 * std::sin(t)}, 5, 24));
  }
  return region;
}
}  // namespace

TEST_CASE("tolerant contact off the axis: a 36-facet pin in a 24-facet hole of a flange", "[interfaces]") {
  // The facets' span about the global axis is ~0.02 rad, their normals differ by up to
  // π/24 + π/36: the normal tolerance must come from the facets' own (smooth-neighbour) angles.
  const TriangleMesh pin = m::translate(m::make_cylinder(5, 0, 10, 36, 0.3), {40, 0, 0});
  const Run r = run({{"plate", "", 0, m::extrude_polygon(plate_with_holes(), 0, 10)}, {"pin", "", 0, pin}},
                    InterfaceMethod::kPredicates);
  const auto three = of_method(r.result, true);
  REQUIRE(three.size() == 1);
  const Interface3D& i = *three[0];
  CHECK(i.components == std::array<std::int32_t, 2>{0, 1});
  CHECK_FALSE(i.exact);
  // The hole wall (side 0's triangles): 24 chords of r 5, 10 high; within 1 % of 2π r h.
  CHECK(i.area == Approx(24 * chord(5, 24) * 10).epsilon(1e-2));
  CHECK(i.area == Approx(2 * M_PI * 5 * 10).epsilon(1e-2));
  CHECK(i.max_deviation_abs <= r.result.contact_tolerance_abs + 2 * 5 * (1 - std::cos(M_PI / 24)));
}

TEST_CASE("faces meeting along an edge only: a column's end under a hole of its radius is no interface", "[interfaces]") {
  // As presse_asm's columns under the top plate: the 36-gon end disc and the 24-gon hole
  // overlap in slivers (narrower than the chord sagitta) that are no contact.
  const TriangleMesh column = m::translate(m::make_cylinder(5, -30, 0, 36, 0.3), {40, 0, 0});
  const Run r = run({{"plate", "", 0, m::extrude_polygon(plate_with_holes(), 0, 10)}, {"column", "", 0, column}},
                    InterfaceMethod::kPredicates);
  CHECK(of_method(r.result, true).empty());
  bool noted = false;
  for (const auto& n : r.result.notes) noted = noted || n.find("narrower than the contact tolerance") != std::string::npos;
  CHECK(noted);
}

TEST_CASE("chain_segments: open chains from odd vertices first, then cycles, by vertex id", "[interfaces]") {
  // A path 0-1-2, a cycle 3-4-5, and a vertex 11 of degree 3.
  const std::vector<std::pair<std::int32_t, std::int32_t>> edges = {{4, 5}, {1, 2}, {3, 4}, {11, 13}, {0, 1},
                                                                    {10, 11}, {5, 3}, {11, 12}};
  const auto chains = detail::chain_segments(edges);
  REQUIRE(chains.size() == 4);
  CHECK(chains[0].vertices == std::vector<std::int32_t>{0, 1, 2});
  CHECK_FALSE(chains[0].closed);
  CHECK(chains[1].vertices == std::vector<std::int32_t>{10, 11, 13});
  CHECK_FALSE(chains[1].closed);
  CHECK(chains[2].vertices == std::vector<std::int32_t>{11, 12});
  CHECK(chains[3].vertices == std::vector<std::int32_t>{4, 5, 3});
  CHECK(chains[3].closed);
  CHECK(detail::chain_segments({}).empty());
}
