#include <cmath>
#include <string>

#include "models/detail.h"
#include "models/models.h"
#include "symhex/core/error.h"

namespace symhex::models {

double division_angle(int s, int divisions, double phase) {
  // Kept in this evaluation order: it reproduces the original stack.obj bit for bit.
  return phase + 2 * M_PI * s / divisions;
}

Vec3 ring_point(double r, int s, int divisions, double z, double phase) {
  const double t = division_angle(s, divisions, phase);
  return {r * std::cos(t), r * std::sin(t), z};
}

double regular_polygon_area(double radius, int segments) {
  return 0.5 * segments * radius * radius * std::sin(2 * M_PI / segments);
}

double faceting_factor(int segments) { return segments * std::sin(2 * M_PI / segments) / (2 * M_PI); }

TriangleMesh revolve_profile(const std::vector<Vec2>& profile, int segments) {
  return revolve_profile(profile, segments, 0.0);
}

TriangleMesh revolve_profile(const std::vector<Vec2>& profile, int segments, double phase) {
  if (segments < 3) throw GeometryError("revolve_profile: need at least 3 segments, got " + std::to_string(segments));
  TriangleMesh m;
  const std::size_t n = profile.size();
  std::vector<std::vector<std::uint32_t>> ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = profile[i];
    if (p.x == 0) {
      ring[i].push_back(static_cast<std::uint32_t>(m.vertices.size()));
      m.vertices.push_back({0, 0, p.y});
      continue;
    }
    for (int s = 0; s < segments; ++s) {
      ring[i].push_back(static_cast<std::uint32_t>(m.vertices.size()));
      m.vertices.push_back(ring_point(p.x, s, segments, p.y, phase));
    }
  }
  auto at = [&](std::size_t i, int s) { return ring[i].size() == 1 ? ring[i][0] : ring[i][s % segments]; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (ring[i].size() == 1 && ring[j].size() == 1) continue;  // a segment on the axis
    for (int s = 0; s < segments; ++s) {
      // Profile counter-clockwise in (r, z) => outward normals with this winding.
      const std::uint32_t a = at(i, s), b = at(i, s + 1), c = at(j, s + 1), d = at(j, s);
      if (ring[i].size() == 1) m.triangles.push_back({a, c, d});
      else if (ring[j].size() == 1) m.triangles.push_back({a, b, c});
      else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
  }
  return m;
}

TriangleMesh revolve_profile_sector(const std::vector<Vec2>& profile, int divisions, int first, int count,
                                    double phase) {
  if (count < 1 || count >= divisions)
    throw GeometryError("revolve_profile_sector: count must be in [1, " + std::to_string(divisions) + "), got " +
                        std::to_string(count));
  TriangleMesh m;
  const std::size_t n = profile.size();
  std::vector<std::vector<std::uint32_t>> ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = profile[i];
    if (p.x == 0) {
      ring[i].push_back(static_cast<std::uint32_t>(m.vertices.size()));
      m.vertices.push_back({0, 0, p.y});
      continue;
    }
    for (int s = 0; s <= count; ++s) {
      ring[i].push_back(static_cast<std::uint32_t>(m.vertices.size()));
      m.vertices.push_back(ring_point(p.x, first + s, divisions, p.y, phase));
    }
  }
  auto at = [&](std::size_t i, int s) { return ring[i].size() == 1 ? ring[i][0] : ring[i][s]; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (ring[i].size() == 1 && ring[j].size() == 1) continue;
    for (int s = 0; s < count; ++s) {
      const std::uint32_t a = at(i, s), b = at(i, s + 1), c = at(j, s + 1), d = at(j, s);
      if (ring[i].size() == 1) m.triangles.push_back({a, c, d});
      else if (ring[j].size() == 1) m.triangles.push_back({a, b, c});
      else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
  }
  // Meridian caps: the (r, z) triangles are counter-clockwise, i.e. their normal is
  // e_r × e_z = −e_θ: outward at the start of the sector, reversed at its end.
  std::vector<Vec2> loop = profile;
  const bool ccw = detail::twice_signed_area(loop) > 0;
  if (!ccw) throw GeometryError("revolve_profile_sector: the profile must be counter-clockwise in (r, z)");
  for (const auto& t : detail::triangulate_region({loop}, {})) {
    m.triangles.push_back({at(t[0], 0), at(t[1], 0), at(t[2], 0)});
    m.triangles.push_back({at(t[0], count), at(t[2], count), at(t[1], count)});
  }
  return m;
}

TriangleMesh make_box(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Each face as a counter-clockwise quad seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
    m.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
  }
  return m;
}

TriangleMesh make_cylinder(double radius, double z0, double z1, int segments, double phase) {
  return revolve_profile({{0, z0}, {radius, z0}, {radius, z1}, {0, z1}}, segments, phase);
}

TriangleMesh make_annulus(double r_in, double r_out, double z0, double z1, int segments, double phase) {
  return revolve_profile({{r_in, z0}, {r_out, z0}, {r_out, z1}, {r_in, z1}}, segments, phase);
}

TriangleMesh make_annulus_sector(double r_in, double r_out, double z0, double z1, int divisions, int first,
                                 int count, double phase) {
  return revolve_profile_sector({{r_in, z0}, {r_out, z0}, {r_out, z1}, {r_in, z1}}, divisions, first, count, phase);
}

std::vector<Vec2> make_regular_polygon(Vec2 center, double radius, int segments, double phase) {
  std::vector<Vec2> p;
  p.reserve(segments);
  for (int s = 0; s < segments; ++s) {
    const double t = division_angle(s, segments, phase);
    p.push_back({center.x + radius * std::cos(t), center.y + radius * std::sin(t)});
  }
  return p;
}

TriangleMesh merge_meshes(const std::vector<TriangleMesh>& meshes) {
  TriangleMesh out;
  for (const TriangleMesh& m : meshes) {
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& t : m.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return out;
}

}  // namespace symhex::models
