#pragma once

#include <cstdint>

namespace ariadne::control {

/// Which way the robot drives to a goal. kReverse runs Indiveri's law on the mirrored robot
/// (heading + pi, the goal's too) and backs up along its path (TrackingController::Step).
enum class DriveDirection : std::uint8_t { kForward, kReverse };

/// "forward" or "reverse".
constexpr const char* ToString(DriveDirection d) {
    return d == DriveDirection::kReverse ? "reverse" : "forward";
}

/// A velocity command or measurement of the differential drive in the robot frame:
/// forward speed along the robot's x axis and yaw rate about +z.
struct VelocityCommand {
    double v_mps = 0.0;        ///< forward speed, m/s (< 0 only on goals driven in reverse)
    double omega_radps = 0.0;  ///< yaw rate, rad/s, counter-clockwise positive
};

}  // namespace ariadne::control
