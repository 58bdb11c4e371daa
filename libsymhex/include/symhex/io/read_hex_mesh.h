#pragma once
/// @file read_hex_mesh.h  Reads an all-hex mesh from .vtu (VTK XML UnstructuredGrid) or .msh
/// (Gmsh 4.1, ASCII or binary). Nodes are taken as they are (never merged), so a check sees duplicates.
#include <cstddef>
#include <string>

#include "symhex/core/hex_mesh.h"

namespace symhex {

/// What the reader found besides the hexahedra.
struct ReadHexMeshInfo {
  std::string format;                    ///< "vtu-ascii", "vtu-binary", "vtu-appended", "msh-4.1-ascii", "msh-4.1-binary"
  std::size_t skipped_lower_dimensional = 0;  ///< points, lines, triangles, quads (ignored)
};

/// Reads a hex mesh.
///  - .vtu: DataArray formats `ascii`, `binary` (base64 inline) and `appended` (raw or base64),
///    header_type UInt32 or UInt64, uncompressed or vtkZLibDataCompressor, any numeric type;
///    several Pieces are concatenated. Cell data `component_id`, `cell_id`, `kind_id` (or
///    meshio's `gmsh:physical`, as component ids) are read when present.
///  - .msh: MSH 4.1, ASCII or little-endian binary. Hexahedra (type 5) become hexes; component ids come from the
///    physical group (dimension 3) of each volume entity, names from `$PhysicalNames`;
///    `$ElementData` views named `cell_id` / `kind_id` / `component_id` are read.
/// Elements of dimension 0–2 (points, lines, triangles, quadrilaterals) are skipped and counted
/// in `info`; every other 3D element type is an error.
/// @throws InputError `file: what` for an unknown extension, a missing or unreadable file, a
///         malformed section, a compressed format other than zlib, MSH other than 4.1 or
///         big-endian binary MSH, a node index out
///         of range, or a non-hex volume element (naming the element and its type).
HexMesh read_hex_mesh(const std::string& path, ReadHexMeshInfo* info = nullptr);

}  // namespace symhex
