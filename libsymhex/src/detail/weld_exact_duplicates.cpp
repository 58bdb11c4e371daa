#include "detail/weld_exact_duplicates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace symhex::detail {

namespace {

std::uint64_t bits_of(double d) {
  if (d == 0) d = 0;  // −0 → +0
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

std::uint64_t hash_point(const Vec3& p) {
  std::uint64_t h = bits_of(p.x) * 0x9E3779B97F4A7C15ull;
  h ^= bits_of(p.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
  h ^= bits_of(p.z) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return h;
}

bool same_point(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// Renumbers vertices in order of first use through `rep` (old -> representative old index).
void compact(TriangleMesh& mesh, const std::vector<std::uint32_t>& rep) {
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  std::vector<std::uint32_t> new_id(mesh.vertices.size(), kNone);
  std::vector<Vec3> out;
  out.reserve(mesh.vertices.size());
  for (auto& tri : mesh.triangles)
    for (auto& v : tri) {
      const std::uint32_t r = rep[v];
      if (new_id[r] == kNone) {
        new_id[r] = static_cast<std::uint32_t>(out.size());
        out.push_back(mesh.vertices[r]);
      }
      v = new_id[r];
    }
  mesh.vertices.swap(out);
}

}  // namespace

std::size_t weld_exact_duplicates(TriangleMesh& mesh) {
  const std::size_t n = mesh.vertices.size();
  if (n == 0) return 0;
  std::size_t cap = 16;
  while (cap < 2 * n) cap <<= 1;
  constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  std::vector<std::uint32_t> table(cap, kEmpty);
  std::vector<std::uint32_t> rep(n);
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.vertices[i];
    std::size_t h = hash_point(p) & (cap - 1);
    for (;;) {
      const std::uint32_t e = table[h];
      if (e == kEmpty) {
        table[h] = static_cast<std::uint32_t>(i);
        rep[i] = static_cast<std::uint32_t>(i);
        break;
      }
      if (same_point(mesh.vertices[e], p)) {
        rep[i] = e;
        ++merged;
        break;
      }
      h = (h + 1) & (cap - 1);
    }
  }
  if (merged) compact(mesh, rep);
  return merged;
}

std::size_t weld_near_vertices(TriangleMesh& mesh, double d) {
  const std::size_t n = mesh.vertices.size();
  if (n == 0 || !(d > 0)) return 0;
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  struct Key {
    std::int64_t i, j, k;
    bool operator==(const Key& o) const { return i == o.i && j == o.j && k == o.k; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return static_cast<std::size_t>(k.i * 73856093ll ^ k.j * 19349663ll ^ k.k * 83492791ll);
    }
  };
  auto cell = [&](const Vec3& p) {
    return Key{static_cast<std::int64_t>(std::floor(p.x / d)), static_cast<std::int64_t>(std::floor(p.y / d)),
               static_cast<std::int64_t>(std::floor(p.z / d))};
  };
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> grid;
  grid.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) grid[cell(mesh.vertices[i])].push_back(i);
  const double d2 = d * d;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.vertices[i];
    const Key c = cell(p);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int e = -1; e <= 1; ++e) {
          auto it = grid.find(Key{c.i + a, c.j + b, c.k + e});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            if (j <= i || squared_norm(mesh.vertices[j] - p) > d2) continue;
            std::uint32_t ri = find(i), rj = find(j);
            if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
          }
        }
  }
  std::vector<std::uint32_t> rep(n);
  std::size_t merged = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    rep[i] = find(i);
    if (rep[i] != i) ++merged;
  }
  if (merged) compact(mesh, rep);
  return merged;
}

}  // namespace symhex::detail
