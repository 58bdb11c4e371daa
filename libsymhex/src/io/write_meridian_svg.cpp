#include "symhex/io/write_meridian_svg.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/svg_frame.h"

namespace symhex {

namespace {
const char* kPalette[] = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948",
                          "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
}  // namespace

std::string meridian_svg(const MeridianArrangement& m, const std::vector<std::string>& names) {
  BBox box;
  for (const Vec2& v : m.vertices) box.extend({v.x, v.y, 0});
  for (const auto& f : m.footprints)
    for (const auto& L : f.loops)
      for (const Vec2& v : L) box.extend({v.x, v.y, 0});
  const detail::SvgFrame frame = detail::make_svg_frame(box, 160);
  const double W = frame.width, pad = frame.pad;
  auto X = [&](double r) { return frame.x(r); };
  auto Y = [&](double z) { return frame.y(z); };
  std::ostringstream s;
  s.precision(6);
  detail::write_svg_open(s, frame,
                         "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
                         "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#333\" "
                         "stroke-width=\"1\"/></pattern></defs>\n");
  s << "<title>meridian arrangement (r right, z up)</title>\n";
  for (const auto& r : m.regions) {
    if (r.component < 0) continue;
    s << "<path fill-rule=\"evenodd\" fill=\"" << kPalette[r.component % 10] << "\" fill-opacity=\"0.35\" d=\"";
    for (const auto& loop : r.loops) {
      for (std::size_t i = 0; i < loop.size(); ++i)
        s << (i ? "L" : "M") << X(m.vertices[loop[i]].x) << " " << Y(m.vertices[loop[i]].y) << " ";
      s << "Z ";
    }
    s << "\"/>\n";
  }
  for (const auto& f : m.footprints) {
    s << "<path fill-rule=\"evenodd\" fill=\"url(#hatch)\" stroke=\"#333\" stroke-width=\"0.8\" d=\"";
    for (const auto& L : f.loops) {
      for (std::size_t i = 0; i < L.size(); ++i) s << (i ? "L" : "M") << X(L[i].x) << " " << Y(L[i].y) << " ";
      s << "Z ";
    }
    s << "\"/>\n";
    if (!f.loops.empty() && !f.loops[0].empty()) {
      Vec2 c{0, 0};
      for (const Vec2& v : f.loops[0]) c = c + v;
      c = c * (1.0 / f.loops[0].size());
      s << "<text x=\"" << X(c.x) << "\" y=\"" << Y(c.y) << "\" font-size=\"11\" font-family=\"sans-serif\" "
        << "text-anchor=\"middle\">C" << f.order << "</text>\n";
    }
  }
  for (const auto& e : m.edges) {
    const Vec2 a = m.vertices[e.vertices[0]], b = m.vertices[e.vertices[1]];
    const bool shared = e.labels.size() >= 2;
    std::string colour = e.labels.empty() ? "#333" : (shared ? "#000" : kPalette[e.labels[0][0] % 10]);
    s << "<line x1=\"" << X(a.x) << "\" y1=\"" << Y(a.y) << "\" x2=\"" << X(b.x) << "\" y2=\"" << Y(b.y)
      << "\" stroke=\"" << colour << "\" stroke-width=\"" << (shared ? 3.5 : 1.2) << "\""
      << (e.on_axis ? " stroke-dasharray=\"4 3\"" : "") << "/>\n";
  }
  s << "<line x1=\"" << X(0) << "\" y1=\"" << Y(frame.box.min.y) << "\" x2=\"" << X(0) << "\" y2=\"" << Y(frame.box.max.y)
    << "\" stroke=\"#888\" stroke-dasharray=\"8 4 2 4\"/>\n";
  for (std::size_t c = 0; c < names.size(); ++c)
    s << "<rect x=\"" << W - 150 << "\" y=\"" << pad + 18 * c << "\" width=\"12\" height=\"12\" fill=\""
      << kPalette[c % 10] << "\"/><text x=\"" << W - 132 << "\" y=\"" << pad + 18 * c + 11
      << "\" font-size=\"12\" font-family=\"sans-serif\">" << detail::escape_xml(names[c]) << "</text>\n";
  s << "<text x=\"" << W - 150 << "\" y=\"" << pad + 18 * names.size() + 11
    << "\" font-size=\"11\" font-family=\"sans-serif\">bold: interface</text>\n</svg>\n";
  return s.str();
}

}  // namespace symhex
