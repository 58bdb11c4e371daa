// The models engineer's fixtures (examples/models/fixtures.h): flanges with n bolt holes and
// rim facet counts not divisible by n, each re-tessellated coarser and finer; a single port,
// an incomplete pattern, a dowel hole, blind and counterbored holes, rim slots, hub lugs.
#include <catch2/catch.hpp>

#include "classify_fixtures.h"
#include "models/fixtures.h"
#include "symhex/classify/classify_assembly.h"

using namespace symhex;

namespace {
const Axis kZ{{0, 0, 0}, {0, 0, 1}};
ComponentSymmetry classify_one(const TriangleMesh& m, const ClassifyOptions& o = {}) {
  Assembly a;
  a.components.push_back({"part", "", 0, m});
  return classify_assembly(a, kZ, o).components[0];
}
// Rim and bore facets must be circles (< Δθ_max) for the intended order: 97 / 211 facets.
}  // namespace

TEST_CASE("flanges with n bolt holes: order n coarser and finer", "[classify][fixtures]") {
  for (int n : {2, 3, 5, 7, 10, 16, 36, 64}) {
    for (auto [rim, hole] : {std::pair<int, int>{97, 12}, std::pair<int, int>{211, 24}}) {
      const models::Fixture f = models::make_flange(n, rim, hole);
      const ComponentSymmetry cs = classify_one(f.mesh);
      INFO("n = " << n << ", rim " << rim << ", hole " << hole << ": residual " << cs.residual_abs << " threshold "
                  << cs.threshold_abs);
      CHECK(cs.order == f.order);
      bool group_n = false;
      for (const CyclicGroup& g : cs.groups) group_n |= g.order == n;
      CHECK(group_n);
    }
  }
}

TEST_CASE("single port / incomplete pattern / dowel hole: order 1 and reported", "[classify][fixtures]") {
  CHECK(classify_one(models::make_single_port_flange(97, 16).mesh).order == 1);
  const ComponentSymmetry miss = classify_one(models::make_flange_missing_hole(8, 3, 97, 16).mesh);
  CHECK(miss.order == 1);
  CHECK(!miss.incomplete.empty());
  const ComponentSymmetry dowel = classify_one(models::make_flange_with_dowel(6, 97, 16).mesh);
  CHECK(dowel.order == 1);
  bool c6 = false;
  for (const CyclicGroup& g : dowel.groups) c6 |= g.order == 6;
  CHECK(c6);  // the six holes alone still a G6
}

TEST_CASE("blind and counterbored holes: order n", "[classify][fixtures]") {
  CHECK(classify_one(models::make_blind_holes(5, 97, 16, 6).mesh).order == 5);
  CHECK(classify_one(models::make_counterbored_holes(7, 97, 16, 6, 3).mesh).order == 7);
}

// The boolean fixtures cut planar slot / lug faces into a faceted rim (facet counts not
// divisible by n), so their intersection curves differ per instance by up to the rim's
// sagitta: the verification tolerance near a curved neighbour must carry that sagitta
// (DESIGN.md §4). Coarser and finer rims, and under rigid motions with the axis moved along.
TEST_CASE("rim slots and hub lugs (boolean fixtures): order n", "[classify][fixtures]") {
  for (int rim : {97, 151, 233}) {
    INFO("rim segments " << rim);
    CHECK(classify_one(models::make_rim_slots(8, rim, 4, 8).mesh).order == 8);
    CHECK(classify_one(models::make_hub_with_lugs(10, rim).mesh).order == 10);
  }
  const TriangleMesh slots = models::make_rim_slots(8, 151, 4, 8).mesh, lugs = models::make_hub_with_lugs(10, 97).mesh;
  for (int trial = 0; trial < 2; ++trial) {
    const test::RigidMotion mo = test::make_motion({0.3, -0.7 + trial, 0.5}, 1.1 + 2 * trial, {700.0 * trial - 300, 250, -900});
    const Axis axis = test::move(kZ, mo);
    INFO("trial " << trial);
    for (auto [mesh, n] : {std::pair<const TriangleMesh*, int>{&slots, 8}, {&lugs, 10}}) {
      Assembly a;
      a.components.push_back({"part", "", 0, test::move(*mesh, mo)});
      CHECK(classify_assembly(a, axis).components[0].order == n);
    }
  }
}

TEST_CASE("fixture hexagonal prism and plain ring", "[classify][fixtures]") {
  const models::Fixture hex = models::make_hex_prism(30, 10, 10, 96);
  CHECK(classify_one(hex.mesh).order == 6);
  ClassifyOptions wide;
  wide.delta_theta_max_rad = 70 * M_PI / 180;
  CHECK(classify_one(hex.mesh, wide).order == 0);
  CHECK(classify_one(models::make_plain_ring(90).mesh).order == 0);
  CHECK(classify_one(models::make_off_axis_box().mesh).order == 1);
}
