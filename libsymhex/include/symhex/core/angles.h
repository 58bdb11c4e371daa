#pragma once
/// @file angles.h  Angle wrapping, radians. Two conventions, one named function each:
/// wrap_angle_pi into (-π, π] (differences of θ, turns of a polygon: a half turn counts
/// positive) and wrap_angle_neg_pi into [-π, π). Both are exact for |a| < 3π up to the
/// rounding of one addition of 2π; |a| > 8π is first reduced by std::fmod (so a huge angle
/// takes no long loop); NaN and ±∞ give NaN. Nothing is thrown.
#include <cmath>

namespace symhex {

/// `a` (radians) wrapped into (-π, π].
inline double wrap_angle_pi(double a) {
  constexpr double kPi = 3.14159265358979323846, kTwoPi = 2 * kPi;
  if (!(std::abs(a) <= 4 * kTwoPi)) a = std::fmod(a, kTwoPi);  // ±∞ -> NaN: no endless loop
  while (a > kPi) a -= kTwoPi;
  while (a <= -kPi) a += kTwoPi;
  return a;
}

/// `a` (radians) wrapped into [-π, π).
inline double wrap_angle_neg_pi(double a) {
  constexpr double kPi = 3.14159265358979323846, kTwoPi = 2 * kPi;
  if (!(std::abs(a) <= 4 * kTwoPi)) a = std::fmod(a, kTwoPi);  // ±∞ -> NaN: no endless loop
  while (a >= kPi) a -= kTwoPi;
  while (a < -kPi) a += kTwoPi;
  return a;
}

}  // namespace symhex
