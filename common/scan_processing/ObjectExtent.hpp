#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "scan_processing/ObjectSegmenter.hpp"

namespace ariadne::scan_processing {

/// Unobserved space behind a top whose shadow the cap cut off: along the ray over the top
/// cell, or along a ray beside it in the same slice (which passes that cell at its own height
/// and says nothing about the top's height band further on), from the cell's range on to where
/// the ray over the top comes down to its height or hits something (uncapped), xy, m.
struct OpenShadow {
    Eigen::Vector2d from, to;
    double z_m = 0.0;  ///< height of the top cell it starts at, m
};

/// Steps of SegmentObjects after linking (level frame, m). Exposed for tests.
struct Cluster {
    int label = -1;                           ///< union-find root cell
    std::vector<std::uint32_t> cells;         ///< its cells, slice-major scan index
    double z_min_m = 0.0, z_max_m = 0.0;      ///< of its returns
    double min_range_m = 0.0;                 ///< nearest return
    double max_range_m = 0.0;                 ///< farthest return
    bool grounded = false;                    ///< z_min below extend_to_floor_below_m
    std::vector<Eigen::Vector2d> returns_xy;  ///< its returns, xy
    std::vector<Eigen::Vector2d> footprint;   ///< extension points bounding what was not seen, xy
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> shadows;  ///< extensions behind tops
    std::vector<OpenShadow> open_shadows;    ///< shadows longer than max_shadow_extension_m
    double z_top_m = 0.0, z_bottom_m = 0.0;  ///< z range including the neighbouring rays
};

/// Gathers the union-find components into clusters; components smaller than min_object_points
/// are counted as clutter. `parent` is the union-find array over cells (-1: not residual).
std::vector<Cluster> CollectClusters(std::vector<int>& parent,
                                     const std::vector<Eigen::Vector3d>& level_points,
                                     const SegmentationInput& input,
                                     const SegmentationConfig& config, SegmentationStats& stats);

/// Extends every cluster to what the scan cannot rule out: at each boundary cell the true edge
/// lies somewhere before the neighbouring ray, so the point where that ray passes at the cell's
/// range joins the footprint and the z range; behind a top seen from above, the neighbouring
/// ray passes over the object and comes down to the top's height only further away, so the
/// top may extend up to there (capped at max_shadow_extension_m) unobserved.
void ExtendIntoUnobserved(std::vector<Cluster>& clusters, std::vector<int>& parent,
                          const std::vector<Eigen::Vector3d>& level_points,
                          const SegmentationInput& input, const SegmentationConfig& config);

/// Merges grounded clusters whose footprints (returns and shadow extensions, rasterised at
/// footprint_cell_m) share a cell; joins each top with an open shadow to the first grounded
/// cluster lying wholly below the top that each open shadow reaches (what holds a top up stands
/// under it); fits one box to each merged object.
std::vector<SegmentedObject> MergeAndFitBoxes(const std::vector<Cluster>& clusters,
                                              const SegmentationInput& input,
                                              const SegmentationConfig& config);

}  // namespace ariadne::scan_processing
