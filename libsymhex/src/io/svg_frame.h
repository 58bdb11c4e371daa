#pragma once
// Internal helper of the SVG writers (meridian.svg, profiles.svg): the (r, z) drawing
// frame (r right, z up, the axis r = 0 always inside), the <svg> opening with its white
// background, and XML escaping of names. One place, so both pictures scale alike.
#include <algorithm>
#include <ostream>
#include <string>

#include "symhex/core/bbox.h"

namespace symhex::detail {

/// Maps (r, z) to SVG pixels: the longer side of the box spans 760 px, 20 px padding,
/// `legend_width` px to the right of the drawing for a legend.
struct SvgFrame {
  BBox box;              ///< the drawn (r, z) box (x = r, y = z), extended to r = 0
  double w = 0, h = 0;   ///< box width and height (model units)
  double scale = 1;      ///< pixels per model unit
  double pad = 20;       ///< pixels around the drawing
  double width = 0;      ///< the picture's width in pixels, legend included
  double height = 0;     ///< the picture's height in pixels

  double x(double r) const { return pad + (r - box.min.x) * scale; }
  double y(double z) const { return pad + (box.max.y - z) * scale; }
};

/// The frame of the points extended into `box` (x = r, y = z); an empty box draws [0,1]^2.
inline SvgFrame make_svg_frame(BBox box, double legend_width) {
  if (box.empty()) box.extend({0, 0, 0}), box.extend({1, 1, 0});
  box.extend({0, box.min.y, 0});
  SvgFrame f;
  f.box = box;
  // A degenerate box (all points on one line) still gets a finite scale.
  f.w = std::max(box.max.x - box.min.x, 1e-12);
  f.h = std::max(box.max.y - box.min.y, 1e-12);
  f.scale = 760.0 / std::max(f.w, f.h);
  f.width = f.w * f.scale + 2 * f.pad + legend_width;
  f.height = f.h * f.scale + 2 * f.pad;
  return f;
}

/// Writes `<svg ...>`, then `defs` verbatim (may be empty), then the white background.
inline void write_svg_open(std::ostream& s, const SvgFrame& f, const std::string& defs = std::string()) {
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.width << "\" height=\"" << f.height
    << "\" viewBox=\"0 0 " << f.width << " " << f.height << "\">\n"
    << defs << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

/// `s` with <, > and & escaped for SVG text.
inline std::string escape_xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

}  // namespace symhex::detail
