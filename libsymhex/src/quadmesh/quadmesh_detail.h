#pragma once
// Internals of the quad mesher shared by its translation units.
#include <cstdint>
#include <vector>

#include "symhex/core/quad_mesh.h"

namespace symhex::detail {

// A region's boundary as loops of node indices into `nodes` (closed, first node not
// repeated): loops[0] counter-clockwise, holes clockwise. Meshers append their interior
// nodes to `nodes` and return quads (counter-clockwise) over global indices.
struct RegionBoundary {
  std::vector<std::vector<std::uint32_t>> loops;
};

// Transfinite interpolation of a four-sided loop whose sides start at loop positions
// corner[0..3] (increasing, cyclic). Opposite sides must have equal counts.
std::vector<Quad> mesh_mapped_region(std::vector<Vec2>& nodes, const std::vector<std::uint32_t>& loop,
                                     const std::vector<int>& corners);

// Submapping of a one-loop region: dirs[k] in {0,1,2,3} (+i, +j, -i, -j) is the index
// direction of the edge loop[k] -> loop[k+1]. Returns false (nodes untouched) when the
// index polygon is not simple or does not close.
bool mesh_submapped_region(std::vector<Vec2>& nodes, const std::vector<std::uint32_t>& loop,
                           const std::vector<int>& dirs, std::vector<Quad>& quads);
// The same for a region with holes: loops[0] outer, loops[1..] holes, dirs per loop in the
// outer loop's index frame; each hole is placed at the integer (i, j) offset fitting an
// affine map of the outer loop best. False when the index loops overlap, touch or leave
// a grid point next to the region that is not a loop node.
bool mesh_submapped_region(std::vector<Vec2>& nodes, const std::vector<std::vector<std::uint32_t>>& loops,
                           const std::vector<std::vector<int>>& dirs, std::vector<Quad>& quads);

// Half O-grid of a one-loop (r, z) region whose loop positions axis_start ..
// axis_start + axis_edges (cyclic) are a straight run on the axis walked top → bottom and
// the rest is the rim: a core block on the axis and three blocks out to the rim (see
// mesh_axis_ogrid.cpp). Returns false (nodes untouched) when the counts do not allow it
// or every candidate has an inverted quad.
bool mesh_axis_ogrid(std::vector<Vec2>& nodes, const std::vector<std::uint32_t>& loop, int axis_start, int axis_edges,
                     std::vector<Quad>& quads);

// A variant of the free mesher's choices (the candidates tried on a poor region): which
// loops take the other parity offset (bit l flips loop l: its skipped nodes become triangle
// vertices and vice versa), the interior lattice spacing relative to 2·size, and a lattice
// shifted by (1/4, 1/2) of its cell.
struct FreeMeshVariant {
  std::uint32_t flip_loops = 0;
  double lattice_scale = 1.0;
  bool lattice_shift = false;
  /// Merge adjacent triangles into quads (best first, merged scaled Jacobian at least
  /// recombine_min_sj) and split those into 4 quads; the rest into 3.
  bool recombine = false;
  double recombine_min_sj = 0.35;
};

// All-quad mesh of any region whose loops all have an even node count: CDT on every
// other boundary node, 3 quads per triangle. Throws GeometryError when the coarse
// boundary would cross itself.
std::vector<Quad> mesh_free_region(std::vector<Vec2>& nodes, const RegionBoundary& boundary, double size,
                                   const FreeMeshVariant& variant = {});
// The free mesh, smoothed; when its min scaled Jacobian is below 0.5 and it has at most
// max_search_quads quads, the variants (parity offsets, lattice spacing and shift) are
// tried in a fixed order and the best mesh (min SJ, then share >= 0.5) is kept.
std::vector<Quad> mesh_free_region_best(std::vector<Vec2>& nodes, const RegionBoundary& boundary, double size,
                                        int iterations, std::size_t max_search_quads);

// Moves nodes with index >= first_free only, never inverting a quad and never lowering
// the smallest scaled Jacobian of the quads around the moved node.
void smooth_quads(std::vector<Vec2>& nodes, const std::vector<Quad>& quads, std::uint32_t first_free,
                  int iterations);

// Scaled Jacobian of one quad over raw node positions.
double quad_scaled_jacobian(const std::vector<Vec2>& nodes, const Quad& q);

}  // namespace symhex::detail
