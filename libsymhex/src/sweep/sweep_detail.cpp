#include "sweep_detail.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/point_grid.h"
#include "symhex/core/error.h"
#include "symhex/quadmesh/mesh_disc_ogrid.h"

namespace symhex::detail {

std::size_t revolve_quads(const std::vector<Vec2>& nodes, const std::vector<Quad>& quads,
                          const std::vector<std::int32_t>& quad_component, int M, double phase, int first, int count,
                          const Axis& axis, std::int32_t cell, CellKind kind, HexMesh& mesh) {
  if (M < 3) throw GeometryError("revolve: at least 3 angle divisions are needed, got " + std::to_string(M));
  if (count < 1 || count > M) throw GeometryError("revolve: bad angular range of " + std::to_string(count) + " divisions");
  const bool full = count == M;
  const std::size_t cols = full ? static_cast<std::size_t>(M) : static_cast<std::size_t>(count) + 1;
  std::vector<std::uint32_t> local(nodes.size(), UINT32_MAX);
  std::vector<std::uint32_t> used;
  for (const Quad& q : quads)
    for (auto v : q)
      if (local[v] == UINT32_MAX) {
        local[v] = static_cast<std::uint32_t>(used.size());
        used.push_back(v);
      }
  for (auto v : used)
    if (!(nodes[v].x > 0))
      throw GeometryError("revolve: profile node (r, z) = (" + std::to_string(nodes[v].x) + ", " +
                          std::to_string(nodes[v].y) + ") lies on or across the axis; such regions need a core cell");
  if (mesh.nodes.size() + used.size() * cols > UINT32_MAX) throw GeometryError("revolve: more than 2^32 nodes");
  const CylindricalFrame frame(axis);
  const Vec3 ex = frame.e_x(), ey = frame.e_y();
  std::vector<double> cs(cols), sn(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    const double t = list_angle(phase, first + static_cast<int>(j), M);
    cs[j] = std::cos(t);
    sn[j] = std::sin(t);
  }
  const auto base = static_cast<std::uint32_t>(mesh.nodes.size());
  mesh.nodes.reserve(mesh.nodes.size() + used.size() * cols);
  for (auto v : used) {
    const Vec2 p = nodes[v];
    const Vec3 b = axis.point + axis.direction * p.y;
    const Vec3 ux = ex * p.x, uy = ey * p.x;
    for (std::size_t j = 0; j < cols; ++j) mesh.nodes.push_back(b + ux * cs[j] + uy * sn[j]);
  }
  const std::size_t h0 = mesh.hexes.size(), added = quads.size() * static_cast<std::size_t>(count);
  mesh.hexes.reserve(h0 + added);
  mesh.component_ids.reserve(h0 + added);
  mesh.cell_ids.resize(h0 + added, cell);
  mesh.kind_ids.resize(h0 + added, static_cast<std::int32_t>(kind));
  const auto c32 = static_cast<std::uint32_t>(cols);
  for (std::size_t q = 0; q < quads.size(); ++q) {
    const Quad& Q = quads[q];
    // Reversed so that (p1 - p0) x (p3 - p0) points along +θ, towards the next angle.
    const std::uint32_t a = base + local[Q[0]] * c32, b = base + local[Q[3]] * c32, c = base + local[Q[2]] * c32,
                        d = base + local[Q[1]] * c32;
    const std::int32_t comp = quad_component.empty() ? 0 : quad_component[q];
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(count); ++j) {
      const std::uint32_t j1 = full && j + 1 == c32 ? 0 : j + 1;
      mesh.hexes.push_back({a + j, b + j, c + j, d + j, a + j1, b + j1, c + j1, d + j1});
      mesh.component_ids.push_back(comp);
    }
  }
  return added;
}

namespace {
// z of a cap polyline (from the axis to the rim) at radius rho: linear along the polyline
// when its r is monotone, else along the straight line between its ends.
double cap_z(const std::vector<Vec2>& cap, double rho) {
  bool monotone = true;
  for (std::size_t i = 1; i < cap.size(); ++i) monotone = monotone && cap[i].x > cap[i - 1].x;
  const Vec2 a = cap.front(), b = cap.back();
  if (!monotone || cap.size() == 2) return a.y + (b.y - a.y) * (rho - a.x) / (b.x - a.x);
  if (rho <= a.x) return a.y;
  for (std::size_t i = 1; i < cap.size(); ++i)
    if (rho <= cap[i].x) {
      const double t = (rho - cap[i - 1].x) / (cap[i].x - cap[i - 1].x);
      return cap[i - 1].y + t * (cap[i].y - cap[i - 1].y);
    }
  return b.y;
}
}  // namespace

std::size_t sweep_core(const CoreSweepInput& in, const Axis& axis, HexMesh& mesh) {
  const int M = in.divisions;
  if (M < 4 || M % 4 != 0) throw GeometryError("core: the angle list must have a multiple of 4 divisions, got " + std::to_string(M));
  if (in.rim.size() < 2 || in.bottom_cap.size() < 2 || in.top_cap.size() < 2) throw GeometryError("core: rim or cap missing");
  const double r_core = in.rim.front().x;
  std::vector<Vec2> rim2(M);
  std::vector<double> cs(M), sn(M);
  for (int j = 0; j < M; ++j) {
    const double t = list_angle(in.phase_rad, j, M);
    cs[j] = std::cos(t);
    sn[j] = std::sin(t);
    rim2[j] = {r_core * cs[j], r_core * sn[j]};
  }
  const QuadMesh disc = mesh_disc_ogrid(rim2);
  const std::size_t nd = disc.nodes.size();
  const CylindricalFrame frame(axis);
  const Vec3 ex = frame.e_x(), ey = frame.e_y();
  const double z_bottom = in.rim.front().y, z_top = in.rim.back().y, span = z_top - z_bottom;
  // Per interior disc node: z on the bottom and the top cap at its radius.
  std::vector<double> zb(nd), zt(nd);
  for (std::size_t d = M; d < nd; ++d) {
    const double rho = std::hypot(disc.nodes[d].x, disc.nodes[d].y);
    zb[d] = cap_z(in.bottom_cap, rho);
    zt[d] = cap_z(in.top_cap, rho);
  }
  const auto base = static_cast<std::uint32_t>(mesh.nodes.size());
  const std::size_t layers = in.rim.size();
  mesh.nodes.reserve(mesh.nodes.size() + layers * nd);
  for (std::size_t k = 0; k < layers; ++k) {
    const Vec2 rz = in.rim[k];
    for (int j = 0; j < M; ++j) mesh.nodes.push_back(place_node(axis, ex, ey, rz, cs[j], sn[j]));
    const double s = span > 0 ? (rz.y - z_bottom) / span : 0.0;
    for (std::size_t d = M; d < nd; ++d) {
      const double z = k == 0 ? zb[d] : k + 1 == layers ? zt[d] : zb[d] + s * (zt[d] - zb[d]);
      mesh.nodes.push_back(axis.point + axis.direction * z + ex * disc.nodes[d].x + ey * disc.nodes[d].y);
    }
  }
  for (std::size_t k = 0; k + 1 < layers; ++k) {
    const auto lo = static_cast<std::uint32_t>(base + k * nd), hi = static_cast<std::uint32_t>(base + (k + 1) * nd);
    for (const Quad& q : disc.quads) {
      mesh.hexes.push_back({lo + q[0], lo + q[1], lo + q[2], lo + q[3], hi + q[0], hi + q[1], hi + q[2], hi + q[3]});
      mesh.component_ids.push_back(in.component);
      mesh.cell_ids.push_back(in.cell);
      mesh.kind_ids.push_back(static_cast<std::int32_t>(CellKind::kCore));
    }
  }
  return disc.quads.size();
}

std::vector<std::vector<std::uint32_t>> extract_grid_rows(const QuadMesh& mesh, const std::vector<std::uint32_t>& quads,
                                                          const std::vector<std::uint32_t>& first_row, int rows,
                                                          const std::string& what) {
  std::unordered_map<std::uint64_t, std::uint32_t> directed;  // (u, v) -> quad index * 4 + position of u
  directed.reserve(quads.size() * 4);
  for (std::uint32_t q : quads)
    for (std::uint32_t i = 0; i < 4; ++i) {
      const Quad& Q = mesh.quads[q];
      directed[(std::uint64_t(Q[i]) << 32) | Q[(i + 1) % 4]] = q * 4 + i;
    }
  std::vector<std::vector<std::uint32_t>> out{first_row};
  for (int k = 0; k < rows; ++k) {
    const auto& row = out.back();
    std::vector<std::uint32_t> next(row.size());
    for (std::size_t i = 0; i + 1 < row.size(); ++i) {
      auto it = directed.find((std::uint64_t(row[i]) << 32) | row[i + 1]);
      if (it == directed.end())
        throw GeometryError(what + ": its quad mesh is not a structured grid (row " + std::to_string(k) + ", node " +
                            std::to_string(i) + "): the region was not meshed mapped");
      const Quad& Q = mesh.quads[it->second / 4];
      const std::uint32_t p = it->second % 4;
      const std::uint32_t up_a = Q[(p + 3) % 4], up_b = Q[(p + 2) % 4];
      if (i == 0) next[0] = up_a;
      else if (next[i] != up_a)
        throw GeometryError(what + ": its quad mesh is not a structured grid (row " + std::to_string(k) + ")");
      next[i + 1] = up_b;
    }
    out.push_back(std::move(next));
  }
  return out;
}

void rotate_piece(HexMesh& piece, const Axis& axis, double angle) {
  const CylindricalFrame frame(axis);
  const Vec3 ex = frame.e_x(), ey = frame.e_y(), ez = axis.direction;
  const double c = std::cos(angle), s = std::sin(angle);
  for (Vec3& p : piece.nodes) {
    const Vec3 d = p - axis.point;
    const double x = dot(d, ex), y = dot(d, ey), z = dot(d, ez);
    p = axis.point + ez * z + ex * (c * x - s * y) + ey * (s * x + c * y);
  }
}

namespace {
// Nodes on faces used by one hex of the mesh (linear time: faces bucketed by smallest id).
std::vector<std::uint32_t> boundary_nodes(const HexMesh& m) {
  const std::size_t n = m.nodes.size(), F = m.hexes.size() * 6;
  std::vector<std::uint32_t> start(n + 1, 0);
  std::vector<std::array<std::uint32_t, 4>> keys(F);
  for (std::size_t h = 0; h < m.hexes.size(); ++h)
    for (int f = 0; f < 6; ++f) {
      std::array<std::uint32_t, 4> k{m.hexes[h][kHexFaces[f][0]], m.hexes[h][kHexFaces[f][1]], m.hexes[h][kHexFaces[f][2]],
                                     m.hexes[h][kHexFaces[f][3]]};
      std::sort(k.begin(), k.end());
      keys[h * 6 + f] = k;
      start[k[0] + 1]++;
    }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<std::uint32_t> order(F), fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < F; ++i) order[fill[keys[i][0]]++] = static_cast<std::uint32_t>(i);
  std::vector<char> on(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t b = start[v], e = start[v + 1];
    for (std::uint32_t i = b; i < e; ++i) {
      int same = 0;
      for (std::uint32_t j = b; j < e; ++j) same += keys[order[i]] == keys[order[j]];
      if (same == 1)
        for (auto x : keys[order[i]]) on[x] = 1;
    }
  }
  std::vector<std::uint32_t> out;
  for (std::size_t v = 0; v < n; ++v)
    if (on[v]) out.push_back(static_cast<std::uint32_t>(v));
  return out;
}

}  // namespace

HexMesh join_pieces(std::vector<HexMesh>& pieces, double tol, std::size_t* merged) {
  HexMesh out;
  std::size_t total_nodes = 0, total_hexes = 0;
  for (const auto& p : pieces) {
    total_nodes += p.nodes.size();
    total_hexes += p.hexes.size();
  }
  if (total_nodes > UINT32_MAX) throw GeometryError("mesh: more than 2^32 nodes");
  // Global index of piece p's node v = offset[p] + v before compaction.
  std::vector<std::uint32_t> offset(pieces.size() + 1, 0);
  for (std::size_t p = 0; p < pieces.size(); ++p) offset[p + 1] = offset[p] + static_cast<std::uint32_t>(pieces[p].nodes.size());
  std::vector<std::uint32_t> rep(total_nodes);
  for (std::uint32_t i = 0; i < total_nodes; ++i) rep[i] = i;
  const double tol2 = tol * tol;
  PointGrid grid(tol);
  auto piece_of = [&](std::uint32_t g) {
    return static_cast<std::size_t>(std::upper_bound(offset.begin(), offset.end(), g) - offset.begin() - 1);
  };
  if (pieces.size() > 1)
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const auto bn = boundary_nodes(pieces[p]);
      for (std::uint32_t v : bn) {
        const Vec3& x = pieces[p].nodes[v];
        const std::uint32_t g = offset[p] + v;
        const std::uint32_t found = grid.find(x, [&](std::uint32_t e) {
          const std::size_t q = piece_of(e);
          return q != p && squared_norm(pieces[q].nodes[e - offset[q]] - x) <= tol2;
        });
        rep[g] = found == PointGrid::kNone ? g : found;
        if (found == PointGrid::kNone) grid.insert(x, g);
      }
    }
  std::vector<std::uint32_t> index(total_nodes, UINT32_MAX);
  out.nodes.reserve(total_nodes);
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t v = 0; v < pieces[p].nodes.size(); ++v) {
      const std::uint32_t g = offset[p] + static_cast<std::uint32_t>(v);
      if (rep[g] == g) {
        index[g] = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes.push_back(pieces[p].nodes[v]);
      }
    }
  if (merged) *merged = total_nodes - out.nodes.size();
  out.hexes.reserve(total_hexes);
  out.component_ids.reserve(total_hexes);
  out.cell_ids.reserve(total_hexes);
  out.kind_ids.reserve(total_hexes);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    HexMesh& m = pieces[p];
    for (Hex h : m.hexes) {
      for (auto& c : h) c = index[rep[offset[p] + c]];
      out.hexes.push_back(h);
    }
    const std::size_t nh = m.hexes.size();
    auto append = [nh](std::vector<std::int32_t>& dst, const std::vector<std::int32_t>& src) {
      if (src.size() == nh) dst.insert(dst.end(), src.begin(), src.end());
      else dst.insert(dst.end(), nh, 0);
    };
    append(out.component_ids, m.component_ids);
    append(out.cell_ids, m.cell_ids);
    append(out.kind_ids, m.kind_ids);
    std::vector<Vec3>().swap(m.nodes);
    std::vector<Hex>().swap(m.hexes);
  }
  return out;
}

}  // namespace symhex::detail
