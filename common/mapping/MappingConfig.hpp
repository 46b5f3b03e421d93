#pragma once

#include <string>
#include <vector>

#include "geometry/Angles.hpp"

namespace ariadne::mapping {

/// One horizontal slice through the registered scan: the band height_m +- half_thickness_m above
/// the floor (map frame, z up, floor z = 0).
struct SliceSpec {
    double height_m = 0.5;           ///< centre of the band above the floor, m
    double half_thickness_m = 0.05;  ///< half the band's thickness, m (0.5 m +- 0.05 m)
};

/// Which points of a registered scan make a slice (section "Slice" of docs/algorithms.md).
struct SliceConfig {
    std::vector<SliceSpec> slices{SliceSpec{}};  ///< one to five bands, distinct heights
    double min_range_m = 0.10;  ///< nearer points (horizontal range) are dropped, m
    double max_range_m = 30.0;  ///< farther points are dropped, m
    double fan_margin_rad = geometry::DegToRad(5.0);  ///< tolerance on the fan's edges, rad
};

/// Hough line detection in one slice (OpenCV HoughLinesPointSet, then inlier fits).
struct LineDetectionConfig {
    double decimation_cell_m = 0.02;  ///< one point per cell enters the Hough, m (0: all)
    double rho_step_m = 0.04;         ///< Hough distance resolution, m
    double theta_step_rad = geometry::DegToRad(1.0);  ///< Hough angle resolution, rad
    int max_candidates = 48;                          ///< Hough peaks examined per round
    int max_rounds = 4;               ///< Hough rounds on the points still unexplained
    double inlier_distance_m = 0.04;  ///< points this near a line support it, m
    double max_gap_m = 0.30;          ///< a line splits where its inliers are further apart, m
    /// ... unless the gap subtends at most this angle at the viewpoint: the scanner's returns
    /// lie an angular step apart, so their spacing grows with range (1 deg is 0.44 m at 25 m)
    /// and a far wall would otherwise fall apart into dropped points. 3 deg bridges two lost
    /// returns of a 1 deg fan; a 0.9 m door stays open out to 17 m. 0 disables it, rad.
    double max_gap_angle_rad = geometry::DegToRad(3.0);
    /// ... and unless a return between the gap's ends lies more than this behind the line: the
    /// scanner saw through the gap (a door at a grazing angle subtends well under 3 deg), m.
    double see_through_depth_m = 0.20;
    /// A gap bridged by its angle that is wider than this is labelled unseen: no ray fell in it,
    /// and a passage as wide as the robot (0.6 m) could hide there. The line is reported in pieces
    /// on one fit, joined by unseen edges along it (a far wall sampled at a grazing angle is
    /// mostly unseen). Must be >= max_gap_m, m.
    double max_seen_gap_m = 0.60;
    int min_line_points = 5;          ///< fewest inliers of a line of positive length
    double min_line_length_m = 0.20;  ///< shortest line of positive length, m
    double corner_snap_m = 0.15;      ///< ends this near two lines' crossing move onto it, m
    double min_corner_angle_rad = geometry::DegToRad(20.0);  ///< snap only less parallel lines
    double cluster_radius_m = 0.10;      ///< leftover points this close form one cluster, m
    int min_cluster_points = 2;          ///< fewest points of a line of length 0
    double max_cluster_extent_m = 0.15;  ///< wider clusters split into several, m
};

/// Polygon construction from the lines of one slice (the paper's figure 3).
struct PolygonConfig {
    double point_shadow_half_angle_rad = geometry::DegToRad(0.5);  ///< a cluster's shadow, rad
    double min_line_distance_m = 0.05;  ///< lines passing nearer the scanner are dropped, m
    double fan_margin_rad = geometry::DegToRad(5.0);  ///< lines are clipped to fan + this, rad
    double max_chord_angle_rad = geometry::DegToRad(150.0);  ///< wider chords get more vertices
    double chord_min_range_m = 0.30;  ///< those vertices lie at least this far out, m
    double vertex_merge_m = 1e-4;     ///< nearer consecutive vertices are merged, m
    double min_area_m2 = 1e-3;        ///< smaller polygons are reported as empty, m^2
    /// A return of the slice lying deeper than this inside the polygon built from the lines
    /// (between the scanner and an edge) bounds the polygon too (docs/algorithms.md, "Stray
    /// returns"): above the 4 cm inlier band of a line and five times the 1 cm range noise.
    /// 0 disables, m.
    double stray_return_depth_m = 0.05;
    /// A line's ends are the extreme returns on it, but the wall may go on up to the next ray:
    /// each end is extended along the line to the neighbouring ray's bearing (one
    /// SliceViewpoint::ray_step_rad), at most this far, as an unseen edge. Without it the
    /// polygon cuts wall ends and pillar corners by up to the rays' spacing (docs/algorithms.md,
    /// "End extension"). 0 disables, m.
    double max_end_extension_m = 0.20;
};

/// Label-preserving union of labelled polygons with Clipper (Vatti), in integer coordinates.
struct UnionConfig {
    double scale_per_m = 1e4;          ///< integer units per metre (1e4: 0.1 mm)
    double label_tolerance_m = 0.005;  ///< result edges this near an input edge lie on it, m
    double label_max_angle_rad = geometry::DegToRad(2.0);  ///< and parallel within this, rad
    double min_label_run_m = 0.01;       ///< shorter label runs take their neighbours' label, m
    double clean_distance_m = 0.001;     ///< Clipper CleanPolygons distance, m
    double sliver_width_m = 0.01;        ///< rings of mean width 2A/P below this go, m
    double min_island_area_m2 = 0.0025;  ///< smaller separate free-space rings go, m^2
    /// Turn the sweep of the outer rings by 90° (exactly, on the integer grid) when they are wider
    /// than tall, so that the sweep line runs along the shorter side: fewer active edges per
    /// scanbeam; the same union up to Clipper's rounding of crossings (0.1 mm) and CleanPolygon's
    /// choice of vertices (within clean_distance_m).
    bool sweep_along_longer_side = true;
    /// Compute the two common kinds of hole piece (a hole's overlap with the holes of one later
    /// polygon; a hole minus one outer region) directly (RingIntersection.hpp) where the rings are
    /// in general position, instead of by a Clipper call; the same rings up to the rounding of
    /// crossings (half a grid unit).
    bool direct_pieces = true;
};

/// Everything map building needs, with the paper's defaults.
struct MappingConfig {
    SliceConfig slice;
    LineDetectionConfig lines;
    PolygonConfig polygon;
    UnionConfig merge;
};

/// Checks a slice specification; one message per violated constraint (empty when valid).
std::vector<std::string> Validate(const SliceSpec& spec);
/// Checks a slice configuration (1..5 slices, distinct heights, ranges); empty when valid.
std::vector<std::string> Validate(const SliceConfig& config);
/// Checks a line detection configuration; empty when valid.
std::vector<std::string> Validate(const LineDetectionConfig& config);
/// Checks a polygon configuration; empty when valid.
std::vector<std::string> Validate(const PolygonConfig& config);
/// Checks a union configuration; empty when valid.
std::vector<std::string> Validate(const UnionConfig& config);
/// Checks every part; messages are prefixed with the part's name ("slice.max_range_m ...").
std::vector<std::string> Validate(const MappingConfig& config);

}  // namespace ariadne::mapping
