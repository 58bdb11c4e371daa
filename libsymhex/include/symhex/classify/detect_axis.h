#pragma once
/// @file detect_axis.h  Axis detection: a robust area-weighted fit of the linear line complex
/// of the revolution triangles (normals of a surface of revolution meet its axis).
#include <string>
#include <vector>

#include "symhex/classify/classify_options.h"
#include "symhex/core/assembly.h"
#include "symhex/core/axis.h"

namespace symhex {

/// One component's view of the axis.
struct ComponentAxis {
  std::string name;
  Axis own;                   ///< the component's best axis on its own
  double own_support = 0;     ///< share of its informative area explained by `own`
  double common_support = 0;  ///< share explained by the common axis
  bool confident = false;     ///< own_support ≥ ClassifyOptions::axis_confidence
  bool agrees = true;         ///< the common axis explains it (or it is a rotation of one that does)
};

struct AxisDetection {
  Axis axis;                         ///< direction sign: largest |component| positive; point: closest to the origin
  double support = 0;                ///< area share of the assembly's informative area explained
  std::vector<ComponentAxis> components;
};

/// Detects the common axis of an assembly (RANSAC over area-weighted samples of triangle
/// normal lines, pitch-0 projection of the fitted linear complex, refined on the inliers;
/// the inertia tensor only breaks ties).
/// @throws GeometryError when no axis explains the assembly, or when confident components
///         disagree (the message names them and their axes).
AxisDetection detect_axis(const Assembly& assembly, const ClassifyOptions& options = {});

}  // namespace symhex
