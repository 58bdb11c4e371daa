#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "symhex/core/hex_mesh.h"

namespace symhex {

namespace {
struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey& o) const { return i == o.i && j == o.j && k == o.k; }
};
struct CellKeyHash {
  std::size_t operator()(const CellKey& c) const {
    std::uint64_t h = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(c.k) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};
}  // namespace

std::size_t merge_coincident_nodes(HexMesh& mesh, double tolerance_abs) {
  const std::size_t n = mesh.nodes.size();
  if (n == 0) return 0;
  const double cell = tolerance_abs > 0 ? 2.0 * tolerance_abs : 1e-300;
  const double tol2 = tolerance_abs * tolerance_abs;
  auto key_of = [&](const Vec3& p) {
    return CellKey{static_cast<std::int64_t>(std::floor(p.x / cell)),
                   static_cast<std::int64_t>(std::floor(p.y / cell)),
                   static_cast<std::int64_t>(std::floor(p.z / cell))};
  };
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellKeyHash> grid;
  grid.reserve(n);
  std::vector<std::uint32_t> rep(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    const Vec3& p = mesh.nodes[v];
    const CellKey k = key_of(p);
    std::uint32_t found = v;
    for (int di = -1; di <= 1 && found == v; ++di)
      for (int dj = -1; dj <= 1 && found == v; ++dj)
        for (int dk = -1; dk <= 1 && found == v; ++dk) {
          auto it = grid.find({k.i + di, k.j + dj, k.k + dk});
          if (it == grid.end()) continue;
          for (std::uint32_t u : it->second)
            if (squared_norm(mesh.nodes[u] - p) <= tol2) { found = u; break; }
        }
    rep[v] = found;
    if (found == v) grid[k].push_back(v);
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
