// OFF (also COFF / NOFF / CNOFF): one component named after the file stem. Indices are
// 0-based; polygons are fan-triangulated; colours and normals after the numbers are ignored.
#include <vector>

#include "detail/weld_exact_duplicates.h"
#include "io/read_support.h"
#include "symhex/io/read_assembly.h"

namespace symhex {

std::vector<Component> read_off(std::string_view text, const std::string& source, const std::string& stem,
                                const ReadOptions& options) {
  using detail::throw_read_error;
  detail::LineCursor cur(text);
  // Tokens over lines, remembering the line of each token.
  std::string_view tok;
  auto next_token = [&]() -> std::string_view {
    for (;;) {
      std::string_view t = cur.token();
      if (!t.empty() && t[0] != '#') return t;
      if (!t.empty()) cur.rest();  // comment: skip the rest of the line
      if (!cur.next_line()) return {};
    }
  };
  if (!cur.next_line()) throw_read_error(source, 0, "empty file");
  tok = next_token();
  if (!(tok == "OFF" || tok == "COFF" || tok == "NOFF" || tok == "CNOFF"))
    throw_read_error(source, cur.line(), "not an OFF file: expected 'OFF', found " + detail::quoted(tok));
  long long counts[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    tok = next_token();
    if (tok.empty()) throw_read_error(source, cur.line(), "truncated header: expected vertex, face and edge counts");
    if (!detail::parse_index(tok, counts[i], false) || counts[i] < 0)
      throw_read_error(source, cur.line(), "malformed count " + detail::quoted(tok));
  }
  const long long nv = counts[0], nf = counts[1];
  if (nv > 0xFFFFFFF0ll || nf > 0xFFFFFFF0ll) throw_read_error(source, cur.line(), "counts too large");
  cur.rest();

  Component c;
  c.name = stem;
  c.source = source;
  c.first_line = 1;
  c.mesh.vertices.reserve(static_cast<std::size_t>(nv));
  auto next_record_line = [&]() {
    while (cur.next_line())
      if (!cur.at_line_end()) {
        std::string_view t = cur.token();
        if (t[0] == '#') continue;
        return t;
      }
    return std::string_view();
  };
  for (long long i = 0; i < nv; ++i) {
    std::string_view t = next_record_line();
    if (t.empty())
      throw_read_error(source, cur.line(), "truncated: " + std::to_string(nv) + " vertices announced, file ends after " +
                                               std::to_string(i));
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (k > 0) t = cur.token();
      if (!detail::parse_double(t, p[k]))
        throw_read_error(source, cur.line(),
                         t.empty() ? "vertex " + std::to_string(i) + " needs three coordinates"
                                   : "vertex " + std::to_string(i) + ": malformed coordinate " + detail::quoted(t));
    }
    if (!is_finite(p)) throw_read_error(source, cur.line(), "vertex " + std::to_string(i) + " has a non-finite coordinate");
    c.mesh.vertices.push_back(p);
  }
  std::vector<long long> poly;
  for (long long f = 0; f < nf; ++f) {
    std::string_view t = next_record_line();
    if (t.empty())
      throw_read_error(source, cur.line(), "truncated: " + std::to_string(nf) + " faces announced, file ends after " +
                                               std::to_string(f));
    long long n = 0;
    if (!detail::parse_index(t, n, false) || n < 0)
      throw_read_error(source, cur.line(), "face " + std::to_string(f) + ": malformed vertex count " + detail::quoted(t));
    if (n < 3)
      throw_read_error(source, cur.line(),
                       "component '" + stem + "': face " + std::to_string(f) + " has " + std::to_string(n) +
                           " vertices, needs 3");
    poly.clear();
    for (long long k = 0; k < n; ++k) {
      std::string_view s = cur.token();
      long long idx = 0;
      if (s.empty())
        throw_read_error(source, cur.line(), "face " + std::to_string(f) + ": " + std::to_string(n) +
                                                 " vertices announced, " + std::to_string(k) + " given");
      if (!detail::parse_index(s, idx, false))
        throw_read_error(source, cur.line(), "face " + std::to_string(f) + ": malformed vertex index " + detail::quoted(s));
      if (idx < 0 || idx >= nv)
        throw_read_error(source, cur.line(),
                         "component '" + stem + "': face " + std::to_string(f) + " references vertex " +
                             std::to_string(idx) + ", only " + std::to_string(nv) + " defined");
      poly.push_back(idx);
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      c.mesh.triangles.push_back({static_cast<std::uint32_t>(poly[0]), static_cast<std::uint32_t>(poly[k]),
                                  static_cast<std::uint32_t>(poly[k + 1])});
      c.triangle_lines.push_back(cur.line());
    }
  }
  if (nf == 0) throw_read_error(source, 0, "component '" + stem + "': no faces");
  if (options.weld_exact_duplicates) detail::weld_exact_duplicates(c.mesh);
  std::vector<Component> out;
  out.push_back(std::move(c));
  return out;
}

}  // namespace symhex
