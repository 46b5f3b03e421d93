#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "evaluation/EvaluationConfig.hpp"
#include "geometry/Polygon2.hpp"
#include "laser_sim/RayCaster.hpp"
#include "world/CollisionChecker.hpp"
#include "world/SurfaceSampling.hpp"
#include "world/World.hpp"

namespace ariadne::evaluation {

/// The registered cloud against a dense sample S of the world's surfaces, world frame. A sample
/// is visible when some viewpoint sees it (VisibleSamples); covered when it is visible and a
/// registered point lies within covered_distance_m. coverage = |covered| / |visible|; the
/// areas are the counts times sample_spacing^2 (the samples are area-proportional).
struct SurfaceCoverageResult {
    std::size_t samples = 0;          ///< |S| (surfaces hidden inside solids dropped)
    std::size_t visible_samples = 0;  ///< seen from some viewpoint
    std::size_t covered_samples = 0;  ///< visible and within covered_distance_m of the cloud
    std::size_t viewpoints = 0;       ///< viewpoints placed in the reachable free space
    std::size_t cloud_points = 0;     ///< registered points searched
    double sample_spacing_m = 0.0;
    double visible_m2 = 0.0;  ///< visible_samples * spacing^2
    double covered_m2 = 0.0;  ///< covered_samples * spacing^2
    double coverage = 0.0;    ///< covered / visible, 0..1 (0 when nothing is visible)
    std::string error;        ///< e.g. Embree could not start, too many samples, no viewpoint

    bool ok() const { return error.empty(); }
};

/// Viewpoints of the scanner, world frame, m: the points of a grid (spacing viewpoint_spacing_m,
/// cell centres of the free polygons' bounding box) inside the free polygons where a square of
/// half side viewpoint_clearance_m from the floor up to the scanner touches no obstacle, at
/// height scanner_height_m.
std::vector<Eigen::Vector3d> PlaceViewpoints(const world::CollisionChecker& checker,
                                             const std::vector<geometry::LabeledPolygon>& free,
                                             const SurfaceConfig& config);

/// 1 for each sample that some viewpoint sees: within max_range_m, in front of the sample's
/// face (either side for mesh objects, whose orientation is the file's), inside the scanner's
/// elevation range [min_elevation_deg, max_elevation_deg], and with nothing hit on the ray
/// before distance - occlusion_tolerance_m. Viewpoints (all at one height, as PlaceViewpoints
/// makes them) are tried nearest first from the horizontal distance the elevation range allows;
/// after max_rays_per_sample blocked rays the sample counts as hidden.
std::vector<std::uint8_t> VisibleSamples(const world::World& world,
                                         const laser_sim::RayCaster& caster,
                                         const world::SurfaceSamples& samples,
                                         const std::vector<Eigen::Vector3d>& viewpoints,
                                         const SurfaceConfig& config);

/// Surface coverage of a registered cloud (world frame, m) seen from the reachable free space.
SurfaceCoverageResult EvaluateSurfaceCoverage(const world::World& world,
                                              const std::vector<geometry::LabeledPolygon>& free,
                                              const std::vector<Eigen::Vector3d>& cloud_world,
                                              const SurfaceConfig& config = {});

}  // namespace ariadne::evaluation
