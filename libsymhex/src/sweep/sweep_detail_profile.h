#pragma once
// The cell graph of an EMR quad-meshed once (DESIGN.md conformity rule 1): the input built
// from the graph, the mesh, and the maps from graph edges and regions to its curves, nodes
// and quads.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/decompose/emr.h"
#include "symhex/quadmesh/mesh_quad_regions.h"

namespace symhex::detail {

struct ProfileMeshOptions {
  double size_abs = 0;
  double feature_angle_rad = 0.5236;  ///< curves break where the boundary turns by more
  double min_scaled_jacobian = 0.3;
  double min_share_ge_0_5 = 0.95;
  int max_refinements = 4;
  /// Fixed interval counts of transition bands' linking sides (per band; 0: free).
  std::vector<int> band_rows;
  /// Per band: its row boundaries 0 .. 1 from the fine side (TransitionBand::row_fractions;
  /// band_rows + 1 values places the cap nodes graded; empty: equal rows).
  std::vector<std::vector<double>> band_row_fractions;
};

struct ProfileMesh {
  QuadMeshInput input;
  QuadMeshResult result;
  std::vector<int> edge_curve;          ///< per cell-graph edge: its curve (-1 when not meshed)
  std::vector<char> edge_forward;       ///< per edge: vertices[0] -> vertices[1] runs along the curve
  std::vector<int> point_of_vertex;     ///< per cell-graph vertex: its input point (-1)
  std::vector<char> region_meshed;      ///< per cell-graph region
  std::vector<std::vector<std::uint32_t>> region_quads;  ///< per cell-graph region: its quads
  double size_abs = 0;                  ///< H of the kept mesh (after refinements)
  int refinements = 0;
  std::vector<std::string> warnings;

  /// The mesh node ids along a run of edge uses (which must start and end on curve ends),
  /// in walking order, ends included.
  std::vector<std::uint32_t> run_nodes(const CellGraph& graph, const std::vector<EdgeUse>& run,
                                       const std::string& what) const;
};

/// Quad-meshes the regions of the cell graph whose cells are revolve, sector or transition
/// cells (void, core and residual regions are left out; their boundary curves still carry
/// the nodes the neighbours need). Column segments and transition bands are meshed mapped
/// between their four side corners. Revolve regions missing the quality bounds trigger the
/// free mesher, then the size × 0.75, at most max_refinements times.
ProfileMesh mesh_cell_graph(const Assembly& assembly, const Emr& emr, const ProfileMeshOptions& options);

/// Whether the column's s = 0 (sides[3]) and s = 1 (sides[1]) linking sides have no cell
/// across them: every edge of those sides (stacked: of every segment; side by side: of the
/// segments in the outermost sub-strip at that end) bounds no other material region of the
/// graph (free surface, or the end of a footprint on the free surface: a slotted rim).
std::array<bool, 2> find_free_linking_sides(const CellGraph& graph, const Column& column);

/// The start vertex of an edge use.
inline std::int32_t use_start(const CellGraph& g, const EdgeUse& u) {
  return u.reversed ? g.edges[u.edge].vertices[1] : g.edges[u.edge].vertices[0];
}
inline std::int32_t use_end(const CellGraph& g, const EdgeUse& u) {
  return u.reversed ? g.edges[u.edge].vertices[0] : g.edges[u.edge].vertices[1];
}

}  // namespace symhex::detail
