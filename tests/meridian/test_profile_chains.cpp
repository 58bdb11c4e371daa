// Profile chains of faceted surfaces of revolution: one monotone chain along the meridian.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "meridian/profile_chains.h"
#include "symhex/meridian/meridian_arrangement.h"
#include "support/test_support.h"
#include "symhex/classify/classify_assembly.h"
#include "symhex/io/read_assembly.h"
#include "symhex/meridian/make_meridian_inputs.h"

using namespace symhex;

namespace {

/// Direction reversals along a chain: consecutive segments turning by more than 150°.
int count_reversals(const std::vector<Vec2>& p) {
  int n = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    const double la = norm(a), lb = norm(b);
    if (la > 0 && lb > 0 && dot(a, b) < -std::cos(M_PI / 6) * la * lb) ++n;
  }
  return n;
}

struct ChainStats {
  std::size_t chains = 0, largest = 0, points = 0;
  int reversals = 0;
};

ChainStats chain_stats(const Assembly& a, const ClassifyResult& cls) {
  const auto inputs = make_meridian_inputs(cls);
  const Tolerance tol(a.bbox());
  const CylindricalFrame frame(cls.axis);
  ChainStats s;
  for (std::size_t c = 0; c < a.components.size(); ++c) {
    const auto chains = detail::extract_profile_chains(a.components[c].mesh, static_cast<std::int32_t>(c), frame, inputs[c], tol, 1.0);
    for (const auto& ch : chains) {
      ++s.chains;
      s.points += ch.points.size();
      s.largest = std::max(s.largest, ch.points.size());
      s.reversals += count_reversals(ch.points);
      if (std::getenv("SYMHEX_CHAIN_VERBOSE"))
        std::printf("  component %zu face %d: %zu points, %d reversals, tol %g, from (%g, %g) to (%g, %g)\n", c, ch.face,
                    ch.points.size(), count_reversals(ch.points), ch.tolerance_abs, ch.points.front().x, ch.points.front().y,
                    ch.points.back().x, ch.points.back().y);
      if (std::getenv("SYMHEX_CHAIN_DUMP") && std::atoi(std::getenv("SYMHEX_CHAIN_DUMP")) == ch.face)
        for (const Vec2& q : ch.points) std::printf("    %.6g %.6g\n", q.x, q.y);
    }
  }
  return s;
}

/// A geodesic sphere about the origin (an icosahedron with a vertex on +z, each triangle split
/// into 4 `levels` times, vertices pushed onto the sphere): unstructured with respect to the z axis,
/// like a tessellator's sphere, with a vertex at each pole.
TriangleMesh make_geodesic_sphere(double radius, int levels) {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v{{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
                      {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> t{{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                              {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                              {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  // Rotate vertex 5 = (0, 1, φ) onto +z (a rotation about x).
  const double a = std::atan2(1.0, phi);
  for (Vec3& p : v) {
    const double y = p.y * std::cos(a) - p.z * std::sin(a), z = p.y * std::sin(a) + p.z * std::cos(a);
    p = Vec3{p.x, y, z} * (1.0 / norm(p));
  }
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
      const auto key = std::minmax(i, j);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3 m = (v[i] + v[j]) * 0.5;
      v.push_back(m * (1.0 / norm(m)));
      return mid[key] = static_cast<std::uint32_t>(v.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& tr : t) {
      const std::uint32_t ab = midpoint(tr[0], tr[1]), bc = midpoint(tr[1], tr[2]), ca = midpoint(tr[2], tr[0]);
      next.push_back({tr[0], ab, ca});
      next.push_back({tr[1], bc, ab});
      next.push_back({tr[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    t = next;
  }
  TriangleMesh m;
  for (const Vec3& p : v) m.vertices.push_back(p * radius);
  m.triangles = t;
  return m;
}

}  // namespace

TEST_CASE("a geodesic sphere's meridian is one monotone chain of O(facets along the meridian) points", "[meridian]") {
  const double R = 10;
  // Its vertices off the sphere by up to ±0.002 R (the poles kept), as where the axis is found
  // only within its tolerance (Ball_02, laufrad): the images fill a band around the meridian
  // wider than the chain's local tolerance, and the vertices ordered by their distance from the
  // pole zigzag across it.
  TriangleMesh sphere = make_geodesic_sphere(R, 4);  // 5,120 triangles
  std::uint32_t seed = 12345;
  for (Vec3& v : sphere.vertices) {
    seed = seed * 1664525u + 1013904223u;
    const double u = (seed >> 8) / double(1u << 24) * 2 - 1;
    if (std::hypot(v.x, v.y) > 1e-9 * R) v = v * (1 + 0.002 * u);
  }
  REQUIRE(sphere.volume() > 0);
  Assembly a;
  a.components.push_back(Component{"sphere", "", 0, sphere});
  const MeridianComponentInput in = make_revolution_input(sphere);
  const Tolerance tol(a.bbox());
  const auto chains = detail::extract_profile_chains(sphere, 0, CylindricalFrame(Axis{}), in, tol, 1.0);
  REQUIRE(chains.size() == 1);
  const auto& p = chains[0].points;
  // Edges of the level-4 sphere are about 0.069 R: about 46 facets along a half meridian.
  const double edge = norm(sphere.vertices[sphere.triangles[0][0]] - sphere.vertices[sphere.triangles[0][1]]);
  const double along = M_PI * R / edge;
  INFO(p.size() << " chain points, " << along << " facets along the meridian");
  CHECK(p.size() >= 8);
  CHECK(p.size() <= 2 * along + 4);
  CHECK(count_reversals(p) == 0);
  // From pole to pole, monotone in z, every point on the sphere's meridian within the chord sagitta.
  CHECK(p.front().x == 0);
  CHECK(p.back().x == 0);
  CHECK(std::abs(std::abs(p.front().y) - R) < 1e-9 * R);
  for (std::size_t i = 1; i < p.size(); ++i) CHECK((p[i].y - p[i - 1].y) * (p.back().y - p.front().y) > 0);
  for (const Vec2& q : p) CHECK(std::abs(norm(q) - R) < 0.01 * R);
  // The whole meridian stage: one region, the half disc's area within 1 %.
  const auto t0 = std::chrono::steady_clock::now();
  const MeridianArrangement m = build_meridian_arrangement(a, Axis{}, {in});
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10);
  REQUIRE(m.regions.size() == 1);
  CHECK(std::abs(m.regions[0].area) == Approx(M_PI * R * R / 2).epsilon(0.01));
  CHECK(m.vertices.size() <= 2 * along + 4);
}

TEST_CASE("occt_ball_socket: the ball's sphere face is a short monotone chain and the meridian stage takes seconds", "[meridian][real]") {
  const Assembly a = read_assembly({test::shared_data("occt_ball_socket/Ball_assembly.obj").string()});
  const ClassifyResult cls = classify_assembly(a, std::nullopt, {}, {});
  const ChainStats s = chain_stats(a, cls);
  // Before: Ball_02's sphere face gave an 11,857-point chain with 8,946 reversals (6 min in the
  // meridian stage). Each chain now has at most a few dozen points.
  CHECK(s.largest <= 60);
  CHECK(s.points <= 200);
  const auto t0 = std::chrono::steady_clock::now();
  const MeridianArrangement m = build_meridian_arrangement(a, cls.axis, make_meridian_inputs(cls));
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("occt_ball_socket meridian: %zu vertices, %zu regions, %.1f s\n", m.vertices.size(), m.regions.size(), sec);
  CHECK(m.vertices.size() < 20000);
  CHECK(sec < 60);
}

// Diagnostic: SYMHEX_CHAIN_MODEL=<file under ../shared/data> prints the chain statistics.
TEST_CASE("diagnostic: profile chain statistics of a shared model", "[.][diag]") {
  const char* m = std::getenv("SYMHEX_CHAIN_MODEL");
  if (!m) return;
  const Assembly a = read_assembly({test::shared_data(m).string()});
  const ClassifyResult cls = classify_assembly(a, std::nullopt, {}, {});
  const auto t0 = std::chrono::steady_clock::now();
  const ChainStats s = chain_stats(a, cls);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: %zu chains, %zu points, largest %zu, reversals %d, %.2f s\n", m, s.chains, s.points, s.largest, s.reversals, sec);
}
