#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

/// SO(3) helpers of the analytic Ceres costs: exponential map and right Jacobian
/// (d/domega R(omega) v = -R(omega) [v]x J_r(omega)).
namespace ariadne::registration {

/// The skew-symmetric matrix [v]x with [v]x w = v x w.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return S;
}

/// R(omega) = exp([omega]x) (Rodrigues), omega in rad.
inline Eigen::Matrix3d ExpSo3(const Eigen::Vector3d& omega) {
    const double angle = omega.norm();
    if (angle < 1e-12) return Eigen::Matrix3d::Identity() + Skew(omega);
    return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}

/// J_r(omega) = I - (1 - cos a)/a^2 [omega]x + (a - sin a)/a^3 [omega]x^2, a = |omega|.
inline Eigen::Matrix3d RightJacobianSo3(const Eigen::Vector3d& omega) {
    const double a2 = omega.squaredNorm();
    const Eigen::Matrix3d W = Skew(omega);
    if (a2 < 1e-10) return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 6.0;  // Taylor
    const double a = std::sqrt(a2);
    return Eigen::Matrix3d::Identity() - (1.0 - std::cos(a)) / a2 * W +
           (a - std::sin(a)) / (a2 * a) * W * W;
}

}  // namespace ariadne::registration
