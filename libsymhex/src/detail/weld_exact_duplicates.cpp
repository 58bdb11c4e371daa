#include "detail/weld_exact_duplicates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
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
  auto unite = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the lowest index is the root
  };
  // Cells of size 4d: a d-ball reaches a neighbouring cell only from within d of a cell face,
  // so most vertices look in their own cell only. Cells are keyed by a hash; a collision
  // merely adds candidates (distances are always checked).
  const double cell = 4 * d;
  auto cell_of = [&](const Vec3& p, int axis) { return static_cast<std::int64_t>(std::floor(p[axis] / cell)); };
  auto key_of = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h ^ (h >> 31);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.vertices[i];
    sorted[i] = {key_of(cell_of(p, 0), cell_of(p, 1), cell_of(p, 2)), i};
  }
  std::sort(sorted.begin(), sorted.end());
  const double d2 = d * d;
  auto visit_cell = [&](std::uint32_t i, std::uint64_t key) {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key, std::uint32_t(0)));
    for (; it != sorted.end() && it->first == key; ++it)
      if (it->second != i && squared_norm(mesh.vertices[it->second] - mesh.vertices[i]) <= d2) unite(i, it->second);
  };
  for (std::size_t s = 0; s < n;) {
    std::size_t e = s + 1;
    while (e < n && sorted[e].first == sorted[s].first) ++e;
    for (std::size_t x = s; x < e; ++x)
      for (std::size_t y = x + 1; y < e; ++y)
        if (squared_norm(mesh.vertices[sorted[x].second] - mesh.vertices[sorted[y].second]) <= d2)
          unite(sorted[x].second, sorted[y].second);
    for (std::size_t x = s; x < e; ++x) {
      const std::uint32_t i = sorted[x].second;
      const Vec3& p = mesh.vertices[i];
      std::int64_t c[3];
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        c[a] = cell_of(p, a);
        const double f = p[a] - static_cast<double>(c[a]) * cell;
        lo[a] = f < d ? -1 : 0;
        hi[a] = f > cell - d ? 1 : 0;
      }
      for (int a = lo[0]; a <= hi[0]; ++a)
        for (int b = lo[1]; b <= hi[1]; ++b)
          for (int k = lo[2]; k <= hi[2]; ++k)
            if (a || b || k) visit_cell(i, key_of(c[0] + a, c[1] + b, c[2] + k));
    }
    s = e;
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
