#include "io/UosFrame.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ariadne::io {

Eigen::Matrix3d UosToOursAxes() {
    Eigen::Matrix3d C;
    C << 0, 0, 1,  // x_ours = z_uos (forward)
        -1, 0, 0,  // y_ours = -x_uos (left)
        0, 1, 0;   // z_ours = y_uos (up)
    return C;
}

Eigen::Vector3d UosPointToOurs(const Eigen::Vector3d& p_uos_cm) {
    return UosToOursAxes() * p_uos_cm / kUosCentimetresPerMetre;
}

Eigen::Vector3d OursPointToUos(const Eigen::Vector3d& p_ours_m) {
    return UosToOursAxes().transpose() * p_ours_m * kUosCentimetresPerMetre;
}

Eigen::Isometry3d UosTransformToOurs(const Eigen::Matrix4d& T_uos_cm) {
    const Eigen::Matrix3d C = UosToOursAxes();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = C * T_uos_cm.topLeftCorner<3, 3>() * C.transpose();
    T.translation() = C * T_uos_cm.topRightCorner<3, 1>() / kUosCentimetresPerMetre;
    return T;
}

Eigen::Matrix4d OursTransformToUos(const Eigen::Isometry3d& T_ours_m) {
    const Eigen::Matrix3d C = UosToOursAxes();
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = C.transpose() * T_ours_m.linear() * C;
    T.topRightCorner<3, 1>() = C.transpose() * T_ours_m.translation() * kUosCentimetresPerMetre;
    return T;
}

Eigen::Matrix4d EulerToMatrix4(const Eigen::Vector3d& t_uos_cm,
                               const Eigen::Vector3d& theta_uos_rad) {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(theta_uos_rad.x(), Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(theta_uos_rad.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(theta_uos_rad.z(), Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = t_uos_cm;
    return T;
}

UosEuler Matrix4ToEuler(const Eigen::Matrix4d& T_uos_cm) {
    // R = Rx(a) Ry(b) Rz(c): R(0,2) = sin b, R(1,2) = -sin a cos b, R(2,2) = cos a cos b,
    // R(0,1) = -cos b sin c, R(0,0) = cos b cos c.
    const Eigen::Matrix3d R = T_uos_cm.topLeftCorner<3, 3>();
    UosEuler out;
    out.t_cm = T_uos_cm.topRightCorner<3, 1>();
    const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
    if (std::abs(R(0, 2)) < 1.0 - 1e-12) {
        out.theta_rad = {std::atan2(-R(1, 2), R(2, 2)), b, std::atan2(-R(0, 1), R(0, 0))};
    } else {
        // Gimbal lock: only a +- c is defined; put it all into c.
        out.theta_rad = {0.0, b, std::atan2(R(1, 0), R(1, 1))};
    }
    return out;
}

Eigen::Isometry3d UosPoseToOurs(const Eigen::Vector3d& t_uos_cm,
                                const Eigen::Vector3d& theta_uos_deg) {
    return UosTransformToOurs(EulerToMatrix4(t_uos_cm, theta_uos_deg * std::numbers::pi / 180.0));
}

UosEuler OursToUosPoseDeg(const Eigen::Isometry3d& T_world_scan) {
    UosEuler pose = Matrix4ToEuler(OursTransformToUos(T_world_scan));
    pose.theta_rad *= 180.0 / std::numbers::pi;
    return pose;
}

Eigen::Matrix4d FromColumnMajor(const std::array<double, 16>& values) {
    return Eigen::Map<const Eigen::Matrix4d>(values.data());  // Eigen's default is column-major
}

std::array<double, 16> ToColumnMajor(const Eigen::Matrix4d& T) {
    std::array<double, 16> values{};
    Eigen::Map<Eigen::Matrix4d>(values.data()) = T;
    return values;
}

}  // namespace ariadne::io
