#pragma once

#include <string>
#include <vector>

#include "control/IndiveriController.hpp"
#include "control/VelocityCommand.hpp"
#include "control/VelocityLimiter.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// The controller as the robot runs it: Indiveri's law, the limits, and the control rate. The
/// motion executor and the planner's rollout both use exactly this, so a rollout predicts the
/// executed path.
struct ControllerConfig {
    IndiveriConfig law;
    VelocityLimits limits;
    double control_rate_hz = 50.0;  ///< commands per second of simulated time, >= 50 Hz
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const ControllerConfig& config);

/// One control step's result.
struct ControlOutput {
    VelocityCommand command;  ///< limited command to hold for one period, robot frame
    ControlMode mode = ControlMode::kReached;
    PolarError error;            ///< the robot seen from the goal (mirrored, in reverse)
    double curvature_1pm = 0.0;  ///< c of the law (kTrack), kept by the limits, 1/m (omega / v)
    LimitFlags flags;
};

/// Indiveri's law followed by the limits, at a fixed rate. Holds the last command (the
/// acceleration limits need it). Not thread-safe; one instance per robot or per rollout.
class TrackingController {
  public:
    explicit TrackingController(const ControllerConfig& config);

    /// The command for the next period, to hold for PeriodS(). Goal and robot poses are in the
    /// same frame (the map frame on the robot). kReverse: the law and the limits run on the
    /// mirrored robot, whose heading (and the goal's) is turned by pi, and the mirrored forward
    /// speed u is driven as v = -u with the same yaw rate: the unicycle x' = v cos(yaw),
    /// y' = v sin(yaw) is the mirrored one, so the law's global stability carries over and the
    /// robot backs up along the mirrored path, ending at T_map_goal with its heading.
    ControlOutput Step(const geometry::Pose2& T_map_goal, const geometry::Pose2& T_map_robot,
                       DriveDirection direction = DriveDirection::kForward);

    /// Forgets the last command: the robot moves at `current` (zero after a stop).
    void Reset(const VelocityCommand& current = {});

    /// Lowers the speed limit to min(max_speed_mps, the configured limit) from the next Step;
    /// 0 (or anything not > 0) restores the configured limit. The path stays the same.
    void SetSpeedLimit(double max_speed_mps);
    /// The limits in force (the configured ones, with the speed limit of SetSpeedLimit).
    const VelocityLimits& Limits() const { return limits_; }

    /// The command returned by the last Step (or set by Reset).
    const VelocityCommand& LastCommand() const { return last_; }

    /// The control period, s.
    double PeriodS() const { return period_s_; }

    /// The configuration the controller was built with.
    const ControllerConfig& Config() const { return config_; }

  private:
    ControllerConfig config_;
    VelocityLimits limits_;
    double period_s_;
    VelocityCommand last_;
};

}  // namespace ariadne::control
