#pragma once
/// @file run_tet_baseline.h  The tetrahedral baseline: TetGen on each component separately.
///
/// symhex's hex counts are compared against a quality tet mesh of the same assembly at the
/// same size H (DESIGN.md §3.10). Each component is meshed on its own: a count needs no
/// conformity between components. TetGen (AGPL-3.0) is linked only when the library is
/// built with SYMHEX_WITH_TETGEN; no TetGen type appears in this header.
///
/// Each component's tetrahedralize() runs in a forked child process (POSIX): TetGen 1.5.0
/// aborts on some internal assertions, which then become a GeometryError instead of
/// ending the caller; its printed chatter never reaches the caller's stdout or stderr.
/// Note that TetGen keeps the input triangles (refining them), so skinny input facets
/// (long revolve facets of 2°) force edges far shorter than H near them: compare at the
/// measured mean edge length, not only at H.
///
/// TetGen switches, built by make_tetgen_switches():
///   p          the input is a piecewise linear complex (the component's closed triangle
///              mesh; its facets are kept, so the tet volume equals the mesh volume)
///   q1.414     radius-edge ratio bound (circumradius / shortest edge ≤ 1.414)
///   a<V>       volume bound V = H³ / (6√2): the volume of a regular tetrahedron of edge H
///   Q          quiet (TetGen prints nothing on success)
///   Y          only with BaselineOptions::keep_boundary: no Steiner points on the boundary
///              (the input triangles stay exactly the boundary faces). TetGen 1.5 then also
///              refuses interior points that encroach a large input facet, so where the
///              input triangles are much longer than H the volume bound is not reached
///              (a 12-triangle box stays 6 tets): off by default.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "symhex/baseline/tet_mesh.h"
#include "symhex/core/assembly.h"

namespace symhex {

struct BaselineOptions {
  /// Target edge length H (model units). 0 = the default: assembly diagonal / default_size_divisor.
  double size_abs = 0;
  double default_size_divisor = 40;  ///< H = L / 40 when size_abs is 0 (L: assembly box diagonal)
  double radius_edge_ratio = 1.414;  ///< TetGen `q`
  bool keep_boundary = false;        ///< TetGen `Y`: no Steiner points on the input facets
  bool keep_tetrahedra = false;      ///< fill BaselineResult::mesh (for writing a .vtu)
  /// Called after each component with (component index, fraction of components done).
  std::function<void(std::size_t, double)> progress;
};

/// One component's tet mesh figures.
struct BaselineComponentResult {
  std::string name;
  std::size_t tetrahedra = 0;
  std::size_t nodes = 0;               ///< nodes used by the component's tets
  std::size_t edges = 0;               ///< unique tet edges
  double mean_edge_length = 0;         ///< over the unique edges, model units
  double volume = 0;                   ///< sum of tet volumes, model units cubed
  double input_volume = 0;             ///< the component mesh's enclosed volume
  double seconds = 0;                  ///< wall time of TetGen's tetrahedralize()
};

/// The whole assembly's figures: sums over the components, the mean edge length over all
/// components' unique edges.
struct BaselineResult {
  std::size_t tetrahedra = 0;
  std::size_t nodes = 0;
  std::size_t edges = 0;
  double size = 0;                     ///< H used, model units
  double mean_edge_length = 0;         ///< model units
  double volume = 0;
  double input_volume = 0;
  double seconds = 0;                  ///< sum of the components' seconds
  std::string switches;                ///< the TetGen switch string used
  std::vector<BaselineComponentResult> components;
  TetMesh mesh;                        ///< only with BaselineOptions::keep_tetrahedra
};

/// True when the library was built with TetGen.
bool tet_baseline_available();

/// H used when BaselineOptions::size_abs is 0: the assembly box diagonal / divisor.
/// Throws InputError for an empty assembly.
double default_baseline_size(const Assembly& assembly, const BaselineOptions& options = {});

/// The TetGen switch string for edge length `size_abs`, e.g. "pq1.414a0.117851Q".
/// Throws UsageError when size_abs or radius_edge_ratio is not a finite positive number.
std::string make_tetgen_switches(const BaselineOptions& options, double size_abs);

/// Meshes every component with TetGen (switches above).
/// Throws UsageError for a bad size; InputError for an empty assembly or component;
/// GeometryError naming the component and TetGen's reason when TetGen gives up
/// (1 out of memory, 2 internal error, 3 self-intersection, 4 very small input feature,
/// 5 two very close input facets, 10 input error) or crashes ("TetGen crashed on component
/// '...' (signal 6, Aborted): ...Assertion..."); UsageError when built without TetGen;
/// InternalError when fork/pipe fail.
BaselineResult run_tet_baseline(const Assembly& assembly, const BaselineOptions& options = {});

}  // namespace symhex
