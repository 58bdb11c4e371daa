#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "quadmesh_fixtures.h"
#include "symhex/core/error.h"
#include "symhex/quadmesh/mesh_disc_ogrid.h"
#include "symhex/quadmesh/mesh_quad_regions.h"

using namespace symhex;
using namespace symhex::test;

namespace {

QuadMeshResult mesh_polygon(const std::vector<Vec2>& outer, const std::vector<std::vector<Vec2>>& holes, double size) {
  return mesh_quad_regions(make_polygon_input(outer, holes, size));
}

double expected_area(const std::vector<Vec2>& outer, const std::vector<std::vector<Vec2>>& holes) {
  double a = polygon_area(outer);
  for (const auto& h : holes) a += polygon_area(h);
  return a;
}

}  // namespace

TEST_CASE("a rectangle is mapped with perfect quads", "[quadmesh]") {
  std::vector<Vec2> rect = {{0, 0}, {4, 0}, {4, 2}, {0, 2}};
  QuadMeshResult r = mesh_polygon(rect, {}, 0.25);
  REQUIRE(r.regions.size() == 1);
  CHECK(r.regions[0].method == "mapped");
  CHECK(r.mesh.quad_count() == 16 * 8);
  CHECK(r.mesh.node_count() == 17 * 9);
  CHECK(r.quality.min_scaled_jacobian > 1 - 1e-12);
  CHECK(relative_error(r.quality.area, 8.0) < 1e-9);
  CHECK(r.mesh.region_ids.size() == r.mesh.quad_count());
}

TEST_CASE("a skewed quadrilateral is mapped with its own boundary spacing", "[quadmesh]") {
  std::vector<Vec2> quad = {{0, 0}, {3, 0.4}, {3.4, 2.2}, {-0.3, 2.0}};
  QuadMeshResult r = mesh_polygon(quad, {}, 0.2);
  CHECK(r.regions[0].method == "mapped");
  check_quality(r, r.regions[0].min_corner_angle_rad);
  CHECK(relative_error(r.quality.area, polygon_area(quad)) < 1e-9);
}

TEST_CASE("L, T and U profiles are submapped with SJ >= 0.9", "[quadmesh]") {
  const std::vector<std::vector<Vec2>> shapes = {
      {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}},                          // L
      {{1, 0}, {2, 0}, {2, 2}, {3, 2}, {3, 3}, {0, 3}, {0, 2}, {1, 2}},          // T
      {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}},          // U
  };
  for (const auto& s : shapes) {
    QuadMeshResult r = mesh_polygon(s, {}, 0.25);
    CHECK(r.regions[0].method == "submapped");
    CHECK(r.quality.min_scaled_jacobian >= 0.9);
    CHECK(r.quality.inverted == 0);
    CHECK(relative_error(r.quality.area, polygon_area(s)) < 1e-9);
  }
}

TEST_CASE("a submapped L with graded but consistent spacing keeps SJ >= 0.9", "[quadmesh]") {
  // Sides carry prescribed counts that are consistent (loop equations hold) but not the
  // size-based ones.
  QuadMeshInput in = make_polygon_input({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}, {}, 0.2);
  in.curves[0].mode = CurveMode::kIntervals;
  in.curves[0].intervals = 15;
  in.curves[2].mode = CurveMode::kIntervals;
  in.curves[2].intervals = 11;
  QuadMeshResult r = mesh_quad_regions(in);
  CHECK(r.regions[0].method == "submapped");
  CHECK(r.curve_counts[0] == 15);
  CHECK(r.curve_counts[4] == 4);  // top of the stem = 15 - 11
  CHECK(r.quality.min_scaled_jacobian >= 0.9);
}

TEST_CASE("a turbine-disc profile with fillets meshes with the quality bound", "[quadmesh]") {
  const std::vector<Vec2> profile = turbine_disc_profile();
  QuadMeshResult r = mesh_polygon(profile, {}, 0.025);
  check_quality(r, r.regions[0].min_corner_angle_rad);
  CHECK(relative_error(r.quality.area, polygon_area(profile)) < 1e-9);
  CHECK(r.mesh.quad_count() > 500);
}

TEST_CASE("annular sectors with one and with two holes", "[quadmesh]") {
  std::vector<Vec2> outer = arc({0, 0}, 2.0, 0, kPi / 3, 24);
  std::vector<Vec2> inner = arc({0, 0}, 1.0, kPi / 3, 0, 12);
  outer.insert(outer.end(), inner.begin(), inner.end());
  const Vec2 c30{1.5 * std::cos(kPi / 6), 1.5 * std::sin(kPi / 6)};
  const Vec2 c20{1.5 * std::cos(kPi / 9), 1.5 * std::sin(kPi / 9)};
  const Vec2 c40{1.5 * std::cos(2 * kPi / 9), 1.5 * std::sin(2 * kPi / 9)};
  for (const auto& holes : std::vector<std::vector<std::vector<Vec2>>>{
           {circle_hole(c30, 0.2, 16)}, {circle_hole(c20, 0.12, 12), circle_hole(c40, 0.12, 12)}}) {
    QuadMeshResult r = mesh_polygon(outer, holes, 0.05);
    CHECK(r.regions[0].method == "free");
    check_quality(r, r.regions[0].min_corner_angle_rad);
    CHECK(relative_error(r.quality.area, expected_area(outer, holes)) < 1e-9);
  }
}

TEST_CASE("an annular sector without holes is mapped", "[quadmesh]") {
  std::vector<Vec2> outer = arc({0, 0}, 2.0, 0, kPi / 4, 16);
  std::vector<Vec2> inner = arc({0, 0}, 1.0, kPi / 4, 0, 8);
  outer.insert(outer.end(), inner.begin(), inner.end());
  QuadMeshResult r = mesh_polygon(outer, {}, 0.1);
  CHECK(r.regions[0].method == "mapped");
  CHECK(r.quality.min_scaled_jacobian >= 0.9);
  CHECK(relative_error(r.quality.area, polygon_area(outer)) < 1e-9);
}

TEST_CASE("a half disc touching the axis meshes without a degenerate quad", "[quadmesh]") {
  // (r, z) half disc: the axis r = 0 from (0, 1) down to (0, -1), then the rim.
  std::vector<Vec2> outer = arc({0, 0}, 1.0, -kPi / 2, kPi / 2, 32);
  QuadMeshResult r = mesh_polygon(outer, {}, 0.08);
  check_quality(r, kPi / 2);
  CHECK(relative_error(r.quality.area, polygon_area(outer)) < 1e-9);
  // No quad has a collapsed edge on the axis.
  for (const Quad& q : r.mesh.quads)
    for (int k = 0; k < 4; ++k) CHECK(norm(r.mesh.nodes[q[k]] - r.mesh.nodes[q[(k + 1) % 4]]) > 1e-6);
}

TEST_CASE("the O-grid of a full disc: butterfly blocks, rim first, no degenerate centre", "[quadmesh]") {
  const int rim = 48;
  DiscOgridOptions o;
  o.rings = 3;
  QuadMesh m = mesh_disc_ogrid(rim, 2.0, o);
  const int q = rim / 4;
  CHECK(m.quad_count() == static_cast<std::size_t>(q * q + 4 * q * 3));
  CHECK(m.node_count() == static_cast<std::size_t>((q + 1) * (q + 1) + 4 * q * 3));
  for (int k = 0; k < rim; ++k) CHECK(std::abs(norm(m.nodes[static_cast<std::size_t>(k)]) - 2.0) < 1e-12);
  CHECK(std::abs(m.nodes[1].y) > 0);  // counter-clockwise from +x
  CHECK(m.nodes[1].y > 0);
  QuadQuality ql = measure_quad_quality(m);
  CHECK(ql.inverted == 0);
  CHECK(ql.min_scaled_jacobian >= 0.6);
  std::vector<Vec2> rim_pts(m.nodes.begin(), m.nodes.begin() + rim);
  CHECK(relative_error(ql.area, polygon_area(rim_pts)) < 1e-12);
  // Given rim nodes are copied bitwise.
  std::vector<Vec2> given = rim_pts;
  for (auto& p : given) p = p + Vec2{10, -3};
  QuadMesh g = mesh_disc_ogrid(given);
  for (int k = 0; k < rim; ++k) CHECK(g.nodes[static_cast<std::size_t>(k)] == given[static_cast<std::size_t>(k)]);
  CHECK(measure_quad_quality(g).inverted == 0);
  CHECK_THROWS_WITH(mesh_disc_ogrid(30, 1.0), Catch::Contains("multiple of 4"));
}

TEST_CASE("prescribed nodes are kept bitwise", "[quadmesh]") {
  QuadMeshInput in = make_polygon_input({{0, 0}, {3, 0}, {3, 2}, {0, 2}}, {}, 0.25);
  // Graded nodes on the bottom edge and a few odd ones on the left edge (top to bottom).
  std::vector<Vec2> bottom;
  for (int k = 1; k < 12; ++k) bottom.push_back({3.0 * std::pow(k / 12.0, 1.3), 0.0});
  in.curves[0].mode = CurveMode::kNodes;
  in.curves[0].nodes = bottom;
  in.curves[3].mode = CurveMode::kNodes;
  in.curves[3].nodes = {{0, 1.7}, {0, 1.123456789}, {0, 0.7}, {0, 0.31}, {0, 0.1}};
  QuadMeshResult r = mesh_quad_regions(in);
  const auto& cn0 = r.curve_nodes[0];
  REQUIRE(cn0.size() == bottom.size() + 2);
  for (std::size_t k = 0; k < bottom.size(); ++k) CHECK(r.mesh.nodes[cn0[k + 1]] == bottom[k]);
  const auto& cn3 = r.curve_nodes[3];
  REQUIRE(cn3.size() == 7);
  for (std::size_t k = 0; k < 5; ++k) CHECK(r.mesh.nodes[cn3[k + 1]] == in.curves[3].nodes[k]);
  // Exactly those nodes on the two edges: no other node lies on y = 0 or x = 0.
  std::size_t on_bottom = 0, on_left = 0;
  for (const Vec2& p : r.mesh.nodes) {
    on_bottom += p.y == 0;
    on_left += p.x == 0;
  }
  CHECK(on_bottom == bottom.size() + 2);
  CHECK(on_left == 7);
  CHECK(r.regions[0].method == "mapped");
  CHECK(r.curve_counts[2] == 12);  // opposite the bottom
  CHECK(r.curve_counts[1] == 6);   // opposite the left
  CHECK(r.quality.inverted == 0);
  CHECK(relative_error(r.quality.area, 6.0) < 1e-9);
}

TEST_CASE("two regions sharing an edge share one set of nodes", "[quadmesh]") {
  // [0,1]x[0,1] (mapped) and a pentagon to its right (free), sharing x = 1.
  QuadMeshInput in;
  in.size = 0.1;
  in.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}, {2.3, 0.6}, {1.6, 1.2}};
  auto curve = [&](int a, int b) {
    Curve c;
    c.start = a;
    c.end = b;
    in.curves.push_back(c);
    return static_cast<int>(in.curves.size() - 1);
  };
  int c01 = curve(0, 1), c12 = curve(1, 2), c23 = curve(2, 3), c30 = curve(3, 0);
  int c14 = curve(1, 4), c45 = curve(4, 5), c56 = curve(5, 6), c62 = curve(6, 2);
  Region a;
  a.label = 7;
  a.loops = {{{c01, false}, {c12, false}, {c23, false}, {c30, false}}};
  Region b;
  b.label = 9;
  b.loops = {{{c14, false}, {c45, false}, {c56, false}, {c62, false}, {c12, true}}};
  in.regions = {a, b};
  QuadMeshResult r = mesh_quad_regions(in);
  CHECK(r.regions[0].method == "mapped");
  CHECK(r.quality.inverted == 0);
  // The shared curve's nodes are used by quads of both regions.
  std::set<std::uint32_t> in_a, in_b;
  for (std::size_t q = 0; q < r.mesh.quad_count(); ++q)
    for (auto v : r.mesh.quads[q]) (r.mesh.region_ids[q] == 7 ? in_a : in_b).insert(v);
  for (auto v : r.curve_nodes[static_cast<std::size_t>(c12)]) {
    CHECK(in_a.count(v) == 1);
    CHECK(in_b.count(v) == 1);
  }
  // No duplicated coordinates anywhere (one set of nodes).
  std::set<std::pair<double, double>> coords;
  for (const Vec2& p : r.mesh.nodes) coords.insert({p.x, p.y});
  CHECK(coords.size() == r.mesh.node_count());
  double area_b = polygon_area({{1, 0}, {2, 0}, {2.3, 0.6}, {1.6, 1.2}, {1, 1}});
  CHECK(relative_error(r.quality.area, 1.0 + area_b) < 1e-9);
  CHECK(relative_error(measure_quad_quality(r.mesh, true, 7).area, 1.0) < 1e-9);
}

TEST_CASE("a periodic sector carries identical nodes on both sides after rotation", "[quadmesh]") {
  // Sector cross-section ⟂ the axis: r in [1, 2], θ in [0, 40°], one bolt hole.
  const double a = 40 * kPi / 180;
  QuadMeshInput in;
  in.size = 0.06;
  in.points = {{1, 0}, {2, 0}, {2 * std::cos(a), 2 * std::sin(a)}, {std::cos(a), std::sin(a)}};
  auto curve = [&](int s, int e, std::vector<Vec2> shape) {
    Curve c;
    c.start = s;
    c.end = e;
    c.shape = std::move(shape);
    in.curves.push_back(c);
  };
  std::vector<Vec2> outer_arc = arc({0, 0}, 2, 0, a, 20), inner_arc = arc({0, 0}, 1, a, 0, 10);
  curve(0, 1, {});                                                                         // side θ = 0
  curve(1, 2, std::vector<Vec2>(outer_arc.begin() + 1, outer_arc.end() - 1));              // outer arc
  curve(3, 2, {});                                                                         // side θ = a (inward → outward)
  curve(3, 0, std::vector<Vec2>(inner_arc.begin() + 1, inner_arc.end() - 1));              // inner arc
  // The θ = 0 side is graded: prescribed nodes; the other side must copy them rotated.
  in.curves[0].mode = CurveMode::kNodes;
  in.curves[0].nodes = {{1.05, 0}, {1.12, 0}, {1.2, 0}, {1.3, 0}, {1.42, 0}, {1.56, 0}, {1.7, 0}, {1.85, 0}};
  // Bolt hole: a closed curve through its own point.
  const Vec2 hc{1.5 * std::cos(a / 2), 1.5 * std::sin(a / 2)};
  in.points.push_back({hc.x + 0.2, hc.y});
  std::vector<Vec2> hole = circle_hole(hc, 0.2, 24);
  Curve h;
  h.start = h.end = 4;
  h.shape.assign(hole.begin() + 1, hole.end());
  in.curves.push_back(h);
  Region rg;
  rg.loops = {{{0, false}, {1, false}, {2, true}, {3, false}}, {{4, false}}};
  in.regions = {rg};
  in.periodic = {{0, 2, {0, 0}, a}};
  QuadMeshResult r = mesh_quad_regions(in);
  CHECK(r.quality.inverted == 0);
  CHECK(r.quality.min_scaled_jacobian >= 0.3);
  const auto& s = r.curve_nodes[0];
  const auto& t = r.curve_nodes[2];
  REQUIRE(s.size() == t.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vec2 p = r.mesh.nodes[s[k]], q = r.mesh.nodes[t[k]];
    Vec2 rp{std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y};
    CHECK(norm(rp - q) < 1e-14);
  }
}

TEST_CASE("an odd prescribed loop count is a clear error naming the loop", "[quadmesh]") {
  QuadMeshInput in = make_polygon_input({{0, 0}, {2, 0}, {1, 1.5}}, {}, 0.2);
  for (auto& c : in.curves) c.mode = CurveMode::kIntervals;
  in.curves[0].intervals = 5;
  in.curves[1].intervals = 4;
  in.curves[2].intervals = 4;
  CHECK_THROWS_AS(mesh_quad_regions(in), GeometryError);
  CHECK_THROWS_WITH(mesh_quad_regions(in), Catch::Contains("region 0 outer loop: even count") &&
                                               Catch::Contains("curve 0") && Catch::Contains("curve 2"));
  // One free curve makes it solvable: its count absorbs the parity.
  in.curves[2].mode = CurveMode::kFree;
  QuadMeshResult r = mesh_quad_regions(in);
  CHECK((r.curve_counts[0] + r.curve_counts[1] + r.curve_counts[2]) % 2 == 0);
  CHECK(r.quality.inverted == 0);
}

TEST_CASE("bad polygons are input errors", "[quadmesh]") {
  CHECK_THROWS_WITH(mesh_polygon({{0, 0}, {1, 0}, {0, 1}, {1, 1}}, {}, 0.1), Catch::Contains("self-intersecting"));
  CHECK_THROWS_WITH(mesh_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, {}, 0.1), Catch::Contains("clockwise"));
  CHECK_THROWS_WITH(mesh_polygon({{0, 0}, {1, 0}}, {}, 0.1), Catch::Contains("fewer than 3 points"));
  CHECK_THROWS_WITH(mesh_polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {2, 1}, {2, 2}}}, 0.1),
                    Catch::Contains("hole 0 is counter-clockwise"));
  CHECK_THROWS_WITH(mesh_polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{3, 1}, {3, 5}, {5, 5}}}, 0.1),
                    Catch::Contains("self-intersecting"));
  CHECK_THROWS_AS(mesh_polygon({{0, 0}, {4, 0}, {4, 4}}, {}, -1), InputError);
}

TEST_CASE("acute corners: the bound min(0.3, 0.9 sin α_min) holds on a 15° wedge and a triangle", "[quadmesh]") {
  const double a = 15 * kPi / 180;
  std::vector<std::vector<Vec2>> shapes = {{{0, 0}, {4, 0}, {4 * std::cos(a), 4 * std::sin(a)}}, {{0, 0}, {4, 0}, {1, 3}}};
  for (const auto& s : shapes) {
    QuadMeshResult r = mesh_polygon(s, {}, 0.1);
    CHECK(r.regions[0].method == "free");
    check_quality(r, r.regions[0].min_corner_angle_rad);
    CHECK(relative_error(r.quality.area, polygon_area(s)) < 1e-9);
  }
  // The 15° corner of the wedge is the one exempt corner (below asin(1/3) ≈ 19.5°); the
  // triangle's corners (45°, 71.6°, 63.4°) are not exempt.
  const QuadMeshResult wedge = mesh_polygon(shapes[0], {}, 0.1);
  REQUIRE(wedge.regions[0].exempt_corners.size() == 1);
  CHECK(wedge.regions[0].exempt_corners[0].x == 0.0);
  CHECK(wedge.regions[0].exempt_corner_angles_rad[0] == Approx(a));
  CHECK(mesh_polygon(shapes[1], {}, 0.1).regions[0].exempt_corners.empty());
}
