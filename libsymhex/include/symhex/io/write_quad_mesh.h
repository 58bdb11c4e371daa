#pragma once
/// @file write_quad_mesh.h  Writers for 2D quad meshes: VTK XML (.vtu) and SVG pictures.
#include <string>

#include "symhex/core/quad_mesh.h"

namespace symhex {

/// VTK XML UnstructuredGrid, ASCII: Float64 points (x, y, 0) printed with 17 significant
/// digits (they read back bit-identical), VTK_QUAD cells (type 9) in QuadMesh corner order,
/// cell data `region_id` (Int32, when region_ids is non-empty) and `scaled_jacobian` (Float64).
/// Readable by ParaView/VTK and meshio.
/// @throws InputError when the file cannot be written; InternalError when a quad references a
///         node out of range or region_ids has the wrong length.
void write_quad_mesh_vtu(const std::string& path, const QuadMesh& mesh);

/// An SVG picture: quads filled per region (a fixed palette), edges in dark grey, the y
/// axis pointing up; the longer side of the bounding box is `width_px` pixels.
/// @throws InputError when the file cannot be written.
void write_quad_mesh_svg(const std::string& path, const QuadMesh& mesh, double width_px = 1000);

}  // namespace symhex
