#pragma once
/// @file classify_options.h  Knobs of the classify stage (DESIGN.md §3 step 2, §4), with defaults.
#include <cmath>

#include "symhex/core/tolerance.h"

namespace symhex {

/// Options of symmetry detection. Angles in radians (`_rad`), lengths relative to the
/// assembly diagonal L (`_rel`), plain factors unitless.
struct ClassifyOptions {
  /// Facets spanning more than this angle about the axis make a polygon C_k, not a circle:
  /// a hexagonal prism and a 6-facet cylinder are the same mesh, this option decides.
  double delta_theta_max_rad = 20.0 * M_PI / 180.0;
  /// Dihedral angle above which an edge is a sharp (face-bounding) edge. Edges between
  /// revolution facets whose normals differ only by a rotation about the axis of at most
  /// delta_theta_max_rad are never sharp.
  double sharp_angle_rad = 35.0 * M_PI / 180.0;
  /// ε of the per-triangle test |n·e_θ| ≤ sin(Δθ_T/2) + ε (plus float32 noise / edge length).
  double normal_eps_rad = 2e-3;
  /// Smallest rotation of the decisive test of a face (centroids rotated by
  /// ±max(Δθ_T, this) must land on revolution facets of the component).
  double probe_angle_rad = 2.0 * M_PI / 180.0;
  /// Area fraction of a candidate face's probes that must pass the decisive test.
  double probe_pass_fraction = 0.75;
  /// Largest cyclic order looked for.
  int max_order = 720;
  /// A candidate order is verified when its normalised angular autocorrelation reaches this.
  double min_correlation = 0.5;
  /// Share of verification samples allowed above their local tolerance (tessellation glitches);
  /// no sample may exceed `outlier_factor` times its tolerance.
  double outlier_fraction = 0.01;
  double outlier_factor = 10.0;
  /// Samples per verification (a deterministic subset of a band's triangles).
  int max_verification_samples = 4000;
  /// Detect congruent components (rotations of one another about the axis).
  bool find_congruent = true;
  /// Axis detection: fraction of a component's (position-informative) area that must be
  /// explained by an axis for the component to claim it as its own.
  double axis_confidence = 0.5;
  /// Axis detection: two axes are the same when their directions differ by less than this
  /// angle and their distance (over the component's extent) by less than `axis_offset_rel` · L.
  double axis_angle_rad = 1.0 * M_PI / 180.0;
  double axis_offset_rel = 5e-3;
  /// Scale-tied tolerances (floor, float32 noise, chord factor).
  ToleranceOptions tolerance;
};

}  // namespace symhex
