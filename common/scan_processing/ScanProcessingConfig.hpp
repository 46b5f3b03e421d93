#pragma once

#include <limits>
#include <string>
#include <vector>

namespace ariadne::scan_processing {

/// Per-slice line detection (adaptive breakpoints + split-and-merge on the ordered profile).
struct LineDetectionConfig {
    double range_noise_m = 0.01;             ///< 1-sigma range noise of the scanner, m
    double breakpoint_incidence_deg = 10.0;  ///< lambda of the adaptive breakpoint detector, deg
    int max_missing_rays = 2;                ///< more invalid rays in a row break a line
    double split_distance_m = 0.04;          ///< split threshold at zero range, m
    double split_distance_per_m = 0.004;     ///< growth of the split threshold with range, m/m
    int min_points = 5;                      ///< lines need at least this many points
    double min_length_m = 0.10;              ///< lines need at least this length, m
};

/// Merging the lines of neighbouring slices into planar surfaces.
struct SurfaceMergeConfig {
    double plane_rms_m = 0.02;              ///< max RMS of the merged plane fit at zero range, m
    double plane_rms_per_m = 0.002;         ///< growth of that bound with range, m/m
    double endpoint_distance_factor = 3.0;  ///< a line's endpoints may lie this many RMS bounds off
    double adjacency_m = 0.10;  ///< base gap allowed between lines of neighbouring slices, m
    double adjacency_spacing_factor =
        2.5;                           ///< plus this many expected slice spacings on the surface
    double min_incidence_deg = 3.0;    ///< grazing angle below which the spacing stops growing
    int max_slice_gap = 2;             ///< a surface stays open this many slices without a line
    int min_ray_overlap = 2;           ///< lines of neighbouring slices share this many rays
    double max_line_angle_deg = 15.0;  ///< and are this close to parallel, deg
    int min_lines = 2;                 ///< surfaces of fewer lines are dissolved
};

/// Estimating the floor plane and levelling the scan onto it (floor z = 0, z along its normal).
struct LevellingConfig {
    bool enabled = true;                   ///< false: the robot frame is used as it is
    double max_tilt_deg = 10.0;            ///< floor candidates tilt at most this much, deg
    double search_band_m = 0.5;            ///< floor candidates lie within +- this of z = 0, m
    int min_points = 200;                  ///< support the floor needs before it is used
    double consistency_angle_deg = 2.0;    ///< other floor pieces agree within this angle, deg
    double consistency_distance_m = 0.05;  ///< and within this height, m
};

/// Telling floor, ceiling and walls apart from the rest (level frame).
struct ClassificationConfig {
    double horizontal_tolerance_deg =
        10.0;  ///< normals this close to z are horizontal surfaces, deg
    double vertical_tolerance_deg =
        10.0;                           ///< normals this close to the floor plane are vertical, deg
    double floor_max_abs_z_m = 0.08;    ///< floor surfaces lie within +- this of z = 0, m
    double ceiling_min_z_m = 1.9;       ///< downward-facing surfaces above this are ceiling, m
    double coplanar_angle_deg = 5.0;    ///< vertical surfaces this parallel ...
    double coplanar_distance_m = 0.08;  ///< ... and this close form one wall candidate, m
    double wall_ceiling_gap_m = 0.2;    ///< rule 1: reaches within this of the ceiling, m
    double wall_min_height_m = 0.5;     ///< rule 1: and is at least this tall, m
    double wall_min_top_m = 2.3;        ///< rule 2: reaches above any furniture, m
    double wall_min_height_tall_m = 1.0;  ///< rule 2: and is at least this tall, m
    double wall_min_length_m = 2.5;       ///< rule 3: at least this long ...
    double wall_long_min_top_m = 1.8;     ///< rule 3: ... and reaching this high, m
    double wall_long_ceiling_gap_m = 0.8;  ///< rule 3, ceiling seen: and within this of it, m
    double wall_min_width_m = 0.6;  ///< walls are at least this long (pillar facets are not), m
    double wall_fov_min_top_m =
        1.8;                 ///< rule 4: cut off by the top of the field of view this high, m
    int fov_top_slices = 3;  ///< rule 4: lines within this many slices of the last one
    double wall_fov_top_gap_m =
        0.15;  ///< rule 4: and its top within this of the field of view's top over its extent, m
    /// The ceiling height to take when no surface of the scan is ceiling (level frame, m; NaN:
    /// none). A scan close in front of a wall sees too little ceiling to fit a surface, yet the
    /// ceiling it saw through a door must still fall in the ceiling band (the mission sets it from
    /// the nearest earlier scan that found one).
    double assumed_ceiling_z_m = std::numeric_limits<double>::quiet_NaN();
};

/// Grouping the unexplained points into objects and fitting their boxes (level frame).
struct SegmentationConfig {
    double floor_band_m = 0.05;        ///< points below this height are floor, m
    double floor_max_slope_deg = 5.0;  ///< the floor grows over neighbours this flat ...
    double floor_step_m = 0.02;        ///< ... plus this much height difference (noise), m
    double floor_max_grow_z_m = 0.30;  ///< and never above this height, m
    double floor_max_grow_run_m = 0.5;  ///< the slope allowance grows over at most this run, m
    double ceiling_band_m = 0.05;      ///< points this close below the ceiling are ceiling, m
    double wall_band_front_m = 0.05;   ///< points this far in front of a wall are wall, m
    double wall_band_back_m = 0.65;    ///< and this far behind it (thickness, reveals), m
    double wall_band_margin_m = 0.20;  ///< the wall's length grows by this for the band, m
    double link_distance_m = 0.10;     ///< neighbouring cells closer than this link, m
    double link_spacing_factor = 2.5;  ///< or closer than this many ray spacings at their range
    double link_min_angle_deg = 5.0;   ///< or seen on one surface steeper than this (no depth jump)
    double link_max_distance_m = 2.0;  ///< ... and closer than this (rays 1 deg apart meet a face at
                                       ///< 5 deg incidence 1.6 m apart at 8 m), m
    int min_object_points = 5;         ///< smaller clusters are dropped as clutter
    double wall_cluster_rms_m = 0.05;  ///< clusters this planar and vertical face the wall rules, m
    double occluder_step_m = 0.10;     ///< a neighbouring return this much nearer hides an edge, m
    double wall_max_own_edge_fraction =
        0.05;  ///< such clusters with at most this fraction of their boundary seen are wall
    double extend_to_floor_below_m = 1.0;  ///< objects reaching below this get boxes from z = 0, m
    double footprint_cell_m = 0.10;        ///< cell of the footprint raster that merges objects, m
    double max_shadow_extension_m = 1.0;   ///< longest extension into unobserved shadow, m
    double max_edge_extension_m = 0.5;     ///< longest extension of a line to the next ray, m
    double box_margin_m = 0.02;            ///< added on every side of a box (noise), m
    /// Objects whose nearest return lies farther than this are left for a closer scan
    /// (docs/algorithms.md, "Segmentation", step 7). Matches the range up to which the view
    /// planner counts what a scan saw as seen (planning::LaserConfig::max_range_m), m
    double max_object_range_m = 15.0;
};

/// Voxel reduction of the scan handed to registration and mapping.
struct ReductionConfig {
    double voxel_size_m = 0.05;  ///< edge of the voxels; 0 disables the reduction, m
};

/// The whole chain: reduction, lines, surfaces, levelling, classification, segmentation.
struct ScanProcessingConfig {
    LineDetectionConfig lines;
    SurfaceMergeConfig surfaces;
    LevellingConfig levelling;
    ClassificationConfig classification;
    SegmentationConfig segmentation;
    ReductionConfig reduction;
};

/// Checks every field; returns one message per violated constraint, naming the field.
std::vector<std::string> Validate(const ScanProcessingConfig& config);

}  // namespace ariadne::scan_processing
