#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/Scan3D.hpp"

namespace ariadne::laser_sim {

/// The simulated scanner: its geometry (fan, pitch range, mount, range limits) and the
/// measurement model (docs/algorithms.md, "World and scanner simulation").
struct LaserSimConfig {
    geometry::ScannerGeometry geometry;      ///< paper defaults: 181 x 256 rays over 180 x 120 deg
    double range_noise_sigma_m = 0.01;       ///< Gaussian range noise, m (SICK LMS: ~1 cm)
    double reflectance_noise_sigma = 0.02;   ///< Gaussian noise on the reflectance (0..1 scale)
    double reflectance_half_range_m = 15.0;  ///< range at which the distance fall-off halves it, m
    double slice_time_1deg_s = 0.013;        ///< one slice at 1 deg resolution (181 points over 180
                                             ///< deg); 0.5 deg takes twice, 0.25 deg four times, s
    double scan_overhead_s = 0.072;          ///< per scan (servo sweep back, sync), s: 181 x 256
                                     ///< then takes 256 * 0.013 + 0.072 = 3.4 s (the paper's)
    std::uint64_t seed = 1;  ///< noise seed: same seed, sequence, pose -> same scan
    int threads = 1;         ///< ray-casting threads; 1 = single core, 0 = all
};

/// Checks a configuration (the geometry included); one message per violated constraint.
std::vector<std::string> Validate(const LaserSimConfig& config);

/// Time one slice takes, s: slice_time_1deg_s times the number of rays per degree of fan.
double SliceTimeS(const LaserSimConfig& config);

/// Time a whole scan takes, s: slices * SliceTimeS + scan_overhead_s.
double AcquisitionTimeS(const LaserSimConfig& config);

}  // namespace ariadne::laser_sim
