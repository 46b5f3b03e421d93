#include "geometry/Pose2.hpp"

#include <random>

#include <gtest/gtest.h>

#include "geometry/Angles.hpp"

namespace ariadne::geometry {
namespace {

Pose2 RandomPose(std::mt19937& rng) {
    std::uniform_real_distribution<double> pos(-10.0, 10.0);
    std::uniform_real_distribution<double> yaw(-3.14, 3.14);
    return {pos(rng), pos(rng), yaw(rng)};
}

TEST(Pose2, ComposeWithInverseIsIdentity) {
    std::mt19937 rng(11);
    for (int i = 0; i < 1000; ++i) {
        const Pose2 T = RandomPose(rng);
        const Pose2 I = Compose(T, Inverse(T));
        EXPECT_NEAR(I.x_m, 0.0, 1e-12);
        EXPECT_NEAR(I.y_m, 0.0, 1e-12);
        EXPECT_NEAR(I.yaw_rad, 0.0, 1e-12);
    }
}

TEST(Pose2, AgreesWithIsometry3) {
    std::mt19937 rng(12);
    for (int i = 0; i < 1000; ++i) {
        const Pose2 T_a_b = RandomPose(rng);
        const Pose2 T_b_c = RandomPose(rng);
        const Pose2 T_a_c = Compose(T_a_b, T_b_c);
        const Eigen::Isometry3d expected = ToIsometry3(T_a_b) * ToIsometry3(T_b_c);
        const Pose2 back = FromIsometry3(expected);
        EXPECT_NEAR(back.x_m, T_a_c.x_m, 1e-9);
        EXPECT_NEAR(back.y_m, T_a_c.y_m, 1e-9);
        EXPECT_NEAR(AngleDiff(back.yaw_rad, T_a_c.yaw_rad), 0.0, 1e-9);
        const Eigen::Vector2d p(1.5, -2.0);
        const Eigen::Vector3d expected_p = expected * Eigen::Vector3d(p.x(), p.y(), 0.0);
        EXPECT_NEAR((TransformPoint(T_a_c, p) - expected_p.head<2>()).norm(), 0.0, 1e-9);
    }
}

TEST(Pose2, QuarterTurnMapsXToY) {
    const Eigen::Vector2d p = TransformPoint({1.0, 2.0, DegToRad(90.0)}, {1.0, 0.0});
    EXPECT_NEAR(p.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

}  // namespace
}  // namespace ariadne::geometry
