// OBJ: each `o` / `g` group is one component (neither CGAL nor OpenMesh keeps groups, so
// the split is ours). Vertices are global across groups; each component gets its own
// compact vertex list. Polygons are fan-triangulated; `v/vt/vn` index forms and negative
// (relative) indices are accepted.
#include <algorithm>
#include <array>
#include <map>
#include <vector>

#include "detail/weld_exact_duplicates.h"
#include "io/read_support.h"
#include "symhex/io/read_assembly.h"

namespace symhex {

namespace {

struct Group {
  std::string name;
  int line = 0;  // where it was opened
  bool from_o = false;
  int faces = 0;
  std::vector<std::array<std::int64_t, 3>> triangles;  // global 0-based vertex indices
  std::vector<int> lines;
  std::vector<int> face_of_triangle;
};

bool ignorable_statement(std::string_view k) {
  static const char* const kIgnored[] = {"vt", "vn", "vp", "l", "p", "s", "usemtl", "mtllib", "cstype", "deg",
                                         "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end",
                                         "con", "bmat", "step", "mg", "maplib", "usemap", "lod", "shadow_obj",
                                         "trace_obj", "ctech", "stech", "c_interp", "d_interp", "bevel", "call",
                                         "csh"};
  for (const char* s : kIgnored)
    if (k == s) return true;
  return false;
}

}  // namespace

std::vector<Component> read_obj(std::string_view text, const std::string& source, const std::string& stem,
                                const ReadOptions& options) {
  using detail::throw_read_error;
  std::vector<Vec3> vertices;
  std::vector<int> vertex_lines;
  std::vector<Group> groups;
  std::map<std::string, std::size_t> by_name;
  std::size_t current = static_cast<std::size_t>(-1);

  auto open_group = [&](std::string name, int line, bool from_o) {
    if (name.empty()) name = stem;
    if (current != static_cast<std::size_t>(-1)) {
      Group& g = groups[current];
      if (g.faces == 0) {
        // `o name` directly followed by `g sub`: one object, keep the object's name.
        if (g.from_o && !from_o) return;
        // Empty group that is reopened later by name is fine; one never filled is an error (at the end).
      }
    }
    auto it = by_name.find(name);
    if (it != by_name.end()) {
      current = it->second;
      return;
    }
    by_name.emplace(name, groups.size());
    current = groups.size();
    groups.push_back(Group{name, line, from_o, 0, {}, {}, {}});
  };

  detail::LineCursor cur(text);
  std::vector<std::int64_t> poly;
  while (cur.next_line()) {
    std::string_view key = cur.token();
    if (key.empty() || key[0] == '#') continue;
    if (key == "v") {
      Vec3 p;
      for (int i = 0; i < 3; ++i) {
        std::string_view t = cur.token();
        if (!detail::parse_double(t, p[i]))
          throw_read_error(source, cur.line(),
                           t.empty() ? "vertex needs three coordinates"
                                     : "malformed vertex coordinate " + detail::quoted(t));
      }
      if (!is_finite(p))
        throw_read_error(source, cur.line(),
                         "vertex " + std::to_string(vertices.size() + 1) + " has a non-finite coordinate");
      vertices.push_back(p);
      vertex_lines.push_back(cur.line());
    } else if (key == "f" || key == "fo") {
      if (current == static_cast<std::size_t>(-1)) open_group(stem, cur.line(), false);
      Group& g = groups[current];
      poly.clear();
      for (std::string_view t = cur.token(); !t.empty(); t = cur.token()) {
        long long idx = 0;
        if (!detail::parse_index(t, idx, true))
          throw_read_error(source, cur.line(), "component '" + g.name + "': face " + std::to_string(g.faces) +
                                                   ": malformed vertex index " + detail::quoted(t));
        const long long defined = static_cast<long long>(vertices.size());
        if (idx == 0)
          throw_read_error(source, cur.line(), "component '" + g.name + "': face " + std::to_string(g.faces) +
                                                   " references vertex 0 (OBJ indices start at 1)");
        if (idx < 0) {
          if (-idx > defined)
            throw_read_error(source, cur.line(),
                             "component '" + g.name + "': face " + std::to_string(g.faces) +
                                 " references vertex " + std::to_string(idx) + " (relative), only " +
                                 std::to_string(defined) + " defined");
          poly.push_back(defined + idx);
        } else {
          poly.push_back(idx - 1);  // checked against the final count below (forward references)
        }
      }
      if (poly.size() < 3)
        throw_read_error(source, cur.line(), "component '" + g.name + "': face " + std::to_string(g.faces) +
                                                 " has " + std::to_string(poly.size()) + " vertices, needs 3");
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
        g.triangles.push_back({poly[0], poly[k], poly[k + 1]});
        g.lines.push_back(cur.line());
        g.face_of_triangle.push_back(g.faces);
      }
      ++g.faces;
    } else if (key == "o" || key == "g") {
      open_group(std::string(cur.rest()), cur.line(), key == "o");
    } else if (!ignorable_statement(key)) {
      throw_read_error(source, cur.line(), "not an OBJ statement: " + detail::quoted(key));
    }
  }
  if (groups.empty()) throw_read_error(source, 0, "no faces");

  const std::int64_t defined = static_cast<std::int64_t>(vertices.size());
  std::vector<Component> out;
  std::vector<std::uint32_t> local(vertices.size(), 0xFFFFFFFFu);
  std::vector<std::uint32_t> used;
  for (Group& g : groups) {
    if (g.faces == 0) throw_read_error(source, g.line, "group '" + g.name + "' has no faces");
    for (std::size_t t = 0; t < g.triangles.size(); ++t)
      for (std::int64_t v : g.triangles[t])
        if (v >= defined)
          throw_read_error(source, g.lines[t],
                           "component '" + g.name + "': face " + std::to_string(g.face_of_triangle[t]) +
                               " references vertex " + std::to_string(v + 1) + ", only " +
                               std::to_string(defined) + " defined");
    // Compact vertex list in file order of the vertices used.
    used.clear();
    for (auto& tri : g.triangles)
      for (std::int64_t v : tri)
        if (local[v] == 0xFFFFFFFFu) {
          local[v] = 0;
          used.push_back(static_cast<std::uint32_t>(v));
        }
    std::sort(used.begin(), used.end());
    Component c;
    c.name = g.name;
    c.source = source;
    c.first_line = g.line;
    c.mesh.vertices.reserve(used.size());
    for (std::size_t i = 0; i < used.size(); ++i) {
      local[used[i]] = static_cast<std::uint32_t>(i);
      c.mesh.vertices.push_back(vertices[used[i]]);
    }
    c.mesh.triangles.reserve(g.triangles.size());
    for (auto& tri : g.triangles)
      c.mesh.triangles.push_back({local[tri[0]], local[tri[1]], local[tri[2]]});
    for (std::uint32_t v : used) local[v] = 0xFFFFFFFFu;
    c.triangle_lines = std::move(g.lines);
    if (options.weld_exact_duplicates) detail::weld_exact_duplicates(c.mesh);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace symhex
