// STL, ASCII (several `solid` blocks = several components) and binary. STL is a triangle
// soup: exactly coincident vertices are always welded.
#include <cstring>
#include <vector>

#include "detail/weld_exact_duplicates.h"
#include "io/read_support.h"
#include "symhex/io/read_assembly.h"

namespace symhex {

namespace {

using detail::throw_read_error;

bool starts_with_solid(std::string_view b) {
  std::size_t i = 0;
  while (i < b.size() && (detail::is_blank(b[i]) || b[i] == '\n')) ++i;
  return b.size() - i >= 5 && detail::iequals(b.substr(i, 5), "solid");
}

// No control bytes (other than white space) in the first kilobyte.
bool is_text(std::string_view b) {
  std::string_view head = b.substr(0, std::min<std::size_t>(b.size(), 1024));
  for (char c : head)
    if (static_cast<unsigned char>(c) < 9 || (static_cast<unsigned char>(c) > 13 && static_cast<unsigned char>(c) < 32))
      return false;
  return true;
}

// Plain text with a `facet` keyword in the first bytes: an ASCII STL whose size happens to
// match the binary formula.
bool looks_like_ascii(std::string_view b) {
  std::string_view head = b.substr(0, std::min<std::size_t>(b.size(), 1024));
  return is_text(b) && (head.find("facet") != std::string_view::npos || head.find("FACET") != std::string_view::npos);
}

std::vector<Component> read_binary(std::string_view b, const std::string& source, const std::string& stem) {
  std::uint32_t n = 0;
  std::memcpy(&n, b.data() + 80, 4);
  Component c;
  c.name = stem;
  c.source = source;
  c.mesh.vertices.resize(3 * static_cast<std::size_t>(n));
  c.mesh.triangles.resize(n);
  const char* p = b.data() + 84;
  for (std::uint32_t t = 0; t < n; ++t, p += 50) {
    float f[9];
    std::memcpy(f, p + 12, sizeof f);
    for (int k = 0; k < 3; ++k) {
      Vec3 v{f[3 * k], f[3 * k + 1], f[3 * k + 2]};
      if (!is_finite(v))
        throw_read_error(source, 0, "triangle " + std::to_string(t) + " has a non-finite coordinate");
      c.mesh.vertices[3 * t + k] = v;
      c.mesh.triangles[t][k] = 3 * t + k;
    }
  }
  if (n == 0) throw_read_error(source, 0, "binary STL with no triangles");
  detail::weld_exact_duplicates(c.mesh);
  std::vector<Component> out;
  out.push_back(std::move(c));
  return out;
}

std::vector<Component> read_ascii(std::string_view text, const std::string& source, const std::string& stem) {
  detail::LineCursor cur(text);
  std::vector<Component> out;
  // Next token anywhere (across lines); empty at the end of the file.
  auto next = [&]() -> std::string_view {
    for (;;) {
      std::string_view t = cur.token();
      if (!t.empty()) return t;
      if (!cur.next_line()) return {};
    }
  };
  auto expect = [&](std::string_view t, const char* keyword, const std::string& solid) {
    if (t.empty())
      throw_read_error(source, cur.line(),
                       "truncated: file ends inside solid '" + solid + "' (expected '" + keyword + "')");
    if (!detail::iequals(t, keyword))
      throw_read_error(source, cur.line(), std::string("expected '") + keyword + "', found " + detail::quoted(t));
  };
  cur.next_line();
  for (std::string_view t = next(); !t.empty(); t = next()) {
    if (!detail::iequals(t, "solid"))
      throw_read_error(source, cur.line(), "expected 'solid', found " + detail::quoted(t));
    Component c;
    c.name = std::string(cur.rest());
    c.source = source;
    c.first_line = cur.line();
    const std::string label = c.name;
    for (;;) {
      t = next();
      if (t.empty())
        throw_read_error(source, cur.line(), "truncated: file ends inside solid '" + label + "' (expected 'endsolid')");
      if (detail::iequals(t, "endsolid")) {
        cur.rest();
        break;
      }
      expect(t, "facet", label);
      const int facet_line = cur.line();
      // Skip "normal nx ny nz" (not used: orientation comes from the vertex order).
      t = next();
      if (detail::iequals(t, "normal")) {
        for (int k = 0; k < 3; ++k) next();
        t = next();
      }
      expect(t, "outer", label);
      expect(next(), "loop", label);
      std::size_t first = c.mesh.vertices.size();
      for (;;) {
        t = next();
        if (t.empty() || !detail::iequals(t, "vertex")) break;
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
          std::string_view s = cur.token();
          if (!detail::parse_double(s, p[k]))
            throw_read_error(source, cur.line(),
                             s.empty() ? "vertex needs three coordinates" : "malformed coordinate " + detail::quoted(s));
        }
        if (!is_finite(p))
          throw_read_error(source, cur.line(),
                           "component '" + label + "': triangle " + std::to_string(c.mesh.triangles.size()) +
                               " has a non-finite coordinate");
        c.mesh.vertices.push_back(p);
      }
      expect(t, "endloop", label);
      const std::size_t n = c.mesh.vertices.size() - first;
      if (n < 3)
        throw_read_error(source, facet_line, "facet with " + std::to_string(n) + " vertices, needs 3");
      for (std::size_t k = 1; k + 1 < n; ++k) {
        c.mesh.triangles.push_back({static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(first + k),
                                    static_cast<std::uint32_t>(first + k + 1)});
        c.triangle_lines.push_back(facet_line);
      }
      expect(next(), "endfacet", label);
    }
    if (c.mesh.triangles.empty())
      throw_read_error(source, c.first_line, "solid '" + label + "' has no facets");
    detail::weld_exact_duplicates(c.mesh);
    out.push_back(std::move(c));
  }
  if (out.empty()) throw_read_error(source, 0, "no 'solid' in the file");
  // One solid: the file stem names it (exporters write "Created by ..." as the solid name).
  if (out.size() == 1) out[0].name = stem;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i].name.empty()) out[i].name = stem + "_" + std::to_string(i + 1);
  return out;
}

}  // namespace

std::vector<Component> read_stl(std::string_view b, const std::string& source, const std::string& stem,
                                const ReadOptions&) {
  if (b.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, b.data() + 80, 4);
    const bool size_matches = 84 + 50ull * n == b.size();
    if (size_matches && !(starts_with_solid(b) && looks_like_ascii(b))) return read_binary(b, source, stem);
    if (!starts_with_solid(b) || !is_text(b))
      throw_read_error(source, 0,
                       "binary STL header announces " + std::to_string(n) + " triangles (" +
                           std::to_string(84 + 50ull * n) + " bytes) but the file has " + std::to_string(b.size()) +
                           " bytes");
  }
  if (!starts_with_solid(b))
    throw_read_error(source, 0, "not an STL file: no 'solid' keyword and too short (" + std::to_string(b.size()) +
                                    " bytes) for a binary STL");
  return read_ascii(b, source, stem);
}

}  // namespace symhex
