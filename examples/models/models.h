#pragma once
// Procedural models for the bundled examples and the tests (fixture builders live in
// fixtures.h). Every builder is deterministic (same arguments, same bytes) and returns a
// closed, outward, edge-manifold mesh. Every builder takes its facet counts as parameters,
// so a test can build coarser or finer tessellations of the same geometry.
//
// Contacts that must coincide exactly: all points on rings come from ring_point(), so two
// builders called with the same radius, division count and phase produce bit-identical
// vertices (a pad tip and a casing bore built with the same divisions lie on the same
// facet planes in exact arithmetic).
//
// No CGAL type appears here; the booleans, the polygon triangulation and the
// self-intersection test live in cgal_ops.cpp (the one heavy TU).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/core/vec3.h"

namespace symhex::models {

// ----------------------------------------------------------------------------------------
// Points on rings
// ----------------------------------------------------------------------------------------

/// Angle (radians) of division s of a turn split into `divisions` equal parts:
/// phase + 2π s / divisions (evaluated in that order, so it is bit-reproducible).
double division_angle(int s, int divisions, double phase = 0);

/// (r cos θ_s, r sin θ_s, z) with θ_s = division_angle(s, divisions, phase).
Vec3 ring_point(double r, int s, int divisions, double z, double phase = 0);

/// A regular polygon about `center`, counter-clockwise: center + radius·(cos θ_s, sin θ_s).
std::vector<Vec2> make_regular_polygon(Vec2 center, double radius, int segments, double phase = 0);

/// Area of a regular N-gon of circumradius r: (N/2) r² sin(2π/N).
double regular_polygon_area(double radius, int segments);

/// Ratio of a faceted solid of revolution's volume to the smooth one: N sin(2π/N) / (2π).
double faceting_factor(int segments);

// ----------------------------------------------------------------------------------------
// Primitives (all about the z axis unless said otherwise; model units)
// ----------------------------------------------------------------------------------------

/// Revolves a closed (r, z) profile (counter-clockwise in the (r, z) plane, r ≥ 0) about the
/// z axis with `segments` facets around. Profile vertices with r == 0 become poles.
TriangleMesh revolve_profile(const std::vector<Vec2>& profile, int segments);
/// The same with the facet divisions rotated by `phase` radians.
TriangleMesh revolve_profile(const std::vector<Vec2>& profile, int segments, double phase);

/// Revolves a closed (r, z) profile over divisions [first, first + count] of a turn split in
/// `divisions` (count < divisions), closing both meridian ends with planar caps. Volume
/// (count/2) sin(2π/divisions) ∮ ... i.e. faceting_factor-scaled smooth sector volume.
/// @throws GeometryError when count is not in [1, divisions).
TriangleMesh revolve_profile_sector(const std::vector<Vec2>& profile, int divisions, int first, int count,
                                    double phase = 0);

/// Axis-aligned box [lo, hi]; 12 triangles.
TriangleMesh make_box(const Vec3& lo, const Vec3& hi);

/// Solid cylinder of the given radius between z0 < z1, `segments` facets, centred on the
/// z axis. Volume regular_polygon_area(radius, segments)·(z1 − z0).
TriangleMesh make_cylinder(double radius, double z0, double z1, int segments, double phase = 0);

/// Ring r_in < r_out between z0 < z1 with `segments` facets on both cylinders.
TriangleMesh make_annulus(double r_in, double r_out, double z0, double z1, int segments, double phase = 0);

/// Annulus sector over divisions [first, first + count] of a `divisions`-turn (r_in may be
/// 0: a pie slice). Volume (count/2) sin(2π/divisions)(r_out² − r_in²)(z1 − z0).
TriangleMesh make_annulus_sector(double r_in, double r_out, double z0, double z1, int divisions, int first,
                                 int count, double phase = 0);

/// A planar region: an outer loop and holes (any orientation; normalised internally).
struct Polygon2 {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};
/// Signed-area-free area of the region: |outer| − Σ|holes| (shoelace).
double polygon_area(const Polygon2& region);

/// Extrudes a planar region along z between z0 < z1. The caps are constrained Delaunay
/// triangulations of the region's loops plus the optional imprint loops (closed loops lying
/// strictly inside the region that become edges of the cap, e.g. the outline of a
/// neighbour's contact). The loops are sorted canonically before triangulation, so two calls
/// with the same set of loops on one plane triangulate it identically.
/// @throws GeometryError when loops cross or a loop has fewer than 3 points.
TriangleMesh extrude_polygon(const Polygon2& region, double z0, double z1,
                             const std::vector<std::vector<Vec2>>& bottom_imprints = {},
                             const std::vector<std::vector<Vec2>>& top_imprints = {});

/// One layer of a stacked extrusion: a planar region extruded over [z0, z1].
struct ExtrusionLayer {
  Polygon2 region;
  double z0 = 0, z1 = 0;
};
/// Stacks extrusions into one solid: layers in increasing z, each starting where the previous
/// ends (layers[k].z1 == layers[k+1].z0). A loop repeated in consecutive layers (same points)
/// makes one continuous wall; on each plane between layers, one triangulation of all loops
/// gives the exposed parts (material on one side only). Blind holes, counterbores and a
/// flange with its hub are built this way without a boolean. Volume Σ polygon_area·height.
/// @throws GeometryError when layers are not contiguous or loops on a plane cross.
TriangleMesh extrude_layers(const std::vector<ExtrusionLayer>& layers);

/// A solid made of cells of a cylindrical grid: angular cell i spans divisions [i, i + 1] of a
/// `divisions`-turn (full turn, periodic), radial cell k spans [radii[k], radii[k+1]], axial
/// cell l spans [zs[l], zs[l+1]]. The boundary is the faces between filled and empty cells,
/// two triangles per grid face; every vertex is a ring_point(). Used for pads, lugs, sector
/// pockets and rim slots whose faces must lie exactly on the facets of a neighbour built with
/// the same divisions. Volume closed form: volume().
struct CylindricalGrid {
  int divisions = 180;
  double phase = 0;
  std::vector<double> radii;  ///< increasing, radii[0] > 0
  std::vector<double> zs;     ///< increasing
  std::vector<std::uint8_t> filled;  ///< divisions × (radii−1) × (zs−1), see at()

  CylindricalGrid(int divisions, std::vector<double> radii, std::vector<double> zs, double phase = 0);
  int radial_cells() const { return static_cast<int>(radii.size()) - 1; }
  int axial_cells() const { return static_cast<int>(zs.size()) - 1; }
  std::uint8_t& at(int i, int k, int l);
  std::uint8_t at(int i, int k, int l) const;
  /// Sets cells with angular index in [i0, i0 + count) (taken modulo divisions), radial index
  /// in [k0, k1), axial index in [l0, l1).
  void set(int i0, int count, int k0, int k1, int l0, int l1, bool value);
  /// Σ over filled cells of ½ sin(2π/divisions)(r_{k+1}² − r_k²)(z_{l+1} − z_l).
  double volume() const;
};
/// @throws GeometryError when the filled cells meet along an edge or vertex only (the
/// boundary would not be edge-manifold) or no cell is filled.
TriangleMesh mesh_cylindrical_grid(const CylindricalGrid& grid);

/// The interface benchmark's lug contact: a hub (r 20-40, z 0-30) with 10 lugs (r 40-50, z 6-24,
/// each 1/20 of the turn: half the turn in all) whose tips touch a casing bore (r 50-60), both
/// cylindrical grids of `divisions` with `layers_over_lugs` layers over the lugs' z range, so the
/// two sides' facets are identical. `shift_one_lug` turns lug 3 by divisions/120 steps (3°): the
/// lugs are then no cyclic group. Contact triangles: 11,520 at (180, 18), 53,680 at (360, 46),
/// 206,720 at (720, 92).
Assembly make_lug_contact(int divisions, int layers_over_lugs, bool shift_one_lug = false);

/// Concatenates disjoint closed meshes into one mesh (several shells; no boolean).
TriangleMesh merge_meshes(const std::vector<TriangleMesh>& meshes);

// ----------------------------------------------------------------------------------------
// Rigid motions and noise
// ----------------------------------------------------------------------------------------

/// x ↦ R x + t with R a rotation matrix (row major).
struct RigidMotion {
  std::array<std::array<double, 3>, 3> rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3 translation{0, 0, 0};

  Vec3 apply(const Vec3& p) const;
  Vec3 apply_direction(const Vec3& d) const;
  /// The motion "this, then next".
  RigidMotion then(const RigidMotion& next) const;
};
/// Rotation by `angle` radians (right-handed) about a line (axis.direction need not be unit).
RigidMotion make_rotation(const Axis& axis, double angle);
RigidMotion make_translation(const Vec3& t);
/// A deterministic pseudo-random proper rigid motion (uniform rotation, translation in the
/// cube [-max_translation, max_translation]³) from a seed.
RigidMotion make_random_rigid_motion(std::uint64_t seed, double max_translation);

TriangleMesh transform(const TriangleMesh& mesh, const RigidMotion& motion);
/// The axis moved with the mesh.
Axis transform(const Axis& axis, const RigidMotion& motion);
TriangleMesh rotate(const TriangleMesh& mesh, const Axis& axis, double angle);
TriangleMesh translate(const TriangleMesh& mesh, const Vec3& offset);

/// Moves every vertex by a deterministic pseudo-random offset in the cube
/// [-rel·L, rel·L]³, L the bounding-box diagonal (same seed, same result on every platform).
TriangleMesh perturb(const TriangleMesh& mesh, double rel, std::uint64_t seed = 1);

// ----------------------------------------------------------------------------------------
// Booleans (CGAL corefinement on the exact kernel, rounded to double at the end)
// ----------------------------------------------------------------------------------------

/// a ∪ b, a − b, a ∩ b of closed, outward, non-self-intersecting meshes (each may hold several
/// disjoint shells). The result is checked with verify_solid().
/// @throws GeometryError when an input is not a valid solid, the corefinement fails, or the
/// rounded result is open, inside-out, non-manifold or self-intersecting.
TriangleMesh unite(const TriangleMesh& a, const TriangleMesh& b);
TriangleMesh subtract(const TriangleMesh& a, const TriangleMesh& b);
TriangleMesh intersect(const TriangleMesh& a, const TriangleMesh& b);

// ----------------------------------------------------------------------------------------
// Solid checks
// ----------------------------------------------------------------------------------------

struct SolidCheck {
  bool closed = false;             ///< every edge in exactly two triangles
  bool edge_manifold = false;      ///< no edge in more than two triangles, no pinched vertex
  bool oriented = false;           ///< each edge used once in each direction
  bool outward = false;            ///< positive volume
  bool degenerate_free = false;    ///< no zero-area triangle, no repeated index, indices in range
  bool self_intersecting = true;   ///< CGAL PMP::does_self_intersect (only run when the above hold)
  double volume = 0;
  std::string problem;  ///< first problem found, "" when valid
  bool valid() const { return problem.empty(); }
};
/// Runs all the checks (exact predicates).
SolidCheck inspect_solid(const TriangleMesh& mesh);
/// @throws GeometryError "<name>: <problem>" when inspect_solid finds a problem.
void verify_solid(const TriangleMesh& mesh, const std::string& name);

// ----------------------------------------------------------------------------------------
// Output
// ----------------------------------------------------------------------------------------

/// OBJ text with an `o` group per component; coordinates in shortest round-trip form, so a
/// reader gets the exact doubles back.
std::string format_obj(const std::vector<Component>& components);
/// Writes components as one OBJ file with an `o` group per component.
/// @throws std::runtime_error when the file cannot be written.
void write_obj(const std::string& path, const std::vector<Component>& components);

// ----------------------------------------------------------------------------------------
// The bundled examples and their truth
// ----------------------------------------------------------------------------------------

/// What is known about one component of a bundled example.
struct ComponentTruth {
  std::string name;
  /// Volume of the faceted solid in closed form (NaN when there is none, e.g. a radial port
  /// through a faceted cylinder).
  double faceted_volume = 0;
  /// Volume of the smooth solid the facets approximate (NaN when there is no closed form).
  double smooth_volume = 0;
  /// Global cyclic order about the example's axis: 0 axisymmetric, 1 none, n ≥ 2.
  int order = 0;
  std::string symmetry;  ///< in words, e.g. "C10: 10 pads, each with a pocket"
};

/// One bundled example: file name in <build>/examples, description, truth per component (in
/// file order). All share the axis (0,0,0)+(0,0,1).
struct ExampleInfo {
  std::string file;
  std::string description;
  std::vector<ComponentTruth> components;
  /// Contacts in words: which components touch where, and whether identically tessellated.
  std::vector<std::string> contacts;
};

/// The bundled examples: hub_casing.obj, discs_c10_c4.obj, flange.obj, stack.obj, engine5.obj.
std::vector<ExampleInfo> bundled_examples();
/// Builds the components of one bundled example (by file name) exactly as the generator does.
/// @throws std::invalid_argument for an unknown name.
std::vector<Component> build_example(const std::string& file);

}  // namespace symhex::models
