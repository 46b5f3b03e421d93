#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/SliceLineDetector.hpp"
#include "scan_processing/SliceProfile.hpp"
#include "scan_processing/Surface.hpp"
#include "scan_processing/SurfaceClassifier.hpp"

namespace ariadne::scan_processing {

/// One segmented object: the returns not explained by floor, ceiling or walls that belong
/// together, and the box around them (level frame). A box of a `grounded` object reaches down
/// to the floor (z_min_m = 0): a table's box covers the floor under its whole top.
struct SegmentedObject {
    geometry::OrientedBox box;         ///< level frame, m: returns and what the scan cannot rule out
    geometry::OrientedBox observed_box;  ///< level frame, m: the returns alone (with box_margin_m)
    bool grounded = false;             ///< reaches below extend_to_floor_below_m
    int num_points = 0;                ///< returns on the object
    double observed_z_min_m = 0.0;     ///< lowest return, m
    double observed_z_max_m = 0.0;     ///< highest return, m
    double min_range_m = 0.0;          ///< nearest return from the scanner, m
    double max_range_m = 0.0;          ///< farthest return from the scanner, m
    std::vector<std::uint32_t> cells;  ///< its cells, slice-major scan index
    std::vector<int> surfaces;         ///< 'other' surfaces its returns lie on
};

/// Where the returns went.
struct SegmentationStats {
    int explained_by_surfaces = 0;  ///< on lines of floor, ceiling or wall surfaces
    int floor_band = 0;             ///< not on such lines but within the floor band
    int below_floor = 0;            ///< below the floor band (holes, steps down, noise)
    int ceiling_band = 0;           ///< within the ceiling band
    int wall_band = 0;              ///< within the band of a wall
    int far_objects = 0;            ///< objects set apart: nearest return beyond max_object_range_m
    int beyond_object_range = 0;    ///< their returns
    int residual = 0;               ///< left for clustering
    int clusters = 0;               ///< clusters of at least min_object_points, not walls
    int wall_clusters = 0;          ///< planar clusters the wall rules took for wall pieces
    int clutter_clusters = 0;       ///< smaller clusters, dropped
    int clutter_points = 0;         ///< their returns
};

/// Objects and statistics; `note` says why there are no objects when there are none.
struct SegmentationResult {
    std::vector<SegmentedObject> objects;
    std::vector<SegmentedObject> far_objects;  ///< nearest return beyond max_object_range_m
    SegmentationStats stats;
    std::string note;
};

/// What segmentation reads: the scan's cells (robot frame), the line of each cell, lines and
/// classified surfaces and walls (level frame) and T_level_robot. References must outlive the call.
struct SegmentationInput {
    const RayModel& rays;
    const Eigen::Isometry3d& T_level_robot;
    const std::vector<Eigen::Vector3f>& cell_points_robot;  ///< NaN where a cell has no return
    const std::vector<int>& cell_line;                      ///< line per cell, -1: none
    const std::vector<SliceLine>& lines;
    const std::vector<Surface>& surfaces;
    const ClassificationResult& classification;
    const ClassificationConfig& classification_config;  ///< wall rules for wall-like clusters
};

/// Marks the returns floor, ceiling and walls do not explain (growing floor and walls over the
/// grid), links neighbouring cells of the organised grid that lie on one surface (close, or no
/// depth jump between them), takes wall pieces out of clusters that hold a wall strip linked to an
/// object across a depth jump, drops planar clusters the wall rules call walls, merges grounded
/// clusters whose footprints overlap (the legs and the top of a table) and tops with the first
/// lower grounded cluster their open shadows reach (what holds them up), fits a floor-plane box
/// to each, extended up to the neighbouring rays that bound what the scan saw of the object, and
/// sets apart as far_objects those whose nearest return lies beyond max_object_range_m.
SegmentationResult SegmentObjects(const SegmentationInput& input, const SegmentationConfig& config);

}  // namespace ariadne::scan_processing
