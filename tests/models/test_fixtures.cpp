// The fixture builders of examples/models/fixtures.h: valid solids, closed-form volumes,
// stated orders, re-tessellation and determinism.
#include <catch2/catch.hpp>
#include <cmath>

#include "models/fixtures.h"

using namespace symhex;
using namespace symhex::models;

namespace {
void require_valid(const Fixture& f) {
  const SolidCheck c = inspect_solid(f.mesh);
  INFO(f.symmetry << ": " << c.problem);
  REQUIRE(c.valid());
  if (std::isfinite(f.faceted_volume)) CHECK(std::abs(c.volume - f.faceted_volume) <= 1e-9 * f.faceted_volume);
  if (std::isfinite(f.smooth_volume)) CHECK(std::abs(c.volume - f.smooth_volume) <= 0.02 * f.smooth_volume);
}
}  // namespace

TEST_CASE("flanges with n holes on rims not divisible by n", "[models]") {
  for (int n : {2, 3, 5, 7, 10, 16, 36, 64}) {
    for (int rim : {61, 97, 193}) {
      INFO("n = " << n << ", rim = " << rim);
      REQUIRE(rim % n != 0);
      const Fixture f = make_flange(n, rim, rim == 61 ? 12 : 24);
      require_valid(f);
      CHECK(f.order == n);
    }
  }
}

TEST_CASE("flange re-tessellations keep the same geometry", "[models]") {
  const Fixture coarse = make_flange(7, 61, 12), mid = make_flange(7, 97, 24), fine = make_flange(7, 389, 96);
  // The faceted volumes converge to the smooth one from below.
  CHECK(std::abs(fine.faceted_volume - fine.smooth_volume) < std::abs(coarse.faceted_volume - coarse.smooth_volume));
  CHECK(coarse.smooth_volume == mid.smooth_volume);
  CHECK(mid.smooth_volume == fine.smooth_volume);
  require_valid(fine);
  CHECK(coarse.mesh.triangles.size() < mid.mesh.triangles.size());
  CHECK(mid.mesh.triangles.size() < fine.mesh.triangles.size());
}

TEST_CASE("incomplete and broken patterns: order 1", "[models]") {
  const Fixture port = make_single_port_flange(97, 24);
  require_valid(port);
  CHECK(port.order == 1);
  const Fixture missing = make_flange_missing_hole(10, 3, 97, 24);
  require_valid(missing);
  CHECK(missing.order == 1);
  CHECK(missing.faceted_volume > make_flange(10, 97, 24).faceted_volume);
  const Fixture dowel = make_flange_with_dowel(10, 97, 24);
  require_valid(dowel);
  CHECK(dowel.order == 1);
}

TEST_CASE("blind and counterbored holes, rim slots, lugs", "[models]") {
  const Fixture blind = make_blind_holes(6, 97, 24, 6);
  require_valid(blind);
  CHECK(blind.order == 6);
  PlateParams p;
  p.hole_radius = 3;
  const Fixture cb = make_counterbored_holes(8, 97, 24, 5, 4, p);
  require_valid(cb);
  CHECK(cb.order == 8);
  const Fixture slots = make_rim_slots(12, 180, 4, 8);
  require_valid(slots);
  CHECK(slots.order == 12);
  CHECK(std::abs(slots.mesh.volume() - slots.smooth_volume) < 1e-3 * slots.smooth_volume);
  // Lugs: no closed form; the exact boolean must satisfy V(a ∪ b) = V(a) + V(b) − V(a ∩ b).
  HubParams hp;
  const Fixture lugs = make_hub_with_lugs(10, 90, hp);
  require_valid(lugs);
  CHECK(lugs.order == 10);
  const TriangleMesh hub = make_annulus(hp.bore_radius, hp.hub_radius, 0, hp.height, 90);
  const TriangleMesh one_lug = make_box({hp.hub_radius - 1, -0.5 * hp.lug_width, hp.lug_z0},
                                        {hp.hub_radius + hp.lug_length, 0.5 * hp.lug_width, hp.lug_z1});
  std::vector<TriangleMesh> all;
  for (int j = 0; j < 10; ++j) all.push_back(rotate(one_lug, {{0, 0, 0}, {0, 0, 1}}, division_angle(j, 10)));
  const TriangleMesh lug_set = merge_meshes(all);
  const double expected = hub.volume() + lug_set.volume() - intersect(hub, lug_set).volume();
  CHECK(std::abs(lugs.mesh.volume() - expected) <= 1e-9 * expected);
}

TEST_CASE("hexagonal prism with a bore, plain ring, off-axis box", "[models]") {
  const Fixture hex = make_hex_prism(30, 10, 12, 180);
  require_valid(hex);
  CHECK(hex.order == 6);
  CHECK(std::abs(hex.faceted_volume - (1.5 * std::sqrt(3.0) * 900 - regular_polygon_area(10, 180)) * 12) < 1e-9);
  const Fixture ring = make_plain_ring(180);
  require_valid(ring);
  CHECK(ring.order == 0);
  const Fixture box = make_off_axis_box();
  require_valid(box);
  CHECK(box.order == 1);
}

TEST_CASE("fixtures are deterministic and survive rigid motions and noise", "[models]") {
  const Fixture a = make_counterbored_holes(5, 97, 24, 6, 3), b = make_counterbored_holes(5, 97, 24, 6, 3);
  CHECK(a.mesh.vertices == b.mesh.vertices);
  CHECK(a.mesh.triangles == b.mesh.triangles);
  const RigidMotion m = make_random_rigid_motion(42, 1e4);
  const TriangleMesh moved = transform(a.mesh, m);
  CHECK(inspect_solid(moved).valid());
  CHECK(std::abs(moved.volume() - a.faceted_volume) < 1e-8 * a.faceted_volume);
  const TriangleMesh noisy = perturb(make_flange(10, 97, 24).mesh, 1e-7, 3);
  CHECK(inspect_solid(noisy).valid());
}
