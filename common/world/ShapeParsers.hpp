#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "world/WorldBuilder.hpp"
#include "world/YamlReader.hpp"

namespace ariadne::world {

/// The optional `name` and `reflectance` (0..1) of an object body; nullopt after an error.
std::optional<ObjectInfo> ParseInfo(YamlReader& r, const YamlField& body);

/// A required finite number under `key`.
std::optional<double> RequiredNumber(YamlReader& r, const YamlField& map, std::string_view key,
                                     std::string_view expected);
/// A required number > 0 under `key`.
std::optional<double> RequiredPositive(YamlReader& r, const YamlField& map, std::string_view key,
                                       std::string_view unit);
/// A required sequence of n numbers under `key`.
std::optional<std::vector<double>> RequiredNumbers(YamlReader& r, const YamlField& map,
                                                   std::string_view key, std::size_t n,
                                                   std::string_view expected);

/// Parsers of the solid kinds of world-format.md; each reports its problems through the reader
/// and adds the object to the builder only when there were none.
bool ParseWalls(YamlReader& r, const YamlField& body, WorldBuilder& builder);
bool ParseBox(YamlReader& r, const YamlField& body, WorldBuilder& builder);
bool ParseCylinder(YamlReader& r, const YamlField& body, WorldBuilder& builder);
bool ParsePrism(YamlReader& r, const YamlField& body, WorldBuilder& builder);
bool ParseTable(YamlReader& r, const YamlField& body, WorldBuilder& builder);

}  // namespace ariadne::world
