#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "laser_sim/LaserSimConfig.hpp"
#include "world/YamlReader.hpp"

namespace ariadne::laser_sim {

/// A scanner configuration read from YAML, or the problems found.
struct LaserSimConfigLoadResult {
    LaserSimConfig config;                 ///< defaults overridden by the file's keys
    std::vector<world::YamlError> errors;  ///< file:line:column, key and what was expected

    bool ok() const { return errors.empty(); }
    std::string ErrorText() const;
};

/// Reads a scanner file (deploy/config/scanner.yaml): a map whose keys are LaserSimConfig's
/// fields (the geometry's fields under `geometry:`), each optional (missing = default); unknown
/// keys and bad values are errors, then Validate(config) runs. Never throws.
LaserSimConfigLoadResult LoadLaserSimConfigFile(const std::filesystem::path& file);

/// The same from text; display_name stands for the file in messages.
LaserSimConfigLoadResult LoadLaserSimConfigText(const std::string& yaml,
                                                const std::string& display_name);

}  // namespace ariadne::laser_sim
