// ariadne-motor as a separate process on loopback DDS: the goal life cycle with odometry
// streaming, stop at once, preemption, pose corrections, sim time, the 200 ms watchdog when the
// goal's writer is killed, and bad flags.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <thread>

#include "MotorRig.hpp"
#include "conversions/PoseConversions.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using geometry::DegToRad;
using geometry::Pose2;

constexpr double kPeriodS = 0.02;  // the motor's default 50 Hz

/// The motor and this test's participant on one leased domain.
struct Rig {
    /// with_goal_writer = false: goals come from a separate process only (watchdog tests).
    explicit Rig(std::vector<std::string> motor_args, bool with_goal_writer = true)
        : domain(CurrentTestName()),
          logs(TestLogDir()),
          motor(MotorSpec(std::move(motor_args), domain, logs)),
          observer(domain, with_goal_writer),
          with_goal_writer_(with_goal_writer) {}

    /// Waits for the motor, its first odometry and both sides of our goal writer's match (the
    /// motor logs each goal writer it sees alive), generously: the machine may be loaded.
    void Start() {
        ASSERT_TRUE(motor.WaitForLine("ariadne-motor ready", 30s)) << motor.Describe();
        ASSERT_TRUE(observer.WaitForOdometry([](const auto&) { return true; }, 20s))
            << motor.Describe();
        if (!with_goal_writer_) return;
        ASSERT_TRUE(observer.goals().WaitForMatch(1, 20s)) << motor.Describe();
        ASSERT_TRUE(motor.WaitForLine("(1 alive)", 20s)) << motor.Describe();
    }

    void SendGoal(std::uint64_t id, const Pose2& target, double stamp_s = 0.0,
                  double max_speed_mps = 0.0) {
        ASSERT_TRUE(observer.goals().Write(
            conversions::ToIdl(control::DriveGoal{id, target, max_speed_mps}, stamp_s)));
    }

    std::string Describe() { return motor.Describe(); }

    DomainLease domain;
    std::filesystem::path logs;
    Process motor;
    MotorObserver observer;

  private:
    bool with_goal_writer_;
};

bool Near(const Pose2& a, const Pose2& b, double tol_m, double tol_rad) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) <= tol_m &&
           std::abs(geometry::AngleDiff(a.yaw_rad, b.yaw_rad)) <= tol_rad;
}

std::string Text(const Pose2& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4f, %.4f, %.3f deg)", p.x_m, p.y_m,
                  geometry::RadToDeg(p.yaw_rad));
    return text;
}

/// Zero velocity: the measured velocity of a standing robot (odometry differences over the
/// last period, so rounding of 1e-14 remains).
bool Standing(const conversions::OdometrySample& o) {
    return std::abs(o.reading.velocity.v_mps) <= 1e-9 &&
           std::abs(o.reading.velocity.omega_radps) <= 1e-9;
}

// The robot stands from the goal's end on: every sample the motor wrote after the final status
// has the same pose and stamp (the clock does not run while no goal does; a goal that ends in a
// tick still has that tick's period simulated, standing) and zero velocity. Returns how many.
std::size_t ExpectStandingSince(const std::vector<OdometryRecord>& odometry,
                                const StatusRecord& end) {
    const double since_s = end.status.stamp_s;
    std::optional<conversions::OdometrySample> first;
    std::size_t n = 0;
    for (const auto& r : odometry) {
        const auto& o = r.odometry;
        if (r.meta.source_time < end.meta.source_time) continue;
        ++n;
        if (!first) first = o;
        EXPECT_GE(o.reading.stamp_s, since_s);
        EXPECT_LE(o.reading.stamp_s, since_s + kPeriodS + 1e-9);
        EXPECT_EQ(o.reading.stamp_s, first->reading.stamp_s) << "the sim clock ran while idle";
        EXPECT_EQ(o.reading.T_odom_robot.x_m, first->reading.T_odom_robot.x_m);
        EXPECT_EQ(o.reading.T_odom_robot.y_m, first->reading.T_odom_robot.y_m);
        EXPECT_EQ(o.reading.T_odom_robot.yaw_rad, first->reading.T_odom_robot.yaw_rad);
        EXPECT_TRUE(Standing(o)) << o.reading.velocity.v_mps << " m/s, "
                                 << o.reading.velocity.omega_radps << " rad/s";
    }
    return n;
}

TEST(MotorLoopback, GoalIsAcceptedActiveSucceededWithOdometryStreaming) {
    Rig rig({"--backend", "ideal", "--time-scale", "4"});
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    const Pose2 target{2.0, 1.0, DegToRad(45.0)};
    ASSERT_NO_FATAL_FAILURE(rig.SendGoal(1, target));
    const auto accepted = rig.observer.WaitForStatus(1, idl::MOTION_ACCEPTED, 10s);
    ASSERT_TRUE(accepted) << rig.Describe();
    const auto succeeded = rig.observer.WaitForStatus(1, idl::MOTION_SUCCEEDED, 30s);
    ASSERT_TRUE(succeeded) << rig.Describe();
    const auto active = rig.observer.WaitForStatus(1, idl::MOTION_ACTIVE, 1s);
    ASSERT_TRUE(active);
    std::vector<idl::MotionState> states;
    for (const auto& s : rig.observer.Statuses()) states.push_back(s.state);
    EXPECT_EQ(states, (std::vector<idl::MotionState>{idl::MOTION_ACCEPTED, idl::MOTION_ACTIVE,
                                                     idl::MOTION_SUCCEEDED}));
    EXPECT_EQ(succeeded->reason, "");
    EXPECT_NEAR(accepted->distance_remaining_m, std::hypot(2.0, 1.0), 1e-9);
    EXPECT_LT(succeeded->distance_remaining_m, 0.02);

    // Odometry streamed every control period of sim time while driving.
    const double t0 = active->status.stamp_s, t1 = succeeded->status.stamp_s;
    ASSERT_GT(t1 - t0, 3.0);
    std::set<double> stamps;
    const auto odometry = rig.observer.Odometry();
    for (const auto& r : odometry) {
        const double t = r.odometry.reading.stamp_s;
        if (t >= t0 && t <= t1) stamps.insert(t);
    }
    const double expected = (t1 - t0) / kPeriodS;
    std::printf("drive of %.2f s sim: %zu odometry stamps of %.0f periods\n", t1 - t0,
                stamps.size(), expected);
    EXPECT_GE(static_cast<double>(stamps.size()), 0.95 * expected);
    for (auto it = std::next(stamps.begin()); it != stamps.end(); ++it) {
        const double periods = (*it - *std::prev(it)) / kPeriodS;
        EXPECT_NEAR(periods, std::round(periods), 1e-6) << "stamps off the control grid";
    }
    // Paced at 4x: the drive took (at least about) a quarter of its sim time on the wall clock.
    const double wall = EpochOf(succeeded->meta.source_time) - EpochOf(active->meta.source_time);
    std::printf("wall %.2f s for %.2f s sim at time scale 4\n", wall, t1 - t0);
    EXPECT_GT(wall, 0.8 * (t1 - t0) / 4.0);

    // The state after the goal's end (the status goes out just before that tick's odometry).
    std::this_thread::sleep_for(200ms);
    EXPECT_GE(ExpectStandingSince(rig.observer.Odometry(), *succeeded), 2u);
    const auto last = rig.observer.Odometry().back().odometry;
    EXPECT_TRUE(Near(last.reading.T_odom_robot, target, 0.02, DegToRad(1.0)))
        << Text(last.reading.T_odom_robot);
    EXPECT_EQ(last.T_map_robot.x_m, last.reading.T_odom_robot.x_m) << "no correction: map = odom";
    ASSERT_TRUE(rig.observer.WaitForTruth(5s));
    const auto truth = conversions::FromIdl(rig.observer.Truth().back().world_pose());
    EXPECT_TRUE(Near(truth, target, 0.02, DegToRad(1.0))) << "ideal drive: truth = odometry";

    // Goals the drive cannot run are rejected with the reason, never silently dropped.
    idl::MotionGoal with_waypoints = conversions::ToIdl(control::DriveGoal{2, target, 0.0}, 0.0);
    with_waypoints.waypoints().push_back(conversions::ToIdl(Pose2{1.0, 0.0, 0.0}));
    ASSERT_TRUE(rig.observer.goals().Write(with_waypoints));
    const auto rejected = rig.observer.WaitForStatus(2, idl::MOTION_REJECTED, 10s);
    ASSERT_TRUE(rejected) << rig.Describe();
    EXPECT_NE(rejected->reason.find("unreachable: MotionGoal 2: 1 waypoints"), std::string::npos)
        << rejected->reason;
    EXPECT_EQ(rejected->distance_remaining_m, 0.0);
    EXPECT_TRUE(rig.observer.BadStatuses().empty());
}

TEST(MotorLoopback, StopIsObeyedAtOnce) {
    Rig rig({"--backend", "sim", "--time-scale", "1"});
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    ASSERT_NO_FATAL_FAILURE(rig.SendGoal(1, {10.0, 0.0, 0.0}));
    ASSERT_TRUE(rig.observer.WaitForStatus(1, idl::MOTION_ACTIVE, 10s)) << rig.Describe();
    ASSERT_TRUE(rig.observer.WaitForOdometry(
        [](const auto& o) { return o.reading.velocity.v_mps > 0.3; }, 10s));
    idl::Stop stop;
    stop.reason("test stop");
    const double sent = EpochNow();
    ASSERT_TRUE(rig.observer.stops.Write(stop));
    const auto preempted = rig.observer.WaitForStatus(1, idl::MOTION_PREEMPTED, 5s);
    ASSERT_TRUE(preempted) << rig.Describe();
    const double latency_ms = 1e3 * (EpochOf(preempted->meta.source_time) - sent);
    std::printf("stop written -> goal preempted and drive stopped: %.1f ms\n", latency_ms);
    EXPECT_LT(latency_ms, 100.0);
    EXPECT_EQ(preempted->reason, "stop_requested: test stop");
    std::this_thread::sleep_for(500ms);
    const std::size_t standing = ExpectStandingSince(rig.observer.Odometry(), *preempted);
    // Standing, the motor still publishes (>= 20 Hz wall) so readers' 200 ms deadline holds.
    EXPECT_GE(standing, 8u);
}

TEST(MotorLoopback, NewGoalPreemptsTheOldOne) {
    Rig rig({"--backend", "ideal", "--time-scale", "4"});
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    ASSERT_NO_FATAL_FAILURE(rig.SendGoal(1, {6.0, 0.0, 0.0}));
    ASSERT_TRUE(rig.observer.WaitForStatus(1, idl::MOTION_ACTIVE, 10s)) << rig.Describe();
    ASSERT_TRUE(rig.observer.WaitForOdometry(
        [](const auto& o) { return o.reading.T_odom_robot.x_m > 0.3; }, 10s));
    const Pose2 second{1.0, 2.0, DegToRad(90.0)};
    ASSERT_NO_FATAL_FAILURE(rig.SendGoal(2, second));
    ASSERT_TRUE(rig.observer.WaitForStatus(2, idl::MOTION_SUCCEEDED, 30s)) << rig.Describe();
    std::vector<std::pair<std::uint64_t, idl::MotionState>> seen;
    std::string preempt_reason;
    for (const auto& s : rig.observer.Statuses()) {
        seen.emplace_back(s.status.goal_id, s.state);
        if (s.state == idl::MOTION_PREEMPTED) preempt_reason = s.reason;
    }
    const std::vector<std::pair<std::uint64_t, idl::MotionState>> expected{
        {1, idl::MOTION_ACCEPTED}, {1, idl::MOTION_ACTIVE}, {1, idl::MOTION_PREEMPTED},
        {2, idl::MOTION_ACCEPTED}, {2, idl::MOTION_ACTIVE}, {2, idl::MOTION_SUCCEEDED}};
    EXPECT_EQ(seen, expected);
    EXPECT_EQ(preempt_reason, "new_goal: preempted by goal 2");
    const auto last = rig.observer.Odometry().back().odometry;
    EXPECT_TRUE(Near(last.reading.T_odom_robot, second, 0.02, DegToRad(1.0)))
        << Text(last.reading.T_odom_robot);
}

// As fast as possible (time scale 0): the correction moves the published map pose at once, the
// motor's clock jumps to the newest stamp it received, and the goal (map frame) is reached in
// the map while the odometry ends where the correction says the map goal lies.
TEST(MotorLoopback, PoseCorrectionShiftsThePublishedMapPose) {
    Rig rig({"--backend", "ideal", "--time-scale", "0"});
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    const auto first = rig.observer.Odometry().front().odometry;
    EXPECT_EQ(first.reading.stamp_s, 0.0);
    EXPECT_EQ(first.T_map_robot.x_m, first.reading.T_odom_robot.x_m);
    const Pose2 T_map_robot{0.5, -0.3, DegToRad(10.0)};
    ASSERT_TRUE(rig.observer.corrections.Write(
        conversions::ToIdl(conversions::RegisteredPose{5.0, 1, Pose2{}, T_map_robot})));
    const auto corrected = rig.observer.WaitForOdometry(
        [&](const auto& o) { return Near(o.T_map_robot, T_map_robot, 1e-9, 1e-9); }, 10s);
    ASSERT_TRUE(corrected) << rig.Describe();
    EXPECT_EQ(corrected->odometry.reading.stamp_s, 5.0) << "clock = max(stamps received)";
    EXPECT_TRUE(Near(corrected->odometry.reading.T_odom_robot, {}, 1e-12, 1e-12))
        << "the odometry itself is never reset";

    const Pose2 target{2.0, 1.0, 0.0};  // map frame
    ASSERT_NO_FATAL_FAILURE(rig.SendGoal(1, target, 6.0));
    const auto succeeded = rig.observer.WaitForStatus(1, idl::MOTION_SUCCEEDED, 20s);
    ASSERT_TRUE(succeeded) << rig.Describe();
    const auto accepted = rig.observer.WaitForStatus(1, idl::MOTION_ACCEPTED, 1s);
    ASSERT_TRUE(accepted);
    EXPECT_EQ(accepted->status.stamp_s, 6.0) << "the goal's stamp moved the idle clock";
    const double sim_s = succeeded->status.stamp_s - accepted->status.stamp_s;
    const double wall_s =
        EpochOf(succeeded->meta.source_time) - EpochOf(accepted->meta.source_time);
    std::printf("as fast as possible: %.2f s of sim time in %.3f s wall\n", sim_s, wall_s);
    EXPECT_LT(wall_s, sim_s / 4.0);
    ASSERT_TRUE(rig.observer.WaitForOdometry(
        [&](const auto& o) { return o.reading.stamp_s >= succeeded->status.stamp_s; }, 5s));
    const auto last = rig.observer.Odometry().back().odometry;
    EXPECT_TRUE(Near(last.T_map_robot, target, 0.02, DegToRad(1.0))) << Text(last.T_map_robot);
    const Pose2 T_map_odom = T_map_robot;  // the correction's odometry was the origin
    const Pose2 odom_goal = geometry::Compose(geometry::Inverse(T_map_odom), target);
    EXPECT_TRUE(Near(last.reading.T_odom_robot, odom_goal, 0.02, DegToRad(1.0)))
        << Text(last.reading.T_odom_robot) << " vs " << Text(odom_goal);
}

// The watchdog test: the goal comes from a separate process, which is killed with
// SIGKILL mid-drive. The robot must stand within 200 ms of the kill (measured from a wall time
// taken just before the signal, so the bound is conservative) and the goal must end aborted with
// the reason. The motor writes the status right after stopping the drive, so the status's
// source timestamp (the motor's wall clock at write) bounds the stop from above; the motor's log
// adds when liveliness loss was reported to it and when it stopped.
TEST(MotorLoopback, WatchdogStopsTheRobotWithin200msWhenTheGoalWriterIsKilled) {
    Rig rig({"--backend", "sim", "--time-scale", "1"}, /*with_goal_writer=*/false);
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    Process writer(GoalWriterSpec("goal-writer", {"--goal", "10,0,0", "--id", "1", "--go-signal"},
                                  rig.domain, rig.logs));
    ASSERT_TRUE(writer.WaitForLine("MATCHED", 20s)) << writer.Describe();
    ASSERT_TRUE(rig.motor.WaitForLine("(1 alive)", 20s)) << rig.Describe();
    writer.Signal(SIGUSR1);
    ASSERT_TRUE(writer.WaitForLine("SENT", 10s)) << writer.Describe();
    ASSERT_TRUE(rig.observer.WaitForStatus(1, idl::MOTION_ACTIVE, 10s)) << rig.Describe();
    ASSERT_TRUE(rig.observer.WaitForOdometry(
        [](const auto& o) { return o.reading.velocity.v_mps > 0.4; }, 10s));

    const std::size_t odometry_before_kill = rig.observer.NumOdometry();
    const double killed_at = EpochNow();
    writer.Kill();
    const auto aborted = rig.observer.WaitForStatus(1, idl::MOTION_ABORTED, 5s);
    ASSERT_TRUE(aborted) << rig.Describe();
    EXPECT_EQ(aborted->reason.rfind("writer_lost: ", 0), 0u) << aborted->reason;
    // The first odometry sample with zero velocity after the kill: the robot stands.
    const auto standing = rig.observer.WaitForOdometry([](const auto& o) { return Standing(o); },
                                                       2s, odometry_before_kill);
    ASSERT_TRUE(standing) << rig.Describe();
    const auto ms_since_kill = [&](std::chrono::system_clock::time_point t) {
        return 1e3 * (EpochOf(t) - killed_at);
    };
    // Written by the motor (its wall clock at write(), same host): when the robot stood.
    const double status_ms = ms_since_kill(aborted->meta.source_time);
    const double standing_ms = ms_since_kill(standing->meta.source_time);
    // Received here: adds the loopback delivery to this (equally loaded) test process.
    const double status_seen_ms = ms_since_kill(aborted->meta.reception_time);
    const double standing_seen_ms = ms_since_kill(standing->meta.reception_time);
    const auto line = rig.motor.WaitForLine("watchdog: goal 1 aborted", 2s);
    ASSERT_TRUE(line) << rig.Describe();
    auto fields = ParseFields(*line);
    const double lost_ms = 1e3 * (std::stod(fields["lost_wall"]) - killed_at);
    const double stopped_ms = 1e3 * (std::stod(fields["stopped_wall"]) - killed_at);
    std::printf(
        "WATCHDOG after SIGKILL of the goal writer (ms): lost_ms=%.1f stopped_ms=%.1f "
        "status_written_ms=%.1f zero_odometry_written_ms=%.1f status_received_ms=%.1f "
        "zero_odometry_received_ms=%.1f (lease 150 ms, budget 200 ms)\n",
        lost_ms, stopped_ms, status_ms, standing_ms, status_seen_ms, standing_seen_ms);
    EXPECT_GT(lost_ms, 50.0) << "lost before the lease could run out: a false alarm?";
    EXPECT_LE(stopped_ms, 200.0);
    EXPECT_LE(status_ms, 200.0);
    EXPECT_LE(standing_ms, 200.0);

    // The stream shows a robot that was driving until the abort and stands from then on.
    std::this_thread::sleep_for(400ms);
    const auto odometry = rig.observer.Odometry();
    std::optional<double> v_before;
    for (const auto& r : odometry) {
        if (r.odometry.reading.stamp_s < aborted->status.stamp_s) {
            v_before = r.odometry.reading.velocity.v_mps;
        }
    }
    ASSERT_TRUE(v_before);
    EXPECT_GT(*v_before, 0.4) << "the robot was driving when its goal's writer died";
    EXPECT_GE(ExpectStandingSince(odometry, *aborted), 4u);
    const auto truth = rig.observer.Truth();
    ASSERT_FALSE(truth.empty());
    EXPECT_EQ(truth.back().stamp().sec(), aborted->status.stamp_s) << "ground truth stands too";
}

TEST(MotorLoopback, GoalWriterLostWhileIdleLeavesTheRobotStopped) {
    Rig rig({"--backend", "ideal", "--time-scale", "4"}, /*with_goal_writer=*/false);
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    Process writer(GoalWriterSpec("goal-writer", {"--goal", "0.5,0,0", "--id", "1", "--go-signal"},
                                  rig.domain, rig.logs));
    ASSERT_TRUE(writer.WaitForLine("MATCHED", 20s)) << writer.Describe();
    ASSERT_TRUE(rig.motor.WaitForLine("(1 alive)", 20s)) << rig.Describe();
    writer.Signal(SIGUSR1);
    const auto succeeded = rig.observer.WaitForStatus(1, idl::MOTION_SUCCEEDED, 20s);
    ASSERT_TRUE(succeeded) << rig.Describe();
    const std::size_t statuses = rig.observer.Statuses().size();
    writer.Kill();
    ASSERT_TRUE(rig.motor.WaitForLine("no goal runs: the drive stays stopped", 5s))
        << rig.Describe();
    std::this_thread::sleep_for(300ms);
    EXPECT_EQ(rig.observer.Statuses().size(), statuses) << "nothing to abort, nothing published";
    EXPECT_GE(ExpectStandingSince(rig.observer.Odometry(), *succeeded), 4u);
}

// Malformed or out-of-range samples are refused with the reason and counted, and the motor goes
// on driving: goals are answered MOTION_REJECTED; a malformed correction is dropped by the
// reader's decoder, an outdated one is ignored; neither moves the map pose. The counts are in the
// motor's SHUTDOWN line.
TEST(MotorLoopback, BadSamplesAreRejectedAndCounted) {
    Rig rig({"--backend", "ideal", "--time-scale", "0"});
    ASSERT_NO_FATAL_FAILURE(rig.Start());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    idl::MotionGoal not_finite =
        conversions::ToIdl(control::DriveGoal{3, {1.0, 0.0, 0.0}, 0.0}, 0.0);
    not_finite.target().x_m(nan);
    idl::MotionGoal too_fast = conversions::ToIdl(control::DriveGoal{4, {1.0, 0.0, 0.0}, 0.0}, 0.0);
    too_fast.max_speed_mps(5.0);
    ASSERT_TRUE(rig.observer.goals().Write(not_finite));
    ASSERT_TRUE(rig.observer.goals().Write(too_fast));
    const auto r3 = rig.observer.WaitForStatus(3, idl::MOTION_REJECTED, 10s);
    const auto r4 = rig.observer.WaitForStatus(4, idl::MOTION_REJECTED, 10s);
    ASSERT_TRUE(r3 && r4) << rig.Describe();
    EXPECT_EQ(r3->reason, "unreachable: MotionGoal 3: target is not finite");
    EXPECT_EQ(r4->reason, "unreachable: MotionGoal 4: max_speed_mps 5.000000 is outside (0, 0.8]");

    // A correction with a NaN map pose, then a good one: delivered in order, so once the good
    // one shows in the odometry the bad one has been handled.
    idl::PoseCorrection malformed =
        conversions::ToIdl(conversions::RegisteredPose{1.0, 7, Pose2{}, Pose2{3.0, 0.0, 0.0}});
    malformed.map_pose().x_m(nan);
    ASSERT_TRUE(rig.observer.corrections.Write(malformed));
    const Pose2 T_map_robot{0.2, 0.1, DegToRad(5.0)};
    ASSERT_TRUE(rig.observer.corrections.Write(
        conversions::ToIdl(conversions::RegisteredPose{5.0, 8, Pose2{}, T_map_robot})));
    ASSERT_TRUE(rig.observer.WaitForOdometry(
        [&](const auto& o) { return Near(o.T_map_robot, T_map_robot, 1e-9, 1e-9); }, 10s))
        << rig.Describe();
    ASSERT_TRUE(
        rig.motor.WaitForLine("rejected a malformed sample: PoseCorrection for scan 7: "
                              "map_pose is not finite",
                              5s))
        << rig.Describe();
    // Older than the one in force: ignored.
    ASSERT_TRUE(rig.observer.corrections.Write(
        conversions::ToIdl(conversions::RegisteredPose{2.0, 6, Pose2{}, Pose2{9.0, 9.0, 0.0}})));
    ASSERT_TRUE(rig.motor.WaitForLine("pose correction for scan 6", 5s)) << rig.Describe();

    // The motor still drives, on the correction that is in force.
    const Pose2 target{1.2, 0.1, 0.0};
    ASSERT_NO_FATAL_FAILURE(rig.SendGoal(5, target, 6.0));
    ASSERT_TRUE(rig.observer.WaitForStatus(5, idl::MOTION_SUCCEEDED, 20s)) << rig.Describe();
    for (const auto& r : rig.observer.Odometry()) {
        EXPECT_LT(std::abs(r.odometry.T_map_robot.x_m), 1.5) << "a refused correction moved it";
    }
    EXPECT_TRUE(rig.observer.BadStatuses().empty());

    rig.motor.Signal(SIGTERM);
    const auto status = rig.motor.WaitForExit(10s);
    ASSERT_TRUE(status) << rig.Describe();
    EXPECT_EQ(*status, 0);
    const auto line = rig.motor.WaitForLine("SHUTDOWN", 1s);
    ASSERT_TRUE(line) << rig.Describe();
    auto f = ParseFields(*line);
    EXPECT_EQ(f["goals"], "3") << *line;
    EXPECT_EQ(f["accepted"], "1") << *line;
    EXPECT_EQ(f["rejected"], "2") << *line;
    EXPECT_EQ(f["corrections"], "1") << *line;
    EXPECT_EQ(f["corrections_ignored"], "1") << *line;
    EXPECT_EQ(f["corrections_malformed"], "1") << *line;
    EXPECT_EQ(f["watchdog_stops"], "0") << *line;
}

TEST(MotorLoopback, BadFlagsExitNonZeroWithAClearMessage) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    const struct {
        std::vector<std::string> args;
        const char* message;
    } cases[] = {
        {{"--backend", "warp"}, "--backend: warp not in {sim,ideal}"},
        {{"--rate-hz", "20"}, "--rate-hz: 20 Hz is outside 50..10000 Hz"},
        {{"--time-scale", "-1"}, "--time-scale"},
        {{"--start", "1,2"}, "--start: '1,2' is not a pose X,Y,YAW_DEG"},
        {{"--world", "atlantis"}, "unknown world 'atlantis'; available worlds:"},
        {{"--world", "small_room", "--start", "1.2,4.3,0"}, "intersects table 'desk'"},
        {{"--bogus"}, "--bogus"},
    };
    for (const auto& c : cases) {
        Process p(MotorSpec(c.args, domain, logs));
        const auto status = p.WaitForExit(20s);
        ASSERT_TRUE(status) << p.Describe();
        EXPECT_EQ(*status, 2) << c.message;
        EXPECT_NE(p.Stderr().find(c.message), std::string::npos) << p.Describe();
    }
    // A world file that is not valid YAML: the message names the file, line and column.
    const auto world_file = logs / "broken_world.yaml";
    {
        std::ofstream out(world_file);
        out << "name: broken\nwalls:\n  - [0, 0]\n  - [1, 0\n";
    }
    {
        Process bad_world(MotorSpec({"--world", world_file.string()}, domain, logs));
        const auto status = bad_world.WaitForExit(20s);
        ASSERT_TRUE(status) << bad_world.Describe();
        EXPECT_EQ(*status, 2);
        EXPECT_NE(bad_world.Stderr().find("--world " + world_file.string() + ": " +
                                          world_file.string() + ":5:1: invalid YAML"),
                  std::string::npos)
            << bad_world.Describe();
    }
    Process p(ProcessSpec{
        "motor-233", BinaryDir() / "bin" / "ariadne-motor", {"--domain", "233"}, {}, logs});
    const auto status = p.WaitForExit(20s);
    ASSERT_TRUE(status);
    EXPECT_NE(*status, 0);
    EXPECT_NE(p.Stderr().find("not in range"), std::string::npos) << p.Describe();
}

}  // namespace
}  // namespace ariadne::test
