#include "symhex/check/check_hex_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "check/hex_mesh_faces.h"
#include "symhex/check/scaled_jacobian.h"
#include "symhex/core/error.h"
#include "symhex/core/tolerance.h"

namespace symhex {

namespace detail {

void validate_hex_mesh_for_check(const HexMesh& mesh) {
  const std::size_t n = mesh.nodes.size(), m = mesh.hexes.size();
  if (m > UINT32_MAX / 6) throw InternalError("check: " + std::to_string(m) + " hexahedra is more than the check supports");
  for (std::size_t h = 0; h < m; ++h)
    for (std::uint32_t v : mesh.hexes[h])
      if (v >= n)
        throw InternalError("check: hexahedron " + std::to_string(h) + " references node " + std::to_string(v) + ", only " +
                            std::to_string(n) + " nodes");
  auto ids = [&](const std::vector<std::int32_t>& v, const char* what) {
    if (!v.empty() && v.size() != m)
      throw InternalError(std::string("check: ") + what + " has " + std::to_string(v.size()) + " entries for " +
                          std::to_string(m) + " hexahedra");
  };
  ids(mesh.component_ids, "component_ids");
  ids(mesh.cell_ids, "cell_ids");
  ids(mesh.kind_ids, "kind_ids");
}

namespace {

/// Nodes that have another node within `tol`: grid of cell size ≥ tol, nodes sorted by cell,
/// neighbours looked up only in the cells the tolerance ball reaches. Returns nodes − clusters.
std::size_t count_duplicate_nodes(const std::vector<Vec3>& nodes, const BBox& box, double tol,
                                  std::size_t max_examples, std::vector<std::size_t>& examples) {
  const std::size_t n = nodes.size();
  if (n < 2 || box.empty()) return 0;
  // 21 bits per axis: the cell is 16 tolerances (so a node rarely needs a neighbour cell) and
  // at least extent / 2^20.
  const Vec3 extent = box.max - box.min;
  const double max_extent = std::max({extent.x, extent.y, extent.z});
  const double cell = std::max({16 * tol, max_extent / double(1 << 20), std::numeric_limits<double>::min()});
  auto cell_of = [&](double x, double lo) {
    return static_cast<std::int64_t>(std::floor((x - lo) / cell));
  };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (static_cast<std::uint64_t>(i) << 42) | (static_cast<std::uint64_t>(j) << 21) | static_cast<std::uint64_t>(k);
  };
  constexpr std::int64_t kMax = (1 << 21) - 1;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted;
  sorted.reserve(n);
  std::vector<std::array<std::int64_t, 3>> cells(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    const Vec3& p = nodes[v];
    if (!is_finite(p)) { cells[v] = {-1, -1, -1}; continue; }
    cells[v] = {std::clamp<std::int64_t>(cell_of(p.x, box.min.x), 0, kMax), std::clamp<std::int64_t>(cell_of(p.y, box.min.y), 0, kMax),
                std::clamp<std::int64_t>(cell_of(p.z, box.min.z), 0, kMax)};
    sorted.push_back({key(cells[v][0], cells[v][1], cells[v][2]), v});
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; }
    return x;
  };
  const double tol2 = tol * tol;
  // In sorted order: pairs inside one cell by a forward scan, others by looking up the few
  // neighbour cells the tolerance ball reaches.
  for (std::size_t rank = 0; rank < sorted.size(); ++rank) {
    const std::uint32_t v = sorted[rank].second;
    const Vec3& p = nodes[v];
    for (std::size_t q = rank + 1; q < sorted.size() && sorted[q].first == sorted[rank].first; ++q) {
      const std::uint32_t u = sorted[q].second;
      if (squared_norm(nodes[u] - p) <= tol2) {
        std::uint32_t a = find(u), b = find(v);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    const double lo[3] = {box.min.x, box.min.y, box.min.z};
    int range[3][2];
    for (int a = 0; a < 3; ++a) {
      const double local = p[a] - lo[a] - cells[v][a] * cell;  // position inside the cell
      range[a][0] = (local <= tol && cells[v][a] > 0) ? -1 : 0;
      range[a][1] = (cell - local <= tol && cells[v][a] < kMax) ? 1 : 0;
    }
    for (int di = range[0][0]; di <= range[0][1]; ++di)
      for (int dj = range[1][0]; dj <= range[1][1]; ++dj)
        for (int dk = range[2][0]; dk <= range[2][1]; ++dk) {
          if (di == 0 && dj == 0 && dk == 0) continue;
          const std::uint64_t k = key(cells[v][0] + di, cells[v][1] + dj, cells[v][2] + dk);
          auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(k, 0u));
          for (; it != sorted.end() && it->first == k; ++it) {
            const std::uint32_t u = it->second;
            if (u <= v) continue;  // each pair once
            if (squared_norm(nodes[u] - p) <= tol2) {
              std::uint32_t a = find(u), b = find(v);
              if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
          }
        }
  }
  std::size_t duplicates = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (find(v) != v) {
      ++duplicates;
      if (examples.size() < max_examples) examples.push_back(v);
    }
  return duplicates;
}

}  // namespace
}  // namespace detail

CheckResult check_hex_mesh(const HexMesh& mesh, const CheckOptions& options) {
  detail::validate_hex_mesh_for_check(mesh);
  CheckResult r;
  const std::size_t n = mesh.nodes.size(), m = mesh.hexes.size();
  r.hexahedra = m;
  r.nodes = n;

  // Per hex: quality, volume, edges.
  const int bins = std::max(1, options.histogram_bins);
  r.histogram.assign(static_cast<std::size_t>(bins), 0);
  std::vector<char> used(n, 0);
  double sj_sum = 0, edge_sum = 0;
  std::size_t good = 0, edge_count = 0;
  r.min_scaled_jacobian = m ? std::numeric_limits<double>::infinity() : 0.0;
  r.min_edge_length = m ? std::numeric_limits<double>::infinity() : 0.0;
  if (!mesh.component_ids.empty()) {
    const std::int32_t count = *std::max_element(mesh.component_ids.begin(), mesh.component_ids.end()) + 1;
    r.component_volumes.assign(static_cast<std::size_t>(std::max<std::int32_t>(count, static_cast<std::int32_t>(mesh.component_names.size()))), 0.0);
  }
  for (std::size_t h = 0; h < m; ++h) {
    const Hex& hex = mesh.hexes[h];
    std::array<Vec3, 8> c;
    for (int k = 0; k < 8; ++k) {
      c[k] = mesh.nodes[hex[k]];
      used[hex[k]] = 1;
      r.bbox.extend(c[k]);
    }
    std::array<std::uint32_t, 8> ids = hex;
    std::sort(ids.begin(), ids.end());
    if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) ++r.degenerate_hexes;
    const double sj = scaled_jacobian(c);
    const double vol = hex_volume(c);
    r.volume += vol;
    if (!r.component_volumes.empty() && mesh.component_ids[h] >= 0) r.component_volumes[mesh.component_ids[h]] += vol;
    sj_sum += sj;
    if (sj < r.min_scaled_jacobian) r.min_scaled_jacobian = sj;
    if (sj <= 0) {
      ++r.inverted;
      if (r.inverted_examples.size() < options.max_examples) r.inverted_examples.push_back(h);
    }
    if (sj >= 0.5) ++good;
    int bin = static_cast<int>(std::floor((sj + 1.0) / 2.0 * bins));
    r.histogram[static_cast<std::size_t>(std::clamp(bin, 0, bins - 1))]++;
    for (const auto& e : kHexEdges) {
      const double l = distance(c[e[0]], c[e[1]]);
      edge_sum += l;
      ++edge_count;
      r.min_edge_length = std::min(r.min_edge_length, l);
      r.max_edge_length = std::max(r.max_edge_length, l);
    }
  }
  if (m) {
    r.mean_scaled_jacobian = sj_sum / static_cast<double>(m);
    r.share_scaled_jacobian_ge_0_5 = static_cast<double>(good) / static_cast<double>(m);
    r.mean_edge_length = edge_sum / static_cast<double>(edge_count);
  }
  r.unused_nodes = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));

  // Faces, boundary, pieces.
  detail::HexMeshFaces faces = detail::collect_hex_mesh_faces(mesh, options.max_examples);
  r.boundary_faces = faces.boundary.size();
  r.interior_faces = faces.interior;
  r.overused_faces = faces.overused;
  r.misoriented_faces = faces.misoriented;
  r.pieces = faces.pieces;
  for (std::uint32_t h : faces.overused_examples) r.overused_examples.push_back(h);
  std::vector<std::uint64_t> edges;
  edges.reserve(4 * faces.boundary.size());
  for (const auto& f : faces.boundary) {
    const Hex& hex = mesh.hexes[f.hex];
    const auto& lf = kHexFaces[f.face];
    r.boundary_area += bilinear_quad_area(mesh.nodes[hex[lf[0]]], mesh.nodes[hex[lf[1]]], mesh.nodes[hex[lf[2]]],
                                          mesh.nodes[hex[lf[3]]]);
    for (int k = 0; k < 4; ++k) {
      std::uint32_t a = hex[lf[k]], b = hex[lf[(k + 1) % 4]];
      if (a > b) std::swap(a, b);
      edges.push_back((static_cast<std::uint64_t>(a) << 32) | b);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) ++r.open_boundary_edges;
    i = j;
  }

  // Duplicate nodes over all nodes, tolerance scaled to the box of all nodes.
  BBox all;
  for (const Vec3& p : mesh.nodes)
    if (is_finite(p)) all.extend(p);
  // Never below the model's noise floor (float32 rounding of far-from-origin coordinates).
  r.duplicate_tolerance_abs = std::max(options.duplicate_rel * all.diagonal(), make_tolerance(all).floor_abs());
  r.duplicate_nodes = detail::count_duplicate_nodes(mesh.nodes, all, r.duplicate_tolerance_abs, options.max_examples,
                                                    r.duplicate_examples);
  return r;
}

}  // namespace symhex
