#include "symhex/sweep/revolve_quad_mesh.h"

#include <cmath>
#include <vector>

#include "symhex/core/error.h"

namespace symhex {

std::uint32_t revolve_quad_mesh(const QuadMesh& profile, int M, const Axis& axis, HexMesh& mesh, std::int32_t cell_id) {
  if (M < 3) throw GeometryError("revolve: at least 3 angle divisions are needed, got " + std::to_string(M));
  const std::size_t n2 = profile.nodes.size(), nq = profile.quads.size();
  for (std::size_t i = 0; i < n2; ++i)
    if (!(profile.nodes[i].x > 0))
      throw GeometryError("revolve: profile node " + std::to_string(i) + " lies on or across the axis (r = " +
                          std::to_string(profile.nodes[i].x) + "); such regions need a core cell");
  if ((mesh.nodes.size() + n2 * M) > UINT32_MAX) throw GeometryError("revolve: more than 2^32 nodes");
  const CylindricalFrame frame(axis);
  const auto first = static_cast<std::uint32_t>(mesh.nodes.size());
  std::vector<double> cs(M), sn(M);
  for (int j = 0; j < M; ++j) {
    cs[j] = std::cos(2 * M_PI * j / M);
    sn[j] = std::sin(2 * M_PI * j / M);
  }
  // reserve + push_back: every byte is written once (resize would zero-fill first, and
  // the revolve is bound by memory bandwidth).
  mesh.nodes.reserve(first + n2 * M);
  const Vec3 ex = frame.e_x(), ey = frame.e_y();
  for (std::size_t i = 0; i < n2; ++i) {
    const Vec2 p = profile.nodes[i];
    const Vec3 base = axis.point + axis.direction * p.y;
    const Vec3 ux = ex * p.x, uy = ey * p.x;
    for (int j = 0; j < M; ++j) mesh.nodes.push_back(base + ux * cs[j] + uy * sn[j]);
  }
  const std::size_t h0 = mesh.hexes.size();
  mesh.hexes.reserve(h0 + nq * M);
  mesh.component_ids.reserve(h0 + nq * M);
  mesh.cell_ids.resize(h0 + nq * M, cell_id);
  mesh.kind_ids.resize(h0 + nq * M, static_cast<std::int32_t>(CellKind::kRevolve));
  const std::uint32_t m = static_cast<std::uint32_t>(M);
  for (std::size_t q = 0; q < nq; ++q) {
    const Quad& Q = profile.quads[q];
    // Reversed so that (p1 - p0) x (p3 - p0) points along +θ, towards the next angle.
    const std::uint32_t a = first + Q[0] * m, b = first + Q[3] * m, c = first + Q[2] * m, d = first + Q[1] * m;
    const std::int32_t label = profile.region_ids.empty() ? 0 : profile.region_ids[q];
    for (std::uint32_t j = 0; j < m; ++j) {
      const std::uint32_t j1 = j + 1 == m ? 0 : j + 1;
      mesh.hexes.push_back({a + j, b + j, c + j, d + j, a + j1, b + j1, c + j1, d + j1});
      mesh.component_ids.push_back(label);
    }
  }
  return first;
}

}  // namespace symhex
