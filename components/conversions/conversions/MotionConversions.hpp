#pragma once

#include "dds/Decoded.hpp"
#include "idl/AriadneMotion.h"

namespace ariadne::conversions {

/// Whole-message checks for the motor's topics; the value is the sample itself.
/// Odometry: finite poses, velocities and covariance, stamp >= 0.
dds::Decoded<idl::Odometry> Validated(const idl::Odometry& odometry);
/// MotionGoal: id != 0, finite target and waypoints, 0 < max_speed_mps <= kMaxSpeedMps.
dds::Decoded<idl::MotionGoal> Validated(const idl::MotionGoal& goal);
/// MotionStatus: known state, finite pose, distance >= 0.
dds::Decoded<idl::MotionStatus> Validated(const idl::MotionStatus& status);
/// Stop: always accepted (a malformed Stop still stops the robot: safety before validation).
dds::Decoded<idl::Stop> Validated(const idl::Stop& stop);
/// GroundTruthPose: finite pose, stamp >= 0.
dds::Decoded<idl::GroundTruthPose> Validated(const idl::GroundTruthPose& pose);

/// The robot's top speed (HELPERS.md: up to 0.8 m/s).
inline constexpr double kMaxSpeedMps = 0.8;

}  // namespace ariadne::conversions
