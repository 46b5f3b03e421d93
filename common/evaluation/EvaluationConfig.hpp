#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geometry/Scan3D.hpp"
#include "world/World.hpp"

namespace ariadne::evaluation {

/// How the area coverage is measured (docs/algorithms.md, "Evaluation").
struct AreaConfig {
    /// Seed of the reachable free space, world frame, m; NaN = the world's robot start.
    double seed_x_m = std::numeric_limits<double>::quiet_NaN();
    double seed_y_m = std::numeric_limits<double>::quiet_NaN();  ///< see seed_x_m
    double mesh_thickness_m = 0.01;  ///< width given to mesh triangles' cross-sections, m
};

/// How the surface coverage is measured: dense samples of the world's surfaces, the visibility
/// of each from viewpoints in the reachable free space, and its distance to the registered cloud.
struct SurfaceConfig {
    double sample_spacing_m = 0.05;    ///< one sample per spacing^2 of surface (5 x 5 cm), m
    std::uint64_t seed = 1;            ///< same seed, same samples
    double viewpoint_spacing_m = 0.5;  ///< grid of viewpoints over the reachable free space, m
    /// A viewpoint is kept when a square of this half side around it, from the floor up to the
    /// scanner, touches no obstacle (the robot's half width: where the scanner can be), m.
    double viewpoint_clearance_m = 0.3;
    /// Height of the scanner's optical centre above the floor, m (mount 0.80 + offset 0.05).
    double scanner_height_m = 0.85;
    double max_range_m = geometry::ScannerGeometry{}.max_range_m;          ///< visibility range, m
    double min_elevation_deg = geometry::ScannerGeometry{}.pitch_min_deg;  ///< lowest ray, deg
    double max_elevation_deg = geometry::ScannerGeometry{}.pitch_max_deg;  ///< highest ray, deg
    double occlusion_tolerance_m = 0.01;  ///< a hit this close before the sample does not occlude
    /// Rays cast per sample at most, to the nearest viewpoints that have it in view (range, face
    /// side, elevation); a sample none of them sees counts as hidden.
    int max_rays_per_sample = 256;
    double covered_distance_m = 0.05;  ///< a sample is covered within this of a point, m
    int threads = 0;                   ///< ray-casting threads, 0 = all hardware threads
};

/// How the true trajectory is checked for collisions.
struct CollisionConfig {
    world::RobotBody body;               ///< 0.8 x 0.6 m, 0.9 m high
    double max_step_m = 0.02;            ///< interpolation step between trajectory samples, m
    double max_step_rad = 0.0174532925;  ///< interpolation step in heading (1 deg), rad
};

/// Everything `ariadne evaluate` and the end of `ariadne explore` measure.
struct EvaluationConfig {
    AreaConfig area;
    SurfaceConfig surface;
    CollisionConfig collision;
};

/// Checks a configuration; one message per violated constraint (empty when valid).
std::vector<std::string> Validate(const EvaluationConfig& config);

}  // namespace ariadne::evaluation
