#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/Angles.hpp"
#include "planning/ViewScore.hpp"

namespace ariadne::planning {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ViewScore, TermsOfThePaper) {
    ScoreConfig config;
    config.c1_per_m = 0.2;
    config.c2_per_rad = 0.5;
    EXPECT_DOUBLE_EQ(Score(40, 0.0, 0.0, config), 40.0);
    // The distance term halves the score every ln 2 / c1 metres, the rotation term every
    // ln 2 / c2 radians; the terms multiply.
    EXPECT_NEAR(Score(40, std::log(2.0) / 0.2, 0.0, config), 20.0, 1e-12);
    EXPECT_NEAR(Score(40, 0.0, std::log(2.0) / 0.5, config), 20.0, 1e-12);
    EXPECT_NEAR(Score(40, 3.0, 1.0, config), 40.0 * std::exp(-0.6) * std::exp(-0.5), 1e-12);
    config.c1_per_m = config.c2_per_rad = 0.0;
    EXPECT_DOUBLE_EQ(Score(7, 100.0, 3.0, config), 7.0);  // pure gain
}

TEST(ViewScore, BoundUsesStraightDistanceAndWrappedHeadingChange) {
    ScoreConfig config;
    config.c1_per_m = 0.1;
    config.c2_per_rad = 1.0;
    const geometry::Pose2 from{0.0, 0.0, geometry::DegToRad(170.0)};
    const geometry::Pose2 to{3.0, 4.0, geometry::DegToRad(-170.0)};
    // 5 m away, 20 degrees of heading change (not 340).
    EXPECT_NEAR(BoundScore(10, from, to, config),
                10.0 * std::exp(-0.5) * std::exp(-geometry::DegToRad(20.0)), 1e-12);
}

TEST(ViewScore, TurnDriveTurnRotation) {
    const geometry::Pose2 origin{0.0, 0.0, 0.0};
    EXPECT_NEAR(TurnDriveTurnRotation(origin, {}, {2.0, 0.0, 0.0}), 0.0, 1e-12);
    EXPECT_NEAR(TurnDriveTurnRotation(origin, {}, {0.0, 2.0, kPi / 2}), kPi / 2, 1e-12);
    // Behind the robot and facing its way: turn round, drive, turn round again.
    EXPECT_NEAR(TurnDriveTurnRotation(origin, {}, {-2.0, 0.0, 0.0}), 2 * kPi, 1e-12);
    // Through a waypoint: 90 deg left, then 90 deg right, then nothing.
    EXPECT_NEAR(TurnDriveTurnRotation(origin, {{0.0, 1.0}}, {1.0, 1.0, 0.0}), kPi, 1e-12);
    // Standing still: only the turn on the spot.
    EXPECT_NEAR(TurnDriveTurnRotation(origin, {}, {0.0, 0.0, -1.0}), 1.0, 1e-12);
    EXPECT_NEAR(PolylineLength(origin, {{0.0, 1.0}}, {1.0, 1.0, 0.0}), 2.0, 1e-12);
}

TEST(ViewScore, BoundIsAnUpperBoundOfEveryRealScore) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> xy(-10.0, 10.0), yaw(-kPi, kPi);
    ScoreConfig config;
    config.c1_per_m = 0.3;
    config.c2_per_rad = 0.7;
    for (int i = 0; i < 2000; ++i) {
        const geometry::Pose2 from{xy(rng), xy(rng), yaw(rng)}, to{xy(rng), xy(rng), yaw(rng)};
        std::vector<Eigen::Vector2d> via;
        for (int k = 0; k < i % 4; ++k) via.emplace_back(xy(rng), xy(rng));
        const double real =
            Score(25, PolylineLength(from, via, to), TurnDriveTurnRotation(from, via, to), config);
        ASSERT_LE(real, BoundScore(25, from, to, config) * (1 + 1e-12));
    }
}

}  // namespace
}  // namespace ariadne::planning
