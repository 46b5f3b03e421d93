#pragma once

#include <optional>
#include <string>

#include "geometry/Pose2.hpp"

namespace ariadne::cli {

/// Parses "X,Y,YAW_DEG" (metres, metres, degrees; finite numbers, nothing else) into a pose with
/// yaw in radians. nullopt when the text is not of that form.
std::optional<geometry::Pose2> ParsePoseArgument(const std::string& text);

/// What ParsePoseArgument expects, for error messages: "X,Y,YAW_DEG (m, m, deg), e.g. 1.2,1.5,90".
inline constexpr const char* kPoseArgumentForm = "X,Y,YAW_DEG (m, m, deg), e.g. 1.2,1.5,90";

}  // namespace ariadne::cli
