#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ariadne::world {

/// Folders searched for worlds by name, in order: every folder of $ARIADNE_WORLDS_DIR
/// (':'-separated), the source tree's deploy/worlds (compiled in), and
/// <folder of the running executable>/../share/ariadne/worlds. Folders that do not exist are left
/// out.
std::vector<std::filesystem::path> DefaultWorldDirs();

/// Where a world file is, or why it cannot be found.
struct WorldLocation {
    std::filesystem::path file;  ///< the world's YAML file (empty on error)
    std::string error;           ///< empty on success

    bool ok() const { return error.empty(); }
};

/// Resolves a world given by name (castle_hall -> <dir>/castle_hall.yaml, first folder that has
/// it) or by path (anything with a '/' or ending in .yaml / .yml). An unknown name gives an
/// error listing the available worlds and the folders searched.
WorldLocation FindWorld(const std::string& name_or_path,
                        const std::vector<std::filesystem::path>& dirs = DefaultWorldDirs());

/// Names of the worlds (*.yaml stems) in the folders, sorted, without duplicates.
std::vector<std::string> ListWorlds(
    const std::vector<std::filesystem::path>& dirs = DefaultWorldDirs());

}  // namespace ariadne::world
