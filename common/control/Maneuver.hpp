#pragma once

#include <string>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/Rollout.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// When the controller's own path from one pose to the next touches something, the robot may
/// turn on the spot first (to face the goal's position) and, if that is not enough, also at the
/// end (to take the goal's heading). A turn on the spot is a goal at the robot's own position
/// with a new heading: Indiveri's law turns in place there (ControlMode::kAlign), so every goal
/// of a maneuver is an ordinary goal of the motor. Straight-ish legs sweep far less than the
/// law's curves where a view's heading differs from the bearing to it (a robot beside a desk
/// with its back to a wall, docs/mission.md).
struct ManeuverConfig {
    bool turn_first = true;  ///< try a turn on the spot towards the goal's position first
    bool turn_last = true;   ///< then also try to arrive facing along the leg and turn there
    /// Turns smaller than this are not tried as separate goals (the law's path is then already
    /// nearly straight), rad; >= 0.
    double min_turn_rad = geometry::DegToRad(5.0);
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const ManeuverConfig& config);

/// The goals that take the robot from `from` to `to` and the check of all of them in a row.
struct Maneuver {
    bool collision_free = false;
    std::vector<geometry::Pose2> goals;  ///< to drive in order (the last is `to`); empty if none
    std::string reason;         ///< why none is free (the direct drive's reason first)
    double path_length_m = 0.0;       ///< of the free maneuver (or of the direct try), m
    double total_rotation_rad = 0.0;  ///< of the free maneuver (or of the direct try), rad
    int turns = 0;                    ///< turns on the spot in `goals`
    DriftState drift;                 ///< at the end of the free maneuver (RolloutConfig)
    /// The goals end at a stop on the way, where the robot scans and registration resets the
    /// odometry drift; the rest of the way to `to` was checked from there with no drift
    /// (mission::ManeuverCheck). path_length_m and total_rotation_rad cover the whole way.
    bool stop_over = false;
};

/// The first collision-free of: the direct drive; a turn on the spot to face `to`'s position,
/// then the drive; the same, arriving facing along the leg, then a turn to `to`'s heading. Each
/// goal is rolled out (Rollout) from where the previous one ends as planned, the odometry drift
/// carried along from `drift`. Reverse drives are only tried directly (back-ups are straight
/// already).
Maneuver PlanManeuver(const RolloutConfig& rollout, const ManeuverConfig& config,
                      const CollisionScene& scene, const geometry::Pose2& T_map_from,
                      const geometry::Pose2& T_map_to,
                      DriveDirection direction = DriveDirection::kForward,
                      const DriftState& drift = {});

}  // namespace ariadne::control
