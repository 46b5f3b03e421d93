#include "control/SimPacer.hpp"

#include <cmath>

namespace ariadne::control {

std::vector<std::string> ValidateTimeScale(double time_scale) {
    if (std::isfinite(time_scale) && time_scale >= 0.0) return {};
    return {"time_scale must be finite and >= 0 (0 = as fast as possible), got " +
            std::to_string(time_scale)};
}

}  // namespace ariadne::control
