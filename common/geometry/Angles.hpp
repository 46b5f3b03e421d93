#pragma once

#include <numbers>

namespace ariadne::geometry {

/// Wraps an angle in radians to (-pi, pi].
double WrapToPi(double angle_rad);

/// Wraps an angle in radians to [0, 2 pi).
double WrapToTwoPi(double angle_rad);

/// Converts degrees to radians.
constexpr double DegToRad(double angle_deg) { return angle_deg * std::numbers::pi / 180.0; }

/// Converts radians to degrees.
constexpr double RadToDeg(double angle_rad) { return angle_rad * 180.0 / std::numbers::pi; }

/// Signed smallest difference a - b of two angles in radians, in (-pi, pi].
double AngleDiff(double a_rad, double b_rad);

}  // namespace ariadne::geometry
