#pragma once
// A uniform grid over 3D points for merging within a tolerance: cells of size 2·tol, so a
// point within tol of p lies in one of the 27 cells around p's. Searches visit the cells in a
// fixed order and each cell's points in insertion order, so the point found (the first one
// accepted) depends only on the input order: merging with it is deterministic.
// Used by merge_coincident_nodes (core) and join_pieces (sweep).

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "symhex/core/vec3.h"

namespace symhex::detail {

class PointGrid {
 public:
  static constexpr std::uint32_t kNone = UINT32_MAX;

  explicit PointGrid(double tolerance_abs, std::size_t expected_points = 0)
      : cell_(tolerance_abs > 0 ? 2.0 * tolerance_abs : 1e-300) {
    cells_.reserve(expected_points);
  }

  /// The first id of the 27 cells around p (in the fixed order) for which accept(id) holds;
  /// kNone when there is none. accept tests the distance (and anything else the caller needs).
  template <class Accept>
  std::uint32_t find(const Vec3& p, Accept&& accept) const {
    const Key k = key_of(p);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          auto it = cells_.find({k.i + di, k.j + dj, k.k + dk});
          if (it == cells_.end()) continue;
          for (std::uint32_t id : it->second)
            if (accept(id)) return id;
        }
    return kNone;
  }

  void insert(const Vec3& p, std::uint32_t id) { cells_[key_of(p)].push_back(id); }

 private:
  struct Key {
    std::int64_t i, j, k;
    bool operator==(const Key& o) const { return i == o.i && j == o.j && k == o.k; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& c) const {
      std::uint64_t h = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull;
      h ^= static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(c.k) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
      return static_cast<std::size_t>(h);
    }
  };
  Key key_of(const Vec3& p) const {
    return Key{static_cast<std::int64_t>(std::floor(p.x / cell_)), static_cast<std::int64_t>(std::floor(p.y / cell_)),
               static_cast<std::int64_t>(std::floor(p.z / cell_))};
  }

  double cell_;
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells_;
};

}  // namespace symhex::detail
