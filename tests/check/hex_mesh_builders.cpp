#include "hex_mesh_builders.h"

#include <cmath>

namespace symhex::test {

HexMesh make_block_mesh(int nx, int ny, int nz, const Vec3& lo, const Vec3& hi) {
  HexMesh m;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.nodes.push_back({lo.x + (hi.x - lo.x) * i / nx, lo.y + (hi.y - lo.y) * j / ny, lo.z + (hi.z - lo.z) * k / nz});
  auto id = [&](int i, int j, int k) { return static_cast<std::uint32_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                           id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return m;
}

HexMesh make_ring_mesh(int nr, int nt, int nz, double r0, double r1, double height) {
  const double kPi = std::acos(-1.0);
  HexMesh m;
  for (int k = 0; k <= nz; ++k)
    for (int t = 0; t < nt; ++t)
      for (int i = 0; i <= nr; ++i) {
        const double r = r0 + (r1 - r0) * i / nr, th = 2 * kPi * t / nt;
        m.nodes.push_back({r * std::cos(th), r * std::sin(th), height * k / nz});
      }
  auto id = [&](int i, int t, int k) { return static_cast<std::uint32_t>(i + (nr + 1) * ((t % nt) + nt * k)); };
  // (r, θ, z) is right-handed, so u = r, v = θ, w = z gives positive hexes.
  for (int k = 0; k < nz; ++k)
    for (int t = 0; t < nt; ++t)
      for (int i = 0; i < nr; ++i)
        m.hexes.push_back({id(i, t, k), id(i + 1, t, k), id(i + 1, t + 1, k), id(i, t + 1, k), id(i, t, k + 1),
                           id(i + 1, t, k + 1), id(i + 1, t + 1, k + 1), id(i, t + 1, k + 1)});
  return m;
}

void append_mesh(HexMesh& a, const HexMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.nodes.size());
  const bool ids = a.component_ids.size() == a.hexes.size() && b.component_ids.size() == b.hexes.size();
  a.nodes.insert(a.nodes.end(), b.nodes.begin(), b.nodes.end());
  for (Hex h : b.hexes) {
    for (auto& v : h) v += base;
    a.hexes.push_back(h);
  }
  if (ids) a.component_ids.insert(a.component_ids.end(), b.component_ids.begin(), b.component_ids.end());
  else a.component_ids.clear();
}

std::array<Vec3, 8> make_twisted_hex(double angle_rad) {
  std::array<Vec3, 8> c;
  const double u[8] = {0, 1, 1, 0, 0, 1, 1, 0}, v[8] = {0, 0, 1, 1, 0, 0, 1, 1}, w[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  for (int k = 0; k < 8; ++k) {
    // Twist the top about the box's vertical centre line, then lift one corner to warp faces.
    const double a = angle_rad * w[k];
    const double x = u[k] - 0.5, y = v[k] - 0.5;
    c[k] = {0.5 + x * std::cos(a) - y * std::sin(a), 0.5 + x * std::sin(a) + y * std::cos(a), w[k] + 0.15 * u[k] * v[k]};
  }
  return c;
}

}  // namespace symhex::test
