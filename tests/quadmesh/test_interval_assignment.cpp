#include <catch2/catch.hpp>

#include "symhex/core/error.h"
#include "symhex/quadmesh/interval_assignment.h"

using namespace symhex;

TEST_CASE("interval assignment meets hard constraints and stays near the targets", "[quadmesh]") {
  IntervalProblem p;
  p.curves = {{"hub", 10.4}, {"arc", 7.2}, {"link_a", 5.6}, {"link_b", 4.4}, {"fine", 9.0}, {"coarse", 3.5}};
  p.constraints.push_back(make_divisible(0, 12, "M_g = k lcm(3, 4)"));
  p.constraints.push_back(make_ratio(0, 1, 2, "arc = M_g / 2"));
  p.constraints.push_back(make_equal(2, 3, "linking sides"));
  p.constraints.push_back(make_ratio(4, 5, 3, "3:1 template"));
  p.constraints.push_back(make_even_sum({2, 3, 4}, "loop parity"));
  IntervalSolution s = solve_intervals(p);
  REQUIRE(s.counts.size() == 6);
  CHECK(s.counts[0] == 12);
  CHECK(s.counts[1] == 6);
  CHECK(s.counts[2] == s.counts[3]);
  CHECK(s.counts[2] == 5);
  CHECK(s.counts[4] == 3 * s.counts[5]);
  CHECK((s.counts[2] + s.counts[3] + s.counts[4]) % 2 == 0);
  CHECK(s.violated_soft.empty());
}

TEST_CASE("soft constraints are penalised, not enforced", "[quadmesh]") {
  IntervalProblem p;
  p.curves = {{"bottom", 10}, {"top", 14}};
  p.constraints.push_back(make_loop_equation({0}, {1}, false, "opposite sides"));
  IntervalSolution s = solve_intervals(p);
  CHECK(s.counts[0] == s.counts[1]);
  CHECK(s.violated_soft.empty());
  p.constraints.push_back(make_fixed(0, 10));
  p.constraints.push_back(make_fixed(1, 14));
  s = solve_intervals(p);
  CHECK(s.counts[0] == 10);
  CHECK(s.counts[1] == 14);
  REQUIRE(s.violated_soft.size() == 1);
  CHECK(s.violated_soft[0] == 0);
}

TEST_CASE("an infeasible interval problem names the conflicting curves only", "[quadmesh]") {
  IntervalProblem p;
  p.curves = {{"shaft_side", 3}, {"casing_side", 4}, {"free_edge", 6}, {"other", 5}};
  p.constraints.push_back(make_fixed(0, 3, "fixed shaft_side = 3"));
  p.constraints.push_back(make_fixed(1, 4, "fixed casing_side = 4"));
  p.constraints.push_back(make_even_sum({2, 3}, "loop parity"));
  p.constraints.push_back(make_equal(0, 1, "linking sides shaft_side = casing_side"));
  try {
    solve_intervals(p);
    FAIL("expected a GeometryError");
  } catch (const GeometryError& e) {
    std::string m = e.what();
    CHECK(m.find("infeasible") != std::string::npos);
    CHECK(m.find("shaft_side") != std::string::npos);
    CHECK(m.find("casing_side") != std::string::npos);
    CHECK(m.find("free_edge") == std::string::npos);
    CHECK(m.find("loop parity") == std::string::npos);
  }
  p.constraints[1].value = 3;
  CHECK_NOTHROW(solve_intervals(p));
}

TEST_CASE("malformed interval constraints are input errors", "[quadmesh]") {
  IntervalProblem p;
  p.curves = {{"a", 3}};
  p.constraints.push_back(make_equal(0, 4));
  CHECK_THROWS_AS(solve_intervals(p), InputError);
}
