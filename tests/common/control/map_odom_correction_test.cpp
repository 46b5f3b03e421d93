#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/DriveLoop.hpp"
#include "control/MapOdomCorrection.hpp"
#include "control/SimDrive.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::Pose2;

void ExpectPose(const Pose2& e, const Pose2& a, double tol = 1e-12) {
    EXPECT_NEAR(a.x_m, e.x_m, tol);
    EXPECT_NEAR(a.y_m, e.y_m, tol);
    EXPECT_NEAR(geometry::AngleDiff(a.yaw_rad, e.yaw_rad), 0.0, tol);
}

TEST(MapOdomCorrection, StartsAtIdentity) {
    MapOdomCorrection c;
    ExpectPose({1.0, 2.0, 0.3}, c.ToMap({1.0, 2.0, 0.3}));
    EXPECT_FALSE(c.Apply(0.0, {}).applied);  // no odometry yet
}

TEST(MapOdomCorrection, MapPoseAtTheStampIsReproduced) {
    MapOdomCorrection c;
    c.AddOdometry(0.0, {0.0, 0.0, 0.0});
    c.AddOdometry(1.0, {1.0, 0.0, 0.2});
    c.AddOdometry(2.0, {2.0, 0.5, 0.4});
    const Pose2 T_map_robot{1.7, 0.4, 0.5};
    const CorrectionResult r = c.Apply(1.5, T_map_robot);
    ASSERT_TRUE(r.applied) << r.reason;
    EXPECT_FALSE(r.held);
    // Odometry at 1.5 s is the midpoint of the neighbours.
    ExpectPose({1.5, 0.25, 0.3}, *c.OdometryAt(1.5));
    ExpectPose(T_map_robot, c.ToMap(*c.OdometryAt(1.5)), 1e-12);
    // The jump is that of the latest pose.
    const Pose2 latest_before{2.0, 0.5, 0.4};
    const Pose2 latest_after = c.ToMap(latest_before);
    EXPECT_NEAR(r.jump_m, std::hypot(latest_after.x_m - 2.0, latest_after.y_m - 0.5), 1e-12);
    EXPECT_NEAR(r.jump_rad, 0.2, 1e-12);
}

TEST(MapOdomCorrection, StampsOutsideTheHistory) {
    MapCorrectionConfig cfg;
    cfg.history_s = 5.0;
    MapOdomCorrection c(cfg);
    for (int i = 0; i <= 100; ++i) c.AddOdometry(0.1 * i, {0.1 * i, 0.0, 0.0});
    const CorrectionResult old = c.Apply(1.0, {});
    EXPECT_FALSE(old.applied);
    EXPECT_NE(old.reason.find("older"), std::string::npos);
    const CorrectionResult future = c.Apply(12.0, {20.0, 0.0, 0.0});
    EXPECT_TRUE(future.applied);
    EXPECT_TRUE(future.held);
    ExpectPose({20.0, 0.0, 0.0}, c.ToMap({10.0, 0.0, 0.0}), 1e-9);
    EXPECT_FALSE(c.Apply(std::nan(""), {}).applied);
}

// A correction that names the odometry it registered (PoseCorrection) needs no history: the
// pair is reproduced exactly and the jump is measured at the latest reading.
TEST(MapOdomCorrection, RegisteredPairIsExactWithoutHistory) {
    MapOdomCorrection c;
    const Pose2 T_odom_scan{2.0, 1.0, 0.3}, T_map_scan{2.4, 0.8, 0.35};
    const CorrectionResult r = c.ApplyRegistered(T_odom_scan, T_map_scan);
    ASSERT_TRUE(r.applied) << r.reason;
    ExpectPose(T_map_scan, c.ToMap(T_odom_scan), 1e-12);
    // Later odometry moves rigidly with the corrected frame.
    c.AddOdometry(5.0, {3.0, 1.0, 0.3});
    const CorrectionResult again = c.ApplyRegistered(T_odom_scan, T_map_scan);
    EXPECT_NEAR(again.jump_m, 0.0, 1e-12);  // same correction: nothing moves
    const Pose2 moved = c.ToMap({3.0, 1.0, 0.3});
    const Pose2 expected = geometry::Compose(
        T_map_scan, geometry::Compose(geometry::Inverse(T_odom_scan), Pose2{3.0, 1.0, 0.3}));
    ExpectPose(expected, moved, 1e-12);
    EXPECT_FALSE(c.ApplyRegistered({std::nan(""), 0.0, 0.0}, {}).applied);
    ExpectPose(T_map_scan, c.ToMap(T_odom_scan), 1e-12);  // a refused one changes nothing
}

// Closed loop: a badly calibrated drive misses the goal by decimetres on odometry alone; with
// the mapper's poses (here the true pose, delivered 0.5 s late, every 2 s) it reaches it.
TEST(MapOdomCorrection, CorrectionsDuringTheDriveBringTheRobotToTheTrueGoal) {
    RobotSimConfig robot;
    robot.odometry_error = {0.02, -0.02, 0.05, 0.0};
    const Pose2 goal{6.0, 3.0, geometry::DegToRad(45.0)};
    double error_m[2] = {0.0, 0.0};
    for (int corrected = 0; corrected < 2; ++corrected) {
        auto drive = std::make_unique<SimDrive>(robot, Pose2{});
        const SimDrive* sim = drive.get();
        DriveLoop loop(ExecutorConfig{}, std::move(drive));
        loop.Accept({1, goal});
        std::vector<std::pair<double, Pose2>> truth_log;
        int ticks = 0;
        while (loop.Executor().Busy() && loop.Now() < 120.0) {
            loop.Tick();
            truth_log.emplace_back(loop.Now(), sim->Simulator().TruePose());
            ++ticks;
            if (corrected && ticks % 100 == 0 && truth_log.size() > 25) {
                const auto& [stamp, T_map_robot] = truth_log[truth_log.size() - 26];
                EXPECT_TRUE(loop.ApplyMapPose(stamp, T_map_robot).applied);
            }
        }
        // The final approach has no further correction: compare where the robot truly is.
        const Pose2& p = sim->Simulator().TruePose();
        error_m[corrected] = std::hypot(p.x_m - goal.x_m, p.y_m - goal.y_m);
        EXPECT_EQ(loop.Executor().Current()->state, GoalState::kSucceeded);
    }
    EXPECT_GT(error_m[0], 0.15);
    EXPECT_LT(error_m[1], 0.03);
    std::printf("true goal error: odometry only %.3f m, with map corrections %.3f m\n", error_m[0],
                error_m[1]);
}

}  // namespace
}  // namespace ariadne::control
