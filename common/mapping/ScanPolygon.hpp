#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// The labelled polygon of one slice of one scan (the paper's figure 3), map frame.
struct ScanPolygonResult {
    geometry::LabeledPolygon polygon;  ///< outer ring CCW, no holes; empty when !valid
    std::vector<int> edge_line;    ///< per outer edge: the line a seen edge lies on, -1 if unseen
    bool valid = false;            ///< a simple polygon of at least config.min_area_m2
    std::string reason;            ///< why the polygon is empty (when !valid)
    std::size_t lines_in = 0;      ///< lines given
    std::size_t lines_near = 0;    ///< dropped: passing within min_line_distance_m of the scanner
    std::size_t lines_radial = 0;  ///< seen edge-on (along a ray): only their nearest point kept
    std::size_t lines_hidden = 0;  ///< wholly occluded by nearer lines or outside the fan
    double area_m2 = 0.0;
    double seen_length_m = 0.0;
    double unseen_length_m = 0.0;
};

/// Builds the polygon of a scan's slice from its lines (section "Polygon construction" of
/// docs/algorithms.md). Seen from the viewpoint, every bearing is bounded by the nearest line
/// covering it (the lower envelope: overlapping lines are cut where the nearer one hides the
/// farther one; lines crossing each other are cut at the crossing); the visible pieces, sorted by
/// bearing, are joined by unseen edges; a line of length 0 becomes a vertex; for a fan narrower
/// than a full circle the scanner itself closes the polygon with two unseen edges. The result is
/// star-shaped around the scanner and hence simple, whatever the input.
ScanPolygonResult BuildScanPolygon(const std::vector<DetectedLine>& lines,
                                   const SliceViewpoint& viewpoint, const PolygonConfig& config);

}  // namespace ariadne::mapping
