#include "check/hex_mesh_faces.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace symhex::detail {

namespace {

struct FaceEntry {
  std::uint32_t b, c, d;  // the three larger sorted ids (the smallest is the bucket)
  std::uint32_t ref;      // 6·hex + face
  bool operator<(const FaceEntry& o) const {
    if (b != o.b) return b < o.b;
    if (c != o.c) return c < o.c;
    if (d != o.d) return d < o.d;
    return ref < o.ref;
  }
  bool same_face(const FaceEntry& o) const { return b == o.b && c == o.c && d == o.d; }
};

/// +1 or −1: the cyclic direction of the face seen from its smallest node.
int orientation(const std::array<std::uint32_t, 4>& q) {
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (q[i] < q[k]) k = i;
  return q[(k + 1) % 4] < q[(k + 3) % 4] ? 1 : -1;
}

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; }
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a); b = find(b);
    if (a == b) return;
    if (a < b) parent[b] = a; else parent[a] = b;
  }
};

}  // namespace

HexMeshFaces collect_hex_mesh_faces(const HexMesh& mesh, std::size_t max_examples) {
  HexMeshFaces out;
  const std::size_t m = mesh.hexes.size(), n = mesh.nodes.size();
  auto face_nodes = [&](std::uint32_t ref) {
    const Hex& h = mesh.hexes[ref / 6];
    const auto& f = kHexFaces[ref % 6];
    return std::array<std::uint32_t, 4>{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
  };
  // Counting sort of the faces by their smallest node id.
  std::vector<std::uint32_t> start(n + 1, 0);
  std::vector<std::uint32_t> smallest(6 * m);
  for (std::uint32_t r = 0; r < 6 * m; ++r) {
    auto q = face_nodes(r);
    const std::uint32_t a = std::min(std::min(q[0], q[1]), std::min(q[2], q[3]));
    smallest[r] = a;
    ++start[a + 1];
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<FaceEntry> entries(6 * m);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t r = 0; r < 6 * m; ++r) {
      auto q = face_nodes(r);
      std::sort(q.begin(), q.end());
      entries[fill[smallest[r]]++] = {q[1], q[2], q[3], r};
    }
  }
  std::vector<std::uint32_t>().swap(smallest);

  UnionFind pieces(m);
  std::vector<std::uint32_t> boundary_refs;
  for (std::size_t v = 0; v < n; ++v) {
    auto first = entries.begin() + start[v], last = entries.begin() + start[v + 1];
    if (last - first > 1) std::sort(first, last);
    for (auto i = first; i != last;) {
      auto j = i + 1;
      while (j != last && j->same_face(*i)) ++j;
      const std::size_t count = static_cast<std::size_t>(j - i);
      if (count == 1) {
        boundary_refs.push_back(i->ref);
      } else {
        if (count == 2) {
          ++out.interior;
          if (orientation(face_nodes(i->ref)) == orientation(face_nodes((i + 1)->ref))) ++out.misoriented;
        } else {
          ++out.overused;
          if (out.overused_examples.size() < max_examples) out.overused_examples.push_back(i->ref / 6);
        }
        for (auto k = i + 1; k != j; ++k) pieces.unite(i->ref / 6, k->ref / 6);
      }
      i = j;
    }
  }
  std::sort(boundary_refs.begin(), boundary_refs.end());
  out.boundary.reserve(boundary_refs.size());
  for (std::uint32_t r : boundary_refs) out.boundary.push_back({r / 6, r % 6});

  out.piece_of_hex.assign(m, 0);
  std::vector<std::uint32_t> label(m, UINT32_MAX);
  for (std::uint32_t h = 0; h < m; ++h) {
    const std::uint32_t root = pieces.find(h);
    if (label[root] == UINT32_MAX) label[root] = static_cast<std::uint32_t>(out.pieces++);
    out.piece_of_hex[h] = label[root];
  }
  return out;
}

}  // namespace symhex::detail
