#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "mapping/MappingConfig.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping {

/// A line found in a slice, endpoints in the map frame (m). A line of length 0 (a == b) stands
/// for an isolated cluster of points (a chair leg, a thin pillar) at the cluster's centroid, or
/// for a lone return of a wall whose neighbours lie more than max_seen_gap_m away along it.
struct DetectedLine {
    Eigen::Vector2d a_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d b_m = Eigen::Vector2d::Zero();
    std::size_t num_inliers = 0;  ///< points explained by the line (after decimation)
    double rms_m = 0.0;  ///< RMS orthogonal residual of the inliers (spread for clusters), m
    /// A stray return's beam footprint (FindStrayReturns), not a wall: its ends are where the
    /// beam's width ends, so BuildScanPolygon does not extend them to the neighbouring rays.
    bool beam_footprint = false;

    double Length() const { return (b_m - a_m).norm(); }
    bool IsPoint() const { return a_m == b_m; }
};

/// The lines of one slice: lines of positive length first, then lines of length 0.
struct LineDetectionResult {
    std::vector<DetectedLine> lines;
    std::size_t input_points = 0;        ///< points of the slice
    std::size_t hough_points = 0;        ///< points after decimation
    std::size_t unexplained_points = 0;  ///< on no line and in no cluster (dropped as noise)
    int hough_rounds = 0;                ///< HoughLinesPointSet calls made
};

/// Detects lines in a slice (section "Hough lines" of docs/algorithms.md): decimation, rounds of
/// OpenCV's HoughLinesPointSet on the points not yet explained, each peak refined by total least
/// squares on its inliers and split at gaps, endpoints = the extreme inliers projected on the fit;
/// a line that bridges gaps wider than max_seen_gap_m comes in collinear pieces, one per seen
/// stretch; corners snapped; leftover clusters become lines of length 0.
LineDetectionResult DetectLines(const Slice2D& slice, const LineDetectionConfig& config);

/// Moves endpoints of pairs of non-parallel lines that nearly meet onto the lines' intersection
/// (corners), in place. Lines of length 0 are left alone.
void SnapCorners(std::vector<DetectedLine>& lines, const LineDetectionConfig& config);

/// Clusters of leftover points as lines of length 0.
struct ClusterResult {
    std::vector<DetectedLine> points;  ///< one line of length 0 per cluster (or part of one)
    std::size_t unclustered = 0;       ///< points in clusters too small to count
};

/// Groups `points` (m) into clusters of neighbours closer than config.cluster_radius_m and returns
/// a line of length 0 for every cluster of at least config.min_cluster_points points; clusters
/// wider than config.max_cluster_extent_m are split along their principal axis.
ClusterResult ClusterPoints(const std::vector<Eigen::Vector2d>& points,
                            const LineDetectionConfig& config);

}  // namespace ariadne::mapping
