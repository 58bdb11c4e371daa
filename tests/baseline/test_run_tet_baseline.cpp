// run_tet_baseline on procedural models: sizes, counts, volumes, errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <map>
#include <set>

#include "models/models.h"
#include "symhex/baseline/run_tet_baseline.h"
#include "symhex/core/error.h"

using namespace symhex;

namespace {

Assembly make_cylinder_assembly(double radius, double height, int segments) {
  Assembly a;
  a.components.push_back(
      {"cylinder", "", 0, models::revolve_profile({{0, 0}, {radius, 0}, {radius, height}, {0, height}}, segments)});
  return a;
}

// A closed axis-aligned box [lo, hi], outward triangles.
TriangleMesh make_box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

}  // namespace

TEST_CASE("switch string: p, q1.414, a = H^3/(6 sqrt 2), Q, optional Y", "[baseline]") {
  BaselineOptions o;
  const std::string s = make_tetgen_switches(o, 2.0);
  const double v = 8.0 / (6.0 * std::sqrt(2.0));
  CHECK(s.rfind("pq1.414a", 0) == 0);
  CHECK(s.back() == 'Q');
  const double parsed = std::stod(s.substr(8, s.size() - 9));
  CHECK(parsed == Approx(v).epsilon(1e-8));
  o.keep_boundary = true;
  CHECK(make_tetgen_switches(o, 2.0).back() == 'Y');
  CHECK_THROWS_AS(make_tetgen_switches(o, 0.0), UsageError);
  CHECK_THROWS_AS(make_tetgen_switches(o, -1.0), UsageError);
  CHECK_THROWS_AS(make_tetgen_switches(o, std::nan("")), UsageError);
}

TEST_CASE("default size is the assembly diagonal / 40", "[baseline]") {
  const Assembly a = make_cylinder_assembly(10, 20, 48);
  const double diagonal = a.bbox().diagonal();
  CHECK(default_baseline_size(a) == Approx(diagonal / 40));
  BaselineOptions o;
  o.default_size_divisor = 10;
  CHECK(default_baseline_size(a, o) == Approx(diagonal / 10));
  CHECK_THROWS_AS(default_baseline_size(Assembly{}), InputError);
}

TEST_CASE("revolved cylinder at two sizes: counts ~ (H1/H2)^3, edges ~ H, volume kept", "[baseline]") {
  REQUIRE(tet_baseline_available());
  const Assembly a = make_cylinder_assembly(10, 20, 48);
  const double input_volume = a.components[0].mesh.volume();
  BaselineOptions o;
  o.keep_tetrahedra = true;
  o.size_abs = 2.0;
  const BaselineResult coarse = run_tet_baseline(a, o);
  o.size_abs = 1.0;
  const BaselineResult fine = run_tet_baseline(a, o);

  for (const BaselineResult* r : {&coarse, &fine}) {
    INFO("H = " << r->size << ": " << r->tetrahedra << " tets, " << r->nodes << " nodes, mean edge "
                << r->mean_edge_length);
    REQUIRE(r->components.size() == 1);
    CHECK(r->components[0].name == "cylinder");
    CHECK(r->tetrahedra == r->components[0].tetrahedra);
    CHECK(r->mesh.tet_count() == r->tetrahedra);
    CHECK(r->mesh.node_count() == r->nodes);
    CHECK(r->mesh.component_ids.size() == r->tetrahedra);
    CHECK(r->mesh.component_names == std::vector<std::string>{"cylinder"});
    // The input points are all kept: nodes ≥ surface vertices.
    CHECK(r->nodes >= a.components[0].mesh.vertices.size());
    // A quality mesh under the volume bound of a regular tet of edge H has edges ~ H.
    CHECK(r->mean_edge_length > 0.4 * r->size);
    CHECK(r->mean_edge_length < 1.5 * r->size);
    // TetGen keeps the PLC: the tets fill exactly the input volume.
    CHECK(std::abs(r->volume - input_volume) <= 1e-6 * input_volume);
    CHECK(std::abs(r->input_volume - input_volume) <= 1e-12 * input_volume);
    // Every stored tet is positive (node order of tet_mesh.h).
    double volume = 0, min_volume = 1e300;
    for (std::size_t t = 0; t < r->mesh.tet_count(); ++t) {
      const double v = tet_volume(r->mesh, t);
      volume += v;
      min_volume = std::min(min_volume, v);
    }
    CHECK(min_volume > 0);
    CHECK(volume == Approx(input_volume).epsilon(1e-6));
    CHECK(r->seconds >= 0);
  }
  // Halving H multiplies the count by about 8; the surface keeps the ratio below that.
  const double ratio = static_cast<double>(fine.tetrahedra) / static_cast<double>(coarse.tetrahedra);
  INFO("count ratio " << ratio);
  CHECK(ratio > 8.0 / 3.0);
  CHECK(ratio < 8.0 * 2.0);
  CHECK(fine.mean_edge_length < coarse.mean_edge_length);
}

TEST_CASE("several components are meshed separately, sums and per-component figures", "[baseline]") {
  REQUIRE(tet_baseline_available());
  Assembly a;
  a.components.push_back({"inner", "", 0, models::revolve_profile({{0, 0}, {5, 0}, {5, 10}, {0, 10}}, 36)});
  a.components.push_back({"ring", "", 0, models::revolve_profile({{5, 0}, {8, 0}, {8, 10}, {5, 10}}, 36)});
  BaselineOptions o;
  o.size_abs = 1.5;
  o.keep_tetrahedra = true;
  std::vector<double> fractions;
  o.progress = [&](std::size_t, double f) { fractions.push_back(f); };
  const BaselineResult r = run_tet_baseline(a, o);
  REQUIRE(r.components.size() == 2);
  CHECK(r.components[0].name == "inner");
  CHECK(r.components[1].name == "ring");
  CHECK(r.tetrahedra == r.components[0].tetrahedra + r.components[1].tetrahedra);
  CHECK(r.nodes == r.components[0].nodes + r.components[1].nodes);
  CHECK(fractions == std::vector<double>{0.5, 1.0});
  std::set<std::int32_t> ids(r.mesh.component_ids.begin(), r.mesh.component_ids.end());
  CHECK(ids == std::set<std::int32_t>{0, 1});
  for (const auto& c : r.components) CHECK(std::abs(c.volume - c.input_volume) <= 1e-6 * c.input_volume);
  // The mean over all edges lies between the components' means.
  CHECK(r.mean_edge_length >= std::min(r.components[0].mean_edge_length, r.components[1].mean_edge_length));
  CHECK(r.mean_edge_length <= std::max(r.components[0].mean_edge_length, r.components[1].mean_edge_length));
}

// Faces of the tet mesh used by one tet only.
static std::size_t count_boundary_faces(const TetMesh& mesh) {
  std::map<std::array<std::uint32_t, 3>, int> uses;
  static constexpr int kFaces[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  for (const Tet& t : mesh.tets)
    for (const auto& f : kFaces) {
      std::array<std::uint32_t, 3> key{t[f[0]], t[f[1]], t[f[2]]};
      std::sort(key.begin(), key.end());
      ++uses[key];
    }
  std::size_t n = 0;
  for (const auto& [key, count] : uses) n += count == 1;
  return n;
}

TEST_CASE("keep_boundary (Y) keeps the input triangles as the boundary faces", "[baseline]") {
  REQUIRE(tet_baseline_available());
  const Assembly a = make_cylinder_assembly(10, 20, 48);
  const std::size_t input_triangles = a.components[0].mesh.triangles.size();
  BaselineOptions o;
  o.size_abs = 2.0;
  o.keep_tetrahedra = true;
  const BaselineResult refined = run_tet_baseline(a, o);
  o.keep_boundary = true;
  const BaselineResult kept = run_tet_baseline(a, o);
  CHECK(kept.switches.back() == 'Y');
  CHECK(count_boundary_faces(kept.mesh) == input_triangles);
  CHECK(count_boundary_faces(refined.mesh) > input_triangles);  // q splits the long side facets
  CHECK(std::abs(kept.volume - kept.input_volume) <= 1e-6 * kept.input_volume);
  // Y forbids Steiner points that encroach the (large) input facets: fewer tets, longer edges.
  CHECK(kept.tetrahedra < refined.tetrahedra);
}

TEST_CASE("a self-intersecting component: GeometryError naming it and TetGen's reason", "[baseline]") {
  REQUIRE(tet_baseline_available());
  // Two overlapping boxes as ONE surface: facets cross each other.
  TriangleMesh m = make_box({0, 0, 0}, {2, 2, 2});
  const TriangleMesh b = make_box({1, 1, 1}, {3, 3, 3});
  const auto offset = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  Assembly a;
  a.components.push_back({"good", "", 0, make_box({10, 0, 0}, {11, 1, 1})});
  a.components.push_back({"crossed", "crossed.obj", 1, m});
  BaselineOptions o;
  o.size_abs = 0.5;
  try {
    run_tet_baseline(a, o);
    FAIL("expected a GeometryError");
  } catch (const GeometryError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("component 'crossed' (crossed.obj)") != std::string::npos);
    CHECK(what.find("self-intersection") != std::string::npos);
    CHECK(what.find("TetGen code 3") != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
  }
}

TEST_CASE("bad sizes and empty inputs are rejected before TetGen runs", "[baseline]") {
  const Assembly a = make_cylinder_assembly(10, 20, 24);
  BaselineOptions o;
  o.size_abs = -1;
  CHECK_THROWS_AS(run_tet_baseline(a, o), UsageError);
  o.size_abs = std::nan("");
  CHECK_THROWS_AS(run_tet_baseline(a, o), UsageError);
  o.size_abs = 1;
  CHECK_THROWS_AS(run_tet_baseline(Assembly{}, o), InputError);
  Assembly empty_component;
  empty_component.components.push_back({"empty", "", 0, {}});
  CHECK_THROWS_AS(run_tet_baseline(empty_component, o), InputError);
}

TEST_CASE("a TetGen abort (flat input: exactinit assertion) becomes a GeometryError", "[baseline]") {
  REQUIRE(tet_baseline_available());
  // Four coplanar points: TetGen 1.5.0 aborts on `Assertion maxz > 0` in exactinit. It runs
  // in a forked child, so this process survives and reports it.
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  Assembly a;
  a.components.push_back({"flat", "", 0, flat});
  BaselineOptions o;
  o.size_abs = 0.3;
  try {
    run_tet_baseline(a, o);
    FAIL("expected a GeometryError");
  } catch (const GeometryError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("TetGen crashed on component 'flat'") != std::string::npos);
    CHECK(what.find("Assertion") != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
  }
}

TEST_CASE("non-finite coordinates and bad vertex indices are InputErrors", "[baseline]") {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  BaselineOptions o;
  o.size_abs = 0.3;
  Assembly bad_index;
  bad_index.components.push_back({"t", "", 0, m});
  bad_index.components[0].mesh.triangles[3][2] = 99;
  CHECK_THROWS_WITH(run_tet_baseline(bad_index, o),
                    Catch::Contains("component 't': triangle 3 references vertex 99, only 4 defined"));
  Assembly nan;
  nan.components.push_back({"t", "", 0, m});
  nan.components[0].mesh.vertices[3].z = std::nan("");
  CHECK_THROWS_AS(run_tet_baseline(nan, o), InputError);
  // The valid tetrahedron meshes, volume 1/6.
  Assembly good;
  good.components.push_back({"t", "", 0, m});
  CHECK(run_tet_baseline(good, o).volume == Approx(1.0 / 6.0).epsilon(1e-9));
}
