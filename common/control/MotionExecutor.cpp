#include "control/MotionExecutor.hpp"

#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::control {
namespace {

bool Finite(const geometry::Pose2& p) {
    return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

double Distance(const geometry::Pose2& a, const geometry::Pose2& b) {
    return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

}  // namespace

std::vector<std::string> Validate(const ExecutorConfig& config) {
    std::vector<std::string> errors = Validate(config.controller);
    if (!(config.timeout_base_s > 0.0)) errors.push_back("executor.timeout_base_s must be > 0");
    if (!(config.timeout_per_m_s >= 0.0)) errors.push_back("executor.timeout_per_m_s must be >= 0");
    if (!(config.stuck_window_s > 0.0)) errors.push_back("executor.stuck_window_s must be > 0");
    if (!(config.stuck_min_commanded_m > 0.0)) {
        errors.push_back("executor.stuck_min_commanded_m must be > 0");
    }
    if (!(config.stuck_progress_ratio >= 0.0 && config.stuck_progress_ratio < 1.0)) {
        errors.push_back("executor.stuck_progress_ratio must be in [0, 1)");
    }
    if (!(config.stuck_turn_radius_m > 0.0)) {
        errors.push_back("executor.stuck_turn_radius_m must be > 0");
    }
    return errors;
}

MotionExecutor::MotionExecutor(const ExecutorConfig& config)
    : config_(config), controller_(config.controller) {}

GoalStatus MotionExecutor::End(GoalState state, GoalReason reason, std::string message,
                               double now_s) {
    status_ = GoalStatus{goal_->id, state, reason, std::move(message), now_s};
    return *status_;
}

std::vector<GoalStatus> MotionExecutor::Accept(const DriveGoal& goal,
                                               const geometry::Pose2& T_map_robot, double now_s) {
    std::optional<std::string> refusal;
    if (!Finite(goal.T_map_goal)) {
        refusal = "goal pose is not finite";
    } else if (!(goal.max_speed_mps >= 0.0 && std::isfinite(goal.max_speed_mps))) {
        refusal = "goal speed limit " + std::to_string(goal.max_speed_mps) + " m/s is not >= 0";
    } else if (reachability_) {
        refusal = reachability_(T_map_robot, goal);
    }
    if (refusal) {
        return {
            GoalStatus{goal.id, GoalState::kAborted, GoalReason::kUnreachable, *refusal, now_s}};
    }
    std::vector<GoalStatus> updates;
    if (Busy()) {
        updates.push_back(End(GoalState::kPreempted, GoalReason::kNewGoal,
                              "preempted by goal " + std::to_string(goal.id), now_s));
    }
    // The controller keeps its last command: the robot may be moving and the ramps apply.
    controller_.SetSpeedLimit(goal.max_speed_mps);
    goal_ = goal;
    status_ = GoalStatus{goal.id, GoalState::kAccepted, GoalReason::kNone, "", now_s};
    accepted_s_ = now_s;
    // timeout_per_m_s is meant for the drive's own top speed: a slower goal gets longer.
    const double slowdown =
        config_.controller.limits.max_speed_mps / controller_.Limits().max_speed_mps;
    deadline_s_ = now_s + config_.timeout_base_s +
                  config_.timeout_per_m_s * slowdown * Distance(T_map_robot, goal.T_map_goal);
    window_start_s_ = now_s;
    window_commanded_m_ = 0.0;
    window_moved_m_ = 0.0;
    last_odom_.reset();
    updates.push_back(*status_);
    return updates;
}

std::vector<GoalStatus> MotionExecutor::Stop(double now_s, GoalReason reason,
                                             const std::string& message) {
    controller_.Reset();
    if (!Busy()) return {};
    const bool preempt = reason == GoalReason::kStopRequested || reason == GoalReason::kNewGoal;
    return {End(preempt ? GoalState::kPreempted : GoalState::kAborted, reason, message, now_s)};
}

std::optional<GoalStatus> MotionExecutor::CheckAbort(const ExecutorInput& in) {
    if (in.fault.kind == DriveFaultKind::kCollision) {
        return End(GoalState::kAborted, GoalReason::kCollision, "collision with " + in.fault.detail,
                   in.now_s);
    }
    if (in.fault.kind == DriveFaultKind::kHardware) {
        return End(GoalState::kAborted, GoalReason::kDriveFault, in.fault.detail, in.now_s);
    }
    if (in.now_s >= deadline_s_) {
        return End(GoalState::kAborted, GoalReason::kTimeout,
                   "not reached within " + std::to_string(deadline_s_ - accepted_s_) + " s",
                   in.now_s);
    }
    if (Stuck(in)) {
        return End(GoalState::kAborted, GoalReason::kStuck,
                   "moved " + std::to_string(window_moved_m_) + " m of " +
                       std::to_string(window_commanded_m_) + " m commanded",
                   in.now_s);
    }
    return std::nullopt;
}

bool MotionExecutor::Stuck(const ExecutorInput& in) {
    // Commanded motion over the last period (the last command was held for it) against the
    // motion the odometry saw; rotation counts as the motion of a point stuck_turn_radius_m out.
    const double r = config_.stuck_turn_radius_m, dt = controller_.PeriodS();
    const VelocityCommand& held = controller_.LastCommand();
    if (last_odom_) {
        window_commanded_m_ += (std::abs(held.v_mps) + r * std::abs(held.omega_radps)) * dt;
        window_moved_m_ +=
            Distance(*last_odom_, in.T_odom_robot) +
            r * std::abs(geometry::AngleDiff(in.T_odom_robot.yaw_rad, last_odom_->yaw_rad));
    }
    last_odom_ = in.T_odom_robot;
    if (in.now_s - window_start_s_ < config_.stuck_window_s) return false;
    const bool stuck = window_commanded_m_ >= config_.stuck_min_commanded_m &&
                       window_moved_m_ < config_.stuck_progress_ratio * window_commanded_m_;
    if (!stuck) {
        window_start_s_ = in.now_s;
        window_commanded_m_ = 0.0;
        window_moved_m_ = 0.0;
    }
    return stuck;
}

ExecutorOutput MotionExecutor::Step(const ExecutorInput& in) {
    ExecutorOutput out;
    if (!Busy()) return out;  // idle: zero command
    if (status_->state == GoalState::kAccepted) {
        status_ = GoalStatus{goal_->id, GoalState::kActive, GoalReason::kNone, "", in.now_s};
        out.updates.push_back(*status_);
    }
    if (auto ended = CheckAbort(in)) {
        controller_.Reset();
        out.stop = true;
        out.updates.push_back(*ended);
        return out;
    }
    out.control = controller_.Step(goal_->T_map_goal, in.T_map_robot, goal_->direction);
    if (out.control->mode == ControlMode::kReached) {
        out.stop = true;
        out.updates.push_back(End(GoalState::kSucceeded, GoalReason::kNone, "", in.now_s));
        return out;
    }
    out.command = out.control->command;
    return out;
}

}  // namespace ariadne::control
