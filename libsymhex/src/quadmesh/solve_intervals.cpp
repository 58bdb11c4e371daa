// Interval assignment as a small integer program solved with GLPK; a deletion filter over
// the hard constraints names an irreducible conflicting subset when it is infeasible.
#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <sstream>

#include "symhex/core/error.h"
#include "symhex/quadmesh/interval_assignment.h"

namespace symhex {

namespace {

struct GlpkSolve {
  bool feasible = false;
  std::vector<int> counts;
  double objective = 0;
};

// Builds and solves the IP with the given hard constraints active (all soft constraints
// are always present: they cannot make the problem infeasible).
GlpkSolve run_glpk(const IntervalProblem& p, const std::vector<char>& active, bool with_objective,
                   const IntervalOptions& options) {
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  const int n = static_cast<int>(p.curves.size());
  // Bounded counts keep branch and bound finite: far above any sensible target.
  std::vector<double> lower(static_cast<std::size_t>(n)), upper(static_cast<std::size_t>(n));
  double largest_value = 0;
  for (const auto& c : p.constraints) largest_value = std::max(largest_value, std::abs(static_cast<double>(c.value)));
  for (int i = 0; i < n; ++i) {
    lower[static_cast<std::size_t>(i)] = std::max(0, p.curves[static_cast<std::size_t>(i)].min);
    upper[static_cast<std::size_t>(i)] =
        std::max(lower[static_cast<std::size_t>(i)], std::ceil(8 * p.curves[static_cast<std::size_t>(i)].target) + 64 + largest_value);
  }
  // Columns: n counts, n deviations, then per constraint an integer multiplier (modulus)
  // and, for soft ones, two slacks.
  int col = glp_add_cols(lp, 2 * n);
  for (int i = 0; i < n; ++i) {
    const IntervalCurve& c = p.curves[static_cast<std::size_t>(i)];
    glp_set_col_kind(lp, col + i, GLP_IV);
    glp_set_col_bnds(lp, col + i, GLP_DB, lower[static_cast<std::size_t>(i)], upper[static_cast<std::size_t>(i)]);
    glp_set_col_bnds(lp, col + n + i, GLP_LO, 0, 0);
    glp_set_obj_coef(lp, col + n + i, with_objective ? c.weight : 0.0);
  }
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  auto add_row = [&](const std::vector<std::pair<int, double>>& terms, int type, double lo, double hi) {
    int r = glp_add_rows(lp, 1);
    glp_set_row_bnds(lp, r, type, lo, hi);
    for (auto& [c, v] : terms) {
      ia.push_back(r);
      ja.push_back(c);
      ar.push_back(v);
    }
  };
  // Deviation cost e_i >= f((n_i - t_i) / t_i) with f convex: |x| plus a piecewise-linear
  // x² (tangents), so an excess spreads over many curves instead of piling on one.
  static const double kTangents[] = {0.1, 0.25, 0.5, 1, 2, 4, 8};
  for (int i = 0; i < n; ++i) {
    double t = std::max(p.curves[static_cast<std::size_t>(i)].target, 1e-3);
    // |x| ≤ e: e·t ± n ≥ ±t.
    add_row({{col + n + i, t}, {col + i, -1.0}}, GLP_LO, -t, 0);
    add_row({{col + n + i, t}, {col + i, 1.0}}, GLP_LO, t, 0);
    for (double x0 : kTangents) {
      for (double sgn : {-1.0, 1.0}) {
        // Tangent of |x| + x² at x = sgn·x0: e >= (1 + 2 x0)·sgn·x − x0².
        double slope = (1 + 2 * x0) * sgn;
        // e − slope·(n − t)/t ≥ −x0²  ⇔  e·t − slope·n ≥ −x0²·t − slope·t
        add_row({{col + n + i, t}, {col + i, -slope}}, GLP_LO, -x0 * x0 * t - slope * t, 0);
      }
    }
  }
  for (std::size_t k = 0; k < p.constraints.size(); ++k) {
    const IntervalConstraint& c = p.constraints[k];
    if (c.hard && !active[k]) continue;
    std::vector<std::pair<int, double>> terms;
    // Merge repeated curves so GLPK never sees a duplicate (row, column) entry.
    std::vector<std::pair<int, double>> merged;
    for (std::size_t j = 0; j < c.curves.size(); ++j) {
      int cc = col + c.curves[j];
      auto it = std::find_if(merged.begin(), merged.end(), [&](auto& e) { return e.first == cc; });
      if (it == merged.end()) merged.emplace_back(cc, c.coefficients[j]);
      else it->second += c.coefficients[j];
    }
    for (auto& e : merged)
      if (e.second != 0) terms.push_back(e);
    if (c.modulus > 0) {
      double lo = -c.value, hi = -c.value;
      for (auto& e : terms) {
        int i = e.first - col;
        lo += e.second * (e.second > 0 ? lower[static_cast<std::size_t>(i)] : upper[static_cast<std::size_t>(i)]);
        hi += e.second * (e.second > 0 ? upper[static_cast<std::size_t>(i)] : lower[static_cast<std::size_t>(i)]);
      }
      int m = glp_add_cols(lp, 1);
      glp_set_col_kind(lp, m, GLP_IV);
      glp_set_col_bnds(lp, m, GLP_DB, std::floor(lo / c.modulus) - 1, std::ceil(hi / c.modulus) + 1);
      terms.emplace_back(m, -static_cast<double>(c.modulus));
    }
    if (!c.hard) {
      int s = glp_add_cols(lp, 2);
      glp_set_col_bnds(lp, s, GLP_LO, 0, 0);
      glp_set_col_bnds(lp, s + 1, GLP_LO, 0, 0);
      glp_set_obj_coef(lp, s, with_objective ? c.weight : 0.0);
      glp_set_obj_coef(lp, s + 1, with_objective ? c.weight : 0.0);
      terms.emplace_back(s, -1.0);
      terms.emplace_back(s + 1, 1.0);
    }
    add_row(terms, GLP_FX, c.value, c.value);
  }
  // A constant term turns GLPK's relative gap into an absolute one (≈ 2e-4 per curve): with
  // targets met almost exactly the optimum is near 0 and a purely relative gap never closes.
  glp_set_obj_coef(lp, 0, with_objective ? 0.02 * (n + 1) : 0.0);
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  parm.tm_lim = static_cast<int>(options.time_limit_s * 1000);
  // The objective is a heuristic trade-off: a solution within 1 % of the bound is as
  // good as optimal, and proving optimality among many near-ties is what costs time.
  parm.mip_gap = 1e-2;
  parm.fp_heur = GLP_ON;
  parm.bt_tech = GLP_BT_DFS;  // dive: a feasible incumbent early matters more than the bound
  parm.gmi_cuts = GLP_ON;
  parm.mir_cuts = GLP_ON;
  int ret = glp_intopt(lp, &parm);
  GlpkSolve out;
  int status = glp_mip_status(lp);
  if ((ret == 0 || ret == GLP_ETMLIM || ret == GLP_EMIPGAP) && (status == GLP_OPT || status == GLP_FEAS)) {
    out.feasible = true;
    out.objective = glp_mip_obj_val(lp) - glp_get_obj_coef(lp, 0);
    for (int i = 0; i < n; ++i) out.counts.push_back(static_cast<int>(std::lround(glp_mip_col_val(lp, col + i))));
  } else if (ret == GLP_ETMLIM) {
    glp_delete_prob(lp);
    throw GeometryError("interval assignment: no feasible solution found within the time limit of " +
                        std::to_string(options.time_limit_s) + " s");
  } else if (ret != 0 && ret != GLP_ENOPFS && ret != GLP_ENODFS) {
    glp_delete_prob(lp);
    throw InternalError("interval assignment: GLPK failed with code " + std::to_string(ret));
  }
  glp_delete_prob(lp);
  return out;
}

bool holds(const IntervalConstraint& c, const std::vector<int>& counts) {
  long long s = 0;
  for (std::size_t j = 0; j < c.curves.size(); ++j)
    s += static_cast<long long>(c.coefficients[j]) * counts[static_cast<std::size_t>(c.curves[j])];
  s -= c.value;
  if (c.modulus > 0) return s % c.modulus == 0;
  return s == 0;
}

std::string describe(const IntervalProblem& p, const IntervalConstraint& c) {
  if (!c.label.empty()) return c.label;
  std::ostringstream o;
  for (std::size_t j = 0; j < c.curves.size(); ++j) {
    if (j) o << " + ";
    o << c.coefficients[j] << "·" << p.curves[static_cast<std::size_t>(c.curves[j])].name;
  }
  o << " = " << c.value;
  if (c.modulus > 0) o << " (mod " << c.modulus << ")";
  return o.str();
}

}  // namespace

namespace {

IntervalSolution solve_reduced(const IntervalProblem& problem, const IntervalOptions& options);

// Curves with the same target, bound, weight and the same coefficient in the same
// constraints are interchangeable (e.g. the many segments of a polygonal hole): every
// constraint sees only their sum, and by convexity the cost is least with an even split.
// So each such group becomes one variable (target, min and weight scaled by its size),
// solved once, then split as evenly as integers allow.
IntervalSolution solve_grouped(const IntervalProblem& problem, const IntervalOptions& options) {
  const std::size_t n = problem.curves.size();
  std::vector<std::vector<std::pair<std::size_t, int>>> member(n);
  for (std::size_t k = 0; k < problem.constraints.size(); ++k) {
    const IntervalConstraint& c = problem.constraints[k];
    std::vector<std::pair<int, int>> merged;
    for (std::size_t j = 0; j < c.curves.size(); ++j) {
      auto it = std::find_if(merged.begin(), merged.end(), [&](auto& e) { return e.first == c.curves[j]; });
      if (it == merged.end()) merged.emplace_back(c.curves[j], c.coefficients[j]);
      else it->second += c.coefficients[j];
    }
    for (auto& [v, coef] : merged) member[static_cast<std::size_t>(v)].emplace_back(k, coef);
  }
  // Targets equal to 1e-6 intervals count as equal (equal segments differ by rounding).
  std::map<std::tuple<long long, int, double, std::vector<std::pair<std::size_t, int>>>, int> key_to_group;
  std::vector<int> group(n);
  std::vector<std::vector<int>> members;
  for (std::size_t i = 0; i < n; ++i) {
    const IntervalCurve& c = problem.curves[i];
    auto key = std::make_tuple(std::llround(c.target * 1e6), c.min, c.weight, member[i]);
    auto it = key_to_group.find(key);
    if (it == key_to_group.end()) {
      it = key_to_group.emplace(key, static_cast<int>(members.size())).first;
      members.emplace_back();
    }
    group[i] = it->second;
    members[static_cast<std::size_t>(it->second)].push_back(static_cast<int>(i));
  }
  if (members.size() == n) return solve_reduced(problem, options);
  IntervalProblem reduced;
  for (const auto& m : members) {
    IntervalCurve c = problem.curves[static_cast<std::size_t>(m[0])];
    const double size = static_cast<double>(m.size());
    if (m.size() > 1) c.name += " (and " + std::to_string(m.size() - 1) + " alike)";
    double sum = 0;
    for (int i : m) sum += problem.curves[static_cast<std::size_t>(i)].target;
    c.target = sum;
    c.min *= static_cast<int>(m.size());
    c.weight *= size;
    reduced.curves.push_back(c);
  }
  for (const IntervalConstraint& c : problem.constraints) {
    IntervalConstraint r = c;
    r.curves.clear();
    r.coefficients.clear();
    std::vector<std::pair<int, int>> merged;  // a group counts once, with its members' coefficient
    for (std::size_t j = 0; j < c.curves.size(); ++j) {
      int g = group[static_cast<std::size_t>(c.curves[j])];
      if (std::find_if(merged.begin(), merged.end(), [&](auto& e) { return e.first == g; }) != merged.end()) continue;
      int coef = 0;
      for (auto& [k, v] : member[static_cast<std::size_t>(c.curves[j])])
        if (&problem.constraints[k] == &c) coef = v;
      merged.emplace_back(g, coef);
    }
    for (auto& [g, coef] : merged) {
      r.curves.push_back(g);
      r.coefficients.push_back(coef);
    }
    reduced.constraints.push_back(r);
  }
  IntervalSolution rs = solve_reduced(reduced, options);
  IntervalSolution sol;
  sol.counts.assign(n, 0);
  for (std::size_t g = 0; g < members.size(); ++g) {
    const int m = static_cast<int>(members[g].size());
    const int total = rs.counts[g];
    for (int k = 0; k < m; ++k) sol.counts[static_cast<std::size_t>(members[g][static_cast<std::size_t>(k)])] = total / m + (k < total % m ? 1 : 0);
  }
  sol.objective = rs.objective;
  for (std::size_t k = 0; k < problem.constraints.size(); ++k)
    if (!problem.constraints[k].hard && !holds(problem.constraints[k], sol.counts))
      sol.violated_soft.push_back(static_cast<int>(k));
  return sol;
}

}  // namespace

IntervalSolution solve_intervals(const IntervalProblem& problem, const IntervalOptions& options) {
  const int n = static_cast<int>(problem.curves.size());
  for (std::size_t k = 0; k < problem.constraints.size(); ++k) {
    const IntervalConstraint& c = problem.constraints[k];
    if (c.curves.size() != c.coefficients.size())
      throw InputError("interval constraint " + std::to_string(k) + ": curves and coefficients differ in size");
    for (int v : c.curves)
      if (v < 0 || v >= n) throw InputError("interval constraint " + std::to_string(k) + ": curve " +
                                            std::to_string(v) + " out of range");
    if (c.modulus < 0) throw InputError("interval constraint " + std::to_string(k) + ": negative modulus");
  }
  return solve_grouped(problem, options);
}

namespace {

IntervalSolution solve_reduced(const IntervalProblem& problem, const IntervalOptions& options) {
  const int n = static_cast<int>(problem.curves.size());
  for (std::size_t k = 0; k < problem.constraints.size(); ++k) {
    const IntervalConstraint& c = problem.constraints[k];
    if (c.curves.size() != c.coefficients.size())
      throw InputError("interval constraint " + std::to_string(k) + ": curves and coefficients differ in size");
    for (int v : c.curves)
      if (v < 0 || v >= n) throw InputError("interval constraint " + std::to_string(k) + ": curve " +
                                            std::to_string(v) + " out of range");
    if (c.modulus < 0) throw InputError("interval constraint " + std::to_string(k) + ": negative modulus");
  }
  IntervalSolution sol;
  if (n == 0) return sol;
  std::vector<char> active(problem.constraints.size(), 1);
  GlpkSolve s = run_glpk(problem, active, true, options);
  if (!s.feasible) {
    // Deletion filter: drop each hard constraint in turn; keep it dropped while the rest
    // stays infeasible. What survives is an irreducible infeasible subset.
    for (std::size_t k = 0; k < problem.constraints.size(); ++k) {
      if (!problem.constraints[k].hard) continue;
      active[k] = 0;
      if (run_glpk(problem, active, false, options).feasible) active[k] = 1;
    }
    std::ostringstream msg;
    std::set<int> curves;
    msg << "interval assignment infeasible: conflicting constraints";
    for (std::size_t k = 0; k < problem.constraints.size(); ++k) {
      if (!problem.constraints[k].hard || !active[k]) continue;
      msg << " [" << describe(problem, problem.constraints[k]) << "]";
      curves.insert(problem.constraints[k].curves.begin(), problem.constraints[k].curves.end());
    }
    msg << " on curves";
    bool first = true;
    for (int c : curves) {
      msg << (first ? " " : ", ") << problem.curves[static_cast<std::size_t>(c)].name;
      first = false;
    }
    throw GeometryError(msg.str());
  }
  sol.counts = s.counts;
  sol.objective = s.objective;
  for (std::size_t k = 0; k < problem.constraints.size(); ++k)
    if (!problem.constraints[k].hard && !holds(problem.constraints[k], sol.counts))
      sol.violated_soft.push_back(static_cast<int>(k));
  return sol;
}

}  // namespace

IntervalConstraint make_equal(int a, int b, const std::string& label) {
  IntervalConstraint c;
  c.curves = {a, b};
  c.coefficients = {1, -1};
  c.label = label;
  return c;
}

IntervalConstraint make_fixed(int curve, int count, const std::string& label) {
  IntervalConstraint c;
  c.curves = {curve};
  c.coefficients = {1};
  c.value = count;
  c.label = label;
  return c;
}

IntervalConstraint make_divisible(int curve, int divisor, const std::string& label) {
  IntervalConstraint c;
  c.curves = {curve};
  c.coefficients = {1};
  c.modulus = divisor;
  c.label = label;
  return c;
}

IntervalConstraint make_ratio(int a, int b, int ratio, const std::string& label) {
  IntervalConstraint c;
  c.curves = {a, b};
  c.coefficients = {1, -ratio};
  c.label = label;
  return c;
}

IntervalConstraint make_even_sum(const std::vector<int>& curves, const std::string& label) {
  IntervalConstraint c;
  c.curves = curves;
  c.coefficients.assign(curves.size(), 1);
  c.modulus = 2;
  c.label = label;
  return c;
}

IntervalConstraint make_loop_equation(const std::vector<int>& plus, const std::vector<int>& minus,
                                      bool hard, const std::string& label) {
  IntervalConstraint c;
  for (int p : plus) { c.curves.push_back(p); c.coefficients.push_back(1); }
  for (int m : minus) { c.curves.push_back(m); c.coefficients.push_back(-1); }
  c.hard = hard;
  c.label = label;
  return c;
}

}  // namespace symhex
