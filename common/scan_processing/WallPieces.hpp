#pragma once

#include <Eigen/Core>
#include <vector>

#include "scan_processing/ObjectExtent.hpp"
#include "scan_processing/ObjectSegmenter.hpp"

namespace ariadne::scan_processing {

/// Step 3 of SegmentObjects (level frame): drops the clusters that one vertical plane explains
/// when they are pieces of wall that yielded no surface (the wall rules call them walls, or the
/// scan saw no edge of their own: a wall strip seen through a door or between furniture).
/// Counts them in stats.
void DropWallClusters(std::vector<Cluster>& clusters, std::vector<int>& parent,
                      const std::vector<Eigen::Vector3d>& level_points,
                      const SegmentationInput& input, const SegmentationConfig& config,
                      SegmentationStats& stats);

/// What SplitOffWallPieces took out of the clusters.
struct WallPiecesTaken {
    int pieces = 0;   ///< wall pieces found inside clusters
    int returns = 0;  ///< their returns
};

/// Step 3b: a cluster that no vertical plane explains may still be a wall piece linked to an
/// object across a depth jump (far away, rays 1 deg apart are farther apart than the depth of
/// the jump, so the link tests take the jump for a surface at moderate incidence). Finds the
/// dominant vertical plane of each such cluster (RANSAC over pairs of returns, deterministic);
/// when its inliers are a wall piece by the tests of step 3, they leave the union-find
/// (`parent` -1). The caller links the rest anew.
WallPiecesTaken SplitOffWallPieces(const std::vector<Cluster>& clusters, std::vector<int>& parent,
                                   const std::vector<Eigen::Vector3d>& level_points,
                                   const SegmentationInput& input,
                                   const SegmentationConfig& config);

}  // namespace ariadne::scan_processing
