#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/PointMoments.hpp"

namespace ariadne::geometry {

/// The principal component analysis of a point set: the eigen decomposition of its covariance.
/// Its smallest axis is a plane's normal, its largest a line's direction; the variances say how
/// planar or linear the set is.
struct PrincipalAxes {
    /// Eigenvalues of the covariance, ascending, m^2 (rounding can leave one a little below 0).
    Eigen::Vector3d variances_m2 = Eigen::Vector3d::Zero();
    /// Column i: the unit direction of variances_m2(i), sign arbitrary, in the points' frame.
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

/// The principal axes of the points behind `moments` (closed-form 3x3 eigen decomposition of
/// PointMoments::Covariance; an empty set has zero variances). The closed form resolves a
/// variance near a double root (the two small ones of a line) only to about sqrt(machine epsilon)
/// of the largest.
PrincipalAxes PrincipalAxesOf(const PointMoments& moments);

/// The covariance of points[indices] about their mean, in two passes (the mean, then the centred
/// outer products), m^2; at least one index.
Eigen::Matrix3d CentredCovariance(const std::vector<Eigen::Vector3d>& points,
                                  std::span<const std::uint32_t> indices);

/// The variances alone (eigenvalues, ascending, m^2) of a covariance by the iterative (QR)
/// solver: slower than PrincipalAxesOf's closed form, but every variance is resolved to about
/// machine epsilon of the largest, the smallest of a near-planar neighbourhood included.
Eigen::Vector3d PrincipalVariances(const Eigen::Matrix3d& covariance);

}  // namespace ariadne::geometry
