#pragma once

#include <string>

#include "geometry/Pose2.hpp"
#include "idl/AriadneCommon.h"

namespace ariadne::conversions {

/// Sim time in seconds <-> idl::SimTime (one float64: exact both ways).
idl::SimTime ToIdlTime(double stamp_s);
double FromIdlTime(const idl::SimTime& stamp);

/// geometry::Pose2 <-> idl::Pose2D (same fields, same units: exact both ways).
idl::Pose2D ToIdl(const geometry::Pose2& pose);
geometry::Pose2 FromIdl(const idl::Pose2D& pose);

/// "" when every field of the pose is finite, else "<field> is not finite".
std::string CheckFinite(const idl::Pose2D& pose, const std::string& field);

/// "" when the stamp is finite and >= 0, else the reason.
std::string CheckStamp(const idl::SimTime& stamp, const std::string& field);

}  // namespace ariadne::conversions
