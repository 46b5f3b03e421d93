#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/Footprint.hpp"
#include "control/MotionExecutor.hpp"
#include "control/TrackingController.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// The planner's trajectory check: the robot's controller and model simulated to the goal.
struct RolloutConfig {
    ControllerConfig controller;  ///< must equal the motor's for the prediction to hold
    RobotFootprint footprint;
    double clearance_m = 0.0;        ///< free distance required around the body, m
    double max_sweep_step_m = 0.02;  ///< no body point moves farther between two checks, m
    double max_duration_s = 300.0;   ///< not reached by then: not collision-free, s
    /// A start whose (grown) body already touches obstacles, e.g. after a collision: the drive
    /// may keep touching those, and only those, while no body point has moved farther than this
    /// and the body's penetration into each of them never deepens; then it must be clear. Any
    /// other contact, or a contact that ends and starts again, is a collision. 0: the start must
    /// touch nothing, m
    double escape_distance_m = 0.5;
    /// While the start's contacts are being left, the clearance stays as it was at the start,
    /// so their depths compare. true: once they are left, the drift grows the clearance from
    /// there on (the drift of the escape itself, at most escape_distance_m times the drift
    /// rates, is not added at once); false: the clearance jumps to what the drift so far gives,
    /// and a body that just left a contact touches it again: a robot that stopped in a door
    /// beside a jamb found by its scan backed up 0.35 m and was refused by 1 cm
    /// (office_floor seed 18, docs/mission.md).
    bool escape_drift_from_release = true;
    /// The drive runs on odometry, whose error grows along it, so the clearance does too (the
    /// body is checked grown by clearance_m + DriftState::margin_m, updated every period):
    /// scale errors and slip add drift_per_m per metre driven, and a heading error of
    /// heading_drift_per_rad per radian turned so far moves the robot sideways by that angle
    /// per metre driven afterwards (a wheel base off by 1 % turns 1 % too far or too little);
    /// the heading error also grows with the distance driven (heading_drift_per_m, and
    /// heading_walk_per_sqrt_m times its square root).
    /// 0: a perfect odometry. Unitless.
    double drift_per_m = 0.0;
    double heading_drift_per_rad = 0.0;  ///< rad of heading error per rad turned
    /// Heading error per metre driven, rad/m: wheel radii off by e_l and e_r turn the robot by
    /// (e_l - e_r) / b per metre (b the wheel base) while the odometry sees it go straight.
    double heading_drift_per_m = 0.0;
    /// Heading error from wheel slip, a random walk: this times the square root of the distance
    /// driven, rad/sqrt(m). Slip of variance k^2 d on each wheel gives sqrt(2) k / b (one sigma).
    double heading_walk_per_sqrt_m = 0.0;
    bool keep_path = false;          ///< return the pose after each control period
};

/// The odometry drift accumulated since the pose was last known (the last scan): carried from
/// one goal of a route to the next.
struct DriftState {
    double margin_m = 0.0;       ///< extra clearance the body is checked with, m
    double heading_rad = 0.0;    ///< heading error bound so far, rad
    double distance_m = 0.0;     ///< driven so far, m
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const RolloutConfig& config);

/// Where a rollout touched something.
struct RolloutHit {
    HitKind kind = HitKind::kNone;  ///< kBox, kEdge or kOutside (start not in free space)
    std::size_t index = 0;          ///< kBox: index of the scene's input box; kEdge: Edges() index
    geometry::Pose2 T_map_robot;    ///< the checked pose that touched
    double time_s = 0.0;            ///< time into the drive, s
    double distance_m = 0.0;        ///< path length driven before it, m
    bool escaping = false;          ///< the start touched it and the drive did not leave it
};

/// A rollout's verdict and measures.
struct RolloutResult {
    bool reached = false;             ///< the controller stopped at the goal within max_duration_s
    bool collision_free = false;      ///< reached, and the swept body touched nothing
    std::optional<RolloutHit> hit;    ///< the first contact (the rollout stops there)
    std::string reason;               ///< empty when collision-free; otherwise why not, for logs
    double path_length_m = 0.0;       ///< driven up to the goal or the hit, m
    double total_rotation_rad = 0.0;  ///< sum of |yaw changes|, rad
    double duration_s = 0.0;          ///< simulated drive time, s
    geometry::Pose2 T_map_final;      ///< last pose
    std::vector<geometry::Pose2> path;  ///< keep_path: the start, then one pose per period
    std::size_t start_contacts = 0;     ///< obstacles the grown body touched at the start
    DriftState drift;                   ///< at the goal (or the hit)
};

/// Simulates the drive from T_map_from to T_map_to with the tracking controller at its rate and
/// exact unicycle steps, and sweeps the footprint along it against the scene. The footprint is
/// checked (exactly, per check) at sub-steps in which no body point moves more than
/// max_sweep_step_m, grown by clearance_m + max_sweep_step_m / 2. Between two checks every body
/// point stays within max_sweep_step_m / 2 of where it was at one of them, so the continuously
/// swept body lies inside the union of the grown checks: nothing, however thin, is tunnelled
/// through, and a collision-free verdict guarantees clearance_m along the whole motion. A start
/// that touches obstacles is accepted only if the drive leaves them (escape_distance_m).
/// `direction` is the goal's (TrackingController::Step).
RolloutResult Rollout(const RolloutConfig& config, const CollisionScene& scene,
                      const geometry::Pose2& T_map_from, const geometry::Pose2& T_map_to,
                      DriveDirection direction = DriveDirection::kForward,
                      const DriftState& drift = {});

/// A goal pre-check for the MotionExecutor: unreachable when the rollout on `scene` is not
/// collision-free (the scene is shared, so the caller may swap in a newer map by a new check).
ReachabilityCheck MakeRolloutCheck(const RolloutConfig& config,
                                   std::shared_ptr<const CollisionScene> scene);

}  // namespace ariadne::control
