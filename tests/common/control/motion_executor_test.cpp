#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "TestWorlds.hpp"
#include "control/DriveLoop.hpp"
#include "control/MotionExecutor.hpp"
#include "control/SimDrive.hpp"
#include "control/Watchdog.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

using geometry::DegToRad;
using geometry::Pose2;

std::unique_ptr<IdealDrive> Ideal(const Pose2& start = {}, CollisionQuery query = {}) {
    return std::make_unique<IdealDrive>(RobotSimConfig{}, start, std::move(query));
}

const RobotSimulator& Truth(const DriveLoop& loop) {
    return dynamic_cast<const SimDrive&>(loop.Backend()).Simulator();
}

// Ticks until the current goal ends (or max_s passes); returns every transition seen.
std::vector<GoalStatus> RunToEnd(DriveLoop& loop, double max_s = 120.0) {
    std::vector<GoalStatus> seen;
    const double end = loop.Now() + max_s;
    while (loop.Executor().Busy() && loop.Now() < end) {
        for (auto& u : loop.Tick().updates) seen.push_back(u);
    }
    return seen;
}

TEST(ExecutorConfig, DefaultsValidAndBadFieldsNamed) {
    EXPECT_TRUE(Validate(ExecutorConfig{}).empty());
    ExecutorConfig c;
    c.stuck_progress_ratio = 1.5;
    c.controller.control_rate_hz = 20.0;  // below the 50 Hz floor
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("control_rate_hz"), std::string::npos);
    EXPECT_NE(errors[1].find("stuck_progress_ratio"), std::string::npos);
}

TEST(MotionExecutor, AcceptedActiveSucceeded) {
    DriveLoop loop(ExecutorConfig{}, Ideal());
    const auto accepted = loop.Accept({7, {3.0, 1.0, DegToRad(90.0)}});
    ASSERT_EQ(accepted.size(), 1u);
    EXPECT_EQ(accepted[0].goal_id, 7u);
    EXPECT_EQ(accepted[0].state, GoalState::kAccepted);
    const auto seen = RunToEnd(loop);
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0].state, GoalState::kActive);
    EXPECT_EQ(seen[1].state, GoalState::kSucceeded);
    EXPECT_EQ(seen[1].reason, GoalReason::kNone);
    const Pose2& p = Truth(loop).TruePose();
    EXPECT_LT(std::hypot(p.x_m - 3.0, p.y_m - 1.0), 0.02);
    EXPECT_LT(std::abs(geometry::AngleDiff(p.yaw_rad, DegToRad(90.0))), DegToRad(1.0));
    // Idle afterwards: zero command, no more transitions, the robot stands.
    const TickResult idle = loop.Tick();
    EXPECT_TRUE(idle.updates.empty());
    EXPECT_EQ(Truth(loop).Command().v_mps, 0.0);
}

// A goal driven in reverse: the robot backs up to it (the truth moves against its heading at
// every step) and ends at the goal's pose; the odometry saw the motion (not "stuck").
TEST(MotionExecutor, ReverseGoalIsBackedUpTo) {
    DriveLoop loop(ExecutorConfig{}, Ideal({1.0, 1.0, DegToRad(30.0)}));
    DriveGoal goal{3, {-0.5, 0.2, DegToRad(60.0)}};
    goal.direction = DriveDirection::kReverse;
    loop.Accept(goal);
    double max_forward_m = -1.0;
    Pose2 last = Truth(loop).TruePose();
    while (loop.Executor().Busy() && loop.Now() < 120.0) {
        loop.Tick();
        const Pose2& p = Truth(loop).TruePose();
        max_forward_m = std::max(max_forward_m, (p.x_m - last.x_m) * std::cos(last.yaw_rad) +
                                                    (p.y_m - last.y_m) * std::sin(last.yaw_rad));
        last = p;
    }
    ASSERT_TRUE(loop.Executor().Current().has_value());
    EXPECT_EQ(loop.Executor().Current()->state, GoalState::kSucceeded)
        << loop.Executor().Current()->message;
    EXPECT_LE(max_forward_m, 1e-6);
    EXPECT_LT(std::hypot(last.x_m + 0.5, last.y_m - 0.2), 0.02);
    EXPECT_LT(std::abs(geometry::AngleDiff(last.yaw_rad, DegToRad(60.0))), DegToRad(1.0));
}

TEST(MotionExecutor, NewGoalPreemptsTheRunningOne) {
    DriveLoop loop(ExecutorConfig{}, Ideal());
    loop.Accept({1, {5.0, 0.0, 0.0}});
    for (int i = 0; i < 50; ++i) loop.Tick();
    const auto updates = loop.Accept({2, {0.0, 3.0, DegToRad(180.0)}});
    ASSERT_EQ(updates.size(), 2u);
    EXPECT_EQ(updates[0].goal_id, 1u);
    EXPECT_EQ(updates[0].state, GoalState::kPreempted);
    EXPECT_EQ(updates[0].reason, GoalReason::kNewGoal);
    EXPECT_EQ(updates[1].goal_id, 2u);
    EXPECT_EQ(updates[1].state, GoalState::kAccepted);
    const auto seen = RunToEnd(loop);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back().goal_id, 2u);
    EXPECT_EQ(seen.back().state, GoalState::kSucceeded);
}

TEST(MotionExecutor, StopActsAtOnceAndPreempts) {
    DriveLoop loop(ExecutorConfig{}, Ideal());
    loop.Accept({1, {8.0, 0.0, 0.0}});
    for (int i = 0; i < 150; ++i) loop.Tick();
    ASSERT_GT(Truth(loop).Command().v_mps, 0.5);
    const auto updates = loop.Stop();
    // The drive is stopped before any further tick.
    EXPECT_EQ(Truth(loop).Command().v_mps, 0.0);
    EXPECT_EQ(Truth(loop).Command().omega_radps, 0.0);
    ASSERT_EQ(updates.size(), 1u);
    EXPECT_EQ(updates[0].state, GoalState::kPreempted);
    EXPECT_EQ(updates[0].reason, GoalReason::kStopRequested);
    const Pose2 stopped = Truth(loop).TruePose();
    for (int i = 0; i < 50; ++i) EXPECT_TRUE(loop.Tick().updates.empty());
    EXPECT_EQ(Truth(loop).TruePose().x_m, stopped.x_m);
    EXPECT_TRUE(loop.Stop().empty());  // nothing left to stop
}

// A goal's speed limit slows the drive without changing its path (the limiter scales the
// law's speed only): same end pose, |v| never above the limit, longer duration.
TEST(MotionExecutor, GoalSpeedLimitSlowsTheDriveOnTheSamePath) {
    const Pose2 target{4.0, 2.0, DegToRad(45.0)};
    DriveLoop fast(ExecutorConfig{}, Ideal());
    DriveLoop slow(ExecutorConfig{}, Ideal());
    fast.Accept({1, target});
    slow.Accept({1, target, 0.3});
    ASSERT_EQ(RunToEnd(fast).back().state, GoalState::kSucceeded);
    double max_v = 0.0;
    std::vector<GoalStatus> seen;
    while (slow.Executor().Busy()) {
        const TickResult t = slow.Tick();
        for (auto& u : t.updates) seen.push_back(u);
        max_v = std::max(max_v, std::abs(t.odometry.velocity.v_mps));
    }
    ASSERT_EQ(seen.back().state, GoalState::kSucceeded) << seen.back().message;
    EXPECT_LE(max_v, 0.3 + 1e-9);
    EXPECT_GT(max_v, 0.29);
    EXPECT_GT(slow.Now(), 1.5 * fast.Now());
    const Pose2& a = Truth(fast).TruePose();
    const Pose2& b = Truth(slow).TruePose();
    EXPECT_LT(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), 0.02);
    EXPECT_NEAR(Truth(slow).TruePathLength(), Truth(fast).TruePathLength(), 0.02);
    // The next goal without a limit drives at the drive's own limit again.
    slow.Accept({2, {0.0, 0.0, 0.0}});
    double max_v2 = 0.0;
    while (slow.Executor().Busy()) max_v2 = std::max(max_v2, slow.Tick().odometry.velocity.v_mps);
    EXPECT_GT(max_v2, 0.5);
    // A nonsensical limit is refused.
    EXPECT_EQ(slow.Accept({3, target, -1.0}).back().reason, GoalReason::kUnreachable);
}

TEST(MotionExecutor, StoppedDriveReportsZeroVelocityAtOnce) {
    DriveLoop loop(ExecutorConfig{}, std::make_unique<SimDrive>(RobotSimConfig{}, Pose2{}));
    loop.Accept({1, {8.0, 0.0, 0.0}});
    for (int i = 0; i < 100; ++i) loop.Tick();
    ASSERT_GT(loop.Backend().Odometry().velocity.v_mps, 0.3);
    loop.Stop();
    EXPECT_EQ(loop.Backend().Odometry().velocity.v_mps, 0.0);
    EXPECT_EQ(loop.Backend().Odometry().velocity.omega_radps, 0.0);
}

// The watchdog test of the issue without DDS: the goal's writer sends a sign of life every 20 ms
// of wall time and dies at 1.0 s; the component polls its watchdog (150 ms) every 50 ms and ticks
// the drive in real time (time scale 1). The robot must stand within 200 ms of the death.
TEST(MotionExecutor, WatchdogOnALostWriterStopsTheRobotWithin200ms) {
    DriveLoop loop(ExecutorConfig{}, Ideal());
    Watchdog watchdog(0.15);
    const double kill_s = 1.0;
    loop.Accept({1, {10.0, 0.0, 0.0}});
    watchdog.Arm(0.0);
    std::optional<double> stopped_at;
    std::vector<GoalStatus> ended;
    for (int ms = 0; ms <= 2000; ++ms) {
        const double wall = ms * 1e-3;
        if (wall < kill_s && ms % 20 == 0) watchdog.Kick(wall);
        if (ms % 50 == 0 && watchdog.Expired(wall)) {
            for (auto& u : loop.Stop(GoalReason::kWriterLost, "goal writer lost"))
                ended.push_back(u);
            watchdog.Disarm();
        }
        if (ms % 20 == 0) loop.Tick();  // 50 Hz, sim time = wall time
        if (!stopped_at && wall >= kill_s && Truth(loop).Command().v_mps == 0.0 &&
            Truth(loop).Command().omega_radps == 0.0) {
            stopped_at = wall;
        }
    }
    ASSERT_TRUE(stopped_at.has_value());
    std::printf("robot stopped %.0f ms after the writer died\n", 1e3 * (*stopped_at - kill_s));
    EXPECT_LE(*stopped_at - kill_s, 0.2);
    EXPECT_GT(*stopped_at - kill_s, 0.1);  // not stopped before the writer was silent long enough
    ASSERT_EQ(ended.size(), 1u);
    EXPECT_EQ(ended[0].state, GoalState::kAborted);
    EXPECT_EQ(ended[0].reason, GoalReason::kWriterLost);
    EXPECT_LT(Truth(loop).TruePose().x_m, 2.0);  // it stopped, not drove on to the goal
}

TEST(MotionExecutor, CollisionAbortsWithTheObjectsNameAndANewGoalReArmsTheDrive) {
    const auto query = MakeBoxListQuery({{"crate", test::Box(3.0, 0.0, 0.4, 0.4, 0.0, 0.5)}});
    DriveLoop loop(ExecutorConfig{}, Ideal({}, query));
    loop.Accept({1, {6.0, 0.0, 0.0}});
    const auto seen = RunToEnd(loop);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back().state, GoalState::kAborted);
    EXPECT_EQ(seen.back().reason, GoalReason::kCollision);
    EXPECT_EQ(seen.back().message, "collision with crate");
    EXPECT_EQ(Truth(loop).Collisions().size(), 1u);
    EXPECT_EQ(loop.Backend().Fault().kind, DriveFaultKind::kCollision);
    // A refused goal does not re-arm; an accepted one does and the robot moves again. With its
    // nose at the crate a forward-only robot cannot leave without touching it: the second
    // contact is a second, counted collision (backing off is not this controller's job).
    loop.Accept({2, {std::nan(""), 0.0, 0.0}});
    EXPECT_EQ(loop.Backend().Fault().kind, DriveFaultKind::kCollision);
    const Pose2& contact = Truth(loop).TruePose();
    loop.Accept({3, {contact.x_m - 1.0, 3.0, geometry::DegToRad(90.0)}});
    EXPECT_EQ(loop.Backend().Fault().kind, DriveFaultKind::kNone);
    const auto second = RunToEnd(loop);
    ASSERT_FALSE(second.empty());
    EXPECT_EQ(second.back().goal_id, 3u);
    EXPECT_EQ(second.back().reason, GoalReason::kCollision);
    // A second event can only be recorded by a drive that tried to move again.
    EXPECT_EQ(Truth(loop).Collisions().size(), 2u);
}

TEST(MotionExecutor, TimeBoundAborts) {
    ExecutorConfig c;
    c.timeout_base_s = 2.0;
    c.timeout_per_m_s = 0.0;
    DriveLoop loop(c, Ideal());
    loop.Accept({1, {10.0, 0.0, 0.0}});
    const auto seen = RunToEnd(loop);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back().reason, GoalReason::kTimeout);
    EXPECT_NEAR(seen.back().stamp_s, 2.0, 0.021);
}

// A drive whose wheels are blocked: it takes commands, its odometry never moves.
class BlockedDrive : public DriveBackend {
  public:
    void Command(const VelocityCommand&) override {}
    void Stop() override {}
    void Advance(double dt_s) override { now_ += dt_s; }
    double Now() const override { return now_; }
    OdometryReading Odometry() const override { return {now_, {}, {}}; }
    EncoderReading Encoders() const override { return {now_, 0, 0}; }
    DriveFault Fault() const override { return {}; }
    void ClearFault() override {}

  private:
    double now_ = 0.0;
};

TEST(MotionExecutor, NoProgressIsStuck) {
    ExecutorConfig c;
    DriveLoop loop(c, std::make_unique<BlockedDrive>());
    loop.Accept({1, {5.0, 0.0, 0.0}});
    const auto seen = RunToEnd(loop);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back().state, GoalState::kAborted);
    EXPECT_EQ(seen.back().reason, GoalReason::kStuck);
    EXPECT_NEAR(seen.back().stamp_s, c.stuck_window_s, 0.05);
}

TEST(MotionExecutor, SlowButMovingIsNotStuck) {
    // Heavy limits make the drive slow; it still progresses as commanded, so it is not stuck.
    ExecutorConfig c;
    c.controller.limits.max_speed_mps = 0.03;
    c.controller.limits.max_angular_speed_radps = 0.05;
    DriveLoop loop(c, Ideal());
    loop.Accept({1, {0.5, 0.2, 0.0}});
    const auto seen = RunToEnd(loop, 200.0);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back().state, GoalState::kSucceeded);
}

TEST(MotionExecutor, RefusedGoalsAreUnreachableAndLeaveTheRunningGoal) {
    DriveLoop loop(ExecutorConfig{}, Ideal());
    loop.Accept({1, {4.0, 0.0, 0.0}});
    loop.Tick();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto refused = loop.Accept({2, {nan, 0.0, 0.0}});
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].goal_id, 2u);
    EXPECT_EQ(refused[0].state, GoalState::kAborted);
    EXPECT_EQ(refused[0].reason, GoalReason::kUnreachable);
    loop.SetReachabilityCheck([](const Pose2&, const DriveGoal& to) -> std::optional<std::string> {
        if (to.T_map_goal.y_m > 1.0) return "blocked by the table";
        return std::nullopt;
    });
    refused = loop.Accept({3, {0.0, 2.0, 0.0}});
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0].message, "blocked by the table");
    EXPECT_TRUE(loop.Executor().Busy());
    EXPECT_EQ(loop.Executor().Goal()->id, 1u);
    const auto seen = RunToEnd(loop);
    EXPECT_EQ(seen.back().goal_id, 1u);
    EXPECT_EQ(seen.back().state, GoalState::kSucceeded);
}

TEST(GoalStatusNames, AreStable) {
    EXPECT_STREQ(ToString(GoalState::kPreempted), "preempted");
    EXPECT_STREQ(ToString(GoalReason::kWriterLost), "writer_lost");
    EXPECT_TRUE(IsTerminal(GoalState::kAborted));
    EXPECT_FALSE(IsTerminal(GoalState::kActive));
}

}  // namespace
}  // namespace ariadne::control
