#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/SurfaceMerger.hpp"

namespace ariadne::scan_processing {

/// The floor plane as measured in the robot frame, and the transform that levels the scan onto
/// it: T_level_robot maps robot-frame points into the level frame, where the measured floor is
/// z = 0 and z is its normal. No yaw: the level frame's x axis stays in the robot's x-z plane.
struct FloorEstimate {
    bool found = false;    ///< a floor with enough support was measured
    bool applied = false;  ///< T_level_robot is the measured levelling
    std::string note;      ///< why no floor was found or used
    Eigen::Vector3d normal_robot = Eigen::Vector3d::UnitZ();  ///< unit, pointing up
    double height_at_origin_m = 0.0;  ///< floor z under the robot origin, robot frame, m
    double tilt_deg = 0.0;            ///< angle between floor normal and robot z, deg
    double rms_m = 0.0;               ///< RMS distance of the floor points to the plane, m
    int support_points = 0;           ///< points on the floor surfaces used
    std::vector<int> surfaces;        ///< merged surfaces taken as floor
    Eigen::Isometry3d T_level_robot = Eigen::Isometry3d::Identity();
};

/// Finds the floor among merged surfaces (robot frame): the best supported near-horizontal
/// surface below the scanner within the search band, plus every surface coplanar with it.
/// viewpoint_robot: the scanner position, robot frame.
FloorEstimate EstimateFloor(const std::vector<MergedSurface>& surfaces,
                            const Eigen::Vector3d& viewpoint_robot, const LevellingConfig& config);

}  // namespace ariadne::scan_processing
