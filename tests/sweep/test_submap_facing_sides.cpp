#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "symhex/quadmesh/mesh_quad_regions.h"

using namespace symhex;

namespace {

// A U-shaped face: a 56 x 14.4 rectangle with a slot 8 wide from the top down to y = 2.5 (the
// column cross-section of a wide rim slot above a thin ligament). The vertical outer sides have
// 3 prescribed intervals (the layer nodes of a column's periodic sides); everything else is free
// at size h. The walls' own target (11.9 / h) rounds to 3 for h = 4.5, which the submap's loop
// equations accept but which puts the slot's bottom on the bottom side's row.
QuadMeshInput make_u_face(double h) {
  QuadMeshInput in;
  in.size = h;
  in.points = {{0, 0}, {56, 0}, {56, 14.4}, {32, 14.4}, {32, 2.5}, {24, 2.5}, {24, 14.4}, {0, 14.4}};
  const char* names[] = {"bottom", "right side", "top right", "right wall", "slot bottom", "left wall", "top left", "left side"};
  Region r;
  r.name = "U face";
  std::vector<CurveRef> loop;
  for (int k = 0; k < 8; ++k) {
    Curve c;
    c.start = k;
    c.end = (k + 1) % 8;
    c.name = names[k];
    if (k == 1 || k == 7) {
      c.mode = CurveMode::kIntervals;
      c.intervals = 3;
    }
    in.curves.push_back(c);
    loop.push_back({k, false});
  }
  r.loops.push_back(loop);
  in.regions.push_back(r);
  return in;
}

}  // namespace

// Facing sides of a submapped region stay at least one interval apart (the slot's bottom and
// the bottom side here): the walls get at most 2 intervals, the face is submapped (not the
// free fallback of split triangles in the ligament), within the quality bounds (min SJ 0.3,
// 95 % >= 0.5; the harmonic map's worst quad is 0.49 at h 4.25 and 4.5).
TEST_CASE("quadmesh: facing sides of a submapped face stay one interval apart", "[sweep][quadmesh]") {
  for (double h : {4.0, 4.25, 4.5, 4.75, 5.0}) {
    INFO("h = " << h);
    const QuadMeshResult m = mesh_quad_regions(make_u_face(h));
    REQUIRE(m.regions.size() == 1);
    CHECK(m.regions[0].method == "submapped");
    CHECK(m.curve_counts[3] <= 2);
    CHECK(m.curve_counts[5] == m.curve_counts[3]);
    CHECK(m.curve_counts[0] == m.curve_counts[2] + m.curve_counts[4] + m.curve_counts[6]);
    CHECK(m.quality.inverted == 0);
    CHECK(m.quality.min_scaled_jacobian >= 0.3);
    CHECK(m.quality.share_ge_0_5 >= 0.95);
    CHECK(m.quality.area == Approx(56 * 14.4 - 8 * 11.9).epsilon(1e-9));
  }
}
