#pragma once
/// @file write_hex_mesh.h  Writers for the all-hex mesh: VTK XML (.vtu), Gmsh MSH 4.1 (.msh),
/// Abaqus (.inp). Every writer copies the hex node order of hex_mesh.h unchanged (it is the
/// VTK, Gmsh and C3D8 order). Coordinates are written so that they read back bit-identical.
#include <string>

#include "symhex/core/hex_mesh.h"

namespace symhex {

/// VTK XML UnstructuredGrid, appended raw binary (little endian, UInt64 block headers,
/// Float64 points, Int64 connectivity/offsets, UInt8 types = 12). Cell data arrays
/// `component_id`, `cell_id`, `kind_id` (Int32) are written for the HexMesh id vectors that are
/// non-empty. Readable by ParaView/VTK and meshio.
/// @throws InputError when the file cannot be written; InternalError when an id vector has the
///         wrong length or a hex references a node out of range.
void write_vtu(const std::string& path, const HexMesh& mesh);

/// Gmsh MSH 4.1 ASCII. One volume entity and one physical group (dimension 3) per component
/// (tag = component index + 1, named after `component_names`, or `component_<i>`); a single
/// volume `1` when the mesh has no component ids. Node tags are node index + 1, element tags hex
/// index + 1 (type 5). `cell_id` / `kind_id` are written as `$ElementData` views when present.
/// @throws InputError when the file cannot be written; InternalError on inconsistent ids.
void write_msh(const std::string& path, const HexMesh& mesh);

/// Abaqus input: `*NODE`, `*ELEMENT, TYPE=C3D8` (ids are index + 1) and one `*ELSET` per
/// component named after `component_names` (sanitised to [A-Za-z0-9_], starting with a letter,
/// made unique), or `COMPONENT_<i>` for a missing name.
/// @throws InputError when the file cannot be written; InternalError on inconsistent ids.
void write_inp(const std::string& path, const HexMesh& mesh);

/// Dispatches on the extension of `path` (.vtu, .msh, .inp).
/// @throws UsageError for any other extension.
void write_hex_mesh(const std::string& path, const HexMesh& mesh);

}  // namespace symhex
