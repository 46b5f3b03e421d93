#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace ariadne::mapping {

/// A total-least-squares line through 2D points: centroid, unit direction, and the orthogonal
/// RMS residual, in the frame of the points (m).
struct LineFit {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  ///< unit vector along the line
    double rms_m = 0.0;
    std::size_t count = 0;

    /// Unit normal (direction turned by +90 degrees).
    Eigen::Vector2d Normal() const { return {-direction.y(), direction.x()}; }
    /// Signed orthogonal distance of p from the line, m.
    double Distance(const Eigen::Vector2d& p) const { return Normal().dot(p - centroid); }
    /// Coordinate of p's projection along the line, measured from the centroid, m.
    double Along(const Eigen::Vector2d& p) const { return direction.dot(p - centroid); }
};

/// Fits a line to points[indices] (all points when indices is empty) by total least squares
/// (principal axis of the scatter matrix). Fewer than two points give a line of count < 2.
LineFit FitLine(const std::vector<Eigen::Vector2d>& points,
                const std::vector<std::size_t>& indices = {});

}  // namespace ariadne::mapping
