#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

namespace ariadne::geometry {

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

/// The moments of points[indices[i]] - origin (e.g. a k-NN neighbourhood about its query point):
/// centred near the points, so the covariance keeps its precision far from the frame's origin.
PointMoments MomentsAbout(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& points,
                          std::span<const std::uint32_t> indices);

}  // namespace ariadne::geometry
