#include "geometry/Pose2.hpp"

#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::geometry {

Pose2 Compose(const Pose2& T_a_b, const Pose2& T_b_c) {
    const double c = std::cos(T_a_b.yaw_rad);
    const double s = std::sin(T_a_b.yaw_rad);
    return {T_a_b.x_m + c * T_b_c.x_m - s * T_b_c.y_m, T_a_b.y_m + s * T_b_c.x_m + c * T_b_c.y_m,
            WrapToPi(T_a_b.yaw_rad + T_b_c.yaw_rad)};
}

Pose2 Inverse(const Pose2& T_a_b) {
    const double c = std::cos(T_a_b.yaw_rad);
    const double s = std::sin(T_a_b.yaw_rad);
    return {-c * T_a_b.x_m - s * T_a_b.y_m, s * T_a_b.x_m - c * T_a_b.y_m, WrapToPi(-T_a_b.yaw_rad)};
}

Eigen::Vector2d TransformPoint(const Pose2& T_a_b, const Eigen::Vector2d& p_b) {
    const double c = std::cos(T_a_b.yaw_rad);
    const double s = std::sin(T_a_b.yaw_rad);
    return {T_a_b.x_m + c * p_b.x() - s * p_b.y(), T_a_b.y_m + s * p_b.x() + c * p_b.y()};
}

Eigen::Isometry3d ToIsometry3(const Pose2& T_a_b) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(T_a_b.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(T_a_b.x_m, T_a_b.y_m, 0.0);
    return T;
}

Pose2 FromIsometry3(const Eigen::Isometry3d& T_a_b) {
    const Eigen::Vector3d x_axis = T_a_b.linear().col(0);
    return {T_a_b.translation().x(), T_a_b.translation().y(), std::atan2(x_axis.y(), x_axis.x())};
}

}  // namespace ariadne::geometry
