#pragma once

#include <Eigen/Core>

#include "geometry/PointMoments.hpp"

namespace ariadne::scan_processing {

/// Total-least-squares plane n.x = offset of a point set; eigen-spreads along its axes.
struct PlaneFit {
    bool valid = false;                                  ///< at least 3 points
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit normal (sign arbitrary)
    double offset_m = 0.0;                               ///< n . x = offset for points on the plane
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< mean of the points, m
    double rms_m = 0.0;           ///< RMS distance of the points to the plane
    double minor_spread_m = 0.0;  ///< standard deviation along the second in-plane axis, m
    double major_spread_m = 0.0;  ///< standard deviation along the first in-plane axis, m
    Eigen::Vector3d major_axis = Eigen::Vector3d::UnitX();  ///< unit direction of largest spread
};

/// Fits a plane to the moments (their principal axes, geometry::PrincipalAxesOf).
PlaneFit FitPlane(const geometry::PointMoments& moments);

/// Mean squared distance of the points behind `moments` to the plane n.x = offset.
double MeanSquaredDistance(const geometry::PointMoments& moments, const Eigen::Vector3d& normal,
                           double offset_m);

}  // namespace ariadne::scan_processing
