#pragma once

#include <cstdint>
#include <string>

#include "control/VelocityCommand.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// A drive goal: where the robot shall stand, in the map frame, with its final heading.
struct DriveGoal {
    std::uint64_t id = 0;
    geometry::Pose2 T_map_goal;
    /// Speed limit of this goal, m/s; 0 = the drive's own limit. The limit scales the law's speed
    /// only (VelocityLimiter), so a slower goal follows the same path, later.
    double max_speed_mps = 0.0;
    /// kReverse: backed up to, nose first away from it (e.g. out of a trap, see
    /// MissionConfig::back_off); the final heading is T_map_goal's either way.
    DriveDirection direction = DriveDirection::kForward;
};

/// Life of a goal: kAccepted -> kActive -> one of kSucceeded, kAborted, kPreempted.
/// A goal refused on arrival goes straight to kAborted (reason kUnreachable).
enum class GoalState : std::uint8_t { kAccepted, kActive, kSucceeded, kAborted, kPreempted };

/// Why a goal ended as it did (kNone while it runs or when it succeeded).
enum class GoalReason : std::uint8_t {
    kNone,
    kCollision,      ///< aborted: the drive reported a collision (bumper)
    kTimeout,        ///< aborted: not reached within the goal's time bound
    kUnreachable,    ///< aborted: refused (invalid goal or no collision-free trajectory)
    kStuck,          ///< aborted: commanded to move but the odometry did not
    kDriveFault,     ///< aborted: the drive reported a hardware fault
    kWriterLost,     ///< aborted: the goal's writer is gone (liveliness/deadline watchdog)
    kNewGoal,        ///< preempted: a newer goal replaced it
    kStopRequested,  ///< preempted: the user or a component asked to stop
};

/// A status update of one goal, published by the motor component on each transition.
struct GoalStatus {
    std::uint64_t goal_id = 0;
    GoalState state = GoalState::kAccepted;
    GoalReason reason = GoalReason::kNone;
    std::string message;   ///< human-readable why, e.g. "collision with table top"
    double stamp_s = 0.0;  ///< simulated time of the transition, s
};

/// Lower-case names for logs, JSON and the IDL enum mapping ("accepted", "collision", ...).
const char* ToString(GoalState state);
const char* ToString(GoalReason reason);

/// True for kSucceeded, kAborted and kPreempted.
bool IsTerminal(GoalState state);

}  // namespace ariadne::control
