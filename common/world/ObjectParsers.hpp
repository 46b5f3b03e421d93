#pragma once

#include <filesystem>

#include "world/WorldBuilder.hpp"
#include "world/YamlReader.hpp"

namespace ariadne::world {

/// Parses one entry of `objects` (a map with exactly one kind key) and adds it to the builder.
/// Reports every problem through the reader; adds nothing and returns false when there was one.
/// Relative mesh and map paths are resolved against base_dir (the world file's folder).
bool ParseObject(YamlReader& reader, const YamlField& entry, const std::filesystem::path& base_dir,
                 WorldBuilder& builder);

}  // namespace ariadne::world
