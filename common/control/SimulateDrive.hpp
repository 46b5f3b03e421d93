#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/CollisionQuery.hpp"
#include "control/GoalStatus.hpp"
#include "control/MotionExecutor.hpp"
#include "control/RobotSimulator.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// Which simulated drive: `sim` (odometry with the configured errors) or `ideal` (exact motion,
/// perfect odometry).
enum class DriveBackendKind { kSim, kIdeal };

/// Parses "sim" / "ideal"; nothing for anything else.
std::optional<DriveBackendKind> ParseDriveBackendKind(std::string_view name);
const char* ToString(DriveBackendKind kind);

/// One simulated drive, as `ariadne drive` runs it.
struct DriveSimConfig {
    DriveBackendKind backend = DriveBackendKind::kSim;
    ExecutorConfig executor;
    RobotSimConfig robot;
    double max_sim_time_s =
        900.0;  ///< hard stop of the simulation (the goal's time bound ends it first), s
    bool keep_path = false;  ///< record the true pose after every control period
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const DriveSimConfig& config);

/// Outcome of one simulated drive. Poses in the world frame (= map = odom at the start).
struct DriveResult {
    DriveBackendKind backend = DriveBackendKind::kSim;
    bool reached = false;     ///< the goal succeeded (by the robot's own odometry)
    GoalStatus final_status;  ///< last transition of the goal
    geometry::Pose2 from, to;
    geometry::Pose2 T_world_robot_final;     ///< ground truth at the end
    geometry::Pose2 T_odom_robot_final;      ///< what the robot believes at the end
    double position_error_m = 0.0;           ///< true final position to goal, m
    double yaw_error_rad = 0.0;              ///< true final heading minus goal heading, (-pi, pi]
    double odometry_position_error_m = 0.0;  ///< odometry minus truth at the end, m
    double odometry_yaw_error_rad = 0.0;     ///< odometry minus truth at the end, rad
    double path_length_m = 0.0;              ///< true distance driven, m
    double rotation_rad = 0.0;               ///< true absolute rotation, rad
    double duration_s = 0.0;                 ///< simulated time from goal to its end, s
    std::vector<CollisionEvent> collisions;
    std::vector<geometry::Pose2> true_path;  ///< keep_path: start, then one pose per period
    std::vector<std::string> errors;         ///< invalid configuration: nothing was simulated
};

/// Simulates one drive from `from` to `to` through the same DriveLoop the motor component runs,
/// at the executor's control rate, as fast as the CPU allows. `query` is the world's collision
/// test of the true body (none: an empty world).
DriveResult SimulateDrive(const DriveSimConfig& config, const geometry::Pose2& from,
                          const geometry::Pose2& to, const CollisionQuery& query = {});

/// The result as JSON (angles in degrees, lengths in metres): reached, status, final errors,
/// path length, rotation, duration, collisions with object names.
nlohmann::json ToJson(const DriveResult& result);

}  // namespace ariadne::control
