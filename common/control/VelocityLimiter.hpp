#pragma once

#include <string>
#include <vector>

#include "control/VelocityCommand.hpp"

namespace ariadne::control {

/// Limits of the drive. ARIADNE reaches 0.8 m/s.
struct VelocityLimits {
    double max_speed_mps = 0.8;                    ///< |v| limit, m/s
    double max_angular_speed_radps = 1.0;          ///< |omega| limit, rad/s
    double max_acceleration_mps2 = 0.5;            ///< |dv/dt| limit, m/s^2
    double max_angular_acceleration_radps2 = 1.5;  ///< |domega/dt| limit, rad/s^2
};

/// Empty when every limit is positive and finite; otherwise one message per bad field.
std::vector<std::string> Validate(const VelocityLimits& limits);

/// Which limits shaped a command. Speed and turn-rate limits always hold; an acceleration limit
/// is broken (flagged) only where no command on the path satisfies it, see LimitAlongPath.
struct LimitFlags {
    bool speed_limited = false;          ///< |v| hit max_speed_mps
    bool turn_limited = false;           ///< |omega| hit max_angular_speed_radps
    bool acceleration_limited = false;   ///< an acceleration limit changed the command
    bool acceleration_exceeded = false;  ///< an acceleration limit could not be met
};

/// A limited command and how it was limited.
struct LimitedCommand {
    VelocityCommand command;
    double scale = 1.0;  ///< s in (v, omega) = s (u, u c); 1 when nothing limited the command
    LimitFlags flags;
};

/// Limits the command (u, u c) of a path-following law by scaling u only, so that the curvature
/// c and hence the path are kept: (v, omega) = s (u, u c) with s >= 0. Priority: the speed and
/// turn-rate limits hold always; then |v - v_prev| <= a dt; then |omega - omega_prev| <= alpha dt.
/// A limit that cannot be met together with the higher ones is met as closely as possible and
/// flagged. previous is the last command sent, dt_s the control period. Requires u_mps > 0.
LimitedCommand LimitAlongPath(const VelocityLimits& limits, double u_mps, double curvature_1pm,
                              const VelocityCommand& previous, double dt_s);

/// Limits a turn in place (v = 0) to the turn-rate and angular acceleration limits.
LimitedCommand LimitRotation(const VelocityLimits& limits, double omega_radps,
                             const VelocityCommand& previous, double dt_s);

}  // namespace ariadne::control
