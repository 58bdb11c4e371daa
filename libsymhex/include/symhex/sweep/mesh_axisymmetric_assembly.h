#pragma once
/// @file mesh_axisymmetric_assembly.h  Revolve cells and cores: the all-hex mesh of an
/// assembly whose components are all axisymmetric (DESIGN.md §2, §3 steps 7-8).
///
/// The meridian arrangement is quad-meshed ONCE for all components (shared curves carry one
/// set of nodes), then every quad is revolved through one angle list θ_j = 2πj/M,
/// j = 0..M-1 (the seam j = M is node j = 0: no duplicate seam nodes). Regions that touch
/// the axis are cut at r = r_core; the part inside is a core cell: an O-grid disc with the
/// M angle-list nodes on its rim, swept along z through the cut line's nodes, so no wedge
/// or degenerate hex exists. Node ids come from index arithmetic only:
///     revolve node = 2D node · M + j,   core node = base + layer block + O-grid node.
#include <cstdint>
#include <string>
#include <vector>

#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"
#include "symhex/core/hex_mesh.h"
#include "symhex/core/progress.h"
#include "symhex/core/quad_mesh.h"
#include "symhex/meridian/meridian_arrangement.h"

namespace symhex {

struct AxisymmetricMeshOptions {
  double size_abs = 0;          ///< target edge length H, model units (0: assembly diagonal / 40)
  int angle_divisions = 0;      ///< M (0: from H at the largest radius, a multiple of 4)
  /// r_core as a fraction of the smallest radius of the profile vertices (off the axis) of
  /// the regions touching the axis.
  double core_radius_fraction = 0.5;
  /// A profile polyline is split into separate curves where it turns by more than this
  /// (so corners become curve ends the quad mesher can classify).
  double feature_angle_rad = 0.5236;
  /// Quality bounds of the profile quads (and so of the revolved hexes). A profile missing
  /// them is re-meshed with the free mesher alone (a structured map of a curved band shears
  /// its cells), then with the size reduced by 0.75, at most max_refinements times; the
  /// first profile meeting them, else the best, is kept.
  double min_scaled_jacobian = 0.3;
  double min_share_ge_0_5 = 0.95;
  int max_refinements = 4;
};

struct AxisymmetricMeshResult {
  HexMesh mesh;
  QuadMesh profile;                    ///< the (r, z) quad mesh of the non-core regions
  int angle_divisions = 0;             ///< M
  double core_radius_abs = 0;          ///< 0 when there is no core
  std::size_t core_cells = 0;
  std::size_t direct_quadrilaterals = 0;  ///< profile quads + one O-grid disc per core
  std::size_t direct_hexahedra = 0;       ///< hexes meshed directly (none: all revolved or swept)
  double size_abs = 0;                 ///< H used for the profile (after any refinement)
  int profile_refinements = 0;         ///< times the profile was re-meshed finer for quality
  std::vector<std::string> region_methods;  ///< quad-mesh method per meshed region
};

/// Meshes the assembly from its meridian arrangement.
/// @throws GeometryError when a component's profile is incomplete (it has cyclic or
///         non-axisymmetric faces: those cells are not meshed by this function) or when a
///         region cannot be meshed (the message names the component).
AxisymmetricMeshResult mesh_axisymmetric_assembly(const Assembly& assembly, const Axis& axis,
                                                  const MeridianArrangement& arrangement,
                                                  const AxisymmetricMeshOptions& options = {},
                                                  const ProgressFn& progress = {});

}  // namespace symhex
