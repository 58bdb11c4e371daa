// The toothed disc fixture (fixtures.h): a spur-gear-like part from two extrusion layers.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "models/fixtures.h"
#include "symhex/core/error.h"

namespace symhex::models {

Fixture make_toothed_disc(int n_teeth, int segments, const ToothedDiscParams& p) {
  if (n_teeth < 2) throw GeometryError("make_toothed_disc: need at least 2 teeth, got " + std::to_string(n_teeth));
  if (!(p.bore_radius > 0 && p.bore_radius < p.hub_radius && p.hub_radius < p.root_radius &&
        p.root_radius < p.tip_radius && p.thickness > 0 && p.hub_height >= p.thickness &&
        p.root_share > 0 && p.tip_share > 0 && p.root_share + p.tip_share < 1))
    throw GeometryError("make_toothed_disc: inconsistent dimensions");
  // One period per tooth: the root arc (facets of about 2π/segments), the rising flank, the
  // tip land, the falling flank; the next period starts on the root circle.
  const int root_facets = p.root_facets > 0 ? p.root_facets : std::max(1, segments / n_teeth);
  const double flank = 0.5 * (1 - p.root_share - p.tip_share);
  std::vector<Vec2> outline;
  auto polar = [](double r, double t) { return Vec2{r * std::cos(t), r * std::sin(t)}; };
  for (int k = 0; k < n_teeth; ++k) {
    const double t0 = division_angle(k, n_teeth), period = 2 * M_PI / n_teeth;
    for (int i = 0; i <= root_facets; ++i) outline.push_back(polar(p.root_radius, t0 + period * p.root_share * i / root_facets));
    outline.push_back(polar(p.tip_radius, t0 + period * (p.root_share + flank)));
    outline.push_back(polar(p.tip_radius, t0 + period * (p.root_share + flank + p.tip_share)));
  }
  Polygon2 disc;
  disc.outer = outline;
  disc.holes.push_back(make_regular_polygon({0, 0}, p.bore_radius, segments));
  std::vector<ExtrusionLayer> layers{{disc, 0, p.thickness}};
  double volume = polygon_area(disc) * p.thickness;
  if (p.hub_height > p.thickness) {
    Polygon2 hub;
    hub.outer = make_regular_polygon({0, 0}, p.hub_radius, segments);
    hub.holes.push_back(disc.holes[0]);
    layers.push_back({hub, p.thickness, p.hub_height});
    volume += polygon_area(hub) * (p.hub_height - p.thickness);
  }
  Fixture f;
  f.mesh = extrude_layers(layers);
  f.faceted_volume = volume;
  f.smooth_volume = std::numeric_limits<double>::quiet_NaN();
  f.order = n_teeth;
  f.symmetry = "C" + std::to_string(n_teeth) + ": " + std::to_string(n_teeth) + " straight teeth; bore and hub axisymmetric";
  return f;
}

}  // namespace symhex::models
