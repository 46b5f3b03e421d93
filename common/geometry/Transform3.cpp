#include "geometry/Transform3.hpp"

#include <algorithm>
#include <cmath>

namespace ariadne::geometry {

Eigen::Isometry3d FromXyzRpy(double x_m, double y_m, double z_m, double roll_rad, double pitch_rad,
                             double yaw_rad) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(x_m, y_m, z_m);
    return T;
}

Eigen::Vector3d ToRpy(const Eigen::Matrix3d& R) {
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    return {roll, pitch, yaw};
}

double RotationAngle(const Eigen::Isometry3d& T) {
    const double cos_angle = std::clamp((T.linear().trace() - 1.0) / 2.0, -1.0, 1.0);
    return std::acos(cos_angle);
}

PoseError ComparePoses(const Eigen::Isometry3d& T_reference, const Eigen::Isometry3d& T_estimate) {
    const Eigen::Isometry3d delta = T_reference.inverse() * T_estimate;
    return {delta.translation().norm(), RotationAngle(delta)};
}

}  // namespace ariadne::geometry
