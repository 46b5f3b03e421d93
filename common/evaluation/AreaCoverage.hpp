#pragma once

#include <string>
#include <vector>

#include "evaluation/EvaluationConfig.hpp"
#include "geometry/Polygon2.hpp"
#include "mapping/LabeledMap.hpp"
#include "world/World.hpp"

namespace ariadne::evaluation {

/// The map of one slice against the world's true free space in that slice's band, world frame
/// (= map frame), m^2. The true free space F is the cut of the world's obstacles with the band
/// height +- half thickness (world::ComputeFreeSpace); F_reach is its connected component that
/// contains the start; O is the obstacles' cross-section. With M the map's free polygons:
///   coverage = |M ∩ F_reach| / |F_reach|,   false free = |M ∩ O|,   share = |M ∩ O| / |M|.
struct AreaCoverageResult {
    double height_m = 0.0;            ///< the slice's centre height, m
    double half_thickness_m = 0.0;    ///< half the band's thickness, m
    double true_free_m2 = 0.0;        ///< |F_reach|
    double map_m2 = 0.0;              ///< |M|
    double covered_m2 = 0.0;          ///< |M ∩ F_reach|
    double false_free_m2 = 0.0;       ///< |M ∩ O|: map inside walls and objects
    double map_unreachable_m2 = 0.0;  ///< |M| - |M ∩ F_reach| - |M ∩ O|: free but not reachable
    double coverage = 0.0;            ///< covered / true free, 0..1
    double false_free_share = 0.0;    ///< false free / map (0 for an empty map)
    /// F_reach itself (outer rings CCW, holes CW), for the surface evaluation's viewpoints.
    std::vector<geometry::LabeledPolygon> reachable_free;
    std::string error;  ///< set when the true free space cannot be cut (e.g. start in an obstacle)

    bool ok() const { return error.empty(); }
};

/// Area coverage of one slice map (exact polygon clipping with Clipper on a 0.1 mm grid).
AreaCoverageResult EvaluateAreaCoverage(const world::World& world, const mapping::SliceMap& map,
                                        const AreaConfig& config = {});

/// Area of the intersection of two polygon sets (each even-odd over its rings), m^2.
double IntersectionArea(const std::vector<geometry::LabeledPolygon>& a,
                        const std::vector<geometry::LabeledPolygon>& b);

}  // namespace ariadne::evaluation
