// Boundary loops of a union of convex pieces: vertices welded on a grid, edges counted,
// T-junctions split (a long edge of one piece against two short edges of its neighbours),
// edges used once chained into loops (chain_segments, shared with the Nef path).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <tuple>
#include <map>
#include <numeric>
#include <unordered_map>

#include "interfaces/interfaces_detail.h"

namespace symhex::detail {
namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { while (p[x] != x) x = p[x] = p[p[x]]; return x; }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

// Welds points within `cell` of an earlier one to it. The result is that of scanning the 27 cells
// (of size `cell`, rounded) around the point in order and, in each, the points in insertion order,
// returning the first within `cell`; it is found faster: stored points are pairwise farther apart
// than `cell`, so a point equal to a stored one can weld to that one only (a map of exact
// coordinates), and otherwise the stored points within `cell` are looked up in a grid of 2 cells
// (8 lookups instead of 27), the one the scan would meet first kept.
struct Welder {
  double cell;
  struct Exact {
    double x, y, z;
    bool operator==(const Exact& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct ExactHash {
    std::size_t operator()(const Exact& e) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const double d : {e.x, e.y, e.z}) {
        std::uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
      }
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<Exact, int, ExactHash> exact;            // lookups only
  std::unordered_map<std::int64_t, std::vector<int>> grid;    // cells of 2 × cell; lookups only
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 3>> fine;              // per point: its cell of size `cell`
  static std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  }
  int add(const Vec3& p) {
    const auto hit = exact.find({p.x, p.y, p.z});
    if (hit != exact.end()) return hit->second;
    const std::array<std::int64_t, 3> f{std::llround(p.x / cell), std::llround(p.y / cell), std::llround(p.z / cell)};
    const double coarse = 2 * cell, reach = cell * (1 + 1e-9);
    std::int64_t lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      lo[c] = static_cast<std::int64_t>(std::floor((p[c] - reach) / coarse));
      hi[c] = static_cast<std::int64_t>(std::floor((p[c] + reach) / coarse));
    }
    int best = -1;
    for (std::int64_t a = lo[0]; a <= hi[0]; ++a)
      for (std::int64_t b = lo[1]; b <= hi[1]; ++b)
        for (std::int64_t c = lo[2]; c <= hi[2]; ++c) {
          const auto it = grid.find(key(a, b, c));
          if (it == grid.end()) continue;
          for (const int id : it->second) {
            const auto& g = fine[id];
            if (std::llabs(g[0] - f[0]) > 1 || std::llabs(g[1] - f[1]) > 1 || std::llabs(g[2] - f[2]) > 1) continue;
            if (distance(points[id], p) > cell) continue;
            if (best < 0 || std::tie(g[0], g[1], g[2], id) < std::tie(fine[best][0], fine[best][1], fine[best][2], best))
              best = id;
          }
        }
    if (best >= 0) return best;
    const int id = static_cast<int>(points.size());
    points.push_back(p);
    fine.push_back(f);
    exact.emplace(Exact{p.x, p.y, p.z}, id);
    grid[key(static_cast<std::int64_t>(std::floor(p.x / coarse)), static_cast<std::int64_t>(std::floor(p.y / coarse)),
             static_cast<std::int64_t>(std::floor(p.z / coarse)))]
        .push_back(id);
    return id;
  }
};

}  // namespace

std::vector<SegmentChain> chain_segments(const std::vector<std::pair<std::int32_t, std::int32_t>>& edges) {
  std::vector<SegmentChain> out;
  std::int32_t n = 0;
  for (const auto& [u, v] : edges) n = std::max({n, u + 1, v + 1});
  std::vector<std::vector<std::int32_t>> adjacency(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < edges.size(); ++i) {
    adjacency[edges[i].first].push_back(static_cast<std::int32_t>(i));
    adjacency[edges[i].second].push_back(static_cast<std::int32_t>(i));
  }
  std::vector<bool> used(edges.size(), false);
  auto walk = [&](std::int32_t e, std::int32_t start) {
    SegmentChain c;
    c.vertices.push_back(start);
    std::int32_t v = start;
    while (true) {
      used[e] = true;
      const std::int32_t next = edges[e].first == v ? edges[e].second : edges[e].first;
      if (next == start) {
        c.closed = true;
        break;
      }
      c.vertices.push_back(next);
      v = next;
      std::int32_t found = -1;
      for (std::int32_t f : adjacency[v])
        if (!used[f]) {
          found = f;
          break;
        }
      if (found < 0) break;
      e = found;
    }
    out.push_back(std::move(c));
  };
  for (std::int32_t v = 0; v < n; ++v)
    if (adjacency[v].size() % 2 == 1)
      for (std::int32_t e : adjacency[v])
        if (!used[e]) walk(e, v);
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (!used[i]) walk(static_cast<std::int32_t>(i), edges[i].first);
  return out;
}

PieceLoops extract_imprint_loops(const std::vector<std::vector<Vec3>>& polygons, double weld_abs) {
  PieceLoops out;
  if (polygons.empty()) return out;
  Welder w;
  w.cell = std::max(weld_abs, 1e-300);
  std::vector<std::vector<int>> ids(polygons.size());
  for (std::size_t p = 0; p < polygons.size(); ++p)
    for (const Vec3& v : polygons[p]) {
      const int id = w.add(v);
      if (ids[p].empty() || ids[p].back() != id) ids[p].push_back(id);
    }
  for (auto& loop : ids)
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
  // Edge -> (count, owning piece).
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (std::size_t p = 0; p < ids.size(); ++p) {
    const auto& loop = ids[p];
    if (loop.size() < 3) continue;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      int u = loop[i], v = loop[(i + 1) % loop.size()];
      if (u == v) continue;
      if (u > v) std::swap(u, v);
      auto& e = edges[{u, v}];
      ++e.first;
      e.second = static_cast<int>(p);
    }
  }
  UnionFind pieces(static_cast<int>(polygons.size()));
  // Pieces sharing a welded vertex are one patch.
  std::vector<int> first_piece(w.points.size(), -1);
  {
    for (std::size_t p = 0; p < ids.size(); ++p)
      for (int v : ids[p]) {
        if (first_piece[v] < 0) first_piece[v] = static_cast<int>(p);
        else pieces.unite(static_cast<int>(p), first_piece[v]);
      }
  }
  // T-junctions: split each edge used once at the once-used edges' endpoints lying on it.
  std::vector<std::pair<int, int>> once;
  for (const auto& [e, c] : edges)
    if (c.first % 2 == 1) once.push_back(e);
  std::vector<int> ends;
  for (const auto& e : once) { ends.push_back(e.first); ends.push_back(e.second); }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  // The endpoints in a uniform grid of about the mean edge length (a sort along x scans
  // every point of a bore parallel to the axis).
  double mean_len = 0;
  for (const auto& e : once) mean_len += distance(w.points[e.first], w.points[e.second]);
  const double gcell = std::max(w.cell, once.empty() ? w.cell : mean_len / static_cast<double>(once.size()));
  auto gkey = [](std::int64_t i, std::int64_t j, std::int64_t k) { return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791); };
  std::unordered_map<std::int64_t, std::vector<int>> grid;  // lookups only
  for (int id : ends) {
    const Vec3& q = w.points[id];
    grid[gkey(std::llround(std::floor(q.x / gcell)), std::llround(std::floor(q.y / gcell)),
              std::llround(std::floor(q.z / gcell)))]
        .push_back(id);
  }
  std::map<std::pair<int, int>, int> split_count;
  for (const auto& e : once) {
    const Vec3 p = w.points[e.first], q = w.points[e.second];
    const Vec3 d = q - p;
    const double len2 = squared_norm(d);
    std::vector<std::pair<double, int>> on;
    std::int64_t lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::llround(std::floor((std::min(p[c], q[c]) - w.cell) / gcell));
      hi[c] = std::llround(std::floor((std::max(p[c], q[c]) + w.cell) / gcell));
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
          const auto it = grid.find(gkey(i, j, k));
          if (it == grid.end()) continue;
          for (const int id : it->second) {
            if (id == e.first || id == e.second) continue;
            const double t = dot(w.points[id] - p, d) / len2;
            if (t <= 0 || t >= 1) continue;
            if (distance(p + d * t, w.points[id]) <= w.cell) on.emplace_back(t, id);
          }
        }
    std::sort(on.begin(), on.end());
    on.erase(std::unique(on.begin(), on.end()), on.end());  // a cell seen twice (hash collision)
    int prev = e.first;
    on.emplace_back(1.0, e.second);
    for (const auto& [t, id] : on) {
      (void)t;
      auto key = std::minmax(prev, id);
      ++split_count[{key.first, key.second}];
      prev = id;
    }
    if (on.size() > 1) {
      const int owner = edges[e].second;
      for (const auto& [t, id] : on)
        if (first_piece[id] >= 0) pieces.unite(owner, first_piece[id]);
    }
  }
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [e, c] : split_count)
    if (c % 2 == 1) boundary.push_back(e);
  // Patches, in the order of their first piece.
  std::vector<int> patch_of_root(polygons.size(), -1);
  out.piece_patch.assign(polygons.size(), -1);
  for (std::size_t p = 0; p < ids.size(); ++p) {
    if (ids[p].size() < 3) continue;
    const int root = pieces.find(static_cast<int>(p));
    if (patch_of_root[root] < 0) {
      patch_of_root[root] = out.patches++;
      out.patch_area.push_back(0);
      out.patch_perimeter.push_back(0);
    }
    out.piece_patch[p] = patch_of_root[root];
    const auto& poly = polygons[p];
    Vec3 s{0, 0, 0};
    for (std::size_t i = 0; i < poly.size(); ++i) s += cross(poly[i], poly[(i + 1) % poly.size()]);
    out.patch_area[out.piece_patch[p]] += 0.5 * norm(s);
  }
  for (const auto& [u, v] : boundary) {
    const int p = first_piece[u] >= 0 ? out.piece_patch[first_piece[u]] : -1;
    if (p >= 0) out.patch_perimeter[p] += distance(w.points[u], w.points[v]);
  }
  for (const SegmentChain& c : chain_segments(boundary)) {
    std::vector<Vec3> line;
    line.reserve(c.vertices.size());
    for (int v : c.vertices) line.push_back(w.points[v]);
    out.polylines.push_back(std::move(line));
    out.closed.push_back(c.closed);
  }
  out.loops = static_cast<int>(out.polylines.size());
  return out;
}

}  // namespace symhex::detail

namespace symhex::detail {

std::vector<std::size_t> summarise_contact_facets(std::vector<std::vector<std::vector<int>>>& cycles,
                                                  const std::vector<Vec3>& vertex_pos, NefContact& out,
                                                  std::vector<std::array<double, 6>>& boxes) {
  const std::size_t nf = cycles.size();
  out.facets_2d = static_cast<std::int32_t>(nf);
  for (auto& facet : cycles) {
    for (auto& ids : facet) std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    std::sort(facet.begin(), facet.end());
  }
  std::vector<std::size_t> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return cycles[x] < cycles[y]; });
  // Edges of the 2D part (as sorted id pairs): how many facets use each, and which.
  std::map<std::pair<int, int>, std::vector<int>> edge_facets;
  boxes.assign(nf, {1e300, 1e300, 1e300, -1e300, -1e300, -1e300});
  for (std::size_t rank = 0; rank < nf; ++rank) {
    Vec3 area_vec{0, 0, 0};
    std::array<double, 6>& box = boxes[rank];
    for (const auto& ids : cycles[order[rank]]) {
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const int u = ids[i], v = ids[(i + 1) % ids.size()];
        edge_facets[std::minmax(u, v)].push_back(static_cast<int>(rank));
        const Vec3& p = vertex_pos[u];
        area_vec += cross(p, vertex_pos[v]);
        for (int c = 0; c < 3; ++c) {
          box[c] = std::min(box[c], p[c]);
          box[c + 3] = std::max(box[c + 3], p[c]);
        }
      }
    }
    out.area += 0.5 * norm(area_vec);
  }
  UnionFind patches(static_cast<int>(nf));
  std::vector<std::pair<int, int>> boundary;  // edges used by one facet, in id order
  for (const auto& [e, fs] : edge_facets) {
    for (std::size_t i = 1; i < fs.size(); ++i) patches.unite(fs[0], fs[i]);
    if (fs.size() == 1) boundary.push_back(e);
  }
  std::vector<int> roots;
  for (std::size_t k = 0; k < nf; ++k) roots.push_back(patches.find(static_cast<int>(k)));
  std::sort(roots.begin(), roots.end());
  out.patches = static_cast<int>(std::unique(roots.begin(), roots.end()) - roots.begin());
  for (const SegmentChain& c : chain_segments(boundary)) {
    std::vector<Vec3> line;
    for (int v : c.vertices) line.push_back(vertex_pos[v]);
    out.polylines.push_back(std::move(line));
    out.closed.push_back(c.closed);
  }
  out.loops = static_cast<int>(out.polylines.size());
  return order;
}

}  // namespace symhex::detail
