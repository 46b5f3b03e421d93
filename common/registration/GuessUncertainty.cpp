#include "registration/GuessUncertainty.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::registration {

GuessBound BoundGuessError(double distance_m, double turn_rad, const OdometryDriftModel& model) {
    GuessBound b;
    b.distance_m = std::max(0.0, distance_m);
    b.turn_rad = std::max(0.0, turn_rad);
    b.yaw_rad = model.heading_drift_per_rad * b.turn_rad +
                model.heading_drift_per_m * b.distance_m +
                model.walk_sigmas * model.heading_walk_per_sqrt_m * std::sqrt(b.distance_m);
    b.translation_m = model.drift_per_m * b.distance_m + 0.5 * b.yaw_rad * b.distance_m;
    return b;
}

std::vector<std::string> Validate(const OdometryDriftModel& m) {
    std::vector<std::string> errors;
    if (!(m.drift_per_m >= 0.0) || !(m.heading_drift_per_rad >= 0.0) ||
        !(m.heading_drift_per_m >= 0.0) || !(m.heading_walk_per_sqrt_m >= 0.0)) {
        errors.push_back("odometry drift terms must be >= 0");
    }
    if (!(m.walk_sigmas >= 0.0)) errors.push_back("odometry walk_sigmas must be >= 0");
    return errors;
}

}  // namespace ariadne::registration
