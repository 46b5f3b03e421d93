#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "control/CollisionQuery.hpp"
#include "control/RobotSimulator.hpp"
#include "control/SimDrive.hpp"
#include "control/SimulateDrive.hpp"
#include "geometry/Pose2.hpp"
#include "world/World.hpp"

// What `ariadne-motor` and `ariadne drive` share to set up a simulated drive: pose arguments,
// a world with its collision checker, and the simulated backends. No DDS here.
namespace ariadne::components::motor {

/// "X,Y,YAW_DEG" (metres, metres, degrees) -> pose (yaw in radians); nothing when malformed.
std::optional<geometry::Pose2> ParsePose(const std::string& text);

/// CLI11 check for a pose argument, with a message naming the expected form.
CLI::Validator PoseValidator();

/// A world loaded for simulation. `query` asks the world's CollisionChecker (common/world)
/// whether the robot's true body touches an object, and shares ownership of world and checker.
struct SimWorld {
    std::shared_ptr<const world::World> world;
    control::CollisionQuery query;
};

/// The world or why not.
struct SimWorldLoad {
    std::optional<SimWorld> sim;
    std::string error;  ///< unknown name (with the available ones), or every problem of the file
};

/// Loads a world by name (deploy/worlds, $ARIADNE_WORLDS_DIR) or by file path.
SimWorldLoad LoadSimWorld(const std::string& name_or_path);

/// Why the robot cannot stand at T_world_robot in the world ("" when it can): its footprint
/// touches an object, or it lies outside every wall.
std::string CheckStartPose(const world::World& world, const geometry::Pose2& T_world_robot);

/// The simulated drive of `kind` at the start pose (world frame; the odometry frame starts
/// there), colliding with `query` (empty: an empty world).
std::unique_ptr<control::SimDrive> MakeSimDrive(control::DriveBackendKind kind,
                                                const control::RobotSimConfig& config,
                                                const geometry::Pose2& T_world_start,
                                                control::CollisionQuery query = {});

/// "(x, y, yaw deg)" for messages.
std::string PoseText(const geometry::Pose2& pose);

}  // namespace ariadne::components::motor
