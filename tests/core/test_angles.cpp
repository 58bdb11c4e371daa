#include <catch2/catch.hpp>
#include <cmath>

#include "symhex/core/angles.h"

using symhex::wrap_angle_neg_pi;
using symhex::wrap_angle_pi;

TEST_CASE("wrap_angle_pi and wrap_angle_neg_pi: conventions at the half turn, large and non-finite angles", "[core][angles]") {
  CHECK(wrap_angle_pi(M_PI) == M_PI);
  CHECK(wrap_angle_pi(-M_PI) == M_PI);
  CHECK(wrap_angle_neg_pi(M_PI) == -M_PI);
  CHECK(wrap_angle_neg_pi(-M_PI) == -M_PI);
  CHECK(wrap_angle_pi(0.25) == 0.25);
  CHECK(wrap_angle_pi(0.25 + 2 * M_PI) == Approx(0.25).margin(1e-15));
  CHECK(wrap_angle_neg_pi(-0.25 - 4 * M_PI) == Approx(-0.25).margin(1e-14));
  // A huge angle is reduced in one step (no loop of 1e299 turns) and lands in range.
  for (double a : {1e300, -1e300, 1e6 + 0.5, -1e6 - 0.5}) {
    const double p = wrap_angle_pi(a), n = wrap_angle_neg_pi(a);
    CHECK((p > -M_PI && p <= M_PI));
    CHECK((n >= -M_PI && n < M_PI));
    CHECK(std::abs(std::remainder(p - a, 2 * M_PI)) <= 1e-9 * std::max(1.0, std::abs(a)));
  }
  CHECK(std::isnan(wrap_angle_pi(INFINITY)));
  CHECK(std::isnan(wrap_angle_neg_pi(-INFINITY)));
  CHECK(std::isnan(wrap_angle_pi(NAN)));
}
