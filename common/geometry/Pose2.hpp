#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ariadne::geometry {

/// A pose in the plane: position in metres and heading in radians (counter-clockwise from +x).
/// As T_a_b it maps coordinates in frame b into frame a.
struct Pose2 {
    double x_m = 0.0;
    double y_m = 0.0;
    double yaw_rad = 0.0;

    /// Position as a vector, metres.
    Eigen::Vector2d Translation() const { return {x_m, y_m}; }
};

/// Composition T_a_c = T_a_b * T_b_c; the result's yaw is wrapped to (-pi, pi].
Pose2 Compose(const Pose2& T_a_b, const Pose2& T_b_c);

/// Inverse T_b_a of T_a_b.
Pose2 Inverse(const Pose2& T_a_b);

/// Maps a point p_b given in frame b into frame a.
Eigen::Vector2d TransformPoint(const Pose2& T_a_b, const Eigen::Vector2d& p_b);

/// The planar pose as a 3D isometry (rotation about +z, z translation 0).
Eigen::Isometry3d ToIsometry3(const Pose2& T_a_b);

/// Projects a 3D isometry onto the plane: x, y and the yaw of its x axis.
Pose2 FromIsometry3(const Eigen::Isometry3d& T_a_b);

}  // namespace ariadne::geometry
