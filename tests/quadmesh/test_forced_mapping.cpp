// Region::corners: forced mapped meshing between given corners, hard opposite sides.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "quadmesh_fixtures.h"
#include "symhex/core/error.h"
#include "symhex/quadmesh/mesh_quad_regions.h"

using namespace symhex;
using namespace symhex::test;

namespace {

// Every node used by the quads of `label` has valence <= 4 and the region is an
// (m x n) grid: quads = m·n, nodes = (m+1)(n+1).
void check_grid(const QuadMeshResult& r, int label, int m, int n) {
  std::map<std::uint32_t, int> valence;
  std::size_t quads = 0;
  for (std::size_t q = 0; q < r.mesh.quad_count(); ++q) {
    if (r.mesh.region_ids[q] != label) continue;
    ++quads;
    for (auto v : r.mesh.quads[q]) valence[v]++;
  }
  CHECK(quads == static_cast<std::size_t>(m * n));
  CHECK(valence.size() == static_cast<std::size_t>((m + 1) * (n + 1)));
  int corners = 0;
  for (auto& [v, k] : valence) {
    CHECK(k <= 4);
    corners += k == 1;
  }
  CHECK(corners == 4);
}

// Nodes of curve c equally spaced by arc length along a straight curve.
void check_equal_spacing(const QuadMeshResult& r, int c) {
  const auto& cn = r.curve_nodes[static_cast<std::size_t>(c)];
  const double total = norm(r.mesh.nodes[cn.back()] - r.mesh.nodes[cn.front()]);
  for (std::size_t k = 1; k < cn.size(); ++k)
    CHECK(std::abs(norm(r.mesh.nodes[cn[k]] - r.mesh.nodes[cn[k - 1]]) - total / (cn.size() - 1)) < 1e-12 * total);
}

}  // namespace

TEST_CASE("forced mapping: a trapezoid with a 45 degree corner is mapped between the given corners", "[quadmesh]") {
  const std::vector<Vec2> trap = {{0, 0}, {4, 0}, {3, 1}, {0, 1}};
  QuadMeshInput in = make_polygon_input(trap, {}, 0.25);
  // Without corners the 45° corner does not classify as an end: not mapped.
  CHECK(mesh_quad_regions(in).regions[0].method != "mapped");
  in.regions[0].corners = {0, 1, 2, 3};
  QuadMeshResult r = mesh_quad_regions(in);
  REQUIRE(r.regions[0].method == "mapped");
  const auto& n = r.curve_counts;
  CHECK(n[0] == n[2]);
  CHECK(n[1] == n[3]);
  check_grid(r, 0, n[0], n[1]);
  for (int c = 0; c < 4; ++c) check_equal_spacing(r, c);  // the boundary spacing is kept
  check_quality(r, kPi / 4);
  CHECK(r.quality.min_scaled_jacobian >= 0.9 * std::sin(kPi / 4) - 1e-12);
  CHECK(relative_error(r.quality.area, polygon_area(trap)) < 1e-9);
  // Corners listed from another start, still in loop order: the same mesh.
  in.regions[0].corners = {2, 3, 0, 1};
  QuadMeshResult r2 = mesh_quad_regions(in);
  CHECK(r2.curve_counts == r.curve_counts);
  CHECK(r2.mesh.quad_count() == r.mesh.quad_count());
}

TEST_CASE("forced mapping: a side of two curves across a 45 degree turn", "[quadmesh]") {
  // Pentagon; the point (2, 0) joins the bottom and the slanted edge inside one side.
  const std::vector<Vec2> pent = {{0, 0}, {2, 0}, {3, 1}, {3, 3}, {0, 3}};
  QuadMeshInput in = make_polygon_input(pent, {}, 0.2);
  in.regions[0].corners = {0, 2, 3, 4};
  QuadMeshResult r = mesh_quad_regions(in);
  REQUIRE(r.regions[0].method == "mapped");
  const auto& n = r.curve_counts;
  CHECK(n[0] + n[1] == n[3]);
  CHECK(n[2] == n[4]);
  check_grid(r, 0, n[3], n[2]);
  CHECK(r.quality.inverted == 0);
  CHECK(relative_error(r.quality.area, polygon_area(pent)) < 1e-9);
}

TEST_CASE("forced mapping: prescribed nodes on one side fix the count of the opposite side", "[quadmesh]") {
  QuadMeshInput in = make_polygon_input({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, {}, 0.5);
  std::vector<Vec2> graded;
  for (int k = 1; k < 20; ++k) graded.push_back({4.0 * std::pow(k / 20.0, 1.5), 0.0});
  in.curves[0].mode = CurveMode::kNodes;
  in.curves[0].nodes = graded;
  in.curves[1].mode = CurveMode::kIntervals;
  in.curves[1].intervals = 3;
  in.regions[0].corners = {0, 1, 2, 3};
  QuadMeshResult r = mesh_quad_regions(in);
  CHECK(r.regions[0].method == "mapped");
  CHECK(r.curve_counts[2] == 20);  // target 8 from the size: the hard constraint wins
  CHECK(r.curve_counts[3] == 3);
  for (std::size_t k = 0; k < graded.size(); ++k) CHECK(r.mesh.nodes[r.curve_nodes[0][k + 1]] == graded[k]);
  check_grid(r, 0, 20, 3);
  CHECK(r.quality.inverted == 0);
  // A side of two curves opposite a prescribed one: the sum is what matches.
  QuadMeshInput p = make_polygon_input({{0, 0}, {2, 0}, {4, 0}, {4, 1}, {0, 1}}, {}, 0.25);
  p.curves[0].mode = CurveMode::kIntervals;
  p.curves[0].intervals = 5;  // the bottom's left half, coarser than the size
  p.curves[3].mode = CurveMode::kIntervals;
  p.curves[3].intervals = 13;  // the top
  p.regions[0].corners = {0, 2, 3, 4};
  QuadMeshResult q = mesh_quad_regions(p);
  CHECK(q.regions[0].method == "mapped");
  CHECK(q.curve_counts[0] + q.curve_counts[1] == 13);
  CHECK(q.curve_counts[1] == 8);
  CHECK(q.quality.inverted == 0);
}

TEST_CASE("forced mapping: stacked regions share their linking sides and propagate counts", "[quadmesh]") {
  // A swept column in (r, z): three segments stacked in z, the middle one a skewed
  // transition band; bottom nodes graded and prescribed.
  QuadMeshInput in;
  in.size = 0.1;
  in.points = {{0, 0}, {1, 0}, {0, 1}, {1.2, 1}, {0, 1.5}, {1.2, 1.7}, {0, 3}, {1, 3}};
  auto curve = [&](int a, int b, const std::string& name) {
    Curve c;
    c.start = a;
    c.end = b;
    c.name = name;
    in.curves.push_back(c);
    return static_cast<int>(in.curves.size() - 1);
  };
  std::vector<int> h, l, rr;
  for (int k = 0; k < 4; ++k) h.push_back(curve(2 * k, 2 * k + 1, "h" + std::to_string(k)));
  for (int k = 0; k < 3; ++k) l.push_back(curve(2 * k, 2 * k + 2, "l" + std::to_string(k)));
  for (int k = 0; k < 3; ++k) rr.push_back(curve(2 * k + 1, 2 * k + 3, "r" + std::to_string(k)));
  in.curves[static_cast<std::size_t>(h[0])].mode = CurveMode::kNodes;
  in.curves[static_cast<std::size_t>(h[0])].nodes = {{0.05, 0}, {0.12, 0}, {0.22, 0}, {0.36, 0}, {0.55, 0}, {0.77, 0}};
  in.curves[static_cast<std::size_t>(l[1])].mode = CurveMode::kIntervals;
  in.curves[static_cast<std::size_t>(l[1])].intervals = 3;
  for (int k = 0; k < 3; ++k) {
    Region rg;
    rg.label = 10 + k;
    rg.loops = {{{h[static_cast<std::size_t>(k)], false}, {rr[static_cast<std::size_t>(k)], false},
                 {h[static_cast<std::size_t>(k + 1)], true}, {l[static_cast<std::size_t>(k)], true}}};
    rg.corners = {2 * k, 2 * k + 1, 2 * k + 3, 2 * k + 2};
    in.regions.push_back(rg);
  }
  QuadMeshResult r = mesh_quad_regions(in);
  for (int k = 0; k < 4; ++k) CHECK(r.curve_counts[static_cast<std::size_t>(h[static_cast<std::size_t>(k)])] == 7);
  CHECK(r.curve_counts[static_cast<std::size_t>(rr[1])] == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(r.regions[static_cast<std::size_t>(k)].method == "mapped");
    CHECK(r.curve_counts[static_cast<std::size_t>(l[static_cast<std::size_t>(k)])] ==
          r.curve_counts[static_cast<std::size_t>(rr[static_cast<std::size_t>(k)])]);
    check_grid(r, 10 + k, 7, r.curve_counts[static_cast<std::size_t>(l[static_cast<std::size_t>(k)])]);
  }
  CHECK(r.quality.inverted == 0);
  // The interfaces are one set of nodes used by both neighbours.
  std::map<int, std::set<std::uint32_t>> used;
  for (std::size_t q = 0; q < r.mesh.quad_count(); ++q)
    for (auto v : r.mesh.quads[q]) used[r.mesh.region_ids[q]].insert(v);
  for (int k = 1; k < 3; ++k)
    for (auto v : r.curve_nodes[static_cast<std::size_t>(h[static_cast<std::size_t>(k)])]) {
      CHECK(used[10 + k - 1].count(v) == 1);
      CHECK(used[10 + k].count(v) == 1);
    }
  std::set<std::pair<double, double>> coords;
  for (const Vec2& p : r.mesh.nodes) coords.insert({p.x, p.y});
  CHECK(coords.size() == r.mesh.node_count());
  // The graded bottom spacing is carried to every interface in normalised form
  // (transfinite map): the i-th node of h1 sits at the i-th normalised parameter.
  const auto& b = r.curve_nodes[static_cast<std::size_t>(h[0])];
  CHECK(r.mesh.nodes[b[3]] == Vec2{0.22, 0});
}

TEST_CASE("forced mapping: an infeasible opposite pair names the curves", "[quadmesh]") {
  QuadMeshInput in = make_polygon_input({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, {}, 0.25);
  const char* names[] = {"bottom", "right", "top", "left"};
  for (int c = 0; c < 4; ++c) in.curves[static_cast<std::size_t>(c)].name = names[c];
  in.curves[0].mode = in.curves[2].mode = CurveMode::kIntervals;
  in.curves[0].intervals = 4;
  in.curves[2].intervals = 5;
  in.regions[0].name = "column segment 3";
  in.regions[0].corners = {0, 1, 2, 3};
  try {
    mesh_quad_regions(in);
    FAIL("expected a GeometryError");
  } catch (const GeometryError& e) {
    const std::string m = e.what();
    CHECK(m.find("infeasible") != std::string::npos);
    CHECK(m.find("column segment 3: mapped opposite sides bottom = top") != std::string::npos);
    CHECK(m.find("bottom") != std::string::npos);
    CHECK(m.find("top") != std::string::npos);
    CHECK(m.find("left") == std::string::npos);
    CHECK(m.find("right") == std::string::npos);
  }
  // Without forced corners the same counts are a soft violation: meshed free instead.
  in.regions[0].corners.clear();
  QuadMeshResult r = mesh_quad_regions(in);
  CHECK(r.regions[0].method == "free");
}

TEST_CASE("forced mapping: an inverting map is an error naming the region, not a fallback", "[quadmesh]") {
  // An L with its reflex corner inside side 2: the transfinite map folds.
  QuadMeshInput in = make_polygon_input({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}, {}, 0.25);
  in.regions[0].name = "band 7";
  in.regions[0].corners = {0, 1, 2, 5};
  CHECK_THROWS_AS(mesh_quad_regions(in), GeometryError);
  CHECK_THROWS_WITH(mesh_quad_regions(in), Catch::Contains("band 7") && Catch::Contains("forced mapping"));
  // It is a QuadRegionError carrying the region's label (mesh_emr leaves that cell out by it).
  in.regions[0].label = 41;
  try {
    mesh_quad_regions(in);
    FAIL("expected a QuadRegionError");
  } catch (const QuadRegionError& e) {
    CHECK(e.region_label() == 41);
  }
  // An infeasible count (no region at fault) is a plain GeometryError, not a region's.
  QuadMeshInput bad = make_polygon_input({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, {}, 0.25);
  bad.curves[0].mode = bad.curves[2].mode = CurveMode::kIntervals;
  bad.curves[0].intervals = 4;
  bad.curves[2].intervals = 5;
  bad.regions[0].corners = {0, 1, 2, 3};
  CHECK_THROWS_AS(mesh_quad_regions(bad), GeometryError);
  bool region_error = false;
  try {
    mesh_quad_regions(bad);
  } catch (const QuadRegionError&) {
    region_error = true;
  } catch (const GeometryError&) {
  }
  CHECK_FALSE(region_error);
}

TEST_CASE("forced mapping: malformed corners are input errors", "[quadmesh]") {
  QuadMeshInput in = make_polygon_input({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, {}, 0.25);
  in.regions[0].corners = {0, 1, 2};
  CHECK_THROWS_WITH(mesh_quad_regions(in), Catch::Contains("corners must list 4 points"));
  in.regions[0].corners = {0, 2, 1, 3};
  CHECK_THROWS_WITH(mesh_quad_regions(in), Catch::Contains("not in the order of the outer loop"));
  in.points.push_back({9, 9});
  in.regions[0].corners = {0, 1, 2, 4};
  CHECK_THROWS_WITH(mesh_quad_regions(in), Catch::Contains("corner point 4 is not a point where two curves"));
  QuadMeshInput h = make_polygon_input({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}, 0.25);
  h.regions[0].corners = {0, 1, 2, 3};
  CHECK_THROWS_WITH(mesh_quad_regions(h), Catch::Contains("needs a region with one loop"));
}
