#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ariadne::scan_processing {

/// First and second moments of a point set (count, sum, sum of outer products), in the frame of
/// its points. Merging two sets adds their moments, so lines and surfaces refit in O(1).
struct PointMoments {
    double count = 0.0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();

    /// Adds one point.
    void Add(const Eigen::Vector3d& p) {
        count += 1.0;
        sum += p;
        sum_outer.noalias() += p * p.transpose();
    }
    /// Adds another point set.
    void Add(const PointMoments& other) {
        count += other.count;
        sum += other.sum;
        sum_outer += other.sum_outer;
    }
    /// Mean of the points (zero for an empty set).
    Eigen::Vector3d Mean() const {
        return count > 0.0 ? Eigen::Vector3d(sum / count) : Eigen::Vector3d::Zero();
    }
    /// Population covariance of the points (zero for an empty set).
    Eigen::Matrix3d Covariance() const;
};

/// The moments of the same points seen in frame a, given T_a_b and moments in frame b.
PointMoments TransformMoments(const Eigen::Isometry3d& T_a_b, const PointMoments& moments_b);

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

/// Fits a plane to the moments (closed-form 3x3 eigen decomposition).
PlaneFit FitPlane(const PointMoments& moments);

/// Mean squared distance of the points behind `moments` to the plane n.x = offset.
double MeanSquaredDistance(const PointMoments& moments, const Eigen::Vector3d& normal,
                           double offset_m);

}  // namespace ariadne::scan_processing
