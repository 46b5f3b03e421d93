#include "geometry/Angles.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace ariadne::geometry {
namespace {

TEST(Angles, WrapToPiStaysInHalfOpenInterval) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> any(-100.0, 100.0);
    for (int i = 0; i < 10000; ++i) {
        const double a = any(rng);
        const double w = WrapToPi(a);
        EXPECT_GT(w, -std::numbers::pi);
        EXPECT_LE(w, std::numbers::pi);
        EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9);
        EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9);
    }
    EXPECT_DOUBLE_EQ(WrapToPi(std::numbers::pi), std::numbers::pi);
    EXPECT_DOUBLE_EQ(WrapToPi(-std::numbers::pi), std::numbers::pi);
}

TEST(Angles, WrapToTwoPiAndDiff) {
    EXPECT_NEAR(WrapToTwoPi(-0.5), 2.0 * std::numbers::pi - 0.5, 1e-12);
    EXPECT_NEAR(AngleDiff(DegToRad(179.0), DegToRad(-179.0)), DegToRad(-2.0), 1e-12);
    EXPECT_NEAR(RadToDeg(DegToRad(37.5)), 37.5, 1e-12);
}

}  // namespace
}  // namespace ariadne::geometry
