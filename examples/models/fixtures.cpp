#include "models/fixtures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "symhex/core/error.h"

namespace symhex::models {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Axis kZ{{0, 0, 0}, {0, 0, 1}};

double hole_radius_for(int n, const PlateParams& p) {
  if (p.hole_radius > 0) return p.hole_radius;
  return std::min(4.0, 0.3 * 2 * M_PI * p.pitch_radius / std::max(n, 1));
}

Vec2 hole_center(int j, int n, const PlateParams& p) {
  const double t = division_angle(j, n, p.hole_phase);
  return {p.pitch_radius * std::cos(t), p.pitch_radius * std::sin(t)};
}

Polygon2 plate_region(int rim_segments, const PlateParams& p) {
  Polygon2 r;
  r.outer = make_regular_polygon({0, 0}, p.outer_radius, rim_segments);
  r.holes.push_back(make_regular_polygon({0, 0}, p.bore_radius, p.bore_segments > 0 ? p.bore_segments : rim_segments));
  return r;
}

double plate_faceted_area(int rim_segments, const PlateParams& p) {
  return regular_polygon_area(p.outer_radius, rim_segments) -
         regular_polygon_area(p.bore_radius, p.bore_segments > 0 ? p.bore_segments : rim_segments);
}

double plate_smooth_area(const PlateParams& p) {
  return M_PI * (p.outer_radius * p.outer_radius - p.bore_radius * p.bore_radius);
}

// Holes at the given pattern positions (plus optional extra holes), extruded through the plate.
Fixture plate_with_holes(const std::vector<Vec2>& centers, const std::vector<double>& radii, int rim_segments,
                         int hole_segments, const PlateParams& p) {
  Polygon2 r = plate_region(rim_segments, p);
  double faceted = plate_faceted_area(rim_segments, p), smooth = plate_smooth_area(p);
  for (std::size_t j = 0; j < centers.size(); ++j) {
    r.holes.push_back(make_regular_polygon(centers[j], radii[j], hole_segments));
    faceted -= regular_polygon_area(radii[j], hole_segments);
    smooth -= M_PI * radii[j] * radii[j];
  }
  Fixture f;
  f.mesh = extrude_polygon(r, 0, p.thickness);
  f.faceted_volume = faceted * p.thickness;
  f.smooth_volume = smooth * p.thickness;
  return f;
}

void check_n(int n, const char* what) {
  if (n < 1) throw GeometryError(std::string(what) + ": need at least one feature, got " + std::to_string(n));
}

}  // namespace

Fixture make_flange(int n_holes, int rim_segments, int hole_segments, const PlateParams& p) {
  check_n(n_holes, "make_flange");
  const double rh = hole_radius_for(n_holes, p);
  std::vector<Vec2> c;
  for (int j = 0; j < n_holes; ++j) c.push_back(hole_center(j, n_holes, p));
  Fixture f = plate_with_holes(c, std::vector<double>(c.size(), rh), rim_segments, hole_segments, p);
  f.order = n_holes >= 2 ? n_holes : 1;
  f.symmetry = "C" + std::to_string(n_holes) + ": " + std::to_string(n_holes) + " through holes on the pitch circle";
  return f;
}

Fixture make_single_port_flange(int rim_segments, int hole_segments, const PlateParams& p) {
  Fixture f = make_flange(1, rim_segments, hole_segments, p);
  f.order = 1;
  f.symmetry = "none: a single through port";
  return f;
}

Fixture make_flange_missing_hole(int n_holes, int missing, int rim_segments, int hole_segments, const PlateParams& p) {
  check_n(n_holes, "make_flange_missing_hole");
  const double rh = hole_radius_for(n_holes, p);
  std::vector<Vec2> c;
  for (int j = 0; j < n_holes; ++j)
    if (j != missing) c.push_back(hole_center(j, n_holes, p));
  Fixture f = plate_with_holes(c, std::vector<double>(c.size(), rh), rim_segments, hole_segments, p);
  f.order = 1;
  f.symmetry = "none: " + std::to_string(n_holes - 1) + " of " + std::to_string(n_holes) +
               " pattern positions drilled (hole " + std::to_string(missing) + " missing)";
  return f;
}

Fixture make_flange_with_dowel(int n_holes, int rim_segments, int hole_segments, const PlateParams& p) {
  check_n(n_holes, "make_flange_with_dowel");
  const double rh = hole_radius_for(n_holes, p);
  std::vector<Vec2> c;
  for (int j = 0; j < n_holes; ++j) c.push_back(hole_center(j, n_holes, p));
  std::vector<double> radii(c.size(), rh);
  const double t = p.hole_phase + M_PI / n_holes;
  c.push_back({0.8 * p.pitch_radius * std::cos(t), 0.8 * p.pitch_radius * std::sin(t)});
  radii.push_back(0.5 * rh);
  Fixture f = plate_with_holes(c, radii, rim_segments, hole_segments, p);
  f.order = 1;
  f.symmetry = "none overall: C" + std::to_string(n_holes) + " holes plus one odd dowel hole";
  return f;
}

Fixture make_blind_holes(int n_holes, int rim_segments, int hole_segments, double depth, const PlateParams& p) {
  check_n(n_holes, "make_blind_holes");
  if (!(depth > 0 && depth < p.thickness)) throw GeometryError("make_blind_holes: need 0 < depth < thickness");
  const double rh = hole_radius_for(n_holes, p), zb = p.thickness - depth;
  Polygon2 drilled = plate_region(rim_segments, p);
  for (int j = 0; j < n_holes; ++j) drilled.holes.push_back(make_regular_polygon(hole_center(j, n_holes, p), rh, hole_segments));
  Fixture f;
  f.mesh = extrude_layers({{plate_region(rim_segments, p), 0, zb}, {drilled, zb, p.thickness}});
  f.faceted_volume =
      (plate_faceted_area(rim_segments, p) * p.thickness - n_holes * regular_polygon_area(rh, hole_segments) * depth);
  f.smooth_volume = plate_smooth_area(p) * p.thickness - n_holes * M_PI * rh * rh * depth;
  f.order = n_holes >= 2 ? n_holes : 1;
  f.symmetry = "C" + std::to_string(n_holes) + ": blind holes from the top face";
  return f;
}

Fixture make_counterbored_holes(int n_holes, int rim_segments, int hole_segments, double cb_radius, double cb_depth,
                                const PlateParams& p) {
  check_n(n_holes, "make_counterbored_holes");
  const double rh = hole_radius_for(n_holes, p);
  if (!(cb_radius > rh && cb_depth > 0 && cb_depth < p.thickness))
    throw GeometryError("make_counterbored_holes: need cb_radius > hole radius and 0 < cb_depth < thickness");
  const double t = p.thickness, zc = t - cb_depth;
  Polygon2 through = plate_region(rim_segments, p), counterbore = through;
  for (int j = 0; j < n_holes; ++j) {
    through.holes.push_back(make_regular_polygon(hole_center(j, n_holes, p), rh, hole_segments));
    counterbore.holes.push_back(make_regular_polygon(hole_center(j, n_holes, p), cb_radius, hole_segments));
  }
  Fixture f;
  f.mesh = extrude_layers({{through, 0, zc}, {counterbore, zc, t}});
  f.faceted_volume = plate_faceted_area(rim_segments, p) * t -
                     n_holes * (regular_polygon_area(rh, hole_segments) * zc +
                                regular_polygon_area(cb_radius, hole_segments) * cb_depth);
  f.smooth_volume = plate_smooth_area(p) * t - n_holes * M_PI * (rh * rh * zc + cb_radius * cb_radius * cb_depth);
  f.order = n_holes >= 2 ? n_holes : 1;
  f.symmetry = "C" + std::to_string(n_holes) + ": counterbored through holes";
  return f;
}

Fixture make_rim_slots(int n_slots, int rim_segments, double slot_width, double slot_depth, const PlateParams& p) {
  check_n(n_slots, "make_rim_slots");
  const double R = p.outer_radius, t = p.thickness, w = slot_width;
  const TriangleMesh plate = extrude_polygon(plate_region(rim_segments, p), 0, t);
  const TriangleMesh box = make_box({R - slot_depth, -0.5 * w, -1}, {R + 5, 0.5 * w, t + 1});
  std::vector<TriangleMesh> tools;
  for (int j = 0; j < n_slots; ++j) tools.push_back(rotate(box, kZ, division_angle(j, n_slots, p.hole_phase)));
  Fixture f;
  f.mesh = subtract(plate, merge_meshes(tools));
  f.faceted_volume = kNaN;
  // Smooth slot area: ∫_{-w/2}^{w/2} (sqrt(R² − y²) − (R − d)) dy.
  auto prim = [R](double y) { return 0.5 * (y * std::sqrt(R * R - y * y) + R * R * std::asin(y / R)); };
  const double slot_area = prim(0.5 * w) - prim(-0.5 * w) - (R - slot_depth) * w;
  f.smooth_volume = (plate_smooth_area(p) - n_slots * slot_area) * t;
  f.order = n_slots >= 2 ? n_slots : 1;
  f.symmetry = "C" + std::to_string(n_slots) + ": radial slots open at the rim";
  return f;
}

Fixture make_hub_with_lugs(int n_lugs, int hub_segments, const HubParams& p) {
  check_n(n_lugs, "make_hub_with_lugs");
  const TriangleMesh hub = make_annulus(p.bore_radius, p.hub_radius, 0, p.height, hub_segments);
  const TriangleMesh lug = make_box({p.hub_radius - 1, -0.5 * p.lug_width, p.lug_z0},
                                    {p.hub_radius + p.lug_length, 0.5 * p.lug_width, p.lug_z1});
  std::vector<TriangleMesh> lugs;
  for (int j = 0; j < n_lugs; ++j) lugs.push_back(rotate(lug, kZ, division_angle(j, n_lugs, p.lug_phase)));
  Fixture f;
  f.mesh = unite(hub, merge_meshes(lugs));
  f.faceted_volume = kNaN;
  f.smooth_volume = kNaN;
  f.order = n_lugs >= 2 ? n_lugs : 1;
  f.symmetry = "C" + std::to_string(n_lugs) + ": box lugs on an axisymmetric hub";
  return f;
}

Fixture make_hex_prism(double radius, double bore_radius, double height, int bore_segments) {
  Polygon2 r;
  r.outer = make_regular_polygon({0, 0}, radius, 6);
  r.holes.push_back(make_regular_polygon({0, 0}, bore_radius, bore_segments));
  Fixture f;
  f.mesh = extrude_polygon(r, 0, height);
  f.faceted_volume = (regular_polygon_area(radius, 6) - regular_polygon_area(bore_radius, bore_segments)) * height;
  f.smooth_volume = (1.5 * std::sqrt(3.0) * radius * radius - M_PI * bore_radius * bore_radius) * height;
  f.order = 6;
  f.symmetry = "C6 polygon when Δθ_max < 60°, axisymmetric (a 6-facet cylinder) when Δθ_max > 60°";
  return f;
}

Fixture make_plain_ring(int segments, double r_in, double r_out, double height) {
  Fixture f;
  f.mesh = make_annulus(r_in, r_out, 0, height, segments);
  f.faceted_volume = (regular_polygon_area(r_out, segments) - regular_polygon_area(r_in, segments)) * height;
  f.smooth_volume = M_PI * (r_out * r_out - r_in * r_in) * height;
  f.order = 0;
  f.symmetry = "axisymmetric ring";
  return f;
}

Fixture make_off_axis_box() {
  Fixture f;
  f.mesh = make_box({30, -5, 0}, {50, 15, 8});
  f.faceted_volume = f.smooth_volume = 20.0 * 20.0 * 8.0;
  f.order = 1;
  f.symmetry = "none about the z axis";
  return f;
}

}  // namespace symhex::models
