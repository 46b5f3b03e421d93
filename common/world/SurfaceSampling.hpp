#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "world/World.hpp"

namespace ariadne::world {

/// How densely to sample the world's surfaces.
struct SurfaceSamplingConfig {
    double spacing_m = 0.05;  ///< mean distance between samples: 1 / spacing^2 per m^2
    std::uint64_t seed = 1;   ///< same seed, same samples
    bool drop_hidden = true;  ///< drop samples on faces covered by another solid or the floor
    double floor_margin_m =
        0.0;  ///< floor and ceiling are sampled over the objects' extent plus this
    std::size_t max_samples = 50'000'000;  ///< refuse to produce more (error instead)
};

/// Checks a configuration; one message per violated constraint.
std::vector<std::string> Validate(const SurfaceSamplingConfig& config);

/// Points on the world's surfaces, world frame, m: uniform random points (area-proportional,
/// seeded) on every triangle and on the floor and ceiling planes over the objects' extent.
struct SurfaceSamples {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;    ///< unit, out of the solid (floor +z, ceiling -z;
                                             ///< for meshes as the file orients its triangles)
    std::vector<std::int32_t> object_index;  ///< into World::objects
    std::string error;                       ///< set (and no samples) when max_samples is exceeded

    std::size_t size() const { return points.size(); }
};

/// Samples every surface. With drop_hidden, a sample is dropped when the point 1 um in front of
/// it lies inside another solid, below the floor or above the ceiling (faces where two pieces
/// touch, the bottoms of things standing on the floor, leg ends under table tops); mesh
/// triangles count as two-sided (dropped only when hidden on both sides). Faces that are
/// exposed but face away from the reachable space (the outside of outer walls) are kept:
/// restrict with a visibility test (laser_sim::RayCaster) where that matters.
SurfaceSamples SampleSurfaces(const World& world, const SurfaceSamplingConfig& config = {});

}  // namespace ariadne::world
