#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Pose2.hpp"
#include "world/World.hpp"
#include "world/YamlReader.hpp"

namespace ariadne::world {

/// The world of a file, or every problem found in it.
struct WorldLoadResult {
    std::optional<World> world;     ///< set exactly when errors is empty
    std::vector<YamlError> errors;  ///< each names file:line:column, the key path and the fix

    bool ok() const { return world.has_value(); }
    /// All errors, one "file:line:column: key: message" per line.
    std::string ErrorText() const;
};

/// Loads a world file (world-format.md, version ariadne-world/1). Refuses anything the
/// contract refuses, with one message per problem; never throws.
WorldLoadResult LoadWorldFile(const std::filesystem::path& file);

/// Loads a world from YAML text; relative mesh and map paths are resolved against base_dir;
/// display_name stands for the file in messages.
WorldLoadResult LoadWorldText(const std::string& yaml, const std::filesystem::path& base_dir,
                              const std::string& display_name);

/// Why a robot start pose is unusable (empty when usable): the robot's footprint
/// (RobotFootprint) intersects an object, or the position lies outside every enclosure of the
/// world's walls and occupancy maps (checked only when the world has enclosures).
std::vector<std::string> CheckRobotStart(const World& world, const geometry::Pose2& T_world_robot);

}  // namespace ariadne::world
