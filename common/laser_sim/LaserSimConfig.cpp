#include "laser_sim/LaserSimConfig.hpp"

#include <cmath>

namespace ariadne::laser_sim {

std::vector<std::string> Validate(const LaserSimConfig& c) {
    std::vector<std::string> errors = geometry::Validate(c.geometry);
    const auto check = [&](bool ok, const char* message) {
        if (!ok) errors.emplace_back(message);
    };
    check(std::isfinite(c.range_noise_sigma_m) && c.range_noise_sigma_m >= 0.0,
          "range_noise_sigma_m must be >= 0");
    check(std::isfinite(c.reflectance_noise_sigma) && c.reflectance_noise_sigma >= 0.0,
          "reflectance_noise_sigma must be >= 0");
    check(std::isfinite(c.reflectance_half_range_m) && c.reflectance_half_range_m > 0.0,
          "reflectance_half_range_m must be positive");
    check(std::isfinite(c.slice_time_1deg_s) && c.slice_time_1deg_s > 0.0,
          "slice_time_1deg_s must be positive");
    check(std::isfinite(c.scan_overhead_s) && c.scan_overhead_s >= 0.0,
          "scan_overhead_s must be >= 0");
    check(c.threads >= 0, "threads must be >= 0 (0 = all hardware threads)");
    return errors;
}

double SliceTimeS(const LaserSimConfig& c) {
    const double rays_per_deg = (c.geometry.points_per_slice - 1) / c.geometry.fan_deg;
    return c.slice_time_1deg_s * rays_per_deg;
}

double AcquisitionTimeS(const LaserSimConfig& c) {
    return c.geometry.slices * SliceTimeS(c) + c.scan_overhead_s;
}

}  // namespace ariadne::laser_sim
