#include "control/TrackingController.hpp"

#include <numbers>

#include "geometry/Angles.hpp"

namespace ariadne::control {

std::vector<std::string> Validate(const ControllerConfig& config) {
    std::vector<std::string> errors = Validate(config.law);
    for (auto& e : Validate(config.limits)) errors.push_back(std::move(e));
    if (!(config.control_rate_hz >= 50.0 && config.control_rate_hz <= 10000.0)) {
        errors.push_back("controller.control_rate_hz must be in [50, 10000] Hz");
    }
    return errors;
}

TrackingController::TrackingController(const ControllerConfig& config)
    : config_(config), limits_(config.limits), period_s_(1.0 / config.control_rate_hz) {}

namespace {

// The pose seen as the mirrored robot's: heading turned by pi.
geometry::Pose2 Mirrored(geometry::Pose2 p) {
    p.yaw_rad = geometry::WrapToPi(p.yaw_rad + std::numbers::pi);
    return p;
}

// Forward and mirrored commands map onto each other by v -> -v.
VelocityCommand Mirrored(const VelocityCommand& c) { return {-c.v_mps, c.omega_radps}; }

}  // namespace

ControlOutput TrackingController::Step(const geometry::Pose2& T_map_goal,
                                       const geometry::Pose2& T_map_robot,
                                       DriveDirection direction) {
    const bool reverse = direction == DriveDirection::kReverse;
    const geometry::Pose2 goal = reverse ? Mirrored(T_map_goal) : T_map_goal;
    const geometry::Pose2 robot = reverse ? Mirrored(T_map_robot) : T_map_robot;
    const VelocityCommand last = reverse ? Mirrored(last_) : last_;
    const geometry::Pose2 T_goal_robot = geometry::Compose(geometry::Inverse(goal), robot);
    const IndiveriOutput law = ComputeIndiveri(config_.law, T_goal_robot);
    ControlOutput out;
    out.mode = law.mode;
    out.error = law.error;
    out.curvature_1pm = reverse ? -law.curvature_1pm : law.curvature_1pm;
    LimitedCommand limited;
    switch (law.mode) {
        case ControlMode::kTrack:
            limited = LimitAlongPath(limits_, law.u_mps, law.curvature_1pm, last, period_s_);
            break;
        case ControlMode::kAlign:
            limited = LimitRotation(limits_, law.omega_radps, last, period_s_);
            break;
        case ControlMode::kReached:
            break;  // zero command: the robot stands at the goal
    }
    out.command = reverse ? Mirrored(limited.command) : limited.command;
    out.flags = limited.flags;
    last_ = out.command;
    return out;
}

void TrackingController::Reset(const VelocityCommand& current) { last_ = current; }

void TrackingController::SetSpeedLimit(double max_speed_mps) {
    limits_ = config_.limits;
    if (max_speed_mps > 0.0 && max_speed_mps < limits_.max_speed_mps) {
        limits_.max_speed_mps = max_speed_mps;
    }
}

}  // namespace ariadne::control
