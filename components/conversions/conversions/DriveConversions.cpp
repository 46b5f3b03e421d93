#include "conversions/DriveConversions.hpp"

#include <string>
#include <string_view>

#include "conversions/MapConversions.hpp"
#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

using control::GoalReason;
using control::GoalState;

// Every reason, for parsing the wire's "<reason>: <message>" back.
constexpr GoalReason kReasons[] = {
    GoalReason::kNone,        GoalReason::kCollision, GoalReason::kTimeout,
    GoalReason::kUnreachable, GoalReason::kStuck,     GoalReason::kDriveFault,
    GoalReason::kWriterLost,  GoalReason::kNewGoal,   GoalReason::kStopRequested};

template <class T>
dds::Decoded<T> Fail(const std::string& error) {
    return dds::Decoded<T>::Error(error);
}

}  // namespace

dds::Decoded<control::DriveGoal> FromIdl(const idl::MotionGoal& goal) {
    const auto checked = Validated(goal);
    if (!checked.ok()) return Fail<control::DriveGoal>(checked.error);
    if (!goal.waypoints().empty()) {
        return Fail<control::DriveGoal>(
            "MotionGoal " + std::to_string(goal.goal_id()) + ": " +
            std::to_string(goal.waypoints().size()) +
            " waypoints, but the motor drives to one pose per goal (send each as its own goal)");
    }
    return dds::Decoded<control::DriveGoal>::Ok(
        {goal.goal_id(), FromIdl(goal.target()), goal.max_speed_mps(),
         goal.reverse() ? control::DriveDirection::kReverse : control::DriveDirection::kForward});
}

idl::MotionGoal ToIdl(const control::DriveGoal& goal, double stamp_s) {
    idl::MotionGoal g;
    g.goal_id(goal.id);
    g.stamp(ToIdlTime(stamp_s));
    g.target(ToIdl(goal.T_map_goal));
    g.max_speed_mps(goal.max_speed_mps > 0.0 ? goal.max_speed_mps : kMaxSpeedMps);
    g.reverse(goal.direction == control::DriveDirection::kReverse);
    return g;
}

idl::MotionState ToIdlState(const control::GoalStatus& status) {
    switch (status.state) {
        case GoalState::kAccepted:
            return idl::MOTION_ACCEPTED;
        case GoalState::kActive:
            return idl::MOTION_ACTIVE;
        case GoalState::kSucceeded:
            return idl::MOTION_SUCCEEDED;
        case GoalState::kPreempted:
            return idl::MOTION_PREEMPTED;
        case GoalState::kAborted:
            break;
    }
    return status.reason == GoalReason::kUnreachable ? idl::MOTION_REJECTED : idl::MOTION_ABORTED;
}

std::string ToIdlReason(const control::GoalStatus& status) {
    if (status.reason == GoalReason::kNone) return {};
    std::string reason = control::ToString(status.reason);
    if (!status.message.empty()) reason += ": " + status.message;
    return reason;
}

idl::MotionStatus ToIdl(const control::GoalStatus& status, const geometry::Pose2& T_odom_robot,
                        double distance_remaining_m) {
    idl::MotionStatus s;
    s.goal_id(status.goal_id);
    s.state(ToIdlState(status));
    s.reason(ToIdlReason(status));
    s.stamp(ToIdlTime(status.stamp_s));
    s.distance_remaining_m(distance_remaining_m);
    s.odom_pose(ToIdl(T_odom_robot));
    return s;
}

dds::Decoded<control::GoalStatus> FromIdl(const idl::MotionStatus& status) {
    const auto checked = Validated(status);
    if (!checked.ok()) return Fail<control::GoalStatus>(checked.error);
    control::GoalStatus out;
    out.goal_id = status.goal_id();
    out.stamp_s = FromIdlTime(status.stamp());
    switch (status.state()) {
        case idl::MOTION_ACCEPTED:
            out.state = GoalState::kAccepted;
            break;
        case idl::MOTION_ACTIVE:
            out.state = GoalState::kActive;
            break;
        case idl::MOTION_SUCCEEDED:
            out.state = GoalState::kSucceeded;
            break;
        case idl::MOTION_PREEMPTED:
            out.state = GoalState::kPreempted;
            break;
        default:
            out.state = GoalState::kAborted;
            break;  // ABORTED, REJECTED
    }
    const std::string& text = status.reason();
    if (text.empty()) return dds::Decoded<control::GoalStatus>::Ok(out);
    const std::string_view name = std::string_view(text).substr(0, text.find(": "));
    for (GoalReason r : kReasons) {
        if (name == control::ToString(r)) {
            out.reason = r;
            if (name.size() + 2 <= text.size()) out.message = text.substr(name.size() + 2);
            return dds::Decoded<control::GoalStatus>::Ok(out);
        }
    }
    return Fail<control::GoalStatus>("MotionStatus of goal " + std::to_string(status.goal_id()) +
                                     ": unknown reason '" + std::string(name) + "'");
}

idl::Odometry ToIdl(const OdometrySample& o) {
    idl::Odometry out;
    out.sequence_number(o.sequence);
    out.stamp(ToIdlTime(o.reading.stamp_s));
    out.odom_pose(ToIdl(o.reading.T_odom_robot));
    out.map_pose(ToIdl(o.T_map_robot));
    out.linear_mps(o.reading.velocity.v_mps);
    out.angular_radps(o.reading.velocity.omega_radps);
    return out;
}

dds::Decoded<OdometrySample> FromIdl(const idl::Odometry& o) {
    const auto checked = Validated(o);
    if (!checked.ok()) return Fail<OdometrySample>(checked.error);
    OdometrySample out;
    out.sequence = o.sequence_number();
    out.reading.stamp_s = FromIdlTime(o.stamp());
    out.reading.T_odom_robot = FromIdl(o.odom_pose());
    out.reading.velocity = {o.linear_mps(), o.angular_radps()};
    out.T_map_robot = FromIdl(o.map_pose());
    return dds::Decoded<OdometrySample>::Ok(out);
}

idl::GroundTruthPose ToIdlGroundTruth(std::uint64_t sequence, double stamp_s,
                                      const geometry::Pose2& T_world_robot) {
    idl::GroundTruthPose p;
    p.sequence_number(sequence);
    p.stamp(ToIdlTime(stamp_s));
    p.world_pose(ToIdl(T_world_robot));
    return p;
}

idl::PoseCorrection ToIdl(const RegisteredPose& c) {
    idl::PoseCorrection out;
    out.stamp(ToIdlTime(c.stamp_s));
    out.scan_sequence(c.scan_sequence);
    out.odom_pose(ToIdl(c.T_odom_robot));
    out.map_pose(ToIdl(c.T_map_robot));
    return out;
}

dds::Decoded<RegisteredPose> FromIdl(const idl::PoseCorrection& c) {
    const auto checked = Validated(c);
    if (!checked.ok()) return Fail<RegisteredPose>(checked.error);
    return dds::Decoded<RegisteredPose>::Ok(
        {FromIdlTime(c.stamp()), c.scan_sequence(), FromIdl(c.odom_pose()), FromIdl(c.map_pose())});
}

}  // namespace ariadne::conversions
