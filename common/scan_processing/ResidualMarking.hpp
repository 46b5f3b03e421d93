#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "scan_processing/ObjectSegmenter.hpp"

namespace ariadne::scan_processing {

/// Per-cell state of segmentation's first step (level frame). Exposed for tests.
struct CellStates {
    std::vector<Eigen::Vector3d> level_points;  ///< every return, level frame; NaN where none
    std::vector<int> parent;        ///< union-find over unexplained returns; -1: explained or none
    std::vector<int> wall_of_cell;  ///< wall group explaining a return, -1: none
    std::vector<std::uint8_t> floor;  ///< 1 where a return is explained as floor
};

/// Marks every return that floor, ceiling or walls explain: returns on lines of such surfaces,
/// in the floor band, the ceiling band or a wall's band; then grows walls and floor over the
/// organised grid (GrowWalls, GrowFloor). What is left is initialised as union-find singletons.
CellStates MarkExplained(const SegmentationInput& input, const SegmentationConfig& config,
                         SegmentationStats& stats);

}  // namespace ariadne::scan_processing
