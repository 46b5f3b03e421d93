#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ariadne::geometry {

/// Builds T_a_b from a translation in metres and roll, pitch, yaw in radians
/// (R = Rz(yaw) * Ry(pitch) * Rx(roll), the ROS/aerospace convention).
Eigen::Isometry3d FromXyzRpy(double x_m, double y_m, double z_m, double roll_rad, double pitch_rad,
                             double yaw_rad);

/// Roll, pitch, yaw in radians of a rotation, inverse of FromXyzRpy's convention.
Eigen::Vector3d ToRpy(const Eigen::Matrix3d& R);

/// The angle in radians of the rotation of an isometry (0 .. pi).
double RotationAngle(const Eigen::Isometry3d& T);

/// Errors of an estimate against a reference: translation in metres, rotation in radians,
/// both of the relative transform T_reference^-1 * T_estimate.
struct PoseError {
    double translation_m = 0.0;
    double rotation_rad = 0.0;
};

/// Relative error of T_estimate against T_reference (both T_a_b of the same frames).
PoseError ComparePoses(const Eigen::Isometry3d& T_reference, const Eigen::Isometry3d& T_estimate);

}  // namespace ariadne::geometry
