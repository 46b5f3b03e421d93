#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestWorlds.hpp"
#include "control/RobotSimulator.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::Pose2;

RobotSimConfig Exact() {
    RobotSimConfig c;
    c.odometry_error = PerfectOdometry();
    return c;
}

// Arc end of a unicycle travelling s metres while turning dyaw, from the origin facing +x.
Pose2 ArcEnd(double s, double dyaw) {
    if (std::abs(dyaw) < 1e-12) return {s, 0.0, 0.0};
    const double r = s / dyaw;
    return {r * std::sin(dyaw), r * (1.0 - std::cos(dyaw)), dyaw};
}

void ExpectPose(const Pose2& expected, const Pose2& actual, double tol_m, double tol_rad) {
    EXPECT_NEAR(actual.x_m, expected.x_m, tol_m);
    EXPECT_NEAR(actual.y_m, expected.y_m, tol_m);
    EXPECT_NEAR(geometry::AngleDiff(actual.yaw_rad, expected.yaw_rad), 0.0, tol_rad);
}

TEST(RobotSimulator, ValidateNamesTheBadField) {
    EXPECT_TRUE(Validate(RobotSimConfig{}).empty());
    RobotSimConfig c;
    c.wheel_base_m = 0.0;
    c.step_s = 0.1;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("step_s"), std::string::npos);
    EXPECT_NE(errors[1].find("wheel_base_m"), std::string::npos);
}

TEST(RobotSimulator, ExactKinematicsFollowTheArc) {
    RobotSimulator sim(Exact(), {});
    sim.SetCommand({0.4, 0.2});
    sim.Advance(5.0);
    EXPECT_NEAR(sim.Now(), 5.0, 1e-12);
    ExpectPose(ArcEnd(2.0, 1.0), sim.TruePose(), 1e-9, 1e-12);
    // The odometry only differs by encoder quantisation (one tick is 0.15 mm of wheel travel).
    ExpectPose(sim.TruePose(), sim.OdometryPose(), 5e-4, 2e-3);
    EXPECT_NEAR(sim.TruePathLength(), 2.0, 1e-9);
    EXPECT_NEAR(sim.TrueRotation(), 1.0, 1e-9);
}

TEST(RobotSimulator, MotionDoesNotDependOnHowTimeIsSliced) {
    RobotSimConfig c;  // with slip noise: the random draws must line up too
    RobotSimulator whole(c, {}), sliced(c, {});
    whole.SetCommand({0.5, 0.3});
    sliced.SetCommand({0.5, 0.3});
    whole.Advance(2.0);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> dt(0.0001, 0.05);
    while (sliced.Now() < 2.0 - 1e-9) sliced.Advance(std::min(dt(rng), 2.0 - sliced.Now()));
    EXPECT_EQ(whole.Now(), sliced.Now());
    EXPECT_EQ(whole.TruePose().x_m, sliced.TruePose().x_m);
    EXPECT_EQ(whole.TruePose().yaw_rad, sliced.TruePose().yaw_rad);
    EXPECT_EQ(whole.OdometryPose().y_m, sliced.OdometryPose().y_m);
}

TEST(RobotSimulator, WheelRadiusErrorCurvesTheTruePathOdometryStaysStraight) {
    RobotSimConfig c = Exact();
    c.odometry_error.wheel_radius_error_right = 0.01;
    RobotSimulator sim(c, {});
    sim.SetCommand({0.5, 0.0});
    sim.Advance(10.0);
    // Nominal wheel travel 5 m each; the right wheel truly covers 5.05 m.
    const double s = 0.5 * (5.0 + 5.05), dyaw = 0.05 / c.wheel_base_m;
    ExpectPose(ArcEnd(s, dyaw), sim.TruePose(), 1e-9, 1e-12);
    ExpectPose({5.0, 0.0, 0.0}, sim.OdometryPose(), 5e-4, 1e-3);
}

TEST(RobotSimulator, WheelBaseErrorScalesTheTrueRotation) {
    RobotSimConfig c = Exact();
    c.odometry_error.wheel_base_error = 0.02;
    RobotSimulator sim(c, {});
    sim.SetCommand({0.0, 1.0});
    sim.Advance(2.0);
    EXPECT_NEAR(sim.OdometryPose().yaw_rad, 2.0, 2e-3);
    EXPECT_NEAR(sim.TruePose().yaw_rad, 2.0 / 1.02, 1e-9);
    EXPECT_NEAR(sim.TruePose().x_m, 0.0, 1e-12);
}

TEST(RobotSimulator, EncodersCountWheelTurns) {
    RobotSimulator sim(Exact(), {});
    const double v = 2.0 * std::numbers::pi * sim.Config().wheel_radius_m;  // one turn per second
    sim.SetCommand({v, 0.0});
    sim.Advance(1.5);
    const EncoderReading enc = sim.Encoders();
    EXPECT_NEAR(static_cast<double>(enc.left_ticks), 1.5 * 4096, 1.0);
    EXPECT_NEAR(static_cast<double>(enc.right_ticks), 1.5 * 4096, 1.0);
    EXPECT_NEAR(enc.stamp_s, 1.5, 1e-12);
}

// Slip: std of the travelled distance k sqrt(d/2), of the heading k sqrt(2 d) / b, whatever the
// step; the encoders (and so the odometry) do not see it.
TEST(RobotSimulator, SlipErrorGrowsWithTheSquareRootOfDistance) {
    for (double step : {0.001, 0.005}) {
        for (double distance : {1.0, 4.0}) {
            RobotSimConfig c = Exact();
            c.step_s = step;
            c.odometry_error.slip_sigma_sqrt_m = 0.01;
            double sum_x = 0, sum_x2 = 0, sum_y2 = 0, max_odo_err = 0;
            constexpr int kRuns = 400;
            for (int run = 0; run < kRuns; ++run) {
                c.seed = static_cast<std::uint64_t>(run + 1);
                RobotSimulator sim(c, {});
                sim.SetCommand({0.5, 0.0});
                sim.Advance(distance / 0.5);
                const double x = sim.TruePose().x_m;
                sum_x += x;
                sum_x2 += x * x;
                sum_y2 += sim.TruePose().yaw_rad * sim.TruePose().yaw_rad;
                max_odo_err = std::max(max_odo_err, std::abs(sim.OdometryPose().x_m - distance));
            }
            const double mean = sum_x / kRuns;
            const double sd_s = std::sqrt(sum_x2 / kRuns - mean * mean);
            const double sd_yaw = std::sqrt(sum_y2 / kRuns);
            const double k = 0.01, b = c.wheel_base_m;
            // x is s cos-ish of a small heading: compare its spread to that of s.
            EXPECT_NEAR(sd_s, k * std::sqrt(distance / 2), 0.15 * k * std::sqrt(distance / 2))
                << "step " << step << " distance " << distance;
            EXPECT_NEAR(sd_yaw, k * std::sqrt(2 * distance) / b,
                        0.15 * k * std::sqrt(2 * distance) / b);
            EXPECT_LT(max_odo_err, 5e-4);
        }
    }
}

TEST(RobotSimulator, CollisionStopsTheRobotAtContactAndIsCountedWithTheName) {
    const auto query = MakeBoxListQuery({{"crate", test::Box(2.0, 0.0, 0.4, 0.4, 0.0, 0.5)}});
    RobotSimulator sim(Exact(), {}, query);
    sim.SetCommand({0.5, 0.0});
    sim.Advance(10.0);
    ASSERT_TRUE(sim.Halted());
    ASSERT_EQ(sim.Collisions().size(), 1u);
    EXPECT_EQ(sim.Collisions()[0].object_name, "crate");
    // The front (x + 0.4) stopped within one step (0.5 mm) before the crate's face at 1.8 m.
    const double front = sim.TruePose().x_m + 0.4;
    EXPECT_LT(front, 1.8);
    EXPECT_GT(front, 1.8 - 0.5 * sim.Config().step_s - 1e-9);
    EXPECT_NEAR(sim.Collisions()[0].stamp_s, (1.8 - 0.4) / 0.5, 2e-3);
    // Halted: commands are ignored and nothing moves.
    const Pose2 stopped = sim.TruePose();
    sim.SetCommand({0.5, 0.0});
    sim.Advance(1.0);
    EXPECT_EQ(sim.TruePose().x_m, stopped.x_m);
    // Re-armed, backing away is free; driving in again is a second collision.
    sim.ClearHalt();
    sim.SetCommand({-0.2, 0.0});
    sim.Advance(1.0);
    EXPECT_NEAR(sim.TruePose().x_m, stopped.x_m - 0.2, 1e-9);
    EXPECT_FALSE(sim.Halted());
    sim.SetCommand({0.5, 0.0});
    sim.Advance(2.0);
    EXPECT_TRUE(sim.Halted());
    EXPECT_EQ(sim.Collisions().size(), 2u);
}

TEST(RobotSimulator, TableTopBlocksWhereTheLegsAloneLetThroughUnder) {
    // Table 1.6 x 1.0 m: 0.9 m between the legs, the 0.6 m wide robot fits through at floor
    // level, but the 0.7 m top is lower than the robot (0.9 m).
    for (bool with_top : {false, true}) {
        RobotSimulator sim(Exact(), {-2.0, 3.0, 0.0},
                           MakeBoxListQuery(test::Table(1.0, 3.0, 1.6, 1.0, with_top)));
        sim.SetCommand({0.5, 0.0});
        sim.Advance(14.0);
        if (with_top) {
            ASSERT_EQ(sim.Collisions().size(), 1u);
            EXPECT_EQ(sim.Collisions()[0].object_name, "table top");
            EXPECT_NEAR(sim.TruePose().x_m + 0.4, 1.0 - 0.8, 1e-3);
        } else {
            EXPECT_TRUE(sim.Collisions().empty());
            EXPECT_NEAR(sim.TruePose().x_m, 5.0, 1e-6);
        }
    }
}

TEST(RobotSimulator, ObjectsAboveTheRobotDoNotCollide) {
    // A shelf board at 0.95 m, higher than the robot.
    RobotSimulator sim(Exact(), {},
                       MakeBoxListQuery({{"shelf", test::Box(2.0, 0.0, 1.0, 1.0, 0.95, 1.0)}}));
    sim.SetCommand({0.5, 0.0});
    sim.Advance(8.0);
    EXPECT_TRUE(sim.Collisions().empty());
}

TEST(RobotSimulator, StartingInsideAnObjectHaltsAndReports) {
    RobotSimulator sim(Exact(), {1.0, 0.0, 0.0},
                       MakeBoxListQuery({{"pillar", test::Box(1.2, 0.0, 0.3, 0.3, 0.0, 2.0)}}),
                       7.0);
    EXPECT_TRUE(sim.Halted());
    ASSERT_EQ(sim.Collisions().size(), 1u);
    EXPECT_EQ(sim.Collisions()[0].object_name, "pillar");
    EXPECT_EQ(sim.Collisions()[0].stamp_s, 7.0);
}

}  // namespace
}  // namespace ariadne::control
