#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "models/models.h"

namespace symhex::models {

TriangleMesh revolve_profile(const std::vector<Vec2>& profile, int segments) {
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
      const double t = 2 * M_PI * s / segments;
      ring[i].push_back(static_cast<std::uint32_t>(m.vertices.size()));
      m.vertices.push_back({p.x * std::cos(t), p.x * std::sin(t), p.y});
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

void write_obj(const std::string& path, const std::vector<Component>& components) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.precision(17);
  std::size_t base = 1;
  for (const Component& c : components) {
    out << "o " << c.name << "\n";
    for (const Vec3& v : c.mesh.vertices) out << "v " << v.x << " " << v.y << " " << v.z << "\n";
    for (const auto& t : c.mesh.triangles)
      out << "f " << t[0] + base << " " << t[1] + base << " " << t[2] + base << "\n";
    base += c.mesh.vertices.size();
  }
}

}  // namespace symhex::models
