#pragma once

// Internal to the GeoJSON reader: typed access to nlohmann::json values that reports the first
// problem with its JSON pointer (RFC 6901) by throwing GeoJsonError; ReadGeoJson turns it into
// data at its boundary.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/Polygon2.hpp"

namespace ariadne::mapping::geojson {

/// The first problem found in a document and where.
struct GeoJsonError {
    std::string pointer;
    std::string message;
};

[[noreturn]] void Fail(const std::string& pointer, const std::string& message);

/// The member `key` of the object at `pointer`.
const nlohmann::json& Member(const nlohmann::json& object, const std::string& pointer,
                             const char* key);
/// A finite number.
double Number(const nlohmann::json& j, const std::string& pointer);
/// A non-negative integer.
std::size_t Index(const nlohmann::json& j, const std::string& pointer);
/// A string.
std::string String(const nlohmann::json& j, const std::string& pointer);
/// An array.
const nlohmann::json& Array(const nlohmann::json& j, const std::string& pointer);
/// Requires object[key] to be the string `value`.
void Expect(const nlohmann::json& object, const std::string& pointer, const char* key,
            const char* value);
/// "seen" or "unseen".
geometry::EdgeLabel Label(const nlohmann::json& j, const std::string& pointer);
/// A position [x, y] in metres.
Eigen::Vector2d Position(const nlohmann::json& j, const std::string& pointer);

}  // namespace ariadne::mapping::geojson
