#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sweep_detail.h"
#include "symhex/core/error.h"
#include "symhex/sweep/revolve_quad_mesh.h"

namespace symhex {

namespace {

// Asks Linux for transparent huge pages on a freshly reserved buffer (THP "madvise" mode):
// the first touch of a large result then costs one fault per 2 MiB instead of per 4 KiB.
// Advisory only; a failure changes nothing.
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
  constexpr std::uintptr_t kPage = std::uintptr_t(1) << 21;
  const std::size_t bytes = v.capacity() * sizeof(T);
  if (bytes < 4 * kPage) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t lo = (begin + kPage - 1) & ~(kPage - 1), hi = (begin + bytes) & ~(kPage - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
}

}  // namespace

std::size_t revolve_quad_mesh_phase(const QuadMesh& profile, int M, double phase_rad, int first, int count,
                                    const Axis& axis, HexMesh& mesh, std::int32_t cell_id) {
  return detail::revolve_quads(profile.nodes, profile.quads, profile.region_ids, M, phase_rad, first, count, axis,
                               cell_id, CellKind::kRevolve, mesh);
}

std::vector<std::array<std::uint32_t, 2>> sector_periodic_nodes(std::uint32_t first_node, std::size_t node_count,
                                                                int count) {
  if (count < 1) throw GeometryError("pattern: a sector needs at least one division, got " + std::to_string(count));
  const std::size_t cols = static_cast<std::size_t>(count) + 1;
  if (node_count % cols != 0)
    throw GeometryError("pattern: " + std::to_string(node_count) + " sector nodes are not a multiple of " +
                        std::to_string(cols) + " node columns");
  std::vector<std::array<std::uint32_t, 2>> pairs(node_count / cols);
  for (std::size_t u = 0; u < pairs.size(); ++u) {
    const auto s = static_cast<std::uint32_t>(first_node + u * cols);
    pairs[u] = {s, static_cast<std::uint32_t>(s + count)};
  }
  return pairs;
}

std::size_t pattern_hex_mesh(HexMesh& mesh, int copies, const Axis& axis,
                             const std::vector<std::array<std::uint32_t, 2>>& periodic) {
  if (copies < 1) throw GeometryError("pattern: at least one copy is needed, got " + std::to_string(copies));
  if (copies == 1) return 0;
  const std::size_t n = mesh.nodes.size(), h = mesh.hexes.size();
  // Node roles: 0 interior, 1 start side (dropped from copies 1.., taken from the previous
  // copy's end side), 2 end side (the last copy takes copy 0's start side instead).
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint8_t> role(n, 0);
  std::vector<std::uint32_t> partner(periodic.empty() ? 0 : n, kNone);
  for (const auto& [s, e] : periodic) {
    if (s >= n || e >= n || s == e || role[s] != 0 || role[e] != 0)
      throw GeometryError("pattern: periodic node pair (" + std::to_string(s) + ", " + std::to_string(e) +
                          ") is out of range or repeats a node");
    role[s] = 1;
    role[e] = 2;
    partner[s] = e;
    partner[e] = s;
  }
  const std::size_t stride = n - periodic.size();  // nodes appended per copy
  if (n + stride * static_cast<std::size_t>(copies - 1) > UINT32_MAX) throw GeometryError("pattern: more than 2^32 nodes");
  const CylindricalFrame frame(axis);
  const Vec3 ex = frame.e_x(), ey = frame.e_y(), ez = axis.direction;
  // (x, y, z) in the frame of every kept node once; each copy is then two multiply-adds.
  // compact: index among the nodes every copy but the last appends (all but the start side);
  // compact_last: among those the last copy appends (neither side).
  std::vector<std::uint32_t> compact(n, kNone), compact_last(n, kNone);
  std::vector<std::uint8_t> kept_role;
  std::vector<double> xs, ys, zs;
  xs.reserve(stride);
  ys.reserve(stride);
  zs.reserve(stride);
  kept_role.reserve(stride);
  std::uint32_t interior = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (role[i] == 1) continue;
    compact[i] = static_cast<std::uint32_t>(xs.size());
    if (role[i] == 0) compact_last[i] = interior++;
    kept_role.push_back(role[i]);
    const Vec3 d = mesh.nodes[i] - axis.point;
    xs.push_back(dot(d, ex));
    ys.push_back(dot(d, ey));
    zs.push_back(dot(d, ez));
  }
  // Node ids of copy k >= 1: table[v] + offset. Copy 1 and the last copy have their own
  // tables (they meet copy 0); the copies between share `rel` with offset base(k).
  auto base = [&](int k) { return static_cast<std::uint32_t>(n + stride * static_cast<std::size_t>(k - 1)); };
  auto make_table = [&](int k, bool relative) {
    std::vector<std::uint32_t> t(n);
    const std::uint32_t b = relative ? 0 : base(k);
    for (std::size_t v = 0; v < n; ++v) {
      if (role[v] == 1) {
        const std::uint32_t e = partner[v];
        t[v] = k == 1 ? e : (relative ? compact[e] - static_cast<std::uint32_t>(stride) : base(k - 1) + compact[e]);
      } else if (k == copies - 1) {
        t[v] = role[v] == 2 ? partner[v] : b + compact_last[v];  // never relative
      } else {
        t[v] = b + compact[v];
      }
    }
    return t;
  };
  const std::vector<std::uint32_t> first_table = make_table(1, false);
  const std::vector<std::uint32_t> last_table = copies > 2 ? make_table(copies - 1, false) : first_table;
  const std::vector<std::uint32_t> rel = copies > 3 ? make_table(2, true) : std::vector<std::uint32_t>();

  const std::size_t total_nodes = n + stride * (copies - 2) + interior;
  mesh.nodes.reserve(total_nodes);
  mesh.hexes.reserve(h * copies);
  advise_huge_pages(mesh.nodes);
  advise_huge_pages(mesh.hexes);
  for (int k = 1; k < copies; ++k) {
    const double a = 2 * M_PI * k / copies, c = std::cos(a), s = std::sin(a);
    const bool last = k == copies - 1;
    for (std::size_t i = 0; i < stride; ++i)
      if (!last || kept_role[i] == 0)
        mesh.nodes.push_back(axis.point + ez * zs[i] + ex * (c * xs[i] - s * ys[i]) + ey * (s * xs[i] + c * ys[i]));
    const bool middle = k != 1 && k != copies - 1;
    const std::vector<std::uint32_t>& t = k == 1 ? first_table : (middle ? rel : last_table);
    const std::uint32_t off = middle ? base(k) : 0;
    for (std::size_t e = 0; e < h; ++e) {
      const Hex& src = mesh.hexes[e];
      Hex x;
      for (int j = 0; j < 8; ++j) x[j] = t[src[j]] + off;
      mesh.hexes.push_back(x);
    }
  }
  auto grow = [&](std::vector<std::int32_t>& ids) {
    if (ids.size() != h) return;
    ids.resize(h * copies);
    for (int k = 1; k < copies; ++k) std::copy(ids.begin(), ids.begin() + h, ids.begin() + h * k);
  };
  grow(mesh.component_ids);
  grow(mesh.cell_ids);
  grow(mesh.kind_ids);
  return h * static_cast<std::size_t>(copies - 1);
}

std::vector<std::uint32_t> sector_end_nodes(std::uint32_t first_node, std::size_t node_count, int count) {
  std::vector<std::uint32_t> ends;
  for (const auto& p : sector_periodic_nodes(first_node, node_count, count)) ends.push_back(p[1]);
  return ends;
}

std::vector<std::uint32_t> reflect_hex_mesh(HexMesh& mesh, const Axis& axis, double mirror_theta_rad,
                                            const std::vector<std::uint32_t>& on_plane) {
  const std::size_t n = mesh.nodes.size(), h = mesh.hexes.size();
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> image(n, kNone);
  for (auto v : on_plane) {
    if (v >= n || image[v] != kNone)
      throw GeometryError("reflect: mirror-plane node " + std::to_string(v) + " is out of range or repeated");
    image[v] = v;
  }
  if (2 * n - on_plane.size() > UINT32_MAX) throw GeometryError("reflect: more than 2^32 nodes");
  const CylindricalFrame frame(axis);
  const Vec3 ez = axis.direction;
  const Vec3 m = frame.e_x() * std::cos(mirror_theta_rad) + frame.e_y() * std::sin(mirror_theta_rad);
  mesh.nodes.reserve(2 * n - on_plane.size());
  for (std::size_t v = 0; v < n; ++v) {
    if (image[v] != kNone) continue;
    const Vec3 d = mesh.nodes[v] - axis.point;
    const double dz = dot(d, ez);
    const Vec3 dp = d - ez * dz;
    image[v] = static_cast<std::uint32_t>(mesh.nodes.size());
    mesh.nodes.push_back(axis.point + m * (2 * dot(dp, m)) - dp + ez * dz);
  }
  mesh.hexes.reserve(2 * h);
  static constexpr int kMirrorCorner[8] = {0, 3, 2, 1, 4, 7, 6, 5};
  for (std::size_t e = 0; e < h; ++e) {
    const Hex src = mesh.hexes[e];
    Hex x;
    for (int j = 0; j < 8; ++j) x[j] = image[src[kMirrorCorner[j]]];
    mesh.hexes.push_back(x);
  }
  auto grow = [&](std::vector<std::int32_t>& ids) {
    if (ids.size() != h) return;
    ids.resize(2 * h);
    std::copy(ids.begin(), ids.begin() + h, ids.begin() + h);
  };
  grow(mesh.component_ids);
  grow(mesh.cell_ids);
  grow(mesh.kind_ids);
  return image;
}

}  // namespace symhex
