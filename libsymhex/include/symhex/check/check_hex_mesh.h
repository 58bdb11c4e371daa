#pragma once
/// @file check_hex_mesh.h  The independent mesh check (DESIGN.md §3 stage 9, report key `check`):
/// conformity (faces in ≤ 2 hexes, closed boundary, no duplicate nodes, one piece per connected
/// part), validity (inverted elements, scaled Jacobian), volume and boundary area; and, against
/// the input assembly, boundary quads lying on an interface and boundary-node distances.
#include <cstddef>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/bbox.h"
#include "symhex/core/hex_mesh.h"

namespace symhex {

struct CheckOptions {
  /// Nodes closer than this fraction of the diagonal of the nodes' bounding box are duplicates
  /// (never less than Tolerance::floor_abs() of that box).
  double duplicate_rel = 1e-6;
  /// Bins of the scaled-Jacobian histogram over [-1, 1].
  int histogram_bins = 20;
  /// Against an assembly: a boundary-quad centre lies on a component's surface when its distance
  /// is within max(min(interface_rel · L, e_min / 4), interface_chord_factor · d_own), L the
  /// assembly diagonal, e_min the quad's shortest edge (a free quad beside a flush contact is half
  /// an element away) and d_own the centre's distance to the surface of its own component (the
  /// mesh's chord error there); never less than Tolerance::floor_abs() of the assembly box.
  double interface_rel = 1e-3;
  double interface_chord_factor = 3.0;
  /// How many example element indices to keep per defect.
  std::size_t max_examples = 10;
};

/// The `check` keys of DESIGN.md §5 plus diagnostics. Counts are of distinct entities.
struct CheckResult {
  std::size_t hexahedra = 0;
  std::size_t nodes = 0;
  double volume = 0;          ///< Σ signed trilinear hex volumes, model units³
  double boundary_area = 0;   ///< Σ bilinear areas of faces used by one hex, model units²
  std::size_t duplicate_nodes = 0;      ///< nodes minus clusters of coincident nodes
  std::size_t overused_faces = 0;       ///< faces (4 node ids) in more than two hexes
  std::size_t open_boundary_edges = 0;  ///< edges of boundary faces not in exactly two boundary faces
  std::size_t pieces = 0;               ///< connected components of hexes through shared faces
  std::size_t inverted = 0;             ///< hexes with scaled Jacobian ≤ 0
  double min_scaled_jacobian = 0;
  double mean_scaled_jacobian = 0;
  double share_scaled_jacobian_ge_0_5 = 0;  ///< fraction of hexes, in [0, 1]

  // Diagnostics beyond the contract.
  std::size_t boundary_faces = 0;
  std::size_t interior_faces = 0;
  std::size_t misoriented_faces = 0;  ///< shared faces listed with the same orientation by both hexes
  std::size_t degenerate_hexes = 0;   ///< hexes repeating a node id
  std::size_t unused_nodes = 0;
  double duplicate_tolerance_abs = 0;
  double min_edge_length = 0, mean_edge_length = 0, max_edge_length = 0;  ///< over the 12 edges of every hex
  BBox bbox;                              ///< of the nodes used by hexes
  std::vector<std::size_t> histogram;     ///< hexes per scaled-Jacobian bin over [-1, 1]
  std::vector<double> component_volumes;  ///< per component id (empty without ids)
  std::vector<std::size_t> inverted_examples;      ///< hex indices
  std::vector<std::size_t> overused_examples;      ///< a hex using each overused face
  std::vector<std::size_t> duplicate_examples;     ///< node indices having an earlier coincident node

  /// Conformal and valid: no duplicate nodes, no overused faces, closed boundary, nothing inverted.
  bool ok() const {
    return duplicate_nodes == 0 && overused_faces == 0 && open_boundary_edges == 0 && inverted == 0 &&
           misoriented_faces == 0 && degenerate_hexes == 0;
  }
};

/// Checks a hex mesh on its own. Linear-time apart from sorts (face keys bucketed by smallest
/// node id; no maps of strings). Deterministic.
/// @throws InternalError when a hex references a node out of range or an id vector has the wrong size.
CheckResult check_hex_mesh(const HexMesh& mesh, const CheckOptions& options = {});

/// One component of the input and the mesh's part of it.
struct ComponentCheck {
  std::string name;
  double input_volume = 0;  ///< enclosed volume of the input triangles
  double mesh_volume = 0;   ///< Σ volumes of the hexes with this component (0 when unmapped)
  bool mapped = false;      ///< whether the mesh's component ids could be matched to this component
};

/// What `--against` adds.
struct AgainstResult {
  std::size_t interface_quads = 0;  ///< boundary quads lying on an interface of the input
  double max_boundary_distance = 0;      ///< worst boundary-node distance from the input surface, model units
  double max_boundary_distance_rel = 0;  ///< the same over the assembly diagonal
  double mean_boundary_distance = 0;     ///< model units
  Vec3 worst_boundary_node{};            ///< where the worst distance occurs
  double assembly_diagonal = 0;
  double input_volume = 0;               ///< Σ component volumes
  double volume_deviation_rel = 0;       ///< (mesh volume − input volume) / input volume
  std::string component_mapping;         ///< "name", "index" or "none": how hexes were matched to components
  std::vector<ComponentCheck> components;
  std::vector<std::size_t> interface_examples;  ///< hex indices owning an interface quad
};

struct CheckAgainstResult {
  CheckResult check;
  AgainstResult against;
};

/// Checks a hex mesh and compares it with the assembly it was made from. Mesh component ids are
/// matched to assembly components by name when every name is found, else by index when the
/// counts agree, else not at all (then a boundary quad is on an interface only when it lies on
/// the surfaces of two different components).
/// @throws InternalError as check_hex_mesh; InputError when the assembly has no triangles.
CheckAgainstResult check_hex_mesh_against(const HexMesh& mesh, const Assembly& assembly,
                                          const CheckOptions& options = {});

}  // namespace symhex
