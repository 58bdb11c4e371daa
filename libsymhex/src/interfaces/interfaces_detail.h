#pragma once
// Internals of the interface stage: the predicate path (find_contact_pieces.cpp), the Nef
// path (nef_contact.cpp, the one TU with Nef_polyhedron_3 and the exact kernel), imprint
// loops from pieces (extract_imprint_loops.cpp). Plain types only.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/core/vec3.h"

namespace symhex::detail {

/// One side of a contact zone: the candidate triangles of a component.
struct ContactSide {
  const TriangleMesh* mesh = nullptr;
  std::vector<std::int32_t> triangles;  ///< indices into mesh->triangles
  std::vector<double> span_rad;         ///< per candidate: angular span about the axis
  std::vector<double> r_max;            ///< per candidate: largest distance to the axis
  /// Per candidate: largest dihedral angle to a smooth edge neighbour and the chord sagitta it
  /// implies (measure_facet_curvature); empty = not known (0).
  std::vector<double> facet_rad, facet_sagitta;
};

/// Per triangle: the largest dihedral angle to an edge neighbour below sharp_rad (0 when none)
/// and the chord sagitta it implies, (w / 2) tan(φ / 4) with w the facet's width across that edge.
struct FacetCurvature {
  std::vector<double> angle_rad, sagitta_abs;
};
FacetCurvature measure_facet_curvature(const TriangleMesh& mesh, double sharp_rad);

/// The values of measure_facet_curvature, measured per triangle on first request and kept (the
/// stage needs the zone and crossing triangles only). Holds a pointer to the mesh.
class FacetCurvatureCache {
 public:
  FacetCurvatureCache() = default;
  FacetCurvatureCache(const TriangleMesh& mesh, double sharp_rad);
  bool empty() const { return mesh_ == nullptr; }
  double angle_rad(std::int32_t t) {
    if (!known_[t]) measure(t);
    return angle_[t];
  }
  double sagitta_abs(std::int32_t t) {
    if (!known_[t]) measure(t);
    return sagitta_[t];
  }

  /// has_closed_edges of the mesh, from the same vertex star (measured once).
  bool has_closed_edges();

 private:
  void measure(std::int32_t t);
  int closed_ = -1;
  const TriangleMesh* mesh_ = nullptr;
  double sharp_rad_ = 0;
  std::vector<std::uint32_t> start_, star_;  ///< vertex -> triangles (CSR)
  std::vector<double> angle_, sagitta_;
  std::vector<char> known_;
};

struct PredicateParams {
  double contact_abs = 0;   ///< contact tolerance (gap or overlap depth)
  double min_normal_rad = 2e-3, max_normal_rad = 0.35;
  double min_piece_area = 0;  ///< pieces smaller than this are dropped (model units²)
};

/// tA ∩ tB of one contacting pair; `polygon` in tA's plane (convex, CCW about tA's normal),
/// `polygon_b` the same points projected onto tB's plane.
struct RawPiece {
  std::int32_t ta = -1, tb = -1;  ///< triangle indices in the meshes
  bool exact = false;
  double deviation = 0;           ///< largest distance of the piece to tB's plane
  double area = 0;
  std::vector<Vec3> polygon, polygon_b;
};

struct PredicateResult {
  std::vector<RawPiece> pieces;  ///< interpenetration is find_crossings' (whole meshes, (r, z) filtered)
};

/// The predicate path on one zone (box_intersection_d + exact coplanarity + tolerant test).
PredicateResult find_contact_pieces(const ContactSide& a, const ContactSide& b, const PredicateParams& params);

/// Triangle pairs (ta, tb), ta among candidates_a and tb among candidates_b, that cross
/// transversally with one reaching through the other's plane deeper than contact_abs
/// (candidates for an interpenetration), sorted. The candidates are the triangles whose (r, z)
/// extent reaches the other mesh's (r, z) box: no other triangle can meet the other mesh.
std::vector<std::pair<std::int32_t, std::int32_t>> find_crossings(const TriangleMesh& a,
                                                                  const std::vector<std::int32_t>& candidates_a,
                                                                  const TriangleMesh& b,
                                                                  const std::vector<std::int32_t>& candidates_b,
                                                                  double contact_abs);

struct Penetration {
  bool found = false;
  Vec3 point;          ///< witness: a vertex of one side inside the other
  double depth = 0;    ///< its distance to the other side's surface
  bool point_of_a = false;
};
/// Depth of the crossings: the deepest vertex of a crossing triangle inside the other solid
/// by more than the allowance of its crossing (allowance[k] for crossings[k]: the contact
/// tolerance plus both facets' chord sagittas).
/// Returns found = false when a mesh is not a closed manifold (the test cannot be made).
Penetration measure_penetration(const TriangleMesh& a, const TriangleMesh& b,
                                const std::vector<std::pair<std::int32_t, std::int32_t>>& crossings,
                                const std::vector<double>& allowance, std::string* problem);

/// Boundary loops of a union of convex pieces (vertices welded within weld_abs, T-junctions split).
struct PieceLoops {
  std::int32_t patches = 0;
  std::int32_t loops = 0;
  std::vector<std::vector<Vec3>> polylines;  ///< closed loops (first point not repeated) and open chains
  std::vector<bool> closed;
  std::vector<std::int32_t> piece_patch;     ///< per input polygon: its patch (0..patches-1), -1 degenerate
  std::vector<double> patch_area;            ///< per patch: area of its pieces
  std::vector<double> patch_perimeter;       ///< per patch: length of its boundary edges
};
PieceLoops extract_imprint_loops(const std::vector<std::vector<Vec3>>& polygons, double weld_abs);

/// A polyline through undirected edges, as vertex ids.
struct SegmentChain {
  std::vector<std::int32_t> vertices;  ///< a closed chain does not repeat its first vertex
  bool closed = false;
};
/// Chains undirected edges (pairs of vertex ids ≥ 0) into polylines: open chains from the
/// vertices of odd degree first (ascending id), then cycles (from the lowest unused edge); at
/// each vertex a chain continues along its first unused edge in input order. The result
/// depends only on the edge list (never on addresses).
std::vector<SegmentChain> chain_segments(const std::vector<std::pair<std::int32_t, std::int32_t>>& edges);

/// The Nef path on one zone of the master sector.
struct NefZone {
  const TriangleMesh* a = nullptr;
  const TriangleMesh* b = nullptr;
  Vec3 origin, e_x, e_y, e_z;      ///< cylindrical frame of the axis
  double theta0 = 0, alpha = 0;    ///< the sector [θ0, θ0 + α]; α ≥ 2π: no angular clip
  double r0 = 0, r1 = 0, z0 = 0, z1 = 0;  ///< the zone's (r, z) box
  std::vector<std::int32_t> candidates_a, candidates_b;  ///< triangles to map faces back to
  /// Merge exactly coplanar adjacent faces of the clipped solids into polygons before Nef.
  bool merge_coplanar = true;
  /// Clip from the triangles meeting the prism (clip_zone_locally; a side whose checks fail gives
  /// ok = false, no Nef); false: PMP::clip of the whole mesh (its open surface inside the prism).
  bool clip_submesh = true;
  /// Whether each side is a closed surface (has_closed_edges): -1 not known (measured here).
  int a_closed = -1, b_closed = -1;
};
struct NefContact {
  bool ok = false;
  std::string problem;
  double area = 0;             ///< master sector
  std::int32_t facets_2d = 0;  ///< Nef facets of the 2D part (coplanar input triangles merged)
  std::int32_t patches = 0, loops = 0;
  std::vector<std::vector<Vec3>> polylines;
  std::vector<bool> closed;
  std::vector<std::int32_t> triangles_a, triangles_b;  ///< candidates lying on a 2D facet
  std::int64_t input_facets = 0;    ///< facets given to Nef (after the coplanar merge)
  std::int64_t clipped_facets = 0;  ///< facets of the two clipped solids (before it)
  std::int32_t clip_fallbacks = 0;  ///< sides whose local clip failed (then ok = false: no Nef)
  std::string fallback_reason;      ///< the first local clip's failure
  double seconds = 0;
};
NefContact compute_nef_contact(const NefZone& zone);

/// The same contact as compute_nef_contact (the 2D part of A ∩ B of the zone's prism) without
/// Nef: both sides' exactly coplanar edge-connected patches among the triangles meeting the
/// prism's box, each pair of patches on one plane with opposite normals intersected with the
/// prism's section of that plane (CGAL Polygon_set_2, exact), collinear vertices dropped as Nef's
/// simplification does, then the facets summarised as the Nef path does (summarise_contact_facets).
/// ok = false with `problem` when a patch cannot be taken (a patch boundary that is no set of loops,
/// a degenerate triangle): the caller runs Nef. input_facets = 0 (no Nef input).
NefContact compute_planar_contact(const NefZone& zone);

/// The zone's prism (both exact paths): the corners of its base polygon (CCW about e_z) at z0
/// (`lo`) and at z1 (`hi`), model coordinates.
void make_zone_prism_corners(const NefZone& zone, std::vector<Vec3>& lo, std::vector<Vec3>& hi);

/// The contact's summary from its 2D facets, shared by both exact paths: `cycles[f]` the vertex-id
/// cycles of facet f (ids in exact lexicographic order of the points, `vertex_pos` their doubles).
/// Each cycle is started at its smallest id, the cycles of a facet sorted, the facets sorted by
/// their cycles; sets out.area (facets summed in that order), out.facets_2d, out.patches (facets
/// sharing an edge), out.polylines / closed / loops (edges used by one facet, chain_segments in id
/// order). Returns the facet order (rank -> f); boxes[rank] = {min xyz, max xyz} of that facet.
std::vector<std::size_t> summarise_contact_facets(std::vector<std::vector<std::vector<int>>>& cycles,
                                                  const std::vector<Vec3>& vertex_pos, NefContact& out,
                                                  std::vector<std::array<double, 6>>& boxes);

/// Every directed edge of the mesh used by exactly one triangle and its reverse by exactly one
/// (a closed, consistently oriented surface; what PMP::clip's closed input needs). Linear time
/// (measure_facet_curvature.cpp: FacetCurvatureCache::has_closed_edges on a cache of its own).
bool has_closed_edges(const TriangleMesh& mesh);

/// Both zone clips of each side of a zone, compared (tests): the local clip and PMP::clip of the
/// whole mesh. Volumes and areas of the clipped solids in model units.
struct ZoneClipComparison {
  bool local_ok[2] = {false, false};  ///< the local clip passed its checks
  std::string problem;                ///< why not, or why a clip failed
  double volume_local[2] = {0, 0}, volume_whole[2] = {0, 0};
  double area_local[2] = {0, 0}, area_whole[2] = {0, 0};
  std::int64_t faces_local[2] = {0, 0}, faces_whole[2] = {0, 0};
};
ZoneClipComparison compare_zone_clips(const NefZone& zone);

/// Peak resident memory of this process so far (kB; 0 when unknown).
long peak_memory_kb();

}  // namespace symhex::detail
