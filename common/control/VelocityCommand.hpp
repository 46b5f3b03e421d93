#pragma once

namespace ariadne::control {

/// A velocity command or measurement of the differential drive in the robot frame:
/// forward speed along the robot's x axis and yaw rate about +z.
struct VelocityCommand {
    double v_mps = 0.0;        ///< forward speed, m/s (the controller never commands v < 0)
    double omega_radps = 0.0;  ///< yaw rate, rad/s, counter-clockwise positive
};

}  // namespace ariadne::control
