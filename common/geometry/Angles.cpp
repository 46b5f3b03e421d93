#include "geometry/Angles.hpp"

#include <cmath>

namespace ariadne::geometry {

double WrapToPi(double angle_rad) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    double wrapped = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
    if (wrapped <= 0.0) wrapped += kTwoPi;
    return wrapped - std::numbers::pi;
}

double WrapToTwoPi(double angle_rad) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    double wrapped = std::fmod(angle_rad, kTwoPi);
    if (wrapped < 0.0) wrapped += kTwoPi;
    return wrapped >= kTwoPi ? 0.0 : wrapped;
}

double AngleDiff(double a_rad, double b_rad) { return WrapToPi(a_rad - b_rad); }

}  // namespace ariadne::geometry
