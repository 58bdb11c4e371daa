#pragma once
// Procedural fixtures for the symmetry-detection tests (and any other stage). Each builder
// is deterministic, takes its facet counts as parameters (re-tessellate by calling it again
// with other counts) and returns the mesh together with its true symmetry and volume.
// All fixtures are about the axis (0,0,0)+(0,0,1); move them with models::transform().
//
// Order convention (DESIGN.md §5): 0 axisymmetric, 1 no symmetry, n ≥ 2 cyclic. The order
// stated is the one of the *intended* solid, treating a faceted circle (facets spanning less
// than Δθ_max) as a circle; where the facet counts make the faceted mesh itself less
// symmetric (a 97-facet rim on a 10-hole flange), the documentation says so.
#include <string>

#include "models/models.h"

namespace symhex::models {

/// A fixture mesh and what is true about it.
struct Fixture {
  TriangleMesh mesh;
  double faceted_volume = 0;  ///< closed form of the faceted solid; NaN when there is none
  double smooth_volume = 0;   ///< the smooth solid's volume; NaN when there is no closed form
  int order = 0;              ///< 0 axisymmetric, 1 none, n ≥ 2
  std::string symmetry;       ///< in words
};

/// Dimensions of the annular plate used by the flange family (model units).
struct PlateParams {
  double bore_radius = 15;
  double outer_radius = 60;
  double thickness = 10;     ///< z from 0 to thickness
  double pitch_radius = 40;  ///< bolt circle
  /// Hole radius; 0 picks min(4, 0.3 · 2π·pitch_radius / n_holes) so holes never touch.
  double hole_radius = 0;
  double hole_phase = 0;  ///< angle (rad) of hole 0; hole j sits at hole_phase + 2πj/n
  int bore_segments = 0;  ///< 0: same as the rim
};

/// Annular plate with n_holes through holes on the pitch circle (extruded; no boolean).
/// rim_segments need not be divisible by n. True order: n (n ≥ 2), 1 for n == 1; the faceted
/// mesh strictly has order gcd(n, rim_segments, bore_segments) — the rim and bore are meant
/// as circles. Faceted volume closed form.
Fixture make_flange(int n_holes, int rim_segments, int hole_segments, const PlateParams& p = {});

/// A flange with a single through port at angle p.hole_phase: order 1.
Fixture make_single_port_flange(int rim_segments, int hole_segments, const PlateParams& p = {});

/// An incomplete pattern: the n-hole flange with hole `missing` left out (order 1; the band
/// holds n − 1 of n instances).
Fixture make_flange_missing_hole(int n_holes, int missing, int rim_segments, int hole_segments,
                                 const PlateParams& p = {});

/// The n-hole flange plus one odd dowel hole (radius hole_radius/2, between holes 0 and 1 on a
/// circle 0.8·pitch_radius): order 1; the n holes alone still form a C_n group.
Fixture make_flange_with_dowel(int n_holes, int rim_segments, int hole_segments, const PlateParams& p = {});

/// Blind holes: the plate with n holes drilled from the top face to `depth` (< thickness),
/// flat bottomed (two stacked extrusion layers; no boolean). Order n. Faceted volume closed form.
Fixture make_blind_holes(int n_holes, int rim_segments, int hole_segments, double depth, const PlateParams& p = {});

/// Counterbored holes: through holes of p.hole_radius with a counterbore of radius
/// cb_radius (> hole radius) and depth cb_depth from the top face (stacked extrusion layers).
/// Order n. Faceted volume closed form.
Fixture make_counterbored_holes(int n_holes, int rim_segments, int hole_segments, double cb_radius,
                                double cb_depth, const PlateParams& p = {});

/// Rim slots: the plate with n radial slots (width `slot_width`, from radius
/// outer_radius − slot_depth outwards, through the thickness) cut by a boolean difference.
/// Order n. No faceted closed form (the slots cut the rim facets): faceted_volume is NaN;
/// smooth_volume is the smooth plate minus the n slot boxes clipped to the smooth rim
/// (closed form, hole-free plate: p.pitch_radius unused).
Fixture make_rim_slots(int n_slots, int rim_segments, double slot_width, double slot_depth, const PlateParams& p = {});

/// Dimensions of the hub-with-lugs fixture.
struct HubParams {
  double bore_radius = 10;
  double hub_radius = 30;
  double height = 20;       ///< hub z in [0, height]
  double lug_length = 12;   ///< radial reach beyond hub_radius
  double lug_width = 6;
  double lug_z0 = 4, lug_z1 = 16;  ///< lug z range (inside the hub's)
  double lug_phase = 0;      ///< angle of lug 0
};
/// A hub (ring) with n box lugs united to its rim (boolean union; each lug starts 1 unit
/// inside the hub's faceted rim). Order n. No faceted closed form (NaN); smooth volume NaN.
Fixture make_hub_with_lugs(int n_lugs, int hub_segments, const HubParams& p = {});

/// A hexagonal prism (circumradius `radius`, 6 facets) with a central bore of bore_segments
/// facets. Order 6 when Δθ_max < 60° (the hexagon is a polygon C6); axisymmetric (0) when
/// Δθ_max > 60°. faceted = smooth volume: (3√3/2 R² − bore polygon) · height.
Fixture make_hex_prism(double radius, double bore_radius, double height, int bore_segments);

/// A fully axisymmetric ring (order 0), for the "no feature" case.
Fixture make_plain_ring(int segments, double r_in = 20, double r_out = 40, double height = 10);

/// A component with no symmetry about the z axis: a box off the axis (order 1).
Fixture make_off_axis_box();

}  // namespace symhex::models

namespace symhex::models {

/// Dimensions of the toothed disc (a spur-gear-like part), model units.
struct ToothedDiscParams {
  double bore_radius = 5;
  double hub_radius = 18;
  double root_radius = 20;   ///< the teeth are cut into the rim down to this radius
  double tip_radius = 24;
  double thickness = 6;      ///< the disc and its teeth: z in [0, thickness]
  double hub_height = 12;    ///< the hub: z in [thickness, hub_height] (equal: no hub)
  double root_share = 0.5;   ///< share of a tooth period spent on the root circle
  double tip_share = 0.25;   ///< share of a tooth period on the tip (flat land)
  int root_facets = 0;       ///< facets per root arc; 0: about segments / n_teeth
};

/// A disc with n straight teeth cut into its rim (trapezoids between root_radius and
/// tip_radius), a bore and a hub on one side: two stacked extrusion layers, no boolean. The
/// bore and the hub are `segments`-gons; each root arc has p.root_facets facets. The disc's
/// flat faces (its star-shaped outline touches them) are cyclic: the meridian arrangement must
/// close the hub and the disc with the teeth's envelope (with the default hub of radius 18, the
/// classification makes the flat face between the hub and the teeth cyclic, as it does the
/// mcad spur gear's rim face). Order n. Faceted volume closed form.
Fixture make_toothed_disc(int n_teeth, int segments, const ToothedDiscParams& p = {});

}  // namespace symhex::models
