#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "scan_processing/FloorLevelling.hpp"
#include "scan_processing/ObjectSegmenter.hpp"
#include "scan_processing/PointReduction.hpp"
#include "scan_processing/SliceLineDetector.hpp"
#include "scan_processing/Surface.hpp"
#include "scan_processing/SurfaceClassifier.hpp"

namespace ariadne::scan_processing {

/// Counts over the scan's cells.
struct ScanStatistics {
    std::size_t cells = 0;               ///< cells of the grid
    std::size_t valid_returns = 0;       ///< valid cells with finite coordinates
    std::size_t non_finite_returns = 0;  ///< cells flagged valid but NaN or infinite (dropped)
    std::size_t line_points = 0;         ///< returns on lines
    std::size_t surface_points = 0;      ///< returns on lines that joined a surface
};

/// Everything one scan yields. Geometry (lines, surfaces, walls, boxes) is in the level frame:
/// the robot frame levelled onto the measured floor, p_level = floor.T_level_robot * p_robot
/// (identity when no floor was found or levelling is off). Owns all its data.
struct ScanProcessingResult {
    bool ok = false;                    ///< false: the input could not be processed (see errors)
    std::vector<std::string> errors;    ///< what is wrong with the input or the config, and where
    std::vector<std::string> warnings;  ///< what was dropped or assumed on the way
    ScanStatistics stats;
    FloorEstimate floor;                   ///< also holds T_level_robot
    ClassificationResult classification;   ///< ceiling height and coplanar vertical groups (walls)
    std::vector<SliceLine> lines;          ///< every line of every slice; line.surface or -1
    std::vector<Surface> surfaces;         ///< planar patches with class and extent
    std::vector<SegmentedObject> objects;  ///< boxes of everything but floor, ceiling and walls
    /// Segmented like `objects` but with their nearest return beyond max_object_range_m: no
    /// objects of this scan (a closer scan segments them); a map may let them narrow an object
    /// it holds (each still bounds what its scan cannot rule out), never add one.
    std::vector<SegmentedObject> far_objects;
    SegmentationStats segmentation;        ///< where the returns went
    std::string objects_note;              ///< why there are no objects, when there are none
    ReducedCloud reduced_robot;            ///< voxel-reduced valid returns, robot frame
    Eigen::Vector3d scanner_level = Eigen::Vector3d::Zero();  ///< scanner position, level frame
};

}  // namespace ariadne::scan_processing
