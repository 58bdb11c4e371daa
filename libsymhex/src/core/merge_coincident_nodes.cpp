#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "core/point_grid.h"
#include "symhex/core/hex_mesh.h"

namespace symhex {

std::size_t merge_coincident_nodes(HexMesh& mesh, double tolerance_abs) {
  const std::size_t n = mesh.nodes.size();
  if (n == 0) return 0;
  const double tol2 = tolerance_abs * tolerance_abs;
  detail::PointGrid grid(tolerance_abs, n);
  std::vector<std::uint32_t> rep(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    const Vec3& p = mesh.nodes[v];
    const std::uint32_t found =
        grid.find(p, [&](std::uint32_t u) { return squared_norm(mesh.nodes[u] - p) <= tol2; });
    rep[v] = found == detail::PointGrid::kNone ? v : found;
    if (found == detail::PointGrid::kNone) grid.insert(p, v);
  }
  std::vector<std::uint32_t> new_index(n, UINT32_MAX);
  std::vector<Vec3> kept;
  for (std::uint32_t v = 0; v < n; ++v)
    if (rep[v] == v) { new_index[v] = static_cast<std::uint32_t>(kept.size()); kept.push_back(mesh.nodes[v]); }
  for (Hex& h : mesh.hexes)
    for (auto& c : h) c = new_index[rep[c]];
  const std::size_t removed = n - kept.size();
  mesh.nodes = std::move(kept);
  return removed;
}

}  // namespace symhex
