#include <catch2/catch.hpp>
#include <cmath>

#include "symhex/core/axis.h"
#include "symhex/core/error.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/core/tolerance.h"

using namespace symhex;

TEST_CASE("parse_axis accepts six numbers and normalises the direction", "[core]") {
  Axis a = parse_axis("1,2,3,0,0,5");
  CHECK(a.point == Vec3{1, 2, 3});
  CHECK(a.direction == Vec3{0, 0, 1});
  CHECK_THROWS_WITH(parse_axis("0,0,0,0,0,0"), Catch::Contains("direction must not be zero"));
  CHECK_THROWS_WITH(parse_axis("0,0,0,1,0"), Catch::Contains("expected six numbers"));
  CHECK_THROWS_WITH(parse_axis("0,0,x,1,0,0"), Catch::Contains("got 'x'"));
  CHECK_THROWS_WITH(parse_axis("0,0,0,nan,0,1"), Catch::Contains("finite"));
  CHECK_THROWS_AS(parse_axis("0,0,0,inf,0,1"), UsageError);
}

TEST_CASE("cylindrical coordinates round-trip about a tilted, offset axis", "[core]") {
  const Axis axis = make_axis({1e4, -3e3, 7}, {1, 2, 3});
  const CylindricalFrame f(axis);
  CHECK(std::abs(dot(f.e_x(), axis.direction)) < 1e-15);
  CHECK(std::abs(norm(f.e_y()) - 1) < 1e-15);
  for (double th : {-3.0, -1.0, 0.0, 0.5, 2.9}) {
    const Vec3 p = f.to_cartesian({5.0, th, -2.0});
    const Cylindrical c = f.to_cylindrical(p);
    CHECK(c.r == Approx(5.0).epsilon(1e-10));
    CHECK(c.theta == Approx(th).margin(1e-10));
    CHECK(c.z == Approx(-2.0).margin(1e-9));
    const Vec3 q = f.rotate(p, 0.25);
    CHECK(std::remainder(f.to_cylindrical(q).theta - (th + 0.25), 2 * M_PI) == Approx(0).margin(1e-10));
    CHECK(std::abs(dot(f.e_theta(p), f.e_r(p))) < 1e-12);
  }
}

TEST_CASE("tolerance scales with the model and the float32 floor", "[core]") {
  BBox b;
  b.extend({0, 0, 0});
  b.extend({3, 4, 0});
  Tolerance t(b);
  CHECK(t.diagonal() == Approx(5));
  CHECK(t.floor_abs() == Approx(5e-7));
  BBox far;
  far.extend({1e6, 0, 0});
  far.extend({1e6 + 3, 4, 0});
  CHECK(Tolerance(far).floor_abs() == Approx(6e-8 * (1e6 + 3)));
  // A 2-degree facet on a circle of radius 100: sagitta R (1 - cos(1 deg)).
  const double R = 100, phi = 2 * M_PI / 180;
  CHECK(chord_sagitta(2 * R * std::sin(phi / 2), phi) == Approx(R * (1 - std::cos(phi / 2))).epsilon(1e-9));
  CHECK(t.local(1.0) == Approx(2.0));
}

TEST_CASE("merge_coincident_nodes merges within tolerance only, keeping the lowest index", "[core]") {
  HexMesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {1e-9, 0, 0}, {1, 1e-7, 0}, {2, 0, 0}};
  m.hexes = {{0, 1, 2, 3, 4, 0, 1, 2}};
  CHECK(merge_coincident_nodes(m, 1e-8) == 1);
  REQUIRE(m.nodes.size() == 4);
  CHECK(m.hexes[0] == Hex{0, 1, 0, 2, 3, 0, 1, 0});
}
