#pragma once
/// @file write_classified_vtp.h  The classified surface as VTK XML PolyData (.vtp), the
/// paper's Fig. 3 in ParaView: colour by the `colour` array (RGB, "Map Scalars" off).
#include <array>
#include <string>

#include "symhex/classify/classify_result.h"
#include "symhex/core/assembly.h"

namespace symhex {

/// RGB colour of a triangle: axisymmetric green, pseudo-axisymmetric blue, master cyclic
/// (instance 0) red, repeated cyclic grey, non-axisymmetric yellow.
std::array<unsigned char, 3> class_colour(SymmetryClass cls, int instance);

/// Writes every component's triangles as one ASCII PolyData piece with point coordinates
/// (Float64, bit-exact to 17 digits) and per-triangle cell arrays (Int32 unless noted):
/// `component` (index), `face` (face id within the component), `class` (SymmetryClass value:
/// 0 axisymmetric, 1 pseudo-axisymmetric, 2 cyclic, 3 non-axisymmetric), `group` (cyclic group
/// id or −1), `instance` (0 master, −1 none), `order` (the group's order or 0) and `colour`
/// (UInt8, 3 components).
/// @throws InputError when the file cannot be written; InternalError when `result` does not
///         match `assembly` (component or triangle counts).
void write_classified_vtp(const std::string& path, const Assembly& assembly, const ClassifyResult& result);

}  // namespace symhex
