// The solid-modelling utilities of examples/models: primitives, grid, extrusion, rigid
// motions, noise and the exact booleans.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "models/models.h"
#include "symhex/core/error.h"

using namespace symhex;
using namespace symhex::models;

namespace {
void require_solid(const TriangleMesh& m) {
  const SolidCheck c = inspect_solid(m);
  INFO(c.problem);
  REQUIRE(c.valid());
  CHECK(c.closed);
  CHECK(c.edge_manifold);
  CHECK(c.oriented);
  CHECK(c.outward);
  CHECK_FALSE(c.self_intersecting);
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST_CASE("primitives are closed solids with their faceted closed-form volumes", "[models]") {
  const TriangleMesh box = make_box({-1, 2, 3}, {4, 5, 9});
  require_solid(box);
  CHECK(rel(box.volume(), 5.0 * 3 * 6) < 1e-12);

  for (int seg : {6, 7, 64, 181}) {
    const TriangleMesh cyl = make_cylinder(3, -2, 5, seg, 0.3);
    require_solid(cyl);
    CHECK(rel(cyl.volume(), regular_polygon_area(3, seg) * 7) < 1e-12);
    const TriangleMesh ring = make_annulus(2, 5, 0, 4, seg);
    require_solid(ring);
    CHECK(rel(ring.volume(), (regular_polygon_area(5, seg) - regular_polygon_area(2, seg)) * 4) < 1e-12);
  }
  const TriangleMesh sector = make_annulus_sector(10, 20, 0, 5, 180, 7, 13);
  require_solid(sector);
  CHECK(rel(sector.volume(), 13 * 0.5 * std::sin(2 * M_PI / 180) * (400 - 100) * 5) < 1e-12);
  const TriangleMesh pie = make_annulus_sector(0, 20, 0, 5, 90, -3, 30);  // r_in = 0: a pie slice with a pole
  require_solid(pie);
  CHECK(rel(pie.volume(), 30 * 0.5 * std::sin(2 * M_PI / 90) * 400 * 5) < 1e-12);
  // A non-convex profile over a sector: the caps are triangulated.
  const std::vector<Vec2> l_profile{{5, 0}, {30, 0}, {30, 4}, {12, 4}, {12, 20}, {5, 20}};
  const TriangleMesh l_sector = revolve_profile_sector(l_profile, 120, 0, 40);
  require_solid(l_sector);
  const double l_full = revolve_profile(l_profile, 120).volume();
  CHECK(rel(l_sector.volume(), l_full * 40 / 120) < 1e-12);
  CHECK_THROWS_WITH(revolve_profile_sector(l_profile, 120, 0, 120), Catch::Contains("count must be in [1, 120)"));
}

TEST_CASE("revolve_profile keeps the original stack.obj vertices bit for bit", "[models]") {
  const TriangleMesh m = revolve_profile({{0, 0}, {10, 0}, {10, 100}, {0, 100}}, 180);
  for (int s = 0; s < 180; ++s) {
    const double t = 2 * M_PI * s / 180;  // the original formula
    CHECK(m.vertices[1 + s] == Vec3{10 * std::cos(t), 10 * std::sin(t), 0});
  }
}

TEST_CASE("extrude_polygon triangulates holes and imprints identically for one loop set", "[models]") {
  Polygon2 r;
  r.outer = make_regular_polygon({0, 0}, 50, 97);
  r.holes.push_back(make_regular_polygon({0, 0}, 10, 40));
  const auto hole_a = make_regular_polygon({30, 0}, 4, 24);
  const auto hole_b = make_regular_polygon({-30, 0}, 5, 24);
  Polygon2 ra = r, rb = r;
  ra.holes.push_back(hole_a);
  rb.holes.push_back(hole_b);
  const TriangleMesh a = extrude_polygon(ra, 0, 3, {}, {hole_b});
  const TriangleMesh b = extrude_polygon(rb, 3, 7, {hole_a}, {});
  require_solid(a);
  require_solid(b);
  CHECK(rel(a.volume(), polygon_area(ra) * 3) < 1e-12);
  CHECK(rel(b.volume(), polygon_area(rb) * 4) < 1e-12);
  // The top of a and the bottom of b at z = 3: the shared region has the same triangles.
  auto cap = [](const TriangleMesh& m) {
    std::vector<std::array<std::array<double, 2>, 3>> tris;
    for (const auto& t : m.triangles) {
      if (m.vertices[t[0]].z != 3 || m.vertices[t[1]].z != 3 || m.vertices[t[2]].z != 3) continue;
      std::array<std::array<double, 2>, 3> k;
      for (int i = 0; i < 3; ++i) k[i] = {m.vertices[t[i]].x, m.vertices[t[i]].y};
      std::sort(k.begin(), k.end());
      tris.push_back(k);
    }
    std::sort(tris.begin(), tris.end());
    return tris;
  };
  const auto ta = cap(a), tb = cap(b);
  std::vector<std::array<std::array<double, 2>, 3>> common;
  std::set_intersection(ta.begin(), ta.end(), tb.begin(), tb.end(), std::back_inserter(common));
  // Everything of a's top face except the part inside b's hole, and vice versa.
  CHECK(common.size() > 100);
  std::size_t a_in_b_hole = 0;
  for (const auto& t : ta) {
    const double cx = (t[0][0] + t[1][0] + t[2][0]) / 3, cy = (t[0][1] + t[1][1] + t[2][1]) / 3;
    if (std::hypot(cx + 30, cy) < 5) ++a_in_b_hole;
  }
  CHECK(common.size() == ta.size() - a_in_b_hole);
  Polygon2 crossing = r;
  crossing.holes.push_back(make_regular_polygon({45, 0}, 10, 12));  // crosses the rim
  CHECK_THROWS_WITH(extrude_polygon(crossing, 0, 1), Catch::Contains("loops cross"));
}

TEST_CASE("cylindrical grid solids: closed form volume and shared ring points", "[models]") {
  CylindricalGrid g(36, {5, 8, 10}, {0, 2, 5});
  g.set(0, 36, 0, 1, 0, 2, true);
  for (int j = 0; j < 4; ++j) g.set(9 * j, 3, 1, 2, 0, 1, true);
  const TriangleMesh m = mesh_cylindrical_grid(g);
  require_solid(m);
  CHECK(rel(m.volume(), g.volume()) < 1e-12);
  // Every vertex is a ring point: same doubles as a revolve with the same divisions.
  const TriangleMesh ring = make_annulus(10, 12, 0, 5, 36);
  std::size_t shared = 0;
  for (const Vec3& v : m.vertices)
    for (const Vec3& w : ring.vertices) shared += v == w;
  CHECK(shared == 4 * 4);  // the lug tips at r = 10, z = 0 (the ring has no z = 2 vertices)
  CylindricalGrid bad(12, {1, 2, 3}, {0, 1});
  bad.set(0, 1, 0, 1, 0, 1, true);
  bad.set(1, 1, 1, 2, 0, 1, true);
  CHECK_THROWS_WITH(mesh_cylindrical_grid(bad), Catch::Contains("not edge-manifold"));
}

TEST_CASE("exact booleans: volumes add up, results are valid solids", "[models]") {
  const TriangleMesh a = make_box({0, 0, 0}, {4, 4, 4});
  const TriangleMesh b = make_box({2, 1, 1}, {6, 3, 5});
  const TriangleMesh u = unite(a, b), d = subtract(a, b), i = intersect(a, b);
  require_solid(u);
  require_solid(d);
  require_solid(i);
  CHECK(rel(i.volume(), 2.0 * 2 * 3) < 1e-12);
  CHECK(rel(u.volume(), 64 + 32 - 12.0) < 1e-12);
  CHECK(rel(d.volume(), 64 - 12.0) < 1e-12);
  // Curved: a cylinder through a ring, and coplanar faces (a box sharing a face with a).
  const TriangleMesh ring = make_annulus(10, 20, 0, 10, 90);
  const TriangleMesh pin = translate(make_cylinder(2, -1, 11, 32, M_PI / 32), {15, 0, 0});
  const TriangleMesh holed = subtract(ring, pin);
  require_solid(holed);
  CHECK(rel(holed.volume(), ring.volume() - regular_polygon_area(2, 32) * 10) < 1e-12);
  const TriangleMesh touching = unite(a, make_box({4, 0, 0}, {5, 4, 4}));
  require_solid(touching);
  CHECK(rel(touching.volume(), 80) < 1e-12);
}

TEST_CASE("booleans reject invalid operands with a clear message", "[models]") {
  TriangleMesh open = make_box({0, 0, 0}, {1, 1, 1});
  open.triangles.pop_back();
  CHECK_THROWS_AS(unite(open, make_box({0, 0, 0}, {2, 2, 2})), GeometryError);
  CHECK_THROWS_WITH(unite(open, make_box({0, 0, 0}, {2, 2, 2})),
                    Catch::Contains("unite: first operand") && Catch::Contains("boundary edge"));
  TriangleMesh inside_out = make_box({0, 0, 0}, {1, 1, 1});
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  CHECK_THROWS_WITH(subtract(make_box({0, 0, 0}, {2, 2, 2}), inside_out),
                    Catch::Contains("subtract: second operand") && Catch::Contains("not positive"));
  const TriangleMesh self = merge_meshes({make_box({0, 0, 0}, {2, 2, 2}), make_box({1, 1, 1}, {3, 3, 3})});
  CHECK_THROWS_WITH(intersect(self, make_box({0, 0, 0}, {1, 1, 1})), Catch::Contains("intersects itself"));
}

TEST_CASE("inspect_solid names each defect", "[models]") {
  TriangleMesh m = make_box({0, 0, 0}, {1, 1, 1});
  CHECK(inspect_solid(m).valid());
  TriangleMesh flipped = m;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  CHECK_THROWS_WITH(verify_solid(flipped, "part"), Catch::StartsWith("part: ") && Catch::Contains("same direction"));
  TriangleMesh nonmanifold = merge_meshes({m, m});
  for (auto& t : nonmanifold.triangles)
    for (auto& i : t) i %= 8;  // two copies welded: every edge in four triangles
  CHECK_FALSE(inspect_solid(nonmanifold).edge_manifold);
  TriangleMesh degenerate = m;
  degenerate.vertices.push_back({0.5, 0, 0});
  degenerate.triangles.push_back({0, 1, 8});
  CHECK_FALSE(inspect_solid(degenerate).degenerate_free);
  // Two cubes sharing one corner: closed, but a pinched vertex.
  TriangleMesh pinched = merge_meshes({m, translate(m, {1, 1, 1})});
  for (auto& t : pinched.triangles)
    for (auto& i : t)
      if (i == 8) i = 7;
  CHECK_THAT(inspect_solid(pinched).problem, Catch::Contains("pinched"));
}

TEST_CASE("rigid motions and perturbation are deterministic and preserve the solid", "[models]") {
  const TriangleMesh ring = make_annulus(10, 20, 0, 10, 60);
  const Axis tilted{{1e4, -3e3, 7}, {1, 2, 3}};
  const RigidMotion r = make_rotation(tilted, 0.7);
  const TriangleMesh moved = transform(ring, r);
  require_solid(moved);
  CHECK(rel(moved.volume(), ring.volume()) < 1e-9);
  // The rotation's axis is fixed pointwise.
  CHECK(distance(r.apply(tilted.point), tilted.point) < 1e-9);
  CHECK(distance(r.apply(tilted.point + tilted.direction * 5.0), tilted.point + tilted.direction * 5.0) < 1e-9);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const RigidMotion m = make_random_rigid_motion(seed, 1e3);
    const auto& R = m.rotation;
    const double det = R[0][0] * (R[1][1] * R[2][2] - R[1][2] * R[2][1]) -
                       R[0][1] * (R[1][0] * R[2][2] - R[1][2] * R[2][0]) +
                       R[0][2] * (R[1][0] * R[2][1] - R[1][1] * R[2][0]);
    CHECK(det == Approx(1).margin(1e-12));
    const RigidMotion again = make_random_rigid_motion(seed, 1e3);
    CHECK(again.rotation == m.rotation);
    CHECK(again.translation == m.translation);
    const Axis a = transform(Axis{{0, 0, 0}, {0, 0, 1}}, m);
    CHECK(norm(a.direction) == Approx(1));
    const RigidMotion back = m.then(make_translation(-m.translation));
    CHECK(norm(back.apply({0, 0, 0})) < 1e-9);
  }
  const TriangleMesh p1 = perturb(ring, 1e-6, 7), p2 = perturb(ring, 1e-6, 7), p3 = perturb(ring, 1e-6, 8);
  CHECK(p1.vertices == p2.vertices);
  CHECK_FALSE(p1.vertices == p3.vertices);
  const BBox b = ring.bbox();
  const double bound = 1e-6 * norm(b.max - b.min);
  double worst = 0;
  for (std::size_t i = 0; i < ring.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(p1.vertices[i][k] - ring.vertices[i][k]));
  CHECK(worst <= bound);
  CHECK(worst > 0.5 * bound);
  require_solid(p1);
}

TEST_CASE("extrude_layers stacks regions into one solid without booleans", "[models]") {
  Polygon2 plate, hub;
  plate.outer = make_regular_polygon({0, 0}, 50, 90);
  plate.holes.push_back(make_regular_polygon({0, 0}, 10, 90));
  plate.holes.push_back(make_regular_polygon({30, 0}, 4, 24));
  hub.outer = make_regular_polygon({0, 0}, 20, 90);
  hub.holes.push_back(make_regular_polygon({0, 0}, 10, 90));
  const TriangleMesh m = extrude_layers({{plate, 0, 5}, {hub, 5, 12}});
  require_solid(m);
  CHECK(rel(m.volume(), polygon_area(plate) * 5 + polygon_area(hub) * 7) < 1e-12);
  // The bore wall is continuous: its vertices at z = 5 are shared by both layers' walls.
  std::size_t bore_mid = 0;
  for (const Vec3& v : m.vertices) bore_mid += v.z == 5 && std::abs(std::hypot(v.x, v.y) - 10) < 1e-9;
  CHECK(bore_mid == 90);
  CHECK_THROWS_WITH(extrude_layers({{plate, 0, 5}, {hub, 6, 12}}), Catch::Contains("does not start where layer 0 ends"));
}
