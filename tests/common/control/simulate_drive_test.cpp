#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "TestWorlds.hpp"
#include "control/Rollout.hpp"
#include "control/SimulateDrive.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::DegToRad;
using geometry::Pose2;

TEST(SimulateDrive, BackendNames) {
    EXPECT_EQ(ParseDriveBackendKind("sim"), DriveBackendKind::kSim);
    EXPECT_EQ(ParseDriveBackendKind("ideal"), DriveBackendKind::kIdeal);
    EXPECT_FALSE(ParseDriveBackendKind("real").has_value());
}

// The issue: with the ideal backend the executed path matches the rollout within 5 cm.
TEST(SimulateDrive, IdealExecutionMatchesTheRollout) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> xy(-8.0, 8.0), yaw(-std::numbers::pi, std::numbers::pi);
    DriveSimConfig config;
    config.backend = DriveBackendKind::kIdeal;
    config.keep_path = true;
    RolloutConfig rollout;
    rollout.controller = config.executor.controller;
    rollout.keep_path = true;
    const CollisionScene empty({}, std::nullopt);
    double worst = 0.0;
    for (int i = 0; i < 40; ++i) {
        const Pose2 from{xy(rng), xy(rng), yaw(rng)}, to{xy(rng), xy(rng), yaw(rng)};
        const DriveResult drive = SimulateDrive(config, from, to);
        const RolloutResult plan = Rollout(rollout, empty, from, to);
        ASSERT_TRUE(drive.reached);
        ASSERT_TRUE(plan.collision_free);
        // Same rate: compare pose by pose at equal times (the drive records one more tick, in
        // which it notices the goal is reached).
        const std::size_t n = std::min(drive.true_path.size(), plan.path.size());
        EXPECT_LE(std::max(drive.true_path.size(), plan.path.size()) - n, 2u);
        for (std::size_t k = 0; k < n; ++k) {
            worst = std::max(
                worst, (drive.true_path[k].Translation() - plan.path[k].Translation()).norm());
        }
        EXPECT_NEAR(drive.path_length_m, plan.path_length_m, 0.05);
        EXPECT_NEAR(drive.rotation_rad, plan.total_rotation_rad, DegToRad(2.0));
        EXPECT_NEAR(drive.duration_s, plan.duration_s, 0.05);
    }
    EXPECT_LT(worst, 0.05);
    std::printf("ideal drive vs rollout: worst pose distance %.2e m\n", worst);
}

TEST(SimulateDrive, SimBackendReachesByOdometryAndReportsTheTrueError) {
    DriveSimConfig config;  // default odometry error model
    const Pose2 from{0, 0, 0}, to{8.0, -4.0, DegToRad(-90.0)};
    const DriveResult r = SimulateDrive(config, from, to);
    ASSERT_TRUE(r.errors.empty());
    EXPECT_TRUE(r.reached);
    // Odometry believes it is at the goal (within the stop tolerance)...
    EXPECT_LT(std::hypot(r.T_odom_robot_final.x_m - to.x_m, r.T_odom_robot_final.y_m - to.y_m),
              0.011);
    // ...truth is off by the odometry drift, which the result reports consistently.
    EXPECT_GT(r.position_error_m, 0.01);
    EXPECT_NEAR(r.odometry_position_error_m, r.position_error_m, 0.011);
    EXPECT_GT(r.path_length_m, std::hypot(8.0, 4.0));
    const nlohmann::json j = ToJson(r);
    EXPECT_EQ(j["backend"], "sim");
    EXPECT_EQ(j["reached"], true);
    EXPECT_EQ(j["status"], "succeeded");
    EXPECT_NEAR(j["final_error"]["position_m"].get<double>(), r.position_error_m, 1e-12);
    EXPECT_NEAR(j["to"]["yaw_deg"].get<double>(), -90.0, 1e-9);
    EXPECT_EQ(j["num_collisions"], 0);
}

TEST(SimulateDrive, CollisionsAreReportedByName) {
    DriveSimConfig config;
    config.backend = DriveBackendKind::kIdeal;
    const auto query = MakeBoxListQuery(test::Table(3.0, 0.0, 1.6, 1.0));
    const DriveResult r = SimulateDrive(config, {0, 0, 0}, {6, 0, 0}, query);
    EXPECT_FALSE(r.reached);
    EXPECT_EQ(r.final_status.reason, GoalReason::kCollision);
    ASSERT_EQ(r.collisions.size(), 1u);
    EXPECT_EQ(r.collisions[0].object_name, "table top");
    const nlohmann::json j = ToJson(r);
    EXPECT_EQ(j["status"], "aborted");
    EXPECT_EQ(j["reason"], "collision");
    EXPECT_EQ(j["collisions"][0]["object"], "table top");
    EXPECT_NEAR(j["final_pose"]["x_m"].get<double>() + 0.4, 3.0 - 0.8, 1e-3);
}

TEST(SimulateDrive, StartInsideAnObjectAndInvalidConfigurationsSayWhy) {
    DriveSimConfig config;
    const auto query = MakeBoxListQuery({{"pillar", test::Box(0.2, 0.0, 0.3, 0.3, 0.0, 2.0)}});
    const DriveResult inside = SimulateDrive(config, {0, 0, 0}, {3, 0, 0}, query);
    EXPECT_FALSE(inside.reached);
    EXPECT_EQ(inside.final_status.message, "start pose in collision with pillar");
    config.executor.controller.law.beta = 5.0;
    const DriveResult bad = SimulateDrive(config, {0, 0, 0}, {3, 0, 0});
    ASSERT_EQ(bad.errors.size(), 1u);
    EXPECT_NE(bad.errors[0].find("beta"), std::string::npos);
    EXPECT_FALSE(bad.reached);
    EXPECT_TRUE(ToJson(bad).contains("errors"));
}

}  // namespace
}  // namespace ariadne::control
