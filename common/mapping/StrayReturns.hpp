#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// Returns of a slice that a scan's polygon claims as free space (section "Stray returns" of
/// docs/algorithms.md): the unseen edges join the lines found, but a return that formed no line
/// and no cluster (a door jamb seen edge-on, a pillar's single return, a leg) may lie between the
/// scanner and such an edge. The polygon must not contain it.
struct StrayReturnsResult {
    /// The nearest stray return of every bearing bin (point_shadow_half_angle_rad wide), as a
    /// short line across its ray: one beam's footprint, two point_shadow_half_angle_rad wide,
    /// map frame. Given to BuildScanPolygon with the slice's lines, it bounds the polygon there.
    std::vector<DetectedLine> footprints;
    std::size_t inside = 0;   ///< returns deeper than stray_return_depth_m inside the polygon
    double max_depth_m = 0.0;  ///< the deepest of them: distance to the boundary's supporting line
};

/// Finds the returns of `slice` lying inside `ring_map` (a scan polygon's outer ring, map frame,
/// star-shaped around slice.viewpoint as BuildScanPolygon makes it) by more than
/// config.stray_return_depth_m from the boundary at their bearing. Cost: O(edges log edges +
/// returns). Returns nothing when stray_return_depth_m is 0.
StrayReturnsResult FindStrayReturns(const Slice2D& slice, const geometry::LabeledRing& ring_map,
                                    const PolygonConfig& config);

}  // namespace ariadne::mapping
