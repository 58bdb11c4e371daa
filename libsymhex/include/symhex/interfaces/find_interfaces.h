#pragma once
/// @file find_interfaces.h  Genuinely 3D interfaces between components (DESIGN.md §3 step 4):
/// contacts inside cyclic and non-axisymmetric zones, and contacts of pseudo-axisymmetric
/// faces whose true extent the meridian arrangement cannot see (holes, pads).
///
/// Two paths compute the same contacts:
///  - the predicate path (always run): triangle boxes of both components in a contact zone
///    (CGAL box_intersection_d), exact coplanarity and opposite orientation (exact
///    predicates) or, failing that, the tolerant test (normals within π/k_A + π/k_B, distance
///    within the contact tolerance plus both chord sagittas); each contacting triangle pair
///    gives a convex piece tA ∩ tB. It covers the whole turn of the zone.
///  - the Nef path (exact contacts): both components clipped to the zone of ONE master sector
///    θ ∈ [θ0, θ0 + 2π/n] (θ0 in an angular gap between contact patches when there is one),
///    converted to Nef_polyhedron_3 on the exact kernel; the 2D part of A ∩ B (facets with no
///    volume on either side) is the contact, replicated n times. By default the same 2D part is
///    computed without Nef, from the exactly coplanar patches of both sides in the zone
///    (InterfaceOptions::planar_contact); Nef stays the reference.
/// Imprints are the boundaries of the contact in the master sector, kept as 3D polylines on
/// both sides (and as (r, z) chains); triangles are split only for write_imprinted_vtp.
/// Contact patches narrower than the contact tolerance (area below tolerance × extent: two
/// faces meeting along an edge through different facets) are no interface (a note says so).
/// Output order never depends on addresses: two runs give identical results.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/classify/classify_result.h"
#include "symhex/core/assembly.h"
#include "symhex/core/tolerance.h"
#include "symhex/core/vec3.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex {

/// How exact contacts are computed.
enum class InterfaceMethod : std::int32_t {
  kNef = 0,         ///< predicate path locates, Nef on the master sector decides (default)
  kPredicates = 1,  ///< predicate path only (fast; areas by exact-predicate convex clipping)
};

/// Options of the interface stage, with defaults.
struct InterfaceOptions {
  ToleranceOptions tolerance;  ///< contact tolerance = Tolerance::contact_abs() (contact_rel · L)
  InterfaceMethod method = InterfaceMethod::kNef;
  /// Smallest normal tolerance of the tolerant test (radians); the tolerance of a triangle
  /// pair is max(this, φ_A/2 + φ_B/2), φ the larger of a triangle's angular span about the axis
  /// and its largest dihedral angle to a smooth edge neighbour (= π/k_A + π/k_B for facet
  /// counts k, also for cylinders off the axis).
  double min_normal_tolerance_rad = 2e-3;
  /// Largest normal tolerance of the tolerant test (radians); also the largest dihedral angle
  /// of an edge still taken as smooth.
  double max_normal_tolerance_rad = 0.35;
  /// The Nef path is skipped (the predicate result kept, `method` says so) for a zone whose
  /// clipped solids hold more facets than this in total (Nef costs ~100 µs and ~7 KB/facet).
  std::int64_t max_nef_facets = 400000;
  /// Recompute the meridian's interfaces that involve a pseudo-axisymmetric face in 3D
  /// (their revolved area ignores holes and pads); fully axisymmetric ones are kept as they are.
  bool refine_pseudo_axisymmetric = true;
  /// Zone symmetry: a zone (and a component pair's interpenetration test) whose faces are all
  /// invariant under the rotation 2π/n (axisymmetric, or cyclic / pseudo-axisymmetric of an order
  /// that is a multiple of n ≥ 2) runs the pair test only on the triangles of one angular window
  /// of 2π/n plus a margin (and the rest of the master sector when θ0 needs it); areas are n ×
  /// the window's. Exact for an n-periodic tessellation. Zones with a narrow patch or without an
  /// angular gap fall back to the whole turn. false: the whole turn always (the reference).
  bool use_zone_symmetry = true;
  /// Merge exactly coplanar adjacent faces of the clipped solids into polygons before Nef
  /// (exact predicates; same Nef result, far fewer facets: a cylinder's facet strip over many
  /// z layers is one polygon). false: Nef gets the clipped triangles (the reference).
  bool merge_coplanar_facets = true;
  /// Clip each side to the Nef zone from its triangles that meet the zone's prism (corefined with
  /// the prism, the prism's faces inside the solid added; checked closed and outward oriented)
  /// instead of PMP::clip of the whole mesh. A side whose local clip fails a check gives the zone no
  /// Nef (the predicate result is kept; Interface3D::nef_clip_fallbacks). false: always whole, which
  /// gives Nef the mesh's open surface inside the prism (the reference of the clip tests).
  bool clip_zone_submesh = true;
  /// Compute the exact master-sector contact (the 2D part of A ∩ B in the zone's prism, what the Nef
  /// path gives) from the exactly coplanar patches of both sides instead of Nef_polyhedron_3: per
  /// pair of patches on one plane with opposite normals, their intersection with the prism's section
  /// (CGAL Polygon_set_2, exact), collinear vertices dropped as Nef's simplification does. Same
  /// areas, patches, loops and imprints (tests compare both on the bundled examples and the lugs);
  /// a zone it cannot take (a patch boundary that is no polygon with holes) goes to Nef
  /// (Interface3D::nef_polyhedra). false: Nef always (the reference, the tests' cross-check).
  bool planar_contact = true;
};

/// A polyline of an imprint (interface boundary) in the master sector, model units.
struct ImprintCurve {
  std::vector<Vec3> points;   ///< closed curves do not repeat the first point
  std::vector<Vec2> rz;       ///< the same points as (r, z)
  bool closed = false;
  bool on_sector_cut = false; ///< some segment lies on a θ0 / θ0 + 2π/n cut (a patch crossing the cut)
};

/// One interface between two components.
struct Interface3D {
  std::array<std::int32_t, 2> components{-1, -1};    ///< i < j
  /// Face ids (ClassifyResult faces) of each side that take part, sorted, every instance.
  std::array<std::vector<std::int32_t>, 2> faces;
  /// Area of the whole interface (all n instances), model units².
  double area = 0;
  /// "axisymmetric-axisymmetric", "axisymmetric-pseudo-axisymmetric", "axisymmetric-cyclic",
  /// "cyclic-cyclic", "pseudo-axisymmetric-pseudo-axisymmetric", "axisymmetric-non-axisymmetric",
  /// "cyclic-non-axisymmetric", "non-axisymmetric-non-axisymmetric", ... (paper §4.1): the
  /// symmetry classes of the two sides' faces, lower class first.
  std::string cls;
  /// The interface's cyclic order: n of the cyclic side (axisymmetric-cyclic), gcd of both
  /// orders (cyclic-cyclic), 0 for axisymmetric contacts, 1 without symmetry.
  std::int32_t order = 0;
  std::array<std::int32_t, 2> side_orders{0, 0};  ///< order of each side's faces (0 axisymmetric)
  bool exact = false;             ///< the two sides coincide in exact arithmetic
  double max_deviation_abs = 0;   ///< largest distance between the two sides (0 when exact)
  /// "meridian" (axisymmetric, from the arrangement), "predicates", "nef" (the value reported).
  std::string method;
  double area_predicates = 0;     ///< the predicate path's area (whole turn)
  double area_nef = -1;           ///< n × the Nef path's master-sector area; −1 when not run
  double theta0_rad = 0;          ///< the master sector's start angle
  bool theta0_in_gap = false;     ///< θ0 lies in an angular gap (no patch crosses the cut)
  std::int32_t patches_per_sector = 0;  ///< connected contact patches in the master sector
  std::int32_t loops_per_sector = 0;    ///< boundary loops of those patches (outer + inner)
  /// Faces the imprint bounds on each side: n × loops on a side whose face is larger than the
  /// contact (the casing bore under C10 pads with pockets: 20), 0 where the face is the contact
  /// itself; when no angular gap exists (theta0_in_gap false), the loops of the whole turn.
  std::array<std::int32_t, 2> imprinted_faces{0, 0};
  std::vector<ImprintCurve> imprints;   ///< the boundary in the master sector (both sides share it)
  double nef_seconds = 0, predicate_seconds = 0;
  std::int64_t nef_facets = 0;          ///< facets of the two clipped solids given to Nef
  /// Sides (0-2) whose local zone clip (InterfaceOptions::clip_zone_submesh) failed a check: the
  /// zone then got no Nef and keeps the predicate result (method "predicates").
  std::int32_t nef_clip_fallbacks = 0;
  /// The exact contact (method "nef") was computed by Nef_polyhedron_3; false: by the planar patch
  /// intersection (InterfaceOptions::planar_contact), which gives the same contact without Nef
  /// (nef_facets is then 0: nothing was given to Nef).
  bool nef_polyhedra = false;
  /// n when the predicate path ran on one angular window of 2π/n (zone symmetry), 0 when on the
  /// whole turn.
  std::int32_t window_order = 0;
};

/// A convex piece of one triangle of one side lying in an interface (full turn), for output.
struct ContactPiece {
  std::int32_t interface = -1;   ///< index into InterfaceResult::interfaces
  std::int32_t component = -1;
  std::int32_t triangle = -1;    ///< triangle index in that component
  std::vector<Vec3> polygon;     ///< convex, in the triangle's plane
};

struct InterfaceResult {
  /// Every interface: the meridian's axisymmetric ones (method "meridian") and the 3D ones,
  /// sorted by (components, area descending).
  std::vector<Interface3D> interfaces;
  std::vector<ContactPiece> pieces;
  double contact_tolerance_abs = 0;
  std::int64_t contact_triangles = 0;   ///< triangles of both sides in contact zones
  double seconds_predicates = 0, seconds_nef = 0;
  /// What the stage changed in the meridian's findings, one line each (e.g. a
  /// pseudo-axisymmetric contact whose faces do not touch in 3D, dropped).
  std::vector<std::string> notes;
  /// Interfaces whose `pieces` hold one angular window only (zone symmetry, window_order ≥ 2):
  /// complete_contact_pieces replaces them by the whole turn's; write_imprinted_vtp does it itself.
  struct PartialZone {
    std::int32_t interface = -1;                   ///< index into interfaces
    double r0 = 0, r1 = 0, z0 = 0, z1 = 0;         ///< the zone's (r, z) box
  };
  std::vector<PartialZone> partial_zones;
  InterfaceOptions options;  ///< the options the result was computed with
};

/// Finds every interface of the assembly.
/// @param classification the classify stage's result (faces, groups, orders, axis)
/// @param arrangement the meridian arrangement built from it (footprints, axisymmetric contacts)
/// @throws GeometryError naming both components, a witness point and the depth when two
///         components interpenetrate deeper than the contact tolerance plus both facets'
///         chord sagittas (checked on every pair whose boxes meet, not only in contact zones).
InterfaceResult find_interfaces(const Assembly& assembly, const ClassifyResult& classification,
                                const MeridianArrangement& arrangement, const InterfaceOptions& options = {});

/// Replaces the pieces of result.partial_zones by the whole turn's pieces (the same predicate
/// test on the whole zone) and clears partial_zones; pieces are then those of use_zone_symmetry
/// = false.
void complete_contact_pieces(const Assembly& assembly, const ClassifyResult& classification, InterfaceResult& result);

/// Writes every component's surface as VTK XML PolyData with the triangles in contact split
/// along the imprints, and per-polygon cell arrays `component`, `triangle` (input index),
/// `interface` (index into result.interfaces, −1 none), `face` (classified face id).
/// Interfaces in result.partial_zones get their whole turn's pieces first (complete_contact_pieces).
/// @throws InputError when the file cannot be written.
void write_imprinted_vtp(const std::string& path, const Assembly& assembly, const ClassifyResult& classification,
                         const InterfaceResult& result);

}  // namespace symhex
