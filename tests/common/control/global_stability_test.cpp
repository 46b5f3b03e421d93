// Global stability of Indiveri's law as the robot runs it (discrete, 50 Hz, saturated): from
// 1000+ random starts the goal is reached within 2 cm and 1 deg, and the robot never backs up;
// on goals driven in reverse it never drives forward.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "control/TrackingController.hpp"
#include "control/Unicycle.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::Pose2;

struct Drive {
    bool reached = false;
    Pose2 final_pose;
    double duration_s = 0.0;
    double min_v_mps = 0.0;  // speeds in the goal's direction (forward or reverse)
    double max_v_mps = 0.0;
    double max_abs_omega_radps = 0.0;
    double min_forward_step_m = 0.0;  // displacement along the heading per period, must be >= 0
};

Drive RunToGoal(const ControllerConfig& config, const Pose2& start, const Pose2& goal,
                double max_time_s, DriveDirection direction) {
    TrackingController controller(config);
    Drive d;
    Pose2 pose = start;
    const double dt = controller.PeriodS();
    for (double t = 0.0; t < max_time_s; t += dt) {
        const ControlOutput out = controller.Step(goal, pose, direction);
        if (out.mode == ControlMode::kReached) {
            d.reached = true;
            d.duration_s = t;
            break;
        }
        d.max_abs_omega_radps = std::max(d.max_abs_omega_radps, std::abs(out.command.omega_radps));
        const Pose2 next = IntegrateUnicycle(pose, out.command.v_mps, out.command.omega_radps, dt);
        // Independent check of "forward only" (or "reverse only"): project the step on the mean
        // heading, in the direction of the goal.
        const double mean_yaw =
            pose.yaw_rad + 0.5 * geometry::AngleDiff(next.yaw_rad, pose.yaw_rad);
        const double sign = direction == DriveDirection::kReverse ? -1.0 : 1.0;
        const double forward = sign * ((next.x_m - pose.x_m) * std::cos(mean_yaw) +
                                       (next.y_m - pose.y_m) * std::sin(mean_yaw));
        if (direction == DriveDirection::kReverse) {
            d.min_v_mps = std::min(d.min_v_mps, -out.command.v_mps);
            d.max_v_mps = std::max(d.max_v_mps, -out.command.v_mps);
        } else {
            d.min_v_mps = std::min(d.min_v_mps, out.command.v_mps);
            d.max_v_mps = std::max(d.max_v_mps, out.command.v_mps);
        }
        d.min_forward_step_m = std::min(d.min_forward_step_m, forward);
        pose = next;
    }
    d.final_pose = pose;
    return d;
}

void ExpectGlobalStability(const ControllerConfig& config, bool random_goals, unsigned seed,
                           DriveDirection direction = DriveDirection::kForward) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> xy(-10.0, 10.0);
    std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
    int failures = 0;
    double worst_pos = 0.0, worst_yaw = 0.0, longest = 0.0;
    constexpr int kStarts = 1000;
    for (int i = 0; i < kStarts; ++i) {
        const Pose2 goal = random_goals ? Pose2{xy(rng), xy(rng), yaw(rng)} : Pose2{};
        const Pose2 start = Pose2{goal.x_m + xy(rng), goal.y_m + xy(rng), yaw(rng)};
        const Drive d = RunToGoal(config, start, goal, 300.0, direction);
        const double pos_err = std::hypot(d.final_pose.x_m - goal.x_m, d.final_pose.y_m - goal.y_m);
        const double yaw_err = std::abs(geometry::AngleDiff(d.final_pose.yaw_rad, goal.yaw_rad));
        const bool ok = d.reached && pos_err <= 0.02 && yaw_err <= geometry::DegToRad(1.0);
        if (!ok && ++failures <= 5) {
            ADD_FAILURE() << "start (" << start.x_m << ", " << start.y_m << ", "
                          << geometry::RadToDeg(start.yaw_rad) << " deg) goal (" << goal.x_m << ", "
                          << goal.y_m << ", " << geometry::RadToDeg(goal.yaw_rad)
                          << " deg): reached " << d.reached << ", error " << pos_err << " m, "
                          << geometry::RadToDeg(yaw_err) << " deg";
        }
        EXPECT_GE(d.min_v_mps, 0.0) << ToString(direction) << ": wrong-way command from start " << i;
        EXPECT_GE(d.min_forward_step_m, -1e-12)
            << ToString(direction) << ": wrong-way motion from start " << i;
        EXPECT_LE(d.max_v_mps, config.limits.max_speed_mps * (1.0 + 1e-12));
        EXPECT_LE(d.max_abs_omega_radps, config.limits.max_angular_speed_radps * (1.0 + 1e-12));
        worst_pos = std::max(worst_pos, pos_err);
        worst_yaw = std::max(worst_yaw, yaw_err);
        longest = std::max(longest, d.duration_s);
    }
    EXPECT_EQ(failures, 0);
    ::testing::Test::RecordProperty("worst_position_error_m", std::to_string(worst_pos));
    ::testing::Test::RecordProperty("worst_yaw_error_deg",
                                    std::to_string(geometry::RadToDeg(worst_yaw)));
    ::testing::Test::RecordProperty("longest_drive_s", std::to_string(longest));
    std::printf("worst error %.4f m %.3f deg, longest drive %.1f s\n", worst_pos,
                geometry::RadToDeg(worst_yaw), longest);
}

TEST(GlobalStability, ThousandRandomStartsReachTheOriginForwardOnly) {
    ExpectGlobalStability(ControllerConfig{}, /*random_goals=*/false, 11);
}

TEST(GlobalStability, ThousandRandomStartsReachRandomGoals) {
    ExpectGlobalStability(ControllerConfig{}, /*random_goals=*/true, 12);
}

// The mirrored law: the same starts and goals, backed up to (TrackingController::Step).
TEST(GlobalStability, ThousandRandomStartsReachRandomGoalsInReverseOnly) {
    ExpectGlobalStability(ControllerConfig{}, /*random_goals=*/true, 14, DriveDirection::kReverse);
}

TEST(GlobalStability, HoldsForOtherValidGainsAndAFasterLoop) {
    ControllerConfig config;
    config.law.gamma_1ps = 0.6;
    config.law.h = 4.0;
    config.law.beta = 3.5;
    config.control_rate_hz = 100.0;
    ExpectGlobalStability(config, /*random_goals=*/true, 13);
}

}  // namespace
}  // namespace ariadne::control
