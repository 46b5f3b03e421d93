// control types <-> the motor's IDL messages: exact round trips, the state mapping, refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "conversions/DriveConversions.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

using control::GoalReason;
using control::GoalState;
using control::GoalStatus;
using geometry::Pose2;

void ExpectSame(const Pose2& a, const Pose2& b) {
    EXPECT_EQ(a.x_m, b.x_m);
    EXPECT_EQ(a.y_m, b.y_m);
    EXPECT_EQ(a.yaw_rad, b.yaw_rad);
}

TEST(DriveConversions, GoalRoundTripIsExact) {
    const control::DriveGoal goal{42, {1.0 / 3.0, -2.5e-7, 3.0}, 0.35};
    const idl::MotionGoal wire = ToIdl(goal, 17.125);
    EXPECT_EQ(wire.stamp().sec(), 17.125);
    const auto back = FromIdl(wire);
    ASSERT_TRUE(back.ok()) << back.error;
    EXPECT_EQ(back.value->id, 42u);
    ExpectSame(back.value->T_map_goal, goal.T_map_goal);
    EXPECT_EQ(back.value->max_speed_mps, 0.35);
    EXPECT_EQ(back.value->direction, control::DriveDirection::kForward);
    EXPECT_FALSE(wire.reverse());
    control::DriveGoal reverse = goal;
    reverse.direction = control::DriveDirection::kReverse;
    const idl::MotionGoal reverse_wire = ToIdl(reverse, 1.0);
    EXPECT_TRUE(reverse_wire.reverse());
    EXPECT_EQ(FromIdl(reverse_wire).value->direction, control::DriveDirection::kReverse);
    // No limit (0) goes out as the robot's top speed, the wire's contract.
    EXPECT_EQ(ToIdl(control::DriveGoal{1, {}, 0.0}, 0.0).max_speed_mps(), 0.8);
}

TEST(DriveConversions, GoalsTheDriveCannotRunAreRefusedWithTheReason) {
    idl::MotionGoal g = ToIdl(control::DriveGoal{5, {2.0, 0.0, 0.0}, 0.5}, 1.0);
    g.waypoints().push_back(ToIdl(Pose2{1.0, 0.0, 0.0}));
    auto d = FromIdl(g);
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error.find("MotionGoal 5: 1 waypoints"), std::string::npos) << d.error;
    g.waypoints().clear();
    g.target().x_m(std::nan(""));
    d = FromIdl(g);
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.error.find("target is not finite"), std::string::npos) << d.error;
}

TEST(DriveConversions, StatusRoundTripForEveryStateAndReason) {
    const struct {
        GoalState state;
        GoalReason reason;
        const char* message;
        idl::MotionState wire;
        const char* wire_reason;
    } cases[] = {
        {GoalState::kAccepted, GoalReason::kNone, "", idl::MOTION_ACCEPTED, ""},
        {GoalState::kActive, GoalReason::kNone, "", idl::MOTION_ACTIVE, ""},
        {GoalState::kSucceeded, GoalReason::kNone, "", idl::MOTION_SUCCEEDED, ""},
        {GoalState::kAborted, GoalReason::kWriterLost, "liveliness of the goal's writer lost",
         idl::MOTION_ABORTED, "writer_lost: liveliness of the goal's writer lost"},
        {GoalState::kAborted, GoalReason::kCollision, "collision with desk", idl::MOTION_ABORTED,
         "collision: collision with desk"},
        {GoalState::kAborted, GoalReason::kTimeout, "not reached within 40 s", idl::MOTION_ABORTED,
         "timeout: not reached within 40 s"},
        {GoalState::kAborted, GoalReason::kStuck, "moved 0 m", idl::MOTION_ABORTED,
         "stuck: moved 0 m"},
        {GoalState::kAborted, GoalReason::kDriveFault, "", idl::MOTION_ABORTED, "drive_fault"},
        {GoalState::kAborted, GoalReason::kUnreachable, "goal pose is not finite",
         idl::MOTION_REJECTED, "unreachable: goal pose is not finite"},
        {GoalState::kPreempted, GoalReason::kNewGoal, "preempted by goal 8", idl::MOTION_PREEMPTED,
         "new_goal: preempted by goal 8"},
        {GoalState::kPreempted, GoalReason::kStopRequested, "a: b", idl::MOTION_PREEMPTED,
         "stop_requested: a: b"},
    };
    for (const auto& c : cases) {
        const GoalStatus status{9, c.state, c.reason, c.message, 12.5};
        const Pose2 odom{1.0, 2.0, -0.5};
        const idl::MotionStatus wire = ToIdl(status, odom, 3.25);
        EXPECT_EQ(wire.state(), c.wire) << c.wire_reason;
        EXPECT_EQ(wire.reason(), c.wire_reason);
        EXPECT_EQ(wire.distance_remaining_m(), 3.25);
        ExpectSame(FromIdl(wire.odom_pose()), odom);
        const auto back = FromIdl(wire);
        ASSERT_TRUE(back.ok()) << back.error;
        EXPECT_EQ(back.value->goal_id, 9u);
        EXPECT_EQ(back.value->state, c.state) << c.wire_reason;
        EXPECT_EQ(back.value->reason, c.reason) << c.wire_reason;
        EXPECT_EQ(back.value->message, c.message);
        EXPECT_EQ(back.value->stamp_s, 12.5);
    }
    idl::MotionStatus odd =
        ToIdl(GoalStatus{1, GoalState::kAborted, GoalReason::kStuck, "", 0}, {}, 0);
    odd.reason("gremlins: everywhere");
    const auto refused = FromIdl(odd);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error.find("unknown reason 'gremlins'"), std::string::npos) << refused.error;
}

TEST(DriveConversions, OdometryRoundTripIsExactAndMapPoseIsChecked) {
    OdometrySample o;
    o.sequence = 77;
    o.reading.stamp_s = 3.02;
    o.reading.T_odom_robot = {1.0 / 7.0, 2.0, 0.1};
    o.reading.velocity = {0.51, -0.2};
    o.T_map_robot = {1.5, 2.25, 0.125};
    const idl::Odometry wire = ToIdl(o);
    for (double c : wire.pose_covariance()) EXPECT_EQ(c, 0.0);
    const auto back = FromIdl(wire);
    ASSERT_TRUE(back.ok()) << back.error;
    EXPECT_EQ(back.value->sequence, 77u);
    EXPECT_EQ(back.value->reading.stamp_s, 3.02);
    ExpectSame(back.value->reading.T_odom_robot, o.reading.T_odom_robot);
    ExpectSame(back.value->T_map_robot, o.T_map_robot);
    EXPECT_EQ(back.value->reading.velocity.v_mps, 0.51);
    EXPECT_EQ(back.value->reading.velocity.omega_radps, -0.2);
    idl::Odometry bad = wire;
    bad.map_pose().yaw_rad(INFINITY);
    EXPECT_NE(FromIdl(bad).error.find("map_pose is not finite"), std::string::npos);
}

TEST(DriveConversions, CorrectionAndGroundTruth) {
    const RegisteredPose c{40.5, 3, {1.0, 0.5, 0.2}, {1.1, 0.45, 0.25}};
    const auto back = FromIdl(ToIdl(c));
    ASSERT_TRUE(back.ok()) << back.error;
    EXPECT_EQ(back.value->stamp_s, 40.5);
    EXPECT_EQ(back.value->scan_sequence, 3u);
    ExpectSame(back.value->T_odom_robot, c.T_odom_robot);
    ExpectSame(back.value->T_map_robot, c.T_map_robot);
    idl::PoseCorrection bad = ToIdl(c);
    bad.stamp().sec(-1.0);
    EXPECT_FALSE(FromIdl(bad).ok());

    const idl::GroundTruthPose t = ToIdlGroundTruth(5, 2.5, {3.0, 4.0, 1.0});
    EXPECT_EQ(t.sequence_number(), 5u);
    EXPECT_EQ(t.stamp().sec(), 2.5);
    ExpectSame(FromIdl(t.world_pose()), {3.0, 4.0, 1.0});
}

}  // namespace
}  // namespace ariadne::conversions
