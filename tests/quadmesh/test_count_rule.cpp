// The element-count rule of mesh_quad_regions (session 6) and the split of free curves at
// their polyline corners: a mesh within the quality bounds is kept as it is; otherwise the
// fewest quads among the retried meshes within the bounds, else the best quality.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "symhex/quadmesh/mesh_quad_regions.h"

using namespace symhex;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A coarse prescribed rectangle (like a sector section's layer and angle-list nodes)
// around one free circular hole loop, plus the hole's own region.
QuadMeshInput make_plate_with_hole(double w, double h, int nw, int nh, Vec2 c, double radius, double size) {
  QuadMeshInput in;
  in.size = size;
  in.points = {{0, 0}, {w, 0}, {w, h}, {0, h}, {c.x + radius, c.y}};
  auto side = [&](int a, int b, int n) {
    Curve cv;
    cv.start = a;
    cv.end = b;
    cv.mode = CurveMode::kIntervals;
    cv.intervals = n;
    in.curves.push_back(cv);
  };
  side(0, 1, nw);
  side(1, 2, nh);
  side(2, 3, nw);
  side(3, 0, nh);
  Curve hole;
  hole.start = hole.end = 4;
  for (int k = 1; k < 96; ++k)
    hole.shape.push_back({c.x + radius * std::cos(2 * kPi * k / 96), c.y + radius * std::sin(2 * kPi * k / 96)});
  in.curves.push_back(hole);
  Region plate;
  plate.loops = {{{0, false}, {1, false}, {2, false}, {3, false}}, {{4, true}}};
  plate.label = 0;
  Region inside;
  inside.loops = {{{4, false}}};
  inside.label = 1;
  in.regions = {plate, inside};
  return in;
}

bool within(const QuadQuality& q, const QuadMeshOptions& o) {
  return q.min_scaled_jacobian >= o.accept_min_scaled_jacobian && q.share_ge_0_5 >= o.accept_share_ge_0_5;
}

}  // namespace

TEST_CASE("count rule: within the bounds the first mesh is kept, else the fewest quads within them", "[quadmesh]") {
  // (hole centre x, radius, intervals across, size) on a 15 x 30 plate, 7 intervals along:
  // the first two meet the bounds at once, and (since the smoother's edge-collapse guard) the
  // fifth, 0.42 / 95.6 %; the others not (measured first meshes: min SJ 0.29 / 93 %, 0.49 / 88 %,
  // 0.13 / 73 %; before the guard the fifth was 0.45 / 90 % and the last 0.30 / 84 %).
  struct Case {
    double cx, radius;
    int nw;
    double size;
  };
  int retried = 0;
  for (const Case& k : {Case{7.4, 2.5, 2, 1.5}, Case{5.0, 2.5, 3, 3.0}, Case{3.5, 2.5, 2, 3.0}, Case{6.5, 4.0, 2, 3.0},
                        Case{11.0, 2.5, 2, 5.0}, Case{6.5, 5.5, 2, 5.0}}) {
    {
      const double cx = k.cx;
      const int nw = k.nw;
      const QuadMeshInput in = make_plate_with_hole(15, 30, nw, 7, {cx, 12}, k.radius, k.size);
      const QuadMeshOptions def;
      QuadMeshOptions first_only;
      first_only.retry_size_factors.clear();
      const QuadMeshResult base = mesh_quad_regions(in, first_only);
      const QuadMeshResult all = mesh_quad_regions(in, def);
      INFO("hole at x " << cx << ", " << nw << " x 7: first " << base.mesh.quads.size() << " quads, min "
                        << base.quality.min_scaled_jacobian << ", share " << base.quality.share_ge_0_5 << "; kept "
                        << all.mesh.quads.size() << ", " << all.quality.min_scaled_jacobian << ", "
                        << all.quality.share_ge_0_5);
      CHECK(all.quality.inverted == 0);
      if (within(base.quality, def)) {
        // Kept as it is, node for node.
        CHECK(all.mesh.quads.size() == base.mesh.quads.size());
        CHECK(all.mesh.nodes == base.mesh.nodes);
        continue;
      }
      ++retried;
      // Each factor on its own: the kept mesh is within the bounds when any is, with no more
      // quads than any of them within the bounds.
      bool any = false;
      std::size_t fewest = SIZE_MAX;
      for (double f : def.retry_size_factors) {
        QuadMeshOptions one;
        one.retry_size_factors = {f};
        const QuadMeshResult r = mesh_quad_regions(in, one);
        if (within(r.quality, def)) {
          any = true;
          fewest = std::min(fewest, r.mesh.quads.size());
        }
      }
      CHECK(within(all.quality, def) == any);
      if (any) CHECK(all.mesh.quads.size() == fewest);
      if (!any) CHECK(all.quality.min_scaled_jacobian >= base.quality.min_scaled_jacobian - 1e-12);
    }
  }
  CHECK(retried == 3);
}

TEST_CASE("count rule: the same input gives the same mesh", "[quadmesh]") {
  const QuadMeshInput in = make_plate_with_hole(15, 30, 2, 7, {7.4, 12}, 2.5, 1.5);
  const QuadMeshResult a = mesh_quad_regions(in), b = mesh_quad_regions(in);
  CHECK(a.mesh.nodes == b.mesh.nodes);
  CHECK(a.mesh.quads.size() == b.mesh.quads.size());
  for (std::size_t q = 0; q < a.mesh.quads.size() && q < b.mesh.quads.size(); ++q) CHECK(a.mesh.quads[q] == b.mesh.quads[q]);
}

TEST_CASE("a free curve is split at its polyline corners: the region maps, results stay per input curve", "[quadmesh]") {
  // A 4 x 2 rectangle from two curves: curve 0 runs (0,0) -> (4,0) -> (4,2) -> (0,2) with its two
  // corners inside the polyline, curve 1 closes it straight down.
  QuadMeshInput in;
  in.size = 0.45;
  in.points = {{0, 0}, {0, 2}};
  Curve u;
  u.start = 0;
  u.end = 1;
  u.shape = {{2, 0}, {4, 0}, {4, 1}, {4, 2}, {2, 2}};
  Curve back;
  back.start = 1;
  back.end = 0;
  in.curves = {u, back};
  Region r;
  r.loops = {{{0, false}, {1, false}}};
  in.regions = {r};
  const QuadMeshResult res = mesh_quad_regions(in);
  REQUIRE(res.regions.size() == 1);
  CHECK(res.regions[0].method == "mapped");
  CHECK(res.quality.min_scaled_jacobian > 0.99);
  REQUIRE(res.curve_nodes.size() == 2);
  REQUIRE(res.curve_counts.size() == 2);
  const auto& cn = res.curve_nodes[0];
  CHECK(static_cast<int>(cn.size()) == res.curve_counts[0] + 1);
  CHECK(res.mesh.nodes[cn.front()] == Vec2{0, 0});
  CHECK(res.mesh.nodes[cn.back()] == Vec2{0, 2});
  int corners = 0;
  for (std::uint32_t id : cn) corners += res.mesh.nodes[id] == Vec2{4, 0} || res.mesh.nodes[id] == Vec2{4, 2};
  CHECK(corners == 2);
  // Mapped: curve 0 is bottom (n) + right (m) + top (n), curve 1 the left side (m).
  const int n2 = res.curve_counts[0] - res.curve_counts[1];
  CHECK(n2 % 2 == 0);
  CHECK(res.mesh.quads.size() == static_cast<std::size_t>(n2 / 2 * res.curve_counts[1]));
  // Switched off: the corners are no junctions, the region is not mapped.
  QuadMeshOptions off;
  off.shape_corner_rad = 0;
  const QuadMeshResult plain = mesh_quad_regions(in, off);
  CHECK(plain.regions[0].method != "mapped");
  CHECK(plain.curve_nodes.size() == 2);
}
