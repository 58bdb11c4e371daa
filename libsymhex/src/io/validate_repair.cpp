// --repair: weld near-coincident vertices, drop degenerate triangles, re-orient triangles
// that disagree with their neighbours, reverse inside-out shells. Each step reports what
// it changed; validation runs afterwards on the result.
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>

#include <cstdio>
#include <vector>

#include "detail/to_surface_mesh.h"
#include "detail/weld_exact_duplicates.h"
#include "io/validate_support.h"

namespace symhex::detail {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Keeps the triangles (and their source lines) for which keep[t] is true.
void filter_triangles(Component& c, const std::vector<char>& keep) {
  std::size_t w = 0;
  const bool lines = c.triangle_lines.size() == c.mesh.triangles.size();
  for (std::size_t t = 0; t < c.mesh.triangles.size(); ++t) {
    if (!keep[t]) continue;
    c.mesh.triangles[w] = c.mesh.triangles[t];
    if (lines) c.triangle_lines[w] = c.triangle_lines[t];
    ++w;
  }
  c.mesh.triangles.resize(w);
  if (lines) c.triangle_lines.resize(w);
}

void flip(std::array<std::uint32_t, 3>& t) { std::swap(t[1], t[2]); }

// Flips the smaller part of every patch of triangles connected through 2-triangle edges so
// that each pair agrees; returns the number of triangles flipped.
std::size_t orient_patches(TriangleMesh& m, std::size_t& patches) {
  patches = 0;
  const std::size_t n = m.triangles.size();
  const std::vector<EdgeUse> e = collect_edge_uses(m);
  std::vector<std::uint32_t> start(n + 1, 0);
  struct Link { std::uint32_t other; char same; };
  std::vector<std::pair<std::uint32_t, Link>> links;
  for (std::size_t i = 0; i < e.size();) {
    std::size_t j = i + 1;
    while (j < e.size() && e[j].a == e[i].a && e[j].b == e[i].b) ++j;
    if (j - i == 2) {
      const char same = e[i].forward == e[i + 1].forward;
      links.push_back({e[i].tri, {e[i + 1].tri, same}});
      links.push_back({e[i + 1].tri, {e[i].tri, same}});
    }
    i = j;
  }
  for (auto& l : links) ++start[l.first + 1];
  for (std::size_t t = 0; t < n; ++t) start[t + 1] += start[t];
  std::vector<Link> adj(links.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (auto& l : links) adj[fill[l.first]++] = l.second;

  std::vector<char> state(n, -1);  // -1 unvisited, 0 keep, 1 flip
  std::vector<std::uint32_t> patch, queue;
  std::size_t flipped = 0;
  for (std::uint32_t s = 0; s < n; ++s) {
    if (state[s] != -1) continue;
    ++patches;
    patch.clear();
    queue.assign(1, s);
    state[s] = 0;
    while (!queue.empty()) {
      const std::uint32_t t = queue.back();
      queue.pop_back();
      patch.push_back(t);
      for (std::uint32_t k = start[t]; k < start[t + 1]; ++k) {
        const Link& l = adj[k];
        if (state[l.other] != -1) continue;  // a conflict (non-orientable) is left for validation
        state[l.other] = static_cast<char>(state[t] ^ l.same);
        queue.push_back(l.other);
      }
    }
    std::size_t f = 0;
    for (std::uint32_t t : patch) f += state[t];
    const bool invert = 2 * f > patch.size();
    for (std::uint32_t t : patch)
      if (state[t] ^ invert) {
        flip(m.triangles[t]);
        ++flipped;
      }
  }
  return flipped;
}

bool same_orientation(const std::array<std::uint32_t, 3>& a, const std::array<std::uint32_t, 3>& b) {
  for (int r = 0; r < 3; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
  return false;
}

}  // namespace

std::vector<std::string> repair_component(Component& c, const Tolerance& tolerance) {
  std::vector<std::string> out;
  TriangleMesh& m = c.mesh;

  const double d = tolerance.weld_abs();
  if (std::size_t merged = weld_near_vertices(m, d))
    out.push_back("welded " + plural(merged, "vertex") + " closer than " + fmt(d) + " to a neighbour");
  // "vertexs" is not a word:
  if (!out.empty()) {
    std::string& s = out.back();
    if (auto p = s.find("vertexs"); p != std::string::npos) s.replace(p, 7, "vertices");
  }

  {
    std::vector<char> keep(m.triangles.size(), 1);
    std::size_t dropped = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tri = m.triangles[t];
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
        keep[t] = 0;
        ++dropped;
      }
    }
    if (dropped) {
      filter_triangles(c, keep);
      out.push_back("removed " + plural(dropped, "degenerate triangle") + " (repeated vertex)");
    }
  }

  // Non-manifold edges: CGAL's soup orientation duplicates the vertices of such edges, which
  // separates shells that only touch along edges (the result may still self-intersect there).
  if (const EdgeReport nm = analyze_edges(m); nm.non_manifold) {
    std::vector<Epick::Point_3> points;
    points.reserve(m.vertices.size());
    for (const Vec3& p : m.vertices) points.emplace_back(p.x, p.y, p.z);
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(m.triangles.size());
    for (const auto& t : m.triangles) polygons.push_back({t[0], t[1], t[2]});
    CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons);
    if (polygons.size() == m.triangles.size()) {
      const TriangleMesh original = m;
      std::size_t reoriented = 0;
      const std::size_t added = points.size() - m.vertices.size();
      for (std::size_t i = m.vertices.size(); i < points.size(); ++i)
        m.vertices.push_back({points[i].x(), points[i].y(), points[i].z()});
      for (std::size_t t = 0; t < polygons.size(); ++t) {
        std::array<std::uint32_t, 3> tri{static_cast<std::uint32_t>(polygons[t][0]),
                                         static_cast<std::uint32_t>(polygons[t][1]),
                                         static_cast<std::uint32_t>(polygons[t][2])};
        std::array<std::uint32_t, 3> old = m.triangles[t];
        // Same triangle up to duplicated vertices: compare positions to tell a reversal.
        bool same = false;
        for (int r = 0; r < 3 && !same; ++r)
          same = m.vertices[tri[0]] == m.vertices[old[r]] && m.vertices[tri[1]] == m.vertices[old[(r + 1) % 3]];
        if (!same) ++reoriented;
        m.triangles[t] = tri;
      }
      if (analyze_edges(m).boundary) {
        m = original;  // splitting opened the mesh: the edges were not shells touching; keep the error
      } else {
      out.push_back("split " + plural(nm.non_manifold, "non-manifold edge") + " by duplicating " +
                    plural(added, "vertex") + (reoriented ? ", re-oriented " + plural(reoriented, "triangle") : ""));
      if (auto p = out.back().find("vertexs"); p != std::string::npos) out.back().replace(p, 7, "vertices");
      }
    }
  }

  std::size_t patches = 0;
  if (std::size_t flipped = orient_patches(m, patches))
    out.push_back("re-oriented " + plural(flipped, "triangle") + " to agree with their neighbours");

  const EdgeReport e = analyze_edges(m);
  const bool closed_manifold = !e.boundary && !e.non_manifold && !e.misoriented;

  std::size_t collinear = 0;
  for (const auto& t : m.triangles)
    if (is_collinear(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]])) ++collinear;

  if (closed_manifold) {
    SurfaceMesh sm;
    if (to_surface_mesh(m, sm)) {
      namespace PMP = CGAL::Polygon_mesh_processing;
      if (collinear) {
        const std::size_t before = sm.number_of_faces();
        PMP::remove_degenerate_faces(sm);
        sm.collect_garbage();
        const std::size_t after = sm.number_of_faces();
        TriangleMesh back = from_surface_mesh(sm);
        std::size_t left = 0;
        for (const auto& t : back.triangles)
          if (is_collinear(back.vertices[t[0]], back.vertices[t[1]], back.vertices[t[2]])) ++left;
        m = std::move(back);
        c.triangle_lines.clear();  // faces were collapsed and flipped: lines no longer map
        out.push_back("removed " + plural(collinear - std::min(collinear, left), "zero-area triangle") + " (" +
                      std::to_string(before - after) + " faces fewer after edge collapses)");
        to_surface_mesh(m, sm);
      }
      // Inside-out shells, nested shells (cavities) taken into account; one shell needs
      // only the sign of its volume (below).
      if (patches > 1) {
      const TriangleMesh before = m;
      PMP::orient_to_bound_a_volume(sm);
      TriangleMesh after = from_surface_mesh(sm);
      std::size_t reversed = 0;
      if (after.triangles.size() == before.triangles.size()) {
        for (std::size_t t = 0; t < before.triangles.size(); ++t)
          if (!same_orientation(before.triangles[t], after.triangles[t])) ++reversed;
        if (reversed) {
          m.triangles = after.triangles;
          out.push_back("reversed " + plural(reversed, "triangle") + " of inside-out shells");
        }
      }
      return out;
      }
    }
  }
  if (m.volume() < 0) {
    for (auto& t : m.triangles) flip(t);
    out.push_back("reversed all " + plural(m.triangles.size(), "triangle") + " (the part was inside-out)");
  }
  return out;
}

}  // namespace symhex::detail
