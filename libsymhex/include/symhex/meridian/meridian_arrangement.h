#pragma once
/// @file meridian_arrangement.h  The (r, z) meridian arrangement of a whole assembly
/// (DESIGN.md §1, §3 step 3) and the axisymmetric interfaces it reveals.
///
/// Profiles are assembled from the (r, z) images of the vertices of every face of
/// revolution (axisymmetric or pseudo-axisymmetric), never from a slice by one half-plane:
/// tessellators put vertices on the true surface, so a 40-gon and a 96-gon of one cylinder
/// have the same image. Chains of different components that coincide within the local
/// tolerance are snapped onto each other, so an edge shared by two components exists once.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/core/tolerance.h"
#include "symhex/core/vec3.h"

namespace symhex {

/// How the meridian stage sees a face (from the classification).
enum class MeridianFaceRole : std::int32_t {
  kRevolution = 0,  ///< axisymmetric or pseudo-axisymmetric: contributes a profile chain
  kFootprint = 1,   ///< cyclic or non-axisymmetric: contributes a footprint region
};

/// The classification of one component as the meridian stage needs it.
struct MeridianComponentInput {
  std::vector<std::int32_t> triangle_face;   ///< face id per triangle (0..faces-1)
  std::vector<MeridianFaceRole> face_role;   ///< role per face
  std::vector<std::int32_t> face_order;      ///< cyclic order per face (0 axisymmetric); optional
  /// Per face, 1 when it is pseudo-axisymmetric (it does not cover every angle θ); optional
  /// (without it, a face covering less than 90 % of the turn by area is taken as partial).
  std::vector<std::uint8_t> face_partial;
};

/// Makes the input for a component all of whose faces are taken as surfaces of revolution,
/// with faces split at sharp edges (dihedral angle above `sharp_angle_rad`). For tests and
/// for inputs known to be axisymmetric; the pipeline uses the classification instead.
MeridianComponentInput make_revolution_input(const TriangleMesh& mesh, double sharp_angle_rad = 0.5);

/// How a component's footprints (the union of its footprint triangles' (r, z) images) are
/// built; both give the same regions.
enum class FootprintMethod : std::int32_t {
  /// Default: only the image edges across which the cover count changes (boundary and fold
  /// edges of the footprint faces) go into one exact arrangement; near-linear in the triangles.
  kOutline = 0,
  /// The reference: one exact Polygon_set_2 join of every triangle image (minutes and
  /// gigabytes on fine meshes whose images nearly coincide).
  kJoin = 1,
};

struct MeridianOptions {
  ToleranceOptions tolerance;        ///< see tolerance.h
  double simplify_factor = 1.0;      ///< chains are simplified within factor · local tolerance
  bool compute_footprints = true;    ///< union of the (r, z) images of footprint faces
  FootprintMethod footprint_method = FootprintMethod::kOutline;
  /// Cyclic and non-axisymmetric faces lying on a surface of revolution (their (r, z) image is
  /// a curve) give envelope chains where they are outside the footprints (ProfileChain::envelope),
  /// so the material they bound makes regions. Off: the behaviour before session 7 (a gear whose
  /// flat faces touch its teeth has no region but its footprints'); for tests.
  bool envelope_chains = true;
};

/// The (r, z) image of one face of revolution, ordered from one boundary circle to the other.
struct ProfileChain {
  std::int32_t component = -1;
  std::int32_t face = -1;
  std::vector<Vec2> points;       ///< (r, z), model units
  double coverage_rad = 0;        ///< angular coverage: 2π · face area / revolved chain area
  double tolerance_abs = 0;       ///< local tolerance the chain was simplified with
  double face_area = 0;           ///< area of the face's triangles
  bool partial = false;           ///< pseudo-axisymmetric: covers only part of the turn
  /// A closed face whose meridian is a closed curve away from the axis (a torus): not
  /// represented yet (no points); its component's profile is reported incomplete.
  bool closed_meridian = false;
  /// The part outside the footprints of a cyclic or non-axisymmetric face lying on a surface
  /// of revolution (its image is a curve, not an area): it closes the component's material
  /// region with the footprints, and takes no part in the profile loops or the axisymmetric
  /// interfaces (its contacts are the 3D interface stage's).
  bool envelope = false;
};

/// Corner types of a profile vertex by its interior angle α (material side), as in
/// submapping (Whiteley et al. 1996): end α ≈ 90°, side α ≈ 180°, corner α ≈ 270°,
/// reversal α ≈ 360°; the nearest type is taken.
enum class CornerType : std::int32_t { kEnd = 1, kSide = 0, kCorner = -1, kReversal = -2 };
const char* to_string(CornerType type);

/// The closed (r, z) outline of a component, made of its chains (and segments on r = 0).
struct ComponentProfile {
  std::int32_t component = -1;
  /// Closed loops (first point not repeated); the outer ones counter-clockwise in (r, z),
  /// holes clockwise, so the material is always on the left.
  std::vector<std::vector<Vec2>> loops;
  /// For each loop, for each segment i (points[i] -> points[i+1]), the face it comes from
  /// (-1 for a closing segment on the axis r = 0).
  std::vector<std::vector<std::int32_t>> segment_faces;
  /// For each loop, per vertex: interior angle (radians, material side) and its type.
  std::vector<std::vector<double>> corner_angles;
  std::vector<std::vector<CornerType>> corner_types;
  bool complete = false;          ///< every face is a face of revolution and the loops closed
  double revolved_volume = 0;     ///< Pappus volume of the loops (compare with the mesh volume)
  std::string problem;            ///< why the profile is not complete, if it is not
};

/// The (r, z) region swept by a component's cyclic or non-axisymmetric faces.
struct Footprint {
  std::int32_t component = -1;
  std::vector<std::int32_t> faces;
  std::vector<std::vector<Vec2>> loops;  ///< outer loops CCW, holes CW
  std::int32_t order = 1;                ///< cyclic order of its faces (1 when none)
  double area = 0;                       ///< (r, z) area
};

/// The three cases of the paper's §4.1.1 for two faces in contact.
enum class InterfaceMatch : std::int32_t {
  kExactMatch = 0,  ///< both faces have the same extent
  kEngulfed = 1,    ///< one face lies entirely within the other
  kOverlap = 2,     ///< each face extends beyond the other
};
const char* to_string(InterfaceMatch match);

/// An axisymmetric contact: coinciding chains of two components.
struct AxisymmetricInterface {
  std::array<std::int32_t, 2> components{-1, -1};
  std::array<std::int32_t, 2> faces{-1, -1};
  std::vector<std::array<Vec2, 2>> segments;  ///< the shared (r, z) pieces
  double length = 0;                          ///< (r, z) length of the shared pieces
  double area = 0;                            ///< revolved area, the smaller coverage applied
  InterfaceMatch match = InterfaceMatch::kOverlap;
  bool exact = false;                         ///< coincident within the floor tolerance
  double max_deviation_abs = 0;               ///< largest distance between the two sides
  std::string kind;                           ///< "axisymmetric-axisymmetric" or "axisymmetric-pseudo-axisymmetric"
};

/// Two full faces of revolution of different components facing each other in parallel at
/// a gap just beyond the contact tolerance (up to 10 times it): surfaces that were almost
/// certainly meant to touch. Reported with the gap and a witness point, never snapped.
struct NearContact {
  std::array<std::int32_t, 2> components{-1, -1};
  std::array<std::int32_t, 2> faces{-1, -1};
  double gap_abs = 0;  ///< smallest distance found between the two, model units
  Vec2 witness;        ///< (r, z) where it occurs, on the first component's face
};

/// One edge of the planar arrangement with the faces that lie along it.
struct MeridianEdge {
  std::array<std::int32_t, 2> vertices{-1, -1};
  /// (component, face) pairs: one for a free boundary, two for an interface.
  std::vector<std::array<std::int32_t, 2>> labels;
  bool on_axis = false;  ///< a closing segment on r = 0
};

/// A bounded face of the arrangement.
struct MeridianRegion {
  std::vector<std::vector<std::int32_t>> loops;  ///< vertex ids; outer loop CCW first, holes CW
  std::int32_t component = -1;                   ///< the component it lies in, -1 for void
  std::vector<std::int32_t> footprints;          ///< footprints it lies in (indices into footprints)
  double area = 0;
};

struct MeridianArrangement {
  double tolerance_abs = 0;  ///< the snapping tolerance used
  std::vector<Vec2> vertices;
  std::vector<MeridianEdge> edges;
  std::vector<MeridianRegion> regions;
  std::vector<ProfileChain> chains;
  std::vector<ComponentProfile> profiles;  ///< one per component
  std::vector<Footprint> footprints;
  std::vector<AxisymmetricInterface> interfaces;
  std::vector<NearContact> near_contacts;
};

/// Builds the meridian arrangement of an assembly about `axis`.
/// @param inputs one per component, in assembly order.
/// @throws GeometryError naming both components and a witness point (r, z) when two
///         components overlap by more than the contact tolerance.
MeridianArrangement build_meridian_arrangement(const Assembly& assembly, const Axis& axis,
                                               const std::vector<MeridianComponentInput>& inputs,
                                               const MeridianOptions& options = {});

}  // namespace symhex
