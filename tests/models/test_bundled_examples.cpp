// The bundled examples written by the build into <build>/examples: valid solids, truth,
// sizes, determinism and exact (or deliberately different) contacts.
#include <catch2/catch.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "models/models.h"
#include "support/test_support.h"

using namespace symhex;
using namespace symhex::models;
namespace fs = std::filesystem;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

// An independent minimal OBJ reader (o groups, v, f with 1-based indices).
std::vector<Component> read_obj(const fs::path& path) {
  std::istringstream in(test::read_text(path));
  std::vector<Component> out;
  std::size_t base = 0, seen = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("o ", 0) == 0) {
      base = seen;
      out.push_back({line.substr(2), path.string(), 0, {}});
    } else if (line.rfind("v ", 0) == 0) {
      const char* p = line.c_str() + 2;
      char* end = nullptr;
      Vec3 v;
      for (int i = 0; i < 3; ++i) v[i] = std::strtod(p, &end), p = end;
      out.back().mesh.vertices.push_back(v);
      ++seen;
    } else if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      std::size_t a, b, c;
      f >> a >> b >> c;
      out.back().mesh.triangles.push_back({std::uint32_t(a - 1 - base), std::uint32_t(b - 1 - base),
                                           std::uint32_t(c - 1 - base)});
    }
  }
  return out;
}

const Component& find(const std::vector<Component>& cs, const std::string& name) {
  for (const Component& c : cs)
    if (c.name == name) return c;
  FAIL("no component " << name);
  return cs.front();
}

double radius(const Vec3& v) { return std::hypot(v.x, v.y); }
K::Point_3 P(const Vec3& v) { return {v.x, v.y, v.z}; }

// Every vertex of `a` with radius ≈ r (and z in [z0, z1]) lies exactly (exact predicate) on the
// plane of a triangle of `b` whose vertices all have radius ≈ r; returns how many were checked.
std::size_t check_on_facets(const TriangleMesh& a, const TriangleMesh& b, double r, double z0, double z1) {
  std::vector<std::array<std::uint32_t, 3>> facets;
  for (const auto& t : b.triangles)
    if (std::abs(radius(b.vertices[t[0]]) - r) < 1e-9 * r && std::abs(radius(b.vertices[t[1]]) - r) < 1e-9 * r &&
        std::abs(radius(b.vertices[t[2]]) - r) < 1e-9 * r)
      facets.push_back(t);
  REQUIRE(!facets.empty());
  std::size_t checked = 0;
  for (const Vec3& v : a.vertices) {
    if (std::abs(radius(v) - r) > 1e-9 * r || v.z < z0 || v.z > z1) continue;
    ++checked;
    bool on = false;
    const double th = std::atan2(v.y, v.x);
    for (const auto& t : facets) {
      // Only facets whose angular span holds the vertex (a facet plane extends everywhere).
      const double t0 = std::atan2(b.vertices[t[0]].y, b.vertices[t[0]].x);
      if (std::abs(std::remainder(th - t0, 2 * M_PI)) > 0.07) continue;
      if (CGAL::orientation(P(b.vertices[t[0]]), P(b.vertices[t[1]]), P(b.vertices[t[2]]), P(v)) == CGAL::COPLANAR) {
        on = true;
        break;
      }
    }
    INFO("vertex (" << v.x << ", " << v.y << ", " << v.z << ")");
    CHECK(on);
  }
  return checked;
}

// Largest dihedral angle (degrees) below 30° between adjacent triangles: the facet angle of
// curved faces.
double largest_smooth_dihedral(const TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> edge;
  double worst = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = m.triangles[t][i], b = m.triangles[t][(i + 1) % 3];
      const auto it = edge.find({b, a});
      if (it == edge.end()) {
        edge[{a, b}] = t;
        continue;
      }
      const Vec3 n1 = m.triangle_normal(t), n2 = m.triangle_normal(it->second);
      const double c = dot(n1, n2) / (norm(n1) * norm(n2));
      const double deg = std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / M_PI;
      if (deg < 30) worst = std::max(worst, deg);
    }
  return worst;
}

}  // namespace

TEST_CASE("bundled examples: files match the builders, valid solids, the stated volumes", "[models]") {
  for (const ExampleInfo& e : bundled_examples()) {
    INFO(e.file);
    const fs::path path = test::bundled_example(e.file);
    CHECK(fs::file_size(path) < 5u * 1024 * 1024);
    const std::vector<Component> file = read_obj(path);
    const std::vector<Component> built = build_example(e.file);
    REQUIRE(file.size() == e.components.size());
    REQUIRE(built.size() == e.components.size());
    for (std::size_t i = 0; i < file.size(); ++i) {
      const ComponentTruth& truth = e.components[i];
      INFO("component " << truth.name);
      CHECK(file[i].name == truth.name);
      // Shortest round-trip form is exact, and the booleans do not depend on the process history.
      const bool same_vertices = file[i].mesh.vertices == built[i].mesh.vertices;
      const bool same_triangles = file[i].mesh.triangles == built[i].mesh.triangles;
      CHECK(same_vertices);
      CHECK(same_triangles);
      const SolidCheck c = inspect_solid(file[i].mesh);
      INFO(c.problem);
      CHECK(c.valid());
      if (std::isfinite(truth.faceted_volume))
        CHECK(std::abs(c.volume - truth.faceted_volume) <= 1e-9 * truth.faceted_volume);
      if (std::isfinite(truth.smooth_volume))
        CHECK(std::abs(c.volume - truth.smooth_volume) <= 1e-3 * truth.smooth_volume);
      CHECK(largest_smooth_dihedral(file[i].mesh) <= 2.0 + 1e-6);
      // No slivers: the booleans' cut points stay away from facet edges.
      double smallest = 1e300, largest = 0;
      for (std::size_t t = 0; t < file[i].mesh.triangles.size(); ++t) {
        const double a = norm(file[i].mesh.triangle_normal(t));
        smallest = std::min(smallest, a);
        largest = std::max(largest, a);
      }
      CHECK(smallest > 1e-9 * largest);
      CHECK(truth.order >= 0);
    }
  }
}

TEST_CASE("bundled examples: stated orders", "[models]") {
  std::map<std::string, int> orders;
  for (const ExampleInfo& e : bundled_examples())
    for (const ComponentTruth& c : e.components) orders[e.file + ":" + c.name] = c.order;
  CHECK(orders["hub_casing.obj:hub"] == 10);
  CHECK(orders["hub_casing.obj:casing"] == 0);
  CHECK(orders["discs_c10_c4.obj:disc_c10"] == 10);
  CHECK(orders["discs_c10_c4.obj:disc_c4"] == 4);
  CHECK(orders["flange.obj:flange"] == 8);
  CHECK(orders["stack.obj:shaft"] == 0);
  CHECK(orders["stack.obj:sleeve"] == 0);
  CHECK(orders["stack.obj:disc"] == 0);
  CHECK(orders["engine5.obj:slotted_disc"] == 20);
  CHECK(orders["engine5.obj:casing"] == 6);
  CHECK(orders["engine5.obj:flange_ring"] == 12);
}

TEST_CASE("bundled examples: the generator is deterministic and fast", "[models]") {
  const fs::path gen = test::binary_dir() / "bin" / "symhex-make-examples";
  const fs::path a = test::fresh_dir("models_gen_a"), b = test::fresh_dir("models_gen_b");
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(test::run_command("'" + gen.string() + "' '" + a.string() + "'").exit_code == 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(test::run_command("'" + gen.string() + "' '" + b.string() + "'").exit_code == 0);
  WARN("generator: " << seconds << " s");
  const std::vector<std::string> names = test::list_dir(a);
  CHECK(names == test::list_dir(b));
  CHECK(names.size() == bundled_examples().size());
  for (const std::string& n : names) {
    INFO(n);
    const bool same_twice = test::read_text(a / n) == test::read_text(b / n);
    CHECK(same_twice);
    const bool same_as_build = test::read_text(a / n) == test::read_text(test::bundled_example(n));
    CHECK(same_as_build);
  }
}

TEST_CASE("hub_casing: pad tips lie exactly on the casing bore facets", "[models]") {
  const auto cs = read_obj(test::bundled_example("hub_casing.obj"));
  const TriangleMesh &hub = find(cs, "hub").mesh, &casing = find(cs, "casing").mesh;
  // 10 pads × (9 division lines × 2 outer z levels + the pocket rim) vertices on r = 50.
  const std::size_t n = check_on_facets(hub, casing, 50, 0, 30);
  CHECK(n == 10 * (9 * 4));
  // Each pad's contact face has an inner loop: the pocket's rim at r = 50 and z 11, 19.
  std::size_t pocket_rim = 0;
  for (const Vec3& v : hub.vertices)
    if (std::abs(radius(v) - 50) < 1e-9 && (v.z == 11 || v.z == 19)) ++pocket_rim;
  CHECK(pocket_rim == 10 * 9 * 2);
}

TEST_CASE("discs_c10_c4: the shared plane is one triangulation on both sides", "[models]") {
  const auto cs = read_obj(test::bundled_example("discs_c10_c4.obj"));
  const TriangleMesh &a = find(cs, "disc_c10").mesh, &b = find(cs, "disc_c4").mesh;
  auto cap = [](const TriangleMesh& m) {
    std::set<std::array<std::array<double, 2>, 3>> tris;
    for (const auto& t : m.triangles) {
      if (m.vertices[t[0]].z != 15 || m.vertices[t[1]].z != 15 || m.vertices[t[2]].z != 15) continue;
      std::array<std::array<double, 2>, 3> k;
      for (int i = 0; i < 3; ++i) k[i] = {m.vertices[t[i]].x, m.vertices[t[i]].y};
      std::sort(k.begin(), k.end());
      tris.insert(k);
    }
    return tris;
  };
  const auto ta = cap(a), tb = cap(b);
  auto inside_hole = [](const std::array<std::array<double, 2>, 3>& t, double pitch, double r, int n, double ph) {
    const double cx = (t[0][0] + t[1][0] + t[2][0]) / 3, cy = (t[0][1] + t[1][1] + t[2][1]) / 3;
    for (int j = 0; j < n; ++j) {
      const double th = ph + 2 * M_PI * j / n;
      if (std::hypot(cx - pitch * std::cos(th), cy - pitch * std::sin(th)) < r) return true;
    }
    return false;
  };
  std::size_t shared = 0, a_only = 0;
  for (const auto& t : ta) {
    if (tb.count(t)) ++shared;
    else {
      CHECK(inside_hole(t, 45, 6, 4, M_PI / 4));  // a's top is solid under b's holes
      ++a_only;
    }
  }
  for (const auto& t : tb)
    if (!ta.count(t)) CHECK(inside_hole(t, 60, 5, 10, 0));
  CHECK(shared > 1000);
  CHECK(a_only > 0);
}

TEST_CASE("stack: sleeve and disc lie exactly on their neighbours' facets", "[models]") {
  const auto cs = read_obj(test::bundled_example("stack.obj"));
  CHECK(check_on_facets(find(cs, "sleeve").mesh, find(cs, "shaft").mesh, 10, 0, 100) == 2 * 180);
  CHECK(check_on_facets(find(cs, "disc").mesh, find(cs, "sleeve").mesh, 16, 0, 100) == 2 * 180);
}

TEST_CASE("engine5: exact rotor contacts, a differently tessellated casing/flange ring contact", "[models]") {
  const auto cs = read_obj(test::bundled_example("engine5.obj"));
  const TriangleMesh &shaft = find(cs, "shaft").mesh, &spacer = find(cs, "spacer").mesh,
                     &disc = find(cs, "slotted_disc").mesh, &casing = find(cs, "casing").mesh,
                     &ring = find(cs, "flange_ring").mesh;
  CHECK(check_on_facets(spacer, shaft, 20, 0, 160) == 2 * 180);
  CHECK(check_on_facets(disc, shaft, 20, 0, 160) == 2 * 180);
  // spacer top (z = 60) and the disc bottom share the rings r = 20 and r = 35.
  std::set<std::array<double, 3>> disc_bottom;
  for (const Vec3& v : disc.vertices)
    if (v.z == 60) disc_bottom.insert({v.x, v.y, v.z});
  std::size_t on = 0;
  for (const Vec3& v : spacer.vertices)
    if (v.z == 60) on += disc_bottom.count({v.x, v.y, v.z});
  CHECK(on == 2 * 180);
  // The casing has no closed-form volume: the 6 ports remove about 6 · π 8² · 10 from the ring.
  const double ring_volume = (regular_polygon_area(110, 180) - regular_polygon_area(100, 180)) * 120;
  const double removed = ring_volume - casing.volume();
  CHECK(removed / (6 * M_PI * 64 * 10) == Approx(1).epsilon(0.02));
  // casing top (z = 140) against the flange ring bottom: 180-gons against 240-gons.
  std::set<std::array<double, 2>> casing_inner, ring_inner;
  for (const Vec3& v : casing.vertices)
    if (v.z == 140 && std::abs(radius(v) - 100) < 1e-9) casing_inner.insert({v.x, v.y});
  for (const Vec3& v : ring.vertices)
    if (v.z == 140 && std::abs(radius(v) - 100) < 1e-9) ring_inner.insert({v.x, v.y});
  CHECK(casing_inner.size() == 180);
  CHECK(ring_inner.size() == 240);
  std::size_t common = 0;
  for (const auto& p : ring_inner) common += casing_inner.count(p);
  CHECK(common < 180);  // only the directions common to both divisions (every 6°) can coincide
}
