#pragma once

#include <string>
#include <vector>

namespace ariadne::mission {

/// Stops on the way where the odometry drift alone blocks a leg (ManeuverCheck).
struct StopOverConfig {
    bool enabled = true;
    double step_m = 0.25;          ///< how near the search comes to the farthest free stop, m
    double min_first_leg_m = 0.5;  ///< a stop nearer than this to the leg's start is no use, m
    /// Also stop at a route leg's start when the drift gathered on the way there alone blocks
    /// the leg (at least min_first_leg_m driven since the scan).
    bool before_a_leg = true;
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const StopOverConfig& config);

}  // namespace ariadne::mission
