#pragma once
/// @file interval_assignment.h  Interval assignment over one constraint graph: the
/// integer counts of edges on every curve of the assembly (DESIGN.md §3 step 7).
///
/// The contract shared by quadmesh, decompose and sweep. A variable n_i >= min_i per
/// curve; every constraint is
///
///     Σ_k coefficients[k] · n_{curves[k]}  =  value + modulus · m,   m an integer
///
/// with modulus 0 for a plain linear equation. Hard constraints must hold; a soft one
/// costs weight · |violation|. The objective is Σ_i weight_i · f((n_i − target_i) / target_i)
/// with f(x) = |x| + x² (piecewise linear, so an excess spreads over many curves rather than
/// piling onto one) plus the soft penalties, minimised as a small integer program (GLPK).
/// Counts are bounded by 8 · target + 64 + max |value|.
///
/// Typical constraints (the helpers below build them):
///   - equal counts: shared edges, linking sides of a swept cell, periodic sides  (make_equal)
///   - fixed counts: prescribed nodes, angle lists already chosen                 (make_fixed)
///   - M_g = k · lcm(orders), arcs = M_g / n                                      (make_divisible, make_ratio)
///   - parity per loop where the triangle → 3 quads split needs it               (make_even_sum)
///   - transition templates: M_fine = 3 · M_coarse or 2 · M_coarse               (make_ratio)
///   - soft: opposite sides of a mapped region, submap loop equations             (make_loop_equation, hard = false)
#include <string>
#include <vector>

namespace symhex {

struct IntervalCurve {
  std::string name;        ///< named in infeasibility messages
  double target = 1;       ///< desired count (length / size), > 0
  int min = 1;             ///< lower bound
  double weight = 1;       ///< weight of the relative deviation
};

struct IntervalConstraint {
  std::vector<int> curves;          ///< indices into IntervalProblem::curves
  std::vector<int> coefficients;    ///< same length as curves
  int value = 0;
  int modulus = 0;                  ///< 0: equation; m > 0: congruence mod m
  bool hard = true;
  double weight = 1;                ///< soft only: cost per interval of violation
  std::string label;                ///< e.g. "region 3: opposite sides"
};

struct IntervalProblem {
  std::vector<IntervalCurve> curves;
  std::vector<IntervalConstraint> constraints;
};

struct IntervalOptions {
  double time_limit_s = 20;   ///< GLPK branch-and-bound limit; the incumbent is used after it
};

struct IntervalSolution {
  std::vector<int> counts;               ///< one per curve
  std::vector<int> violated_soft;        ///< indices of soft constraints that do not hold
  double objective = 0;
};

/// Solves the problem. Throws GeometryError when the hard constraints are infeasible; the
/// message names the curves and labels of an irreducible conflicting subset found by a
/// deletion filter, e.g. `interval assignment infeasible: conflicting constraints
/// [fixed a = 3] [fixed b = 4] [equal a, b] on curves a, b`. Throws InputError on an index
/// out of range or a coefficients/curves size mismatch.
IntervalSolution solve_intervals(const IntervalProblem& problem, const IntervalOptions& options = {});

IntervalConstraint make_equal(int a, int b, const std::string& label = "");
IntervalConstraint make_fixed(int curve, int count, const std::string& label = "");
IntervalConstraint make_divisible(int curve, int divisor, const std::string& label = "");
/// n_a = ratio · n_b.
IntervalConstraint make_ratio(int a, int b, int ratio, const std::string& label = "");
IntervalConstraint make_even_sum(const std::vector<int>& curves, const std::string& label = "");
/// Σ plus − Σ minus = 0 (a submap loop equation; opposite sides of a mapped region).
IntervalConstraint make_loop_equation(const std::vector<int>& plus, const std::vector<int>& minus,
                                      bool hard, const std::string& label = "");

}  // namespace symhex
