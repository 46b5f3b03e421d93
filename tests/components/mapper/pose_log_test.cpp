// The mapper's record of the received poses without DDS: the true path and rotation of a known
// drive, trajectory.csv's sampling, and the one-sample-per-stamp rules.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "PoseLog.hpp"

namespace ariadne::components::mapper {
namespace {

geometry::Pose2 OnCircle(double radius_m, double angle_rad) {
    // Driving counter-clockwise on the circle: the heading is the tangent.
    return {radius_m * std::cos(angle_rad), radius_m * std::sin(angle_rad),
            angle_rad + std::numbers::pi / 2.0};
}

conversions::OdometrySample Odometry(double stamp_s, double x_m) {
    conversions::OdometrySample o;
    o.reading.stamp_s = stamp_s;
    o.reading.T_odom_robot = {x_m, 0.0, 0.0};
    o.T_map_robot = {x_m, 1.0, 0.0};
    return o;
}

// A quarter circle of radius 2 m in 90 steps of 1 deg, one sample per 0.1 s: the path is 90
// chords 2 r sin(0.5 deg), the rotation pi / 2; a window counts the steps inside it only.
TEST(PoseLog, TrueMotionOfAQuarterCircle) {
    PoseLog log;
    const double r = 2.0, step = std::numbers::pi / 180.0;
    for (int i = 0; i <= 90; ++i) log.AddTruth(0.1 * i, OnCircle(r, i * step));
    const TrueMotion all = log.TrueMotionBetween(0.0, 9.0);
    EXPECT_NEAR(all.path_length_m, 90 * 2.0 * r * std::sin(step / 2.0), 1e-9);
    EXPECT_NEAR(all.rotation_rad, std::numbers::pi / 2.0, 1e-9);
    // [2.0, 3.0] s holds samples 20..30: the steps from 19 to 30, 11 of them (the step into the
    // window's first sample counts, as the motion since the previous sample).
    const TrueMotion part = log.TrueMotionBetween(2.0 - 1e-9, 3.0 + 1e-9);
    EXPECT_NEAR(part.rotation_rad, 11 * step, 1e-9);
    EXPECT_NEAR(part.path_length_m, 11 * 2.0 * r * std::sin(step / 2.0), 1e-9);
    ASSERT_TRUE(log.LatestTruePose().has_value());
    EXPECT_NEAR(log.LatestTruePose()->y_m, r, 1e-12);
}

TEST(PoseLog, OneSamplePerStampAndNoneOlder) {
    PoseLog log;
    EXPECT_FALSE(log.HasTruth());
    EXPECT_FALSE(log.LatestTruePose().has_value());
    log.AddTruth(1.0, {1.0, 0.0, 0.0});
    log.AddTruth(1.0, {2.0, 0.0, 0.0});  // same stamp: replaces
    log.AddTruth(0.5, {9.0, 0.0, 0.0});  // older: dropped
    EXPECT_EQ(log.LatestTruePose()->x_m, 2.0);
    EXPECT_EQ(log.Trajectory(0.0).size(), 1u);

    EXPECT_FALSE(log.HasOdometry());
    log.AddOdometry(Odometry(1.0, 1.0));
    log.AddOdometry(Odometry(1.0, 5.0));  // the motor repeating its state: kept once, the first
    EXPECT_TRUE(log.HasOdometry());
    EXPECT_EQ(log.Trajectory(0.0).front().T_odom_robot.x_m, 1.0);
}

// Truth every 0.1 s for 10 s, odometry every 0.25 s: with a period of 0.35 s the trajectory
// takes the first truth sample at least 0.35 s after the previous one, i.e. every 0.4 s (0, 0.4,
// ..., 10 s), each with the odometry of the latest stamp not after it (0.4 s: 0.25 s).
TEST(PoseLog, TrajectoryTakesOneSamplePerPeriodWithTheLatestOdometry) {
    PoseLog log;
    for (int i = 0; i <= 100; ++i) log.AddTruth(0.1 * i, {0.01 * i, 0.0, 0.0});
    for (int j = 0; j <= 40; ++j) log.AddOdometry(Odometry(0.25 * j, 0.25 * j));
    const std::vector<mission::TrajectorySample> samples = log.Trajectory(0.35);
    ASSERT_EQ(samples.size(), 26u);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const double t = 0.4 * static_cast<double>(k);
        EXPECT_NEAR(samples[k].stamp_s, t, 1e-9) << k;
        EXPECT_NEAR(samples[k].T_world_robot.x_m, 0.1 * t, 1e-12) << k;
        EXPECT_NEAR(samples[k].T_odom_robot.x_m, 0.25 * std::floor(t / 0.25 + 1e-9), 1e-12) << k;
        EXPECT_EQ(samples[k].T_map_robot.y_m, 1.0) << k;
    }
}

}  // namespace
}  // namespace ariadne::components::mapper
