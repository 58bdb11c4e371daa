#include <catch2/catch.hpp>
#include <cmath>

#include "models/models.h"
#include "symhex/core/error.h"
#include "symhex/meridian/meridian_arrangement.h"

using namespace symhex;

namespace {
Component comp(const std::string& name, const std::vector<Vec2>& profile, int seg) {
  return Component{name, "", 0, models::revolve_profile(profile, seg)};
}
MeridianArrangement build(const Assembly& a) {
  std::vector<MeridianComponentInput> in;
  for (const auto& c : a.components) in.push_back(make_revolution_input(c.mesh));
  return build_meridian_arrangement(a, Axis{}, in);
}
}  // namespace

TEST_CASE("a revolved shaft gives one closed profile touching the axis", "[meridian]") {
  Assembly a;
  a.components.push_back(comp("shaft", {{0, 0}, {10, 0}, {10, 100}, {0, 100}}, 180));
  const auto m = build(a);
  REQUIRE(m.profiles.size() == 1);
  const auto& p = m.profiles[0];
  INFO(p.problem);
  REQUIRE(p.complete);
  REQUIRE(p.loops.size() == 1);
  CHECK(p.loops[0].size() == 4);
  CHECK(p.revolved_volume == Approx(M_PI * 100 * 100).epsilon(1e-9));
  CHECK(a.components[0].mesh.volume() == Approx(p.revolved_volume).epsilon(3e-4));
  CHECK(m.regions.size() == 1);
  CHECK(m.regions[0].component == 0);
  CHECK(m.regions[0].area == Approx(1000).epsilon(1e-12));
  int on_axis = 0;
  for (const auto& e : m.edges) on_axis += e.on_axis;
  CHECK(on_axis == 1);
}

TEST_CASE("differently tessellated contacts give the same shared edges", "[meridian]") {
  for (int seg_sleeve : {40, 96, 180}) {
    Assembly a;
    a.components.push_back(comp("shaft", {{0, 0}, {10, 0}, {10, 100}, {0, 100}}, 96));
    a.components.push_back(comp("sleeve", {{10, 20}, {16, 20}, {16, 80}, {10, 80}}, seg_sleeve));
    a.components.push_back(comp("disc", {{16, 40}, {60, 40}, {60, 60}, {16, 60}}, 180));
    const auto m = build(a);
    REQUIRE(m.interfaces.size() == 2);
    const auto& i0 = m.interfaces[0];
    CHECK(i0.components == std::array<std::int32_t, 2>{0, 1});
    CHECK(i0.match == InterfaceMatch::kEngulfed);  // the sleeve bore lies within the shaft's cylinder
    CHECK(i0.exact);
    CHECK(i0.length == Approx(60).epsilon(1e-12));
    // Area of the revolved chain with the faceted coverage applied: within 0.5 % of 2π r h.
    CHECK(i0.area == Approx(2 * M_PI * 10 * 60).epsilon(5e-3));
    const auto& i1 = m.interfaces[1];
    CHECK(i1.components == std::array<std::int32_t, 2>{1, 2});
    CHECK(i1.length == Approx(20).epsilon(1e-12));
    // The regions: one per component, all labelled; shared edges exist once.
    int labelled = 0;
    for (const auto& r : m.regions) labelled += r.component >= 0;
    CHECK(labelled == 3);
    int shared = 0;
    for (const auto& e : m.edges) shared += e.labels.size() == 2;
    CHECK(shared >= 2);
  }
}

TEST_CASE("a sloped contact and an exact match are found", "[meridian]") {
  Assembly a;
  a.components.push_back(comp("cone", {{0, 0}, {20, 0}, {10, 30}, {0, 30}}, 120));
  a.components.push_back(comp("collar", {{20, 0}, {30, 0}, {30, 30}, {10, 30}}, 72));
  const auto m = build(a);
  REQUIRE(m.interfaces.size() == 1);
  CHECK(m.interfaces[0].match == InterfaceMatch::kExactMatch);
  const double slant = std::hypot(10.0, 30.0);
  CHECK(m.interfaces[0].length == Approx(slant).epsilon(1e-9));
  CHECK(m.interfaces[0].area == Approx(M_PI * (20 + 10) * slant).epsilon(5e-3));
}

TEST_CASE("components that do not touch have no interface, interpenetration is an error", "[meridian]") {
  Assembly apart;
  apart.components.push_back(comp("a", {{5, 0}, {10, 0}, {10, 10}, {5, 10}}, 90));
  apart.components.push_back(comp("b", {{12, 0}, {20, 0}, {20, 10}, {12, 10}}, 90));
  CHECK(build(apart).interfaces.empty());
  Assembly bad;
  bad.components.push_back(comp("a", {{5, 0}, {10, 0}, {10, 10}, {5, 10}}, 90));
  bad.components.push_back(comp("b", {{8, 2}, {20, 2}, {20, 8}, {8, 8}}, 90));
  CHECK_THROWS_WITH(build(bad), Catch::Contains("'a' and 'b' interpenetrate") && Catch::Contains("witness point"));
}

TEST_CASE("a chamfered and filleted profile keeps its corners", "[meridian]") {
  std::vector<Vec2> prof{{5, 0}, {18, 0}, {20, 2}};  // chamfer
  for (int k = 0; k <= 8; ++k) {                     // fillet of radius 4 at the top outer corner
    const double t = M_PI / 2 * k / 8;
    prof.push_back({16 + 4 * std::cos(t), 16 + 4 * std::sin(t)});
  }
  prof.push_back({5, 20});
  Assembly a;
  a.components.push_back(comp("ring", prof, 180));
  const auto m = build(a);
  REQUIRE(m.profiles[0].complete);
  // Chamfer corners and the fillet's points survive the simplification (the fillet is
  // tessellated with 11.25 degree steps, far above the chord tolerance).
  CHECK(m.profiles[0].loops[0].size() == prof.size());
}

TEST_CASE("corners along a profile are classified end, side and corner", "[meridian]") {
  // An L-shaped ring: five convex corners (end, 90°) and one re-entrant corner (270°).
  Assembly a;
  a.components.push_back(comp("l", {{10, 0}, {30, 0}, {30, 5}, {15, 5}, {15, 20}, {10, 20}}, 180));
  const auto m = build(a);
  const auto& p = m.profiles[0];
  REQUIRE(p.complete);
  int ends = 0, corners = 0;
  for (std::size_t i = 0; i < p.loops[0].size(); ++i) {
    ends += p.corner_types[0][i] == CornerType::kEnd;
    if (p.corner_types[0][i] == CornerType::kCorner) {
      ++corners;
      CHECK(p.loops[0][i].x == Approx(15));
      CHECK(p.loops[0][i].y == Approx(5));
      CHECK(p.corner_angles[0][i] == Approx(1.5 * M_PI));
    }
  }
  CHECK(ends == 5);
  CHECK(corners == 1);
}

TEST_CASE("an overlapping contact is told from engulfed and exact-match ones", "[meridian]") {
  // Two rings side by side whose shared cylinder r = 20 runs z in [0, 10] for one and [5, 15]
  // for the other: the contact z in [5, 10] leaves each face beyond the other.
  Assembly a;
  a.components.push_back(comp("inner", {{10, 0}, {20, 0}, {20, 10}, {10, 10}}, 180));
  a.components.push_back(comp("outer", {{20, 5}, {30, 5}, {30, 15}, {20, 15}}, 120));
  const auto m = build(a);
  REQUIRE(m.interfaces.size() == 1);
  CHECK(m.interfaces[0].match == InterfaceMatch::kOverlap);
  CHECK(m.interfaces[0].length == Approx(5).epsilon(1e-12));
  CHECK(m.interfaces[0].area == Approx(2 * M_PI * 20 * 5).epsilon(5e-3));
}

TEST_CASE("a gap just beyond the contact tolerance is reported with a witness point", "[meridian]") {
  // Sleeve bore at r = 10.5 around a shaft of r = 10: L ≈ 112, contact tolerance ≈ 0.11,
  // gap 0.5 is within 10 × tolerance: a near contact, not an interface.
  Assembly a;
  a.components.push_back(comp("shaft", {{0, 0}, {10, 0}, {10, 100}, {0, 100}}, 180));
  a.components.push_back(comp("sleeve", {{10.5, 20}, {16, 20}, {16, 80}, {10.5, 80}}, 180));
  const auto m = build(a);
  CHECK(m.interfaces.empty());
  REQUIRE(m.near_contacts.size() == 1);
  CHECK(m.near_contacts[0].components == std::array<std::int32_t, 2>{0, 1});
  CHECK(m.near_contacts[0].gap_abs == Approx(0.5).epsilon(1e-9));
  CHECK(m.near_contacts[0].witness.x == Approx(10));
  CHECK(m.near_contacts[0].witness.y >= 20);
  CHECK(m.near_contacts[0].witness.y <= 80);
}
